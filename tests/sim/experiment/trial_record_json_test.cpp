#include "sim/experiment/trial_record_json.h"
#include "sim/io/atomic_file.h"
#include "sim/io/line_journal.h"
#include "tests/support/scratch_folder.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace corridor::sim {
namespace {

namespace fs = std::filesystem;

experiment::TrialRecord sampleRecord() {
  experiment::TrialRecord r;
  r.condition = "direct_sunlight";
  r.trial = 17;
  r.seed = 0xFEDCBA9876543210ULL;  // above 2^63: must not pass through a double or int64
  r.world = "paper_corridor";
  r.outcome = experiment::TrialOutcome::kCollision;
  r.collision_body = "box_1";
  r.cause = experiment::FailureCause::kObstacleUnseen;
  r.time_s = 12.3;
  r.path_length_m = 0.1 + 0.2;  // not the double nearest 0.3: needs 17 digits
  r.min_clearance_m = 1.0 / 3.0;
  r.rms_reference_error_m = 5e-324;  // the smallest subnormal
  r.frames = 123;
  r.frames_no_floor = 1;
  r.frames_one_wall = 40;
  r.frames_no_walls = 2;
  r.frames_stalled = 31;
  r.stalls = 2;
  r.longest_stall_s = 1.0 / 3.0;
  r.mean_dropout_fraction = 0.4567891234567891;
  r.sun_exposure = 2.0 / 3.0;
  r.trajectory = {{0.0, 0.5, -0.0, 0.0}, {0.1, 0.55, 1e-17, -3.141592653589793}};
  return r;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSame(const experiment::TrialRecord& a, const experiment::TrialRecord& b) {
  EXPECT_EQ(a.condition, b.condition);
  EXPECT_EQ(a.trial, b.trial);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.world, b.world);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.collision_body, b.collision_body);
  EXPECT_EQ(a.cause, b.cause);
  EXPECT_TRUE(sameBits(a.time_s, b.time_s));
  EXPECT_TRUE(sameBits(a.path_length_m, b.path_length_m));
  EXPECT_TRUE(sameBits(a.min_clearance_m, b.min_clearance_m));
  EXPECT_TRUE(sameBits(a.rms_reference_error_m, b.rms_reference_error_m));
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.frames_no_floor, b.frames_no_floor);
  EXPECT_EQ(a.frames_one_wall, b.frames_one_wall);
  EXPECT_EQ(a.frames_no_walls, b.frames_no_walls);
  EXPECT_EQ(a.frames_stalled, b.frames_stalled);
  EXPECT_EQ(a.stalls, b.stalls);
  EXPECT_TRUE(sameBits(a.longest_stall_s, b.longest_stall_s));
  EXPECT_TRUE(sameBits(a.mean_dropout_fraction, b.mean_dropout_fraction));
  EXPECT_TRUE(sameBits(a.sun_exposure, b.sun_exposure));
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_TRUE(sameBits(a.trajectory[i].t_s, b.trajectory[i].t_s)) << i;
    EXPECT_TRUE(sameBits(a.trajectory[i].x_m, b.trajectory[i].x_m)) << i;
    EXPECT_TRUE(sameBits(a.trajectory[i].y_m, b.trajectory[i].y_m)) << i;
    EXPECT_TRUE(sameBits(a.trajectory[i].yaw_rad, b.trajectory[i].yaw_rad)) << i;
  }
}

template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no exception";
}

// `text` with its first `from` replaced by `to`; fails the test if `from` is not there.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A fresh folder per test, removed afterwards.
class TrialRecordJsonFiles : public testing::ScratchFolderTest {
 protected:
  static std::string slurp(const std::string& path) { return testing::readWholeFile(path); }
};

