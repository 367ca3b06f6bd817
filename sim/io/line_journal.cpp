#include "sim/io/line_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <utility>

#include "sim/io/io_error.h"
#include "sim/io/write_all.h"

namespace corridor::sim::io {

namespace {

// The length of the file up to and including its last '\n' (0 without one), read backwards in
// blocks so that a long journal is not read whole. Returns -1 with errno set on a failed read.
off_t lengthOfWholeLines(int fd, off_t size) {
  std::array<char, 4096> block{};
  off_t end = size;
  while (end > 0) {
    const off_t begin = std::max<off_t>(0, end - static_cast<off_t>(block.size()));
    const auto want = static_cast<std::size_t>(end - begin);
    const ssize_t n = ::pread(fd, block.data(), want, begin);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return -1;
    if (static_cast<std::size_t>(n) != want) {
      errno = EIO;  // the file shrank under us
      return -1;
    }
    for (std::size_t i = want; i > 0; --i) {
      if (block[i - 1] == '\n') return begin + static_cast<off_t>(i);
    }
    end = begin;
  }
  return 0;
}

}  // namespace

LineJournal::LineJournal(std::string path, bool keep) : path_(std::move(path)) {
  const int flags = O_RDWR | O_CREAT | O_CLOEXEC | (keep ? 0 : O_TRUNC);
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) throw IoError::fromErrno(path_, "cannot open the journal");
  const auto fail = [this](const char* action) {
    IoError error = IoError::fromErrno(path_, action, IoError::Direction::kRead);
    ::close(fd_);
    fd_ = -1;
    throw error;
  };
  const off_t size = ::lseek(fd_, 0, SEEK_END);
  size_ = size < 0 ? -1 : lengthOfWholeLines(fd_, size);
  if (size_ < 0) fail("cannot read the journal");
  cut_torn_record_ = size_ != size;
  if (cut_torn_record_ && ::ftruncate(fd_, size_) != 0)
    fail("cannot cut off the journal's torn last record");
}

LineJournal::~LineJournal() {
  if (fd_ >= 0) ::close(fd_);
}

LineJournal::LineJournal(LineJournal&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      size_(other.size_),
      broken_(other.broken_),
      cut_torn_record_(other.cut_torn_record_) {}

LineJournal& LineJournal::operator=(LineJournal&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    size_ = other.size_;
    broken_ = other.broken_;
    cut_torn_record_ = other.cut_torn_record_;
  }
  return *this;
}

void LineJournal::append(std::string_view record) {
  // Written at the end of the whole records rather than with O_APPEND, so that a record always
  // starts where the last whole one ended.
  if (broken_) {
    throw IoError(path_, "cannot write", EIO, "an earlier failed write could not be cut off");
  }
  if (::lseek(fd_, size_, SEEK_SET) < 0 || !writeAll(fd_, path_, record)) {
    IoError error = IoError::fromErrno(path_, "cannot write");
    // Shrinking needs no space, so this succeeds on a full disk; should it not, no later record
    // may follow the torn one.
    broken_ = ::ftruncate(fd_, size_) != 0;
    throw error;
  }
  size_ += static_cast<off_t>(record.size());
}

void LineJournal::close() {
  const int fd = std::exchange(fd_, -1);
  if (fd >= 0 && ::close(fd) != 0) throw IoError::fromErrno(path_, "cannot close the journal");
}

}  // namespace corridor::sim::io
