#include "sim/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include "sim/io/io_error.h"
#include "sim/io/write_all.h"

namespace corridor::sim::io {

void writeFileAtomically(const std::string& path, const std::string& contents) {
  const std::string partial = path + ".partial";
  // Takes errno before the clean-up can overwrite it.
  const auto fail = [&](const char* action, int fd) {
    IoError error = IoError::fromErrno(path, action);
    if (fd >= 0) ::close(fd);
    ::unlink(partial.c_str());
    throw error;
  };
  // POSIX calls rather than a stream: only they can fsync, without which a crash soon after the
  // rename could leave an empty file under the final name.
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError::fromErrno(path, "cannot create");
  if (!writeAll(fd, path, contents)) fail("cannot write", fd);
  if (::fsync(fd) != 0) fail("cannot flush to disk", fd);
  if (::close(fd) != 0) fail("cannot close", -1);
  if (::rename(partial.c_str(), path.c_str()) != 0) fail("cannot move into place", -1);
}

}  // namespace corridor::sim::io
