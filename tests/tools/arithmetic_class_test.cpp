// Every result records what computed it, and trials of two arithmetic classes are never mixed
// into one study: merge and resume refuse them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/tools/cli_runner.h"

namespace corridor::testing {
namespace {

class ArithmeticClass : public ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    write("short.yaml", shortNightScenarioYaml("0.5"));
    study_ = write("study.yaml",
                   "name: classes\nscenario: short.yaml\ntrials: 2\nseed: 4\nconditions:\n"
                   "  - {name: night}\n");
  }

  // Runs shard `shard` of 2 into `out`.
  void runShard(const std::filesystem::path& out, int shard) const {
    const CliResult r = runCli("study " + study_ + " --threads 1 --shard " + std::to_string(shard) +
                               "/2 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
  }

  // Rewrites the arithmetic class recorded in `folder`'s study.json.
  static void recordClass(const std::filesystem::path& folder, const std::string& name) {
    const auto path = folder / "study.json";
    auto meta = nlohmann::ordered_json::parse(readWholeFile(path));
    meta["build"]["arithmetic_class"] = name;
    std::ofstream(path) << meta.dump(2) << '\n';
  }

  std::string study_;
};

TEST_F(ArithmeticClass, StudyAndTimingRecordTheBuildButTrialsStayTheTrialsOwn) {
  runShard(dir_ / "a", 0);
  for (const char* file : {"study.json", "timing.json"}) {
    const auto j = nlohmann::json::parse(readWholeFile(dir_ / "a" / file));
    ASSERT_TRUE(j.contains("build")) << file;
    for (const char* key :
         {"commit", "compiler", "embree", "vector_isa", "embree_isa", "arithmetic_class"}) {
      EXPECT_FALSE(j["build"].value(key, "").empty()) << file << ": " << key;
    }
  }
  EXPECT_EQ(readWholeFile(dir_ / "a" / "trials.jsonl").find("build"), std::string::npos);
}

TEST_F(ArithmeticClass, MergeRefusesShardsOfTwoClassesNamingTheShard) {
  runShard(dir_ / "a", 0);
  runShard(dir_ / "b", 1);
  const std::string merge =
      "merge " + (dir_ / "a").string() + " " + (dir_ / "b").string() + " --out ";
  ASSERT_EQ(runCli(merge + (dir_ / "same").string()).status, 0);
  recordClass(dir_ / "b", "x86-64-v9");
  const CliResult r = runCli(merge + (dir_ / "mixed").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find((dir_ / "b").string() + ": computed in the arithmetic class x86-64-v9"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "mixed"));
}

TEST_F(ArithmeticClass, ResumeRefusesAFolderOfAnotherClass) {
  runShard(dir_ / "a", 0);
  const std::string before = readWholeFile(dir_ / "a" / "trials.jsonl");
  recordClass(dir_ / "a", "x86-64-v9");
  const CliResult r = runCli("study --resume " + (dir_ / "a").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("arithmetic class x86-64-v9"), std::string::npos) << r.output;
  EXPECT_EQ(readWholeFile(dir_ / "a" / "trials.jsonl"), before);
}

}  // namespace
}  // namespace corridor::testing
