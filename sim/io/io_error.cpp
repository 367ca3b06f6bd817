#include "sim/io/io_error.h"

#include <cerrno>
#include <cstring>
#include <utility>

namespace corridor::sim::io {

IoError::IoError(std::string path, std::string action, int error, const std::string& reason)
    : std::runtime_error(path + ": " + action + ": " + reason),
      path_(std::move(path)),
      error_(error) {}

IoError IoError::fromErrno(std::string path, std::string action) {
  const int error = errno;
  return IoError(std::move(path), std::move(action), error, std::strerror(error));
}

bool IoError::missing() const { return error_ == ENOENT; }

}  // namespace corridor::sim::io
