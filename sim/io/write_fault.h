#pragma once

#include <optional>
#include <string>

namespace corridor::sim::io {

/// The environment variable of the write-failure test hook, CORRIDOR_TEST_FAIL_WRITE=NAME[:N]:
/// the N-th write (from 1, default 1) to a file whose name is NAME fails as on a full disk
/// (ENOSPC), after half of its bytes went to the file. It lets the tests fail each writer of the
/// program in turn, where no small filesystem can be mounted; docs/cli.md describes it.
inline constexpr const char* kWriteFaultVariable = "CORRIDOR_TEST_FAIL_WRITE";

/// Which write the hook fails.
struct WriteFault {
  std::string file_name;
  int nth = 1;
};

/// Parses the variable's value. Throws std::invalid_argument naming the variable for a bad one.
[[nodiscard]] WriteFault parseWriteFault(const std::string& value);

/// Reads and checks the variable (nothing when it is unset); main calls it before any work, so
/// that a bad value is one line, not a failed write later. Throws std::invalid_argument.
void checkWriteFaultVariable();

/// Counts a write to `path` and tells whether the hook fails this one. Thread-safe.
[[nodiscard]] bool injectedWriteFault(const std::string& path);

}  // namespace corridor::sim::io
