#include "sim/io/io_error.h"

#include <cerrno>
#include <cstring>
#include <utility>

namespace corridor::sim::io {

IoError::IoError(std::string path, std::string action, int error, const std::string& reason,
                 Direction direction)
    : std::runtime_error(path + ": " + action + ": " + reason),
      path_(std::move(path)),
      error_(error),
      direction_(direction) {}

IoError IoError::fromErrno(std::string path, std::string action, Direction direction) {
  const int error = errno;
  return IoError(std::move(path), std::move(action), error, std::strerror(error), direction);
}

bool IoError::missing() const { return direction_ == Direction::kRead && error_ == ENOENT; }

}  // namespace corridor::sim::io
