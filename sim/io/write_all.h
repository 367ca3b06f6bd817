#pragma once

#include <string>
#include <string_view>

namespace corridor::sim::io {

/// Writes all of `bytes` to the open file `fd`, retrying short writes and EINTR. Returns false
/// with errno set when the system refuses, or when the write-failure test hook (write_fault.h)
/// picks this write of `path`: then half of the bytes are written first and errno is ENOSPC, as
/// a disk that fills in the middle of a write leaves it.
[[nodiscard]] bool writeAll(int fd, const std::string& path, std::string_view bytes);

}  // namespace corridor::sim::io