TEST(TrialRecordJson, LineHasTheKeysInTheFixedOrderOnOneLine) {
  experiment::TrialRecord r;
  r.condition = "night";
  r.trial = 2;
  r.seed = 7;
  r.world = "w";
  r.outcome = experiment::TrialOutcome::kSuccess;
  r.time_s = 1.5;
  r.trajectory = {{0.0, 1.0, 2.0, 0.25}};
  EXPECT_EQ(
      experiment::toJsonLine(r),
      "{\"condition\":\"night\",\"trial\":2,\"seed\":7,\"world\":\"w\",\"outcome\":"
      "\"success\",\"collision_body\":\"\",\"cause\":\"\",\"time_s\":1.5,\"path_length_m\":0.0,"
      "\"min_clearance_m\":0.0,\"rms_reference_error_m\":0.0,\"frames\":0,"
      "\"frames_stalled\":0,\"stalls\":0,\"longest_stall_s\":0.0,\"frames_no_floor\":0,\"frames_"
      "one_wall\":0,\"frames_no_walls\":0,"
      "\"mean_dropout_fraction\":0.0,\"sun_exposure\":0.0,\"trajectory\":[[0.0,1.0,2.0,0.25]]}");
}

TEST(TrialRecordJson, RoundTripsEveryFieldBitForBit) {
  const experiment::TrialRecord r = sampleRecord();
  const std::string line = experiment::toJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const experiment::TrialRecord back = experiment::trialRecordFromJson(line);
  expectSame(r, back);
  EXPECT_TRUE(std::signbit(back.trajectory[0].y_m));  // -0.0 stays negative
  EXPECT_EQ(experiment::toJsonLine(back), line);
}

TEST(TrialRecordJson, ArbitraryDoublesRoundTripBitForBit) {
  // Random bit patterns cover subnormals, huge exponents and 17-digit mantissas alike.
  std::mt19937_64 bits(20240601);
  experiment::TrialRecord r;
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t pattern = bits();
    double v = 0.0;
    std::memcpy(&v, &pattern, sizeof v);
    r.trajectory.push_back({v, -v, v * 1e-3, 0.0});
  }
  const experiment::TrialRecord back = experiment::trialRecordFromJson(experiment::toJsonLine(r));
  ASSERT_EQ(back.trajectory.size(), r.trajectory.size());
  int mismatches = 0;
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const auto& a = r.trajectory[i];
    const auto& b = back.trajectory[i];
    // NaN payloads are not kept (all NaNs read back as the quiet NaN); compare the rest.
    if (std::isnan(a.t_s)) continue;
    mismatches += !sameBits(a.t_s, b.t_s) || !sameBits(a.x_m, b.x_m) || !sameBits(a.y_m, b.y_m);
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(TrialRecordJson, SeedRoundTripsAtTheEndsOfItsRange) {
  experiment::TrialRecord r = sampleRecord();
  for (std::uint64_t seed :
       {std::uint64_t{0}, std::uint64_t{1} << 53 | 1, std::numeric_limits<std::uint64_t>::max()}) {
    r.seed = seed;
    EXPECT_EQ(experiment::trialRecordFromJson(experiment::toJsonLine(r)).seed, seed);
  }
  EXPECT_NE(experiment::toJsonLine(r).find("\"seed\":18446744073709551615,"), std::string::npos);
}

TEST(TrialRecordJson, NonFiniteNumbersRoundTripAsStrings) {
  experiment::TrialRecord r = sampleRecord();
  r.time_s = std::numeric_limits<double>::quiet_NaN();
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  r.trajectory[1].x_m = -std::numeric_limits<double>::infinity();
  const std::string line = experiment::toJsonLine(r);
  EXPECT_NE(line.find("\"time_s\":\"nan\""), std::string::npos);
  EXPECT_NE(line.find("\"min_clearance_m\":\"inf\""), std::string::npos);
  const experiment::TrialRecord back = experiment::trialRecordFromJson(line);
  EXPECT_TRUE(std::isnan(back.time_s));
  EXPECT_EQ(back.min_clearance_m, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.trajectory[1].x_m, -std::numeric_limits<double>::infinity());
}

TEST(TrialRecordJson, StringsWithNewlinesAndQuotesStayOnOneLine) {
  experiment::TrialRecord r = sampleRecord();
  r.collision_body = "wall \"left\"\nsegment 2";
  const std::string line = experiment::toJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(experiment::trialRecordFromJson(line).collision_body, r.collision_body);
}

