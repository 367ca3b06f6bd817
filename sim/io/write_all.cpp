#include "sim/io/write_all.h"

#include <unistd.h>

#include <cerrno>

#include "sim/io/write_fault.h"

namespace corridor::sim::io {

namespace {

bool writeEvery(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

bool writeAll(int fd, const std::string& path, std::string_view bytes) {
  if (injectedWriteFault(path)) {
    if (!writeEvery(fd, bytes.substr(0, bytes.size() / 2))) return false;
    errno = ENOSPC;
    return false;
  }
  return writeEvery(fd, bytes);
}

}  // namespace corridor::sim::io
