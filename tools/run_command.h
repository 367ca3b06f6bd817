#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include "tools/cli_flags.h"

namespace corridor::tools {

/// What `corridor-sim run` is asked to do: one closed-loop trial of a scenario.
struct RunOptions {
  std::string scenario_file;  ///< a scenario, or a study (then `condition` and `seed` pick a trial)
  std::string condition;      ///< for a study file: the condition to replay
  std::optional<std::uint64_t> seed;  ///< default: the scenario's seed
  std::string out_dir;                ///< empty: print only
  bool overwrite = false;             ///< replace the results already in out_dir (else refused)
  bool json = false;          ///< print the trial's trials.jsonl object instead of the text summary
  std::string bag_file;       ///< empty: no bag; else the trial as a ROS 1 bag here
  int bag_points_every = 10;  ///< the bag's point cloud every n-th frame; 0: none
  std::string bag_depth = "16UC1";  ///< the bag's depth encoding: 16UC1 (mm) or 32FC1 (m)
};

/// Runs the trial, prints its outcome and metrics, and with an output folder writes trial.json
/// (the record, one JSON object), trajectory.csv, top.png (the top view) and, for a failed
/// trial, chase.png (the chase view of the moment it failed); with a bag file, the trial as a ROS
/// bag (an existing file is replaced only with `overwrite`). Returns 0 when the robot traversed
/// the corridor, 1 when the trial failed, 2 for a bad input (one line on `errors`).
int runTrialCommand(const RunOptions& options, std::ostream& out, std::ostream& errors);

/// Adds `run SCENARIO [--condition --seed --out --overwrite --json --bag --bag-points-every
/// --bag-depth]`.
Subcommand addRunCommand(CLI::App& app);

}  // namespace corridor::tools
