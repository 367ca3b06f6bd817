#include "sim/io/read_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>

#include "sim/io/io_error.h"

namespace corridor::sim::io {

std::string readFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError::fromErrno(path, "cannot open for reading", IoError::Direction::kRead);
  std::string contents;
  std::array<char, 65536> block{};
  while (true) {
    const ssize_t n = ::read(fd, block.data(), block.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      IoError error = IoError::fromErrno(path, "cannot read", IoError::Direction::kRead);
      ::close(fd);
      throw error;
    }
    if (n == 0) break;
    contents.append(block.data(), static_cast<std::size_t>(n));
  }
  ::close(fd);
  return contents;
}

}  // namespace corridor::sim::io
