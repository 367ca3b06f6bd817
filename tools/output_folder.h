#pragma once

#include <ostream>
#include <string>

namespace corridor::tools {

/// Creates the folder a subcommand's --out names (and its parents) and returns 0. Otherwise it
/// writes one line naming --out, the folder and the reason to `errors` and returns the exit
/// status: kBadInput when the path is a file, kIoFailure when the system refuses (a read-only
/// folder, a parent that is a file, a full disk).
[[nodiscard]] int createOutputFolder(const std::string& dir, std::ostream& errors);

/// Creates the --out folder of a subcommand that writes results (study, merge, run, frames,
/// capture), refusing one that already holds results: a file named as any subcommand names its
/// output (trials.jsonl, summary.csv, report.md, study.json, timing.json, sweep.png, sweep.svg,
/// sweep.pdf, success_map.png, .svg and .pdf, top_*.png, bag_*.bag, video_*.mp4, trial.json, trajectory.csv, top.png, chase.png, depth.png,
/// preview.png, cloud.pcd, stats.txt, panel.png, nav.json, nav.jsonl, the study's journal, or one
/// of these cut short as NAME.partial). Other files do not count and are never touched. Refused, it
/// writes one line naming the folder and those files to `errors` and returns kBadInput; with
/// `overwrite` it removes them first instead, so that no file of an earlier run is left beside the
/// new ones. Returns 0 when the folder is ready, else the exit status (see createOutputFolder).
[[nodiscard]] int prepareResultFolder(const std::string& dir, bool overwrite,
                                      std::ostream& errors);

/// Whether a subcommand may write the file a flag names (`what`, e.g. "run: --bag"): not a folder,
/// in a folder that exists, and replacing a file only with `overwrite`. Refused, it writes one
/// line naming the flag and the file to `errors` and returns false.
[[nodiscard]] bool outputFileWritable(const std::string& what, const std::string& path, bool overwrite,
                        std::ostream& errors);

}  // namespace corridor::tools
