#pragma once

#include <string>

namespace corridor::sim::io {

/// Replaces `path` with `contents` so that readers see the old file or the new one, never half:
/// writes `path + ".partial"`, flushes it to disk, then renames it over `path`. Throws
/// std::runtime_error naming the file on any failure (and removes the partial file).
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace corridor::sim::io
