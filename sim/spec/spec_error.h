#pragma once

#include <stdexcept>
#include <string>

namespace corridor::sim::spec {

/// Where a value came from in a user's file: for error messages that point at the line.
struct SpecLocation {
  std::string file;
  int line = 1;          ///< 1-based
  int column = 1;        ///< 1-based
  std::string key_path;  ///< dotted path from the document root, e.g. "boxes[2].size_m"
};

/// A user's file is wrong. what() is one line, `FILE:LINE:COL: key.path: what is wrong`, with any
/// control character from the file (a newline in a quoted value or key) written as an escape.
class SpecError : public std::runtime_error {
 public:
  /// Builds the one-line message from the location and the problem.
  SpecError(SpecLocation where, const std::string& problem);

  /// The place the message points at.
  [[nodiscard]] const SpecLocation& where() const { return where_; }
  /// The problem alone, without the location.
  [[nodiscard]] const std::string& problem() const { return problem_; }

 private:
  SpecLocation where_;
  std::string problem_;
};

}  // namespace corridor::sim::spec
