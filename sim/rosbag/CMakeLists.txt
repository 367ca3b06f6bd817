# ROS 1 bags, with Debian's librosbag (ROS Noetic's). ROS 1's message headers need C++17 (their
# allocators use std::allocator<void>::rebind, gone in C++20): they stay in corridor_bag_file,
# built as C++17, whose own headers are plain structs valid in both. `pkg-config rosbag` fails on
# Debian (it asks for a pluginlib.pc that does not exist), so the libraries are found one by one,
# and rosbag/bag.h's pluginlib chain needs these include folders.
set(CORRIDOR_ROS_INCLUDE_DIRS /usr/include/pluginlib /usr/include/class_loader
                              /usr/include/rcpputils /usr/include/rcutils
                              /usr/include/ament_index_cpp)
foreach(ros_library rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(CORRIDOR_ROS_${ros_library}_LIBRARY ${ros_library} REQUIRED)
  list(APPEND CORRIDOR_ROS_LIBRARIES ${CORRIDOR_ROS_${ros_library}_LIBRARY})
endforeach()
find_path(CORRIDOR_ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)

add_library(corridor_bag_file bag_reader.cpp bag_writer.cpp)
set_target_properties(corridor_bag_file PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(corridor_bag_file PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(corridor_bag_file SYSTEM PRIVATE ${CORRIDOR_ROSBAG_INCLUDE_DIR}
                                                            ${CORRIDOR_ROS_INCLUDE_DIRS})
target_link_libraries(corridor_bag_file PUBLIC corridor_file_io
                                        PRIVATE ${CORRIDOR_ROS_LIBRARIES} corridor_warnings)

# A trial's frames as bag messages (C++20, no ROS header).
add_library(corridor_rosbag bag_navigation.cpp navigator_messages.cpp trial_bag.cpp)
target_include_directories(corridor_rosbag PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_rosbag PUBLIC corridor_experiment corridor_bag_file
                                      PRIVATE corridor_warnings)
