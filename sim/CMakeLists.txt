# The simulator: Bullet world, Pioneer body, YAML specs. Bullet and yaml-cpp stay PRIVATE.
find_package(Bullet REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# PCL found directly, as in nav/ (its package file drags in VTK): only depth_pcd.cpp uses it.
find_library(CORRIDOR_PCL_io_LIBRARY pcl_io REQUIRED)

# Reading and checking the YAML files a user writes (worlds, robots, lighting, scenarios, studies).
# A library of its own so that the loaders' fuzz target (tests/fuzz) builds without Bullet, Embree
# or the simulation; corridor_sim re-exports it.
add_library(corridor_spec
  footprint_geometry.cpp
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
target_link_libraries(corridor_spec PUBLIC corridor_nav corridor_sensors PRIVATE yaml-cpp corridor_warnings)

add_library(corridor_sim
  build_identity.cpp
  bullet_ray_caster.cpp
  corridor_solids.cpp
  depth_pcd.cpp
  depth_png.cpp
  drive_limiter.cpp
  embree_ray_caster.cpp
  exact_box.cpp
  kinect_environment.cpp
  navigator_record_json.cpp
  pioneer.cpp
  proportion_statistics.cpp
  solid_mesh.cpp
  study.cpp
  study_merge.cpp
  study_report.cpp
  trial_record_json.cpp
  trial.cpp
  world.cpp
)
target_include_directories(corridor_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(corridor_sim SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS} ${CORRIDOR_PCL_INCLUDE_DIR})
target_link_libraries(corridor_sim
  PUBLIC corridor_spec corridor_nav corridor_sensors Eigen3::Eigen
  PRIVATE ${BULLET_LIBRARIES} embree PNG::PNG ${CORRIDOR_PCL_io_LIBRARY} ${CORRIDOR_PCL_common_LIBRARY}
          nlohmann_json::nlohmann_json corridor_warnings)
# The commit the binary is built from, looked up at every build (cheap) rather than at configure
# time, which would go stale with the next commit.
add_custom_target(corridor_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/sim/build_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/build_commit.h
  COMMENT "Looking up the commit")
add_dependencies(corridor_sim corridor_build_commit)
target_include_directories(corridor_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Snapshots build on the simulator, never the other way round.
add_subdirectory(render)
# The normals of a packet's hits are computed for all its lanes at once: -O3 in every build type,
# no errno or trap semantics on sqrt and division, and no FMA, so that the loop vectorises with the
# same values in every clone.
set_source_files_properties(embree_ray_caster.cpp PROPERTIES COMPILE_OPTIONS
  "-O3;-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
# The exact box tests decide every pixel: no FMA, so that every CPU gives the same bits.
set_source_files_properties(exact_box.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
