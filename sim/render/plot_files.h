#pragma once

#include <string>
#include <vector>

namespace corridor::sim::render {

/// What writing a plot's files (PNG, SVG, PDF) left: the files written and, for each that could
/// not be, its io::IoError text.
struct PlotFiles {
  std::vector<std::string> written;   ///< paths, in the order written
  std::vector<std::string> failures;  ///< "PATH: what failed: reason"
};

}  // namespace corridor::sim::render
