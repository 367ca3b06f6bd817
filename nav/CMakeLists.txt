# The navigation stack of the paper. Depends on Eigen (and PCL, for perception) only, so that it
# could run on a real robot fed by a real Kinect.
# PCL's own package file drags in VTK (and, through it, MPI targets that Debian's VTK cannot
# resolve); the four libraries perception needs are found directly instead.
find_path(CORRIDOR_PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 REQUIRED)
set(CORRIDOR_PCL_LIBRARIES)
foreach(component common filters sample_consensus segmentation)
  find_library(CORRIDOR_PCL_${component}_LIBRARY pcl_${component} REQUIRED)
  list(APPEND CORRIDOR_PCL_LIBRARIES ${CORRIDOR_PCL_${component}_LIBRARY})
endforeach()

add_library(corridor_nav
  camera_mount.cpp
  depth_frame.cpp
  floor_plane.cpp
  follow_wall.cpp
  ground_transform.cpp
  navigator.cpp
  nd_guards.cpp
  nd_security_zone.cpp
  nearness_diagram.cpp
  occupancy_grid.cpp
  perception.cpp
  paper_controller.cpp
  param_fields.cpp
  perception_params.cpp
  perception_status.cpp
  plane_segmentation.cpp
  skirting_line.cpp
  skirting_line_detector.cpp
  velocity_laws.cpp
  wheel_odometry.cpp
)
target_include_directories(corridor_nav PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_nav PUBLIC Eigen3::Eigen PRIVATE corridor_warnings)
# PCL stays private: only perception.cpp and plane_segmentation.cpp include it (and the test of
# the latter, through this target), and no public header names a PCL type.
add_library(corridor_pcl INTERFACE)
target_include_directories(corridor_pcl SYSTEM INTERFACE ${CORRIDOR_PCL_INCLUDE_DIR})
target_link_libraries(corridor_pcl INTERFACE ${CORRIDOR_PCL_LIBRARIES})
target_link_libraries(corridor_nav PRIVATE corridor_pcl)
if(CORRIDOR_SANITIZE OR CORRIDOR_FUZZ)
  # Under AddressSanitizer Eigen stops trusting malloc's 16-byte alignment and switches to its
  # handmade allocator; the prebuilt PCL was compiled trusting it. Eigen's allocator is inline,
  # so the two configurations meet in one process (PCL allocates a model through our copy and
  # frees it through its own) and ASan reports a bad free. Keep everyone on PCL's configuration.
  target_compile_definitions(corridor_nav PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
