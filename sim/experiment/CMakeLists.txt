# Trials, studies and what they leave: the closed loop, Monte Carlo studies, their records,
# merging of shards, statistics and reports, and the identity of the build that ran them.
add_library(corridor_experiment
  build_identity.cpp
  build_identity_json.cpp
  controller_catalogue.cpp
  failure_cause.cpp
  frame_evidence.cpp
  proportion_statistics.cpp
  study.cpp
  study_processes.cpp
  study_merge.cpp
  study_folder.cpp
  failed_stops.cpp
  study_report.cpp
  sun_exposure.cpp
  trial.cpp
  trial_draws.cpp
  trial_outcome.cpp
  trial_record_json.cpp
)
target_include_directories(corridor_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_experiment
  PUBLIC corridor_casting corridor_physics corridor_spec corridor_io corridor_geometry
         corridor_sensors corridor_nav Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE corridor_warnings)
# The commit the binary is built from, looked up at every build (cheap) rather than at configure
# time, which would go stale with the next commit.
add_custom_target(corridor_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/sim/build_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/build_commit.h
  COMMENT "Looking up the commit")
add_dependencies(corridor_experiment corridor_build_commit)
target_include_directories(corridor_experiment PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
