#pragma once

#include <string>

namespace corridor::sim::io {

/// The whole content of the file at `path`. Throws IoError naming the file, what failed and the
/// system's reason: a missing file (IoError::missing()), a folder, a file it may not read or one
/// whose read fails (an I/O error).
[[nodiscard]] std::string readFile(const std::string& path);

}  // namespace corridor::sim::io