TEST(TrialRecordJson, BadLinesSayWhatIsWrong) {
  const std::string good = experiment::toJsonLine(sampleRecord());
  const auto errorFor = [](const std::string& line) {
    return errorOf([&] { (void)experiment::trialRecordFromJson(line); });
  };
  EXPECT_NE(errorFor("{\"condition\":").find("not valid JSON"), std::string::npos);
  EXPECT_NE(errorFor(replaced(good, "\"time_s\":12.3", "\"time_s\":1e999")).find("not valid JSON"),
            std::string::npos);
  EXPECT_NE(errorFor("[1,2]").find("expected a JSON object"), std::string::npos);

  EXPECT_NE(errorFor(replaced(good, "\"world\"", "\"wrld\"")).find("unknown key \"wrld\""),
            std::string::npos);
  EXPECT_NE(
      errorFor(replaced(good, ",\"world\":\"paper_corridor\"", "")).find("missing key \"world\""),
      std::string::npos);
  EXPECT_NE(errorFor(replaced(good, "\"seed\":18364758544493064720", "\"seed\":-5"))
                .find("seed: expected a non-negative"),
            std::string::npos);
  EXPECT_NE(errorFor(replaced(good, "\"seed\":18364758544493064720", "\"seed\":1.0"))
                .find("seed: expected a non-negative"),
            std::string::npos);
  EXPECT_NE(
      errorFor(replaced(good, "\"trial\":17", "\"trial\":1.5")).find("trial: expected an integer"),
      std::string::npos);
  EXPECT_NE(errorFor(replaced(good, "\"frames\":123", "\"frames\":3000000000"))
                .find("frames: expected an integer in the range of int"),
            std::string::npos);
  EXPECT_NE(errorFor(replaced(good, "[[0.0,0.5,-0.0,0.0]", "[[0.0,0.5]"))
                .find("trajectory[0]: expected [t_s, x_m, y_m, yaw_rad]"),
            std::string::npos);
  EXPECT_NE(errorFor(replaced(good, "\"time_s\":12.3", "\"time_s\":\"soon\""))
                .find("time_s: expected a number"),
            std::string::npos);
  EXPECT_NE(errorFor(replaced(good, "\"outcome\":\"collision\"", "\"outcome\":null"))
                .find("outcome: expected a string"),
            std::string::npos);
}

TEST(TrialRecordJson, AnUnknownOutcomeIsRefusedNamingTheKnownOnes) {
  const std::string good = experiment::toJsonLine(sampleRecord());
  for (const char* outcome : {"lost_walls", "Collision", ""}) {
    const std::string error = errorOf([&] {
      (void)experiment::trialRecordFromJson(replaced(
          good, "\"outcome\":\"collision\"", "\"outcome\":\"" + std::string(outcome) + "\""));
    });
    EXPECT_NE(error.find("outcome: unknown outcome \"" + std::string(outcome) +
                         "\" (known: running, "
                         "success, collision, timeout, stuck, tipped, numerical_error, "
                         "controller_error)"),
              std::string::npos)
        << error;
  }
}

TEST(TrialRecordJson, EveryCauseRoundTripsAsItsNameAndNoneAsEmpty) {
  std::vector<experiment::FailureCause> causes(experiment::kFailureCauses.begin(),
                                               experiment::kFailureCauses.end());
  causes.push_back(experiment::FailureCause::kNone);
  for (const experiment::FailureCause cause : causes) {
    experiment::TrialRecord r = sampleRecord();
    r.cause = cause;
    const std::string line = experiment::toJsonLine(r);
    EXPECT_NE(line.find("\"collision_body\":\"box_1\",\"cause\":\"" +
                        std::string(experiment::name(cause)) + "\","),
              std::string::npos)
        << line;
    EXPECT_EQ(experiment::trialRecordFromJson(line).cause, cause);
  }
}

TEST(TrialRecordJson, AnUnknownOrMissingCauseIsRefused) {
  const std::string good = experiment::toJsonLine(sampleRecord());
  const std::string unknown = errorOf([&] {
    (void)experiment::trialRecordFromJson(
        replaced(good, "\"cause\":\"obstacle_unseen\"", "\"cause\":\"gremlins\""));
  });
  EXPECT_NE(unknown.find("cause: unknown cause \"gremlins\" (known: \"\", stream_stalled, "
                         "obstacle_unseen, floor_lost,"),
            std::string::npos)
      << unknown;
  // A record written before causes existed lacks the key: refused like any missing key.
  const std::string missing = errorOf([&] {
    (void)experiment::trialRecordFromJson(replaced(good, ",\"cause\":\"obstacle_unseen\"", ""));
  });
  EXPECT_NE(missing.find("missing key \"cause\""), std::string::npos) << missing;
}

