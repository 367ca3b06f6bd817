#pragma once

#include <string>

namespace corridor::sim::io {

/// Replaces `path` with `contents` so that readers see the old file or the new one, never half:
/// writes `path + ".partial"`, flushes it to disk, then renames it over `path`. On any failure it
/// removes the partial file and throws IoError naming `path`, what failed and the system's reason.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace corridor::sim::io
