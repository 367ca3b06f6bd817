find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per module keeps link times short; tests mirror the source tree.
function(corridor_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main corridor_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE CORRIDOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             CORRIDOR_SIM_EXE="$<TARGET_FILE:corridor-sim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

corridor_test(nav_tests
  SOURCES
    nav/camera_mount_test.cpp
    nav/follow_wall_test.cpp
    nav/ground_transform_test.cpp
    nav/navigator_test.cpp
    nav/nearness_diagram_test.cpp
    nav/occupancy_grid_test.cpp
    nav/perception_allocation_test.cpp
    nav/perception_test.cpp
    nav/pose2_test.cpp
    nav/skirting_line_detector_test.cpp
    nav/velocity_laws_test.cpp
    nav/wheel_odometry_test.cpp
  LIBS corridor_nav)
corridor_test(sensors_tests SOURCES sensors/kinect_intrinsics_test.cpp sensors/kinect_test.cpp LIBS corridor_sensors)
corridor_test(sim_tests
  SOURCES
    sim/closed_loop_test.cpp
    sim/corridor_solids_test.cpp
    sim/depth_export_test.cpp
    sim/drive_limiter_test.cpp
    sim/kinect_world_test.cpp
    sim/pioneer_test.cpp
    sim/proportion_statistics_test.cpp
    sim/robot_spec_loader_test.cpp
    sim/spec_text_test.cpp
    sim/trial_test.cpp
    sim/study_merge_test.cpp
    sim/study_report_test.cpp
    sim/trial_record_json_test.cpp
    sim/world_spec_loader_test.cpp
    sim/world_test.cpp
  LIBS corridor_sim)
corridor_test(tools_tests
  SOURCES
    tools/study_progress_test.cpp
    tools/validate_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/tools/study_progress.cpp
  LIBS corridor_sim)
add_dependencies(tools_tests corridor-sim)

add_test(NAME DependencyRule
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/dependency_rule_test.sh ${PROJECT_SOURCE_DIR})
