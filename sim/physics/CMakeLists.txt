# The Bullet world of a corridor and the Pioneer body stepped in it; Bullet stays private.
add_library(corridor_physics
  corridor_solids.cpp
  drive_limiter.cpp
  pioneer.cpp
  solid_mesh.cpp
  world.cpp
)
target_include_directories(corridor_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(corridor_physics SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(corridor_physics PUBLIC corridor_spec corridor_geometry corridor_nav
                                       PRIVATE ${BULLET_LIBRARIES} corridor_warnings)
