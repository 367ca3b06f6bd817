#include "sim/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace corridor::sim::io {

void writeFileAtomically(const std::string& path, const std::string& contents) {
  const std::string partial = path + ".partial";
  // Takes errno before anything else can overwrite it.
  const auto fail = [&](const std::string& what, int fd) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(partial.c_str());
    throw std::runtime_error(partial + ": " + what + ": " + std::strerror(error));
  };
  // POSIX calls rather than a stream: only they can fsync, without which a crash soon after the
  // rename could leave an empty file under the final name.
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(partial + ": cannot open for writing: " + std::strerror(errno));
  }
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed", fd);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("fsync failed", fd);
  if (::close(fd) != 0) fail("close failed", -1);
  if (::rename(partial.c_str(), path.c_str()) != 0) fail("rename to " + path + " failed", -1);
}

}  // namespace corridor::sim::io
