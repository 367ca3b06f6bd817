find_package(CLI11 REQUIRED)

add_executable(corridor-sim
  capture_command.cpp
  cli_controllers.cpp
  cli_flags.cpp
  corridor_sim_main.cpp
  drive_command.cpp
  frame_stats_text.cpp
  io_failure.cpp
  navigate_command.cpp
  output_folder.cpp
  run_command.cpp
  snapshot_command.cpp
  study_command.cpp
  study_pictures.cpp
  study_replays.cpp
  study_progress.cpp
  trial_selection.cpp
  validate_command.cpp
  video_command.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(corridor-sim PRIVATE corridor_sim corridor_render corridor_rosbag corridor_video
  corridor_python_embedded CLI11::CLI11 nlohmann_json::nlohmann_json
  corridor_warnings)

if(CORRIDOR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(corridor-bench
    bench/bench_main.cpp
    bench/kinect_bench.cpp
    bench/navigator_bench.cpp
    bench/perception_bench.cpp
    bench/physics_bench.cpp
    bench/python_study_bench.cpp
    bench/snapshot_bench.cpp
    bench/trial_bench.cpp
  )
  target_link_libraries(corridor-bench PRIVATE corridor_sim corridor_render corridor_nav
                                               corridor_python_embedded benchmark::benchmark
                                               corridor_warnings)
endif()
if(TARGET corridor-bench)
  target_compile_definitions(corridor-bench PRIVATE CORRIDOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
