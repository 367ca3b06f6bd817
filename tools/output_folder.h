#pragma once

#include <ostream>
#include <string>

namespace corridor::tools {

/// Creates the folder a subcommand's --out names (and its parents). On failure writes one line
/// naming --out to `errors` and returns false.
bool makeOutputFolder(const std::string& dir, std::ostream& errors);

/// Creates the --out folder of a subcommand that writes results (study, merge, run, frames,
/// capture), refusing one that already holds results: a file named as any subcommand names its
/// output (trials.jsonl, summary.csv, report.md, study.json, timing.json, sweep.png, sweep.svg,
/// sweep.pdf, top_*.png, bag_*.bag, trial.json, trajectory.csv, top.png, chase.png, depth.png,
/// preview.png, cloud.pcd, stats.txt, panel.png, nav.json, nav.jsonl, the study's journal, or one
/// of these cut short as NAME.partial). Other files do not count and are never touched. Refused, it
/// writes one line naming the folder and those files to `errors` and returns false; with
/// `overwrite` it removes them first instead, so that no file of an earlier run is left beside the
/// new ones.
bool makeResultFolder(const std::string& dir, bool overwrite, std::ostream& errors);

/// Whether a subcommand may write the file a flag names (`what`, e.g. "run: --bag"): not a folder,
/// in a folder that exists, and replacing a file only with `overwrite`. Refused, it writes one
/// line naming the flag and the file to `errors` and returns false.
bool outputFileWritable(const std::string& what, const std::string& path, bool overwrite,
                        std::ostream& errors);

}  // namespace corridor::tools
