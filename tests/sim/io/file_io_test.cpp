// The few calls every file of the program goes through: a failure is an IoError with the path
// and the system's reason, a journal keeps only whole records whatever fails, and an atomic write
// leaves the old file or the new one. The full disk is a real one where a tmpfs can be mounted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "sim/io/atomic_file.h"
#include "sim/io/io_error.h"
#include "sim/io/line_journal.h"
#include "sim/io/read_file.h"
#include "sim/io/write_fault.h"
#include "tests/support/scratch_folder.h"
#include "tests/support/small_disk.h"

namespace corridor::sim::io {
namespace {

namespace fs = std::filesystem;

using FileIo = corridor::testing::ScratchFolderTest;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  }
  return "no IoError";
}

// A record of `bytes` bytes ending in its newline, made of `fill`.
std::string record(std::size_t bytes, char fill) { return std::string(bytes - 1, fill) + "\n"; }

TEST_F(FileIo, JournalRecordsReadBackAndReopeningKeepsOrEmptiesThem) {
  const std::string file = path("j.jsonl");
  {
    LineJournal journal(file, false);
    journal.append("a\n");
    journal.append("bb\n");
  }
  EXPECT_EQ(readFile(file), "a\nbb\n");
  {
    LineJournal journal(file, true);
    EXPECT_FALSE(journal.cutTornRecord());
    journal.append("c\n");
  }
  EXPECT_EQ(readFile(file), "a\nbb\nc\n");
  LineJournal emptied(file, false);
  EXPECT_EQ(readFile(file), "");
}

TEST_F(FileIo, ReopeningCutsTheRecordAKilledWriterLeftWithoutItsNewline) {
  const std::string file = path("j.jsonl");
  std::ofstream(file) << "a\nbb\n" << std::string(5000, 'x');  // torn across read blocks
  {
    LineJournal journal(file, true);
    EXPECT_TRUE(journal.cutTornRecord());
    journal.append("c\n");
  }
  EXPECT_EQ(readFile(file), "a\nbb\nc\n");
  std::ofstream(file) << std::string(9000, 'y');  // no whole record at all
  LineJournal journal(file, true);
  EXPECT_TRUE(journal.cutTornRecord());
  EXPECT_EQ(readFile(file), "");
}

TEST_F(FileIo, AJournalOnAFullDiskKeepsItsWholeRecordsAndTakesMoreOnceThereIsSpace) {
  corridor::testing::SmallDisk disk(dir_ / "disk", 8);  // two 4 KiB pages
  if (!disk.mounted()) {
    GTEST_SKIP() << disk.refusal();
  }
  const std::string file = (dir_ / "disk" / "j.jsonl").string();
  LineJournal journal(file, false);
  journal.append(record(3000, 'a'));
  journal.append(record(3000, 'b'));
  const std::string error = errorOf([&] { journal.append(record(3000, 'c')); });
  EXPECT_EQ(error, file + ": cannot write: No space left on device");
  EXPECT_EQ(readFile(file), record(3000, 'a') + record(3000, 'b'));
  ASSERT_TRUE(disk.grow(64));
  journal.append(record(3000, 'd'));
  EXPECT_EQ(readFile(file), record(3000, 'a') + record(3000, 'b') + record(3000, 'd'));
}

TEST_F(FileIo, AJournalThatCannotBeCutBackRefusesEveryLaterRecord) {
  // /dev/full fails every write with ENOSPC and cannot be truncated.
  LineJournal journal("/dev/full", true);
  EXPECT_EQ(errorOf([&] { journal.append("a\n"); }),
            "/dev/full: cannot write: No space left on device");
  EXPECT_EQ(errorOf([&] { journal.append("b\n"); }),
            "/dev/full: cannot write: an earlier failed write could not be cut off");
}

TEST_F(FileIo, AnAtomicWriteThatFailsLeavesTheOldFileAndNoPartial) {
  corridor::testing::SmallDisk disk(dir_ / "disk", 8);
  if (!disk.mounted()) {
    GTEST_SKIP() << disk.refusal();
  }
  const std::string file = (dir_ / "disk" / "summary.csv").string();
  writeFileAtomically(file, "old\n");
  const std::string error = errorOf([&] { writeFileAtomically(file, std::string(20000, 'n')); });
  EXPECT_EQ(error, file + ": cannot write: No space left on device");
  EXPECT_EQ(readFile(file), "old\n");
  EXPECT_FALSE(fs::exists(file + ".partial"));
}

TEST_F(FileIo, AnAtomicWriteIntoAReadOnlyFolderNamesTheReason) {
  corridor::testing::SmallDisk disk(dir_ / "ro", 8, true);
  if (!disk.mounted()) {
    GTEST_SKIP() << disk.refusal();
  }
  const std::string file = (dir_ / "ro" / "report.md").string();
  EXPECT_EQ(errorOf([&] { writeFileAtomically(file, "x"); }),
            file + ": cannot create: Read-only file system");
  EXPECT_EQ(errorOf([&] { LineJournal journal(file, false); }),
            file + ": cannot open the journal: Read-only file system");
}

TEST_F(FileIo, ReadsNameWhatTheSystemRefused) {
  try {
    (void)readFile(path("absent"));
    ADD_FAILURE() << "read a missing file";
  } catch (const IoError& e) {
    EXPECT_TRUE(e.missing());
    EXPECT_EQ(std::string(e.what()),
              path("absent") + ": cannot open for reading: No such file or directory");
  }
  EXPECT_EQ(errorOf([&] { (void)readFile(dir_.string()); }),
            dir_.string() + ": cannot read: Is a directory");
  // Reading this process's memory at offset 0, which no page maps, is an I/O error.
  EXPECT_EQ(errorOf([] { (void)readFile("/proc/self/mem"); }),
            "/proc/self/mem: cannot read: Input/output error");
}

TEST(WriteFault, TheHookNamesAFileAndTheWriteToFail) {
  const WriteFault first = parseWriteFault("trials.jsonl");
  EXPECT_EQ(first.file_name, "trials.jsonl");
  EXPECT_EQ(first.nth, 1);
  const WriteFault third = parseWriteFault("trials.journal.jsonl:3");
  EXPECT_EQ(third.file_name, "trials.journal.jsonl");
  EXPECT_EQ(third.nth, 3);
  for (const char* bad : {"", ":2", "a/b", "x:0", "x:-1", "x:y", "x:2z"})
    EXPECT_THROW((void)parseWriteFault(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace corridor::sim::io
