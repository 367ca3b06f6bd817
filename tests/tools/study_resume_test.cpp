// A study stopped by SIGTERM or killed outright keeps every finished trial, and `study --resume`
// runs only the missing ones: the final trials.jsonl equals an uninterrupted run's, byte for byte.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/tools/cli_runner.h"

extern char** environ;

namespace corridor::testing {
namespace {

class StudyResume : public ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    write("short.yaml", shortNightScenarioYaml("1.5"));
    study_ = write("study.yaml",
                   "name: resumable\nscenario: short.yaml\ntrials: 4\nseed: 8\nconditions:\n"
                   "  - {name: night}\n  - {name: day, lighting: " +
                       kSource + "/scenarios/lighting/daylight.yaml}\n");
  }

  // Starts `corridor-sim study` on one thread in the background, output into a log file.
  pid_t startStudy(const std::filesystem::path& out) const {
    const std::string log = out.string() + ".log";
    std::vector<std::string> args = {kExe, "study", study_,      "--threads",
                                     "1",  "--out", out.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    EXPECT_EQ(posix_spawn(&pid, kExe.c_str(), &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
  }

  // Waits until the running study's journal holds at least `lines` finished trials.
  static void waitForJournal(const std::filesystem::path& out, int lines) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string text = readWholeFile(out / "trials.journal.jsonl");
      if (std::count(text.begin(), text.end(), '\n') >= lines) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    FAIL() << "the study never finished " << lines << " trials";
  }

  static int waitForExit(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
  }

  std::string study_;
};

TEST_F(StudyResume, SigtermKeepsFinishedTrialsAndResumeCompletesTheSameBytes) {
  const auto whole = dir_ / "whole";
  ASSERT_EQ(runCli("study " + study_ + " --threads 2 --out " + whole.string()).status, 0);
  const std::string expected = readWholeFile(whole / "trials.jsonl");
  ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'), 8);

  const auto stopped = dir_ / "stopped";
  const pid_t pid = startStudy(stopped);
  waitForJournal(stopped, 1);
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  EXPECT_EQ(waitForExit(pid), 128 + SIGTERM) << readWholeFile(stopped.string() + ".log");
  const std::string kept = readWholeFile(stopped / "trials.jsonl");
  const auto kept_lines = std::count(kept.begin(), kept.end(), '\n');
  EXPECT_GE(kept_lines, 1);
  EXPECT_LT(kept_lines, 8) << "the stop came too late to test anything";
  EXPECT_FALSE(std::filesystem::exists(stopped / "trials.journal.jsonl"));
  EXPECT_NE(readWholeFile(stopped.string() + ".log").find("--resume"), std::string::npos);

  const CliResult resumed = runCli("study --resume " + stopped.string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming resumable: " + std::to_string(kept_lines) +
                                " trials done, " + std::to_string(8 - kept_lines) + " to run"),
            std::string::npos)
      << resumed.output;
  EXPECT_EQ(readWholeFile(stopped / "trials.jsonl"), expected);
  EXPECT_EQ(readWholeFile(stopped / "report.md"), readWholeFile(whole / "report.md"));
  // Resuming a finished study runs nothing and changes nothing.
  const CliResult again = runCli("study --resume " + stopped.string());
  EXPECT_NE(again.output.find("8 trials done, 0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(readWholeFile(stopped / "trials.jsonl"), expected);
}

TEST_F(StudyResume, AKilledStudyResumesFromItsJournal) {
  const auto whole = dir_ / "whole";
  ASSERT_EQ(runCli("study " + study_ + " --threads 2 --out " + whole.string()).status, 0);
  const auto killed = dir_ / "killed";
  const pid_t pid = startStudy(killed);
  waitForJournal(killed, 2);
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  EXPECT_EQ(waitForExit(pid), 128 + SIGKILL);
  EXPECT_FALSE(std::filesystem::exists(killed / "trials.jsonl")) << "never half-written";
  // Whatever the kill cut short is dropped; the finished trials are kept.
  const std::string journal = readWholeFile(killed / "trials.journal.jsonl");
  write("killed/trials.journal.jsonl", journal + "{\"condition\":\"ni");
  const CliResult resumed = runCli("study --resume " + killed.string() + " --threads 2");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ignored the last journal line"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(readWholeFile(killed / "trials.jsonl"), readWholeFile(whole / "trials.jsonl"));
}

TEST_F(StudyResume, ATrialFromAnotherStudyIsRefused) {
  const auto out = dir_ / "out";
  ASSERT_EQ(runCli("study " + study_ + " --threads 2 --out " + out.string()).status, 0);
  // Change the study's seed: the recorded trials no longer belong to it.
  write("study.yaml",
        readWholeFile(study_).replace(readWholeFile(study_).find("seed: 8"), 7, "seed: 9"));
  const CliResult r = runCli("study --resume " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("does not belong to this study"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace corridor::testing
