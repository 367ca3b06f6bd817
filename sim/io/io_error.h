#pragma once

#include <stdexcept>
#include <string>

namespace corridor::sim::io {

/// A file or folder the system would not write or read: which one, what was being done and the
/// system's reason. what() is "PATH: ACTION: REASON", e.g. "out/trials.jsonl: cannot write: No
/// space left on device", ready to follow "corridor-sim: COMMAND: ".
class IoError : public std::runtime_error {
 public:
  /// Whether the failed call was reading the file or writing it.
  enum class Direction { kRead, kWrite };

  /// `error` is the errno value of the failed call (0 when the library that failed gave none);
  /// `reason` is its text, strerror(error) unless the library said more.
  IoError(std::string path, std::string action, int error, const std::string& reason,
          Direction direction = Direction::kWrite);

  /// The error of a system call that has just failed: takes errno and strerror(errno).
  [[nodiscard]] static IoError fromErrno(std::string path, std::string action,
                                         Direction direction = Direction::kWrite);

  /// The file or folder.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// The errno value, 0 when unknown.
  [[nodiscard]] int error() const { return error_; }
  /// Whether a file to read is simply not there (a path the user gave that names nothing).
  [[nodiscard]] bool missing() const;

 private:
  std::string path_;
  int error_ = 0;
  Direction direction_ = Direction::kWrite;
};

}  // namespace corridor::sim::io
