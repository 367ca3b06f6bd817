# Snapshots: raster images, labels and (later in this folder) OSMesa views. OSMesa and GL stay
# PRIVATE so that no GL type reaches a public header.
find_package(PNG REQUIRED)

add_library(corridor_render
  bitmap_font.cpp
  rgb_image.cpp
)
target_include_directories(corridor_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_render PUBLIC corridor_sim PRIVATE PNG::PNG corridor_warnings)
