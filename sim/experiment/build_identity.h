#pragma once

#include <string>

namespace corridor::sim::experiment {

/// What built and runs this process, recorded beside every result (study.json, trial.json,
/// timing.json) so that a number can be traced to the code and arithmetic that made it.
struct BuildIdentity {
  /// The git commit the binary was built from ("-dirty" when tracked files differed).
  std::string commit;
  /// The compiler and its version.
  std::string compiler;
  /// The Embree version built against.
  std::string embree_version;
  /// The vectorised passes' path and Embree's kernels in use (sensors/kernel_paths.h).
  std::string vector_isa;
  std::string embree_isa;
  /// The arithmetic class: results agree bit for bit between machines of one class.
  std::string arithmetic_class;
};

/// This process's identity.
const BuildIdentity& buildIdentity();

}  // namespace corridor::sim::experiment