TEST(TrialRecordJson, EveryOutcomeRoundTripsAsItsName) {
  for (const experiment::TrialOutcome outcome : experiment::kTrialOutcomes) {
    experiment::TrialRecord r = sampleRecord();
    r.outcome = outcome;
    const std::string line = experiment::toJsonLine(r);
    EXPECT_NE(line.find("\"outcome\":\"" + std::string(experiment::name(outcome)) + "\","),
              std::string::npos)
        << line;
    EXPECT_EQ(experiment::trialRecordFromJson(line).outcome, outcome);
  }
}

TEST(TrialRecordJson, InvalidUtf8IsRefusedOnWriting) {
  experiment::TrialRecord r = sampleRecord();
  r.world = "corridor\xff";
  EXPECT_THROW((void)experiment::toJsonLine(r), std::runtime_error);
}

TEST_F(TrialRecordJsonFiles, AppendedLinesReadBackInOrder) {
  const std::string path = (dir_ / "trials.jsonl").string();
  experiment::TrialRecord a = sampleRecord(), b = sampleRecord();
  b.trial = 18;
  b.outcome = experiment::TrialOutcome::kSuccess;
  {
    io::LineJournal journal(path, false);
    journal.append(experiment::toJsonLine(a) + "\n");
    journal.append(experiment::toJsonLine(b) + "\n");
  }
  EXPECT_EQ(slurp(path), experiment::toJsonLine(a) + "\n" + experiment::toJsonLine(b) + "\n");
  const auto records = experiment::readTrialsJsonl(path);
  ASSERT_EQ(records.size(), 2u);
  expectSame(records[0], a);
  expectSame(records[1], b);
}

TEST_F(TrialRecordJsonFiles, EmptyFileHasNoRecords) {
  EXPECT_TRUE(experiment::readTrialsJsonl(write("empty.jsonl", "")).empty());
}

TEST_F(TrialRecordJsonFiles, MissingFinalNewlineIsFineWhenTheLineParses) {
  const std::string line = experiment::toJsonLine(sampleRecord());
  const auto records = experiment::readTrialsJsonl(write("t.jsonl", line + "\n" + line));
  EXPECT_EQ(records.size(), 2u);
}

TEST_F(TrialRecordJsonFiles, TruncatedLastLineIsAnErrorNamingIt) {
  const std::string line = experiment::toJsonLine(sampleRecord());
  const std::string path = write("t.jsonl", line + "\n" + line + "\n" + line.substr(0, 40));
  const std::string error = errorOf([&] { (void)experiment::readTrialsJsonl(path); });
  EXPECT_NE(error.find(path + ":3: last line is truncated"), std::string::npos) << error;
}

TEST_F(TrialRecordJsonFiles, BadMiddleLineNamesFileAndLine) {
  const std::string line = experiment::toJsonLine(sampleRecord());
  const std::string path = write("t.jsonl", line + "\n\n" + line + "\n");
  const std::string error = errorOf([&] { (void)experiment::readTrialsJsonl(path); });
  EXPECT_NE(error.find(path + ":2: not valid JSON"), std::string::npos) << error;
}

TEST_F(TrialRecordJsonFiles, MissingFileIsNamed) {
  const std::string path = (dir_ / "absent.jsonl").string();
  const std::string error = errorOf([&] { (void)experiment::readTrialsJsonl(path); });
  EXPECT_EQ(error, path + ": cannot open for reading: No such file or directory");
}

TEST_F(TrialRecordJsonFiles, AtomicWriteReplacesTheFileAndLeavesNoPartial) {
  const std::string path = write("summary.csv", "old contents\n");
  io::writeFileAtomically(path, "new\ncontents\n");
  EXPECT_EQ(slurp(path), "new\ncontents\n");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  io::writeFileAtomically(path, "");
  EXPECT_EQ(slurp(path), "");
}

TEST_F(TrialRecordJsonFiles, AtomicWriteIntoAMissingFolderThrowsNamingIt) {
  const std::string path = (dir_ / "no_such_dir" / "x.csv").string();
  const std::string error = errorOf([&] { io::writeFileAtomically(path, "x"); });
  EXPECT_EQ(error, path + ": cannot create: No such file or directory");
}

}  // namespace
}  // namespace corridor::sim
