find_package(GTest REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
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
    nav/navigator_faults_test.cpp
    nav/navigator_test.cpp
    nav/nd_guards_test.cpp
    nav/nd_security_zone_test.cpp
    nav/nearness_diagram_test.cpp
    nav/occupancy_grid_test.cpp
    nav/param_fields_test.cpp
    nav/perception_allocation_test.cpp
    nav/perception_test.cpp
    nav/plane_segmentation_test.cpp
    nav/pose2_test.cpp
    nav/skirting_line_detector_test.cpp
    nav/velocity_laws_test.cpp
    nav/wheel_odometry_test.cpp
  LIBS corridor_nav corridor_pcl)
corridor_test(sensors_tests SOURCES sensors/kinect_intrinsics_test.cpp sensors/kinect_test.cpp
              sensors/kinect_params_test.cpp sensors/lighting_test.cpp sensors/ir_camera_test.cpp
              sensors/projector_shadows_test.cpp sensors/seed_mixing_test.cpp
              sensors/kinect_firmware_test.cpp LIBS corridor_sensors)
corridor_test(sim_tests
  SOURCES
    sim/casting/embree_ray_caster_test.cpp
    sim/casting/raster_ray_caster_test.cpp
    sim/casting/kinect_world_test.cpp
    sim/casting/kinect_light_test.cpp
    sim/experiment/closed_loop_test.cpp
    sim/experiment/failed_stops_test.cpp
    sim/experiment/failure_cause_test.cpp
    sim/experiment/frame_evidence_test.cpp
    sim/experiment/proportion_statistics_test.cpp
    sim/experiment/study_folder_test.cpp
    sim/experiment/study_merge_test.cpp
    sim/experiment/study_report_test.cpp
    sim/experiment/controller_test.cpp
    sim/experiment/trial_cause_test.cpp
    sim/experiment/trial_draws_test.cpp
    sim/experiment/trial_faults_test.cpp
    sim/experiment/trial_outcome_test.cpp
    sim/experiment/trial_record_json_test.cpp
    sim/experiment/sun_exposure_test.cpp
    sim/experiment/trial_stall_test.cpp
    sim/experiment/trial_test.cpp
    sim/geometry/exact_box_test.cpp
    sim/geometry/solar_position_test.cpp
    sim/io/depth_export_test.cpp
    sim/io/file_io_test.cpp
    sim/physics/corridor_solids_test.cpp
    sim/physics/drive_limiter_test.cpp
    sim/physics/pioneer_test.cpp
    sim/physics/world_test.cpp
    sim/spec/lighting_spec_loader_test.cpp
    sim/spec/robot_spec_loader_test.cpp
    sim/spec/spec_text_test.cpp
    sim/spec/study_spec_test.cpp
    sim/spec/world_spec_loader_test.cpp
  LIBS corridor_sim)
corridor_test(render_tests
  SOURCES
    sim/render/text_test.cpp
    sim/render/chase_view_test.cpp
    sim/render/condition_view_test.cpp
    sim/render/frame_export_test.cpp
    sim/render/rgb_image_test.cpp
    sim/render/success_map_test.cpp
    sim/render/sweep_plot_test.cpp
    sim/render/top_view_test.cpp
  LIBS corridor_render PNG::PNG nlohmann_json::nlohmann_json)
corridor_test(rosbag_tests
  SOURCES
    sim/rosbag/bag_navigation_test.cpp
    sim/rosbag/trial_bag_test.cpp
  LIBS corridor_rosbag corridor_sim)
corridor_test(video_tests
  SOURCES sim/video/trial_video_test.cpp
  LIBS corridor_video PkgConfig::CORRIDOR_FFMPEG)
corridor_test(tools_tests
  SOURCES
    tools/arithmetic_class_test.cpp
    tools/bad_input_catalogue_test.cpp
    tools/navigate_cli_test.cpp
    tools/output_folder_cli_test.cpp
    tools/snapshot_cli_test.cpp
    tools/trial_replays_cli_test.cpp
    tools/study_progress_test.cpp
    tools/study_resume_test.cpp
    tools/validate_cli_test.cpp
    tools/write_failure_catalogue_test.cpp
    ${PROJECT_SOURCE_DIR}/tools/study_progress.cpp
  LIBS corridor_render corridor_rosbag nlohmann_json::nlohmann_json)
add_dependencies(tools_tests corridor-sim)

# The golden study: one committed answer (tests/golden) that every kernel path must give. The
# default paths in every build; the others, which take as long again, in the non-sanitizer build.
set(CORRIDOR_GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_study_test.sh)
add_test(NAME GoldenStudy COMMAND bash ${CORRIDOR_GOLDEN} $<TARGET_FILE:corridor-sim> ${PROJECT_SOURCE_DIR})
set(CORRIDOR_GOLDEN_TESTS GoldenStudy)
if(NOT CORRIDOR_SANITIZE)
  add_test(NAME GoldenStudyAvx512Paths
           COMMAND bash ${CORRIDOR_GOLDEN} $<TARGET_FILE:corridor-sim> ${PROJECT_SOURCE_DIR} avx512 avx512)
  add_test(NAME GoldenStudyBaselinePaths
           COMMAND bash ${CORRIDOR_GOLDEN} $<TARGET_FILE:corridor-sim> ${PROJECT_SOURCE_DIR} baseline sse2)
  list(APPEND CORRIDOR_GOLDEN_TESTS GoldenStudyAvx512Paths GoldenStudyBaselinePaths)
endif()
set_tests_properties(${CORRIDOR_GOLDEN_TESTS} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# A trial's bag as Debian's python3-rosbag reads it (Debian's own python: another on PATH does
# not see Debian's modules).
add_test(NAME TrialBagPython
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/trial_bag_python_test.py
                 $<TARGET_FILE:corridor-sim> ${PROJECT_SOURCE_DIR})

add_test(NAME DependencyRule
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/dependency_rule_test.sh ${PROJECT_SOURCE_DIR})

# A real single-node Slurm (Debian's packages, private munge socket and slurm.conf) running a
# sharded study and its merge. Registered only in the non-sanitizer build: CI runs both builds,
# and one Slurm run is enough (the shards exercise the same code the study tests already cover
# under the sanitizers). Exit 77 = skipped: the Slurm packages could not be installed, or slurmd
# cannot start on this machine (no cgroup file system, as in some containers).
if(NOT CORRIDOR_SANITIZE)
  add_test(NAME SlurmStudy
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/slurm_study_test.sh
                   $<TARGET_FILE:corridor-sim> ${PROJECT_SOURCE_DIR})
  set_tests_properties(SlurmStudy PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# The Python module's tests (pytest), against the module and corridor-sim of this build.
if(CORRIDOR_BUILD_PYTHON_MODULE)
  add_test(NAME PythonModule
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(PythonModule PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CORRIDOR_SIM_EXE=$<TARGET_FILE:corridor-sim>;CORRIDOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 900)
endif()

# The C++ example, built against an install of this build into a temporary prefix. Not under the
# sanitizers: the example is built without them and could not load their runtime.
if(NOT CORRIDOR_SANITIZE AND NOT CORRIDOR_SANITIZE_THREAD)
  add_test(NAME CppControllerExample
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/cpp_example_test.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(CppControllerExample PROPERTIES TIMEOUT 900)
endif()
