# Files a trial leaves for other tools: depth images (PNG, PCD) and the navigator's records (JSON).
# PCL found directly, as in nav/ (its package file drags in VTK).
find_library(CORRIDOR_PCL_io_LIBRARY pcl_io REQUIRED)

# Every file the program writes or reads whole goes through these few POSIX calls, so that each
# failure is an IoError with the system's reason (and the write-failure test hook sees it). No
# other dependency, so that the fuzz build links it alone.
add_library(corridor_file_io
  atomic_file.cpp
  io_error.cpp
  line_journal.cpp
  read_file.cpp
  write_all.cpp
  write_fault.cpp
)
target_include_directories(corridor_file_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_file_io PRIVATE corridor_warnings)

add_library(corridor_io
  depth_pcd.cpp
  depth_png.cpp
  navigator_record_json.cpp
  png_encoding.cpp
)
target_include_directories(corridor_io PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(corridor_io SYSTEM PRIVATE ${CORRIDOR_PCL_INCLUDE_DIR})
target_link_libraries(corridor_io PUBLIC corridor_nav corridor_file_io nlohmann_json::nlohmann_json
                                  PRIVATE PNG::PNG ${CORRIDOR_PCL_io_LIBRARY}
                                          ${CORRIDOR_PCL_common_LIBRARY} corridor_warnings)
