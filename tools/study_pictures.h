#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "sim/experiment/study_folder.h"
#include "sim/experiment/trial_record.h"
#include "sim/spec/study_spec.h"

namespace corridor::tools {

/// What drawing a study's pictures left: the report's lines linking those written, their file
/// names, and the ones the disk refused.
struct StudyPictures {
  std::vector<std::string> report_lines;
  std::vector<std::string> written;  ///< file names, in the order drawn
  std::vector<std::string> missing;  ///< one io::IoError text per picture not written
  bool drawing_failed = false;       ///< OSMesa or Cairo failed (said on `errors`)
};

/// Draws the pictures of a study's results into `dir`: the sweep plot (for a sweep), the success
/// map (for a map) and, with `study`, one top view per condition. A picture the disk refuses is
/// listed in `missing` and said in the report's lines; the others are still drawn. When OSMesa or
/// Cairo fails, `command` and the reason are one line on `errors` and the top views are left out.
[[nodiscard]] StudyPictures drawStudyPictures(
    const std::filesystem::path& dir, const sim::experiment::StudyDescription& description,
    const sim::spec::StudySpec* study, const std::vector<sim::experiment::TrialRecord>& records,
    const std::string& command, std::ostream& errors);

/// The pictures the disk refused, their errors joined by "; " ("" for none).
[[nodiscard]] std::string missingPicturesText(const StudyPictures& pictures);

}  // namespace corridor::tools
