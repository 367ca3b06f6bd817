# Files a trial leaves for other tools: depth images (PNG, PCD) and the navigator's records (JSON).
# PCL found directly, as in nav/ (its package file drags in VTK).
find_library(CORRIDOR_PCL_io_LIBRARY pcl_io REQUIRED)
add_library(corridor_io
  atomic_file.cpp
  depth_pcd.cpp
  depth_png.cpp
  navigator_record_json.cpp
)
target_include_directories(corridor_io PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(corridor_io SYSTEM PRIVATE ${CORRIDOR_PCL_INCLUDE_DIR})
target_link_libraries(corridor_io PUBLIC corridor_nav nlohmann_json::nlohmann_json
                                  PRIVATE PNG::PNG ${CORRIDOR_PCL_io_LIBRARY}
                                          ${CORRIDOR_PCL_common_LIBRARY} corridor_warnings)
