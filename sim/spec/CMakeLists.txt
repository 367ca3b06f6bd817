# Reading and checking the YAML files a user writes (worlds, robots, lighting, scenarios, studies).
# Built without Bullet, Embree or the simulation, so that the loaders' fuzz target (tests/fuzz)
# links it alone; yaml-cpp stays private.
add_library(corridor_spec
  controller_spec_loader.cpp
  lighting_spec_loader.cpp
  robot_spec_loader.cpp
  scenario_spec_loader.cpp
  spec_error.cpp
  spec_file.cpp
  study_spec_loader.cpp
  world_spec_loader.cpp
  yaml_reader.cpp
)
target_include_directories(corridor_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_spec PUBLIC corridor_geometry corridor_nav corridor_sensors
                                    PRIVATE yaml-cpp corridor_warnings)
