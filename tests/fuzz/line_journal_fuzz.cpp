// libFuzzer target of the failing-write path of a study's journal (sim/io/line_journal.h). An
// input is a file size limit (its first two bytes, in bytes) and a journal: the bytes before the
// first newline-led separator are what a killed writer left in the file, the rest are records.
// Under the limit (RLIMIT_FSIZE, SIGXFSZ ignored, so that a write past it is short and then fails
// as on a full disk) every append must land whole or leave the file as it was: the file must
// end as the whole records of the left-over bytes followed by exactly the records whose appends
// succeeded. Anything else (a torn record, an exception other than IoError, a crash) is a finding.

#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "sim/io/io_error.h"
#include "sim/io/line_journal.h"
#include "sim/io/read_file.h"

namespace {

const std::string kPath = "/tmp/corridor_line_journal_fuzz_" + std::to_string(::getpid());

// Sets the largest file this process may write; RLIM_INFINITY lifts it again.
void limitFileSize(rlim_t bytes) {
  const rlimit limit{bytes, RLIM_INFINITY};
  if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) std::abort();
}

// The input split at "\n\x01": the left-over bytes first, then the records (each given its
// newline).
std::vector<std::string> pieces(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t at = text.find("\n\x01", begin);
    out.push_back(text.substr(begin, at == std::string::npos ? std::string::npos : at - begin));
    if (at == std::string::npos) return out;
    begin = at + 2;
  }
}

// A record's bytes without a newline of their own, then its newline.
std::string asRecord(std::string piece) {
  std::erase(piece, '\n');
  return piece + '\n';
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ignored = std::signal(SIGXFSZ, SIG_IGN) != SIG_ERR;
  if (!ignored || size < 2) return 0;
  const rlim_t limit = static_cast<rlim_t>(data[0]) | static_cast<rlim_t>(data[1]) << 8;
  const std::vector<std::string> parts =
      pieces(std::string(reinterpret_cast<const char*>(data) + 2, size - 2));
  std::ofstream(kPath, std::ios::binary | std::ios::trunc) << parts[0];
  const std::size_t last_newline = parts[0].rfind('\n');
  std::string expected =
      last_newline == std::string::npos ? "" : parts[0].substr(0, last_newline + 1);
  limitFileSize(limit);
  try {
    corridor::sim::io::LineJournal journal(kPath, true);
    for (std::size_t i = 1; i < parts.size(); ++i) {
      const std::string record = asRecord(parts[i]);
      try {
        journal.append(record);
        expected += record;
      } catch (const corridor::sim::io::IoError&) {  // refused: the file must be as it was
      }
      limitFileSize(RLIM_INFINITY);
      if (corridor::sim::io::readFile(kPath) != expected) std::abort();
      limitFileSize(limit);
    }
  } catch (const corridor::sim::io::IoError&) {  // the left-over bytes could not be cut off
  }
  limitFileSize(RLIM_INFINITY);
  std::remove(kPath.c_str());
  return 0;
}
