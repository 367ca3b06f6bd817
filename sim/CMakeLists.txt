# The simulator, one target per concern; each folder's CMakeLists.txt says what it may use, and
# tests/tools/dependency_rule_test.sh checks the includes against the same lines:
#   geometry   <- (Eigen only)
#   spec       <- geometry, nav, sensors            (yaml-cpp private)
#   physics    <- spec, geometry, nav               (Bullet private)
#   casting    <- physics, spec, geometry, sensors  (Embree, Bullet private)
#   io         <- nav                               (PNG, PCL io, nlohmann_json private)
#   experiment <- casting, physics, spec, io, geometry, sensors, nav
#   render     <- experiment and everything below   (OSMesa private)
#   rosbag     <- experiment, io, nav                (librosbag private, C++17 inside)
#   video      <- render and everything below        (FFmpeg private)
find_package(Bullet REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(geometry)
add_subdirectory(spec)
add_subdirectory(physics)
add_subdirectory(casting)
add_subdirectory(io)
add_subdirectory(experiment)
# Snapshots build on the simulator, never the other way round.
add_subdirectory(render)
# ROS bags of trials, for the CLI; nothing below depends on them.
add_subdirectory(rosbag)
# Trial videos, for the CLI, drawn by render.
add_subdirectory(video)

# Everything but the snapshots, for the CLI, the benchmarks and the tests.
add_library(corridor_sim INTERFACE)
target_link_libraries(corridor_sim INTERFACE corridor_experiment corridor_casting corridor_physics
                                             corridor_spec corridor_io corridor_geometry)
