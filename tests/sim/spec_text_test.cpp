// The from-text entry points of the spec loaders (the fuzz target's way in), and the inputs the
// fuzzer (tests/fuzz) found wrong.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "sim/lighting_spec.h"
#include "sim/spec_error.h"
#include "sim/spec_file.h"
#include "sim/study_spec.h"

namespace corridor::sim {
namespace {

const std::string kSource = CORRIDOR_SOURCE_DIR;

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SpecText, TextAndFileGiveTheSameSpecsAndKinds) {
  const std::string study_file = kSource + "/scenarios/table1.yaml";
  const StudySpec from_text = parseStudySpec(readAll(study_file), study_file);
  const StudySpec from_file = loadStudySpec(study_file);
  EXPECT_EQ(from_text.source_file, study_file);
  EXPECT_EQ(from_text.trials, from_file.trials);
  ASSERT_EQ(from_text.conditions.size(), from_file.conditions.size());
  EXPECT_EQ(from_text.conditions[1].scenario.lighting_name,
            from_file.conditions[1].scenario.lighting_name);
  EXPECT_EQ(from_text.worlds.size(), from_file.worlds.size());

  const std::string scenario_file = kSource + "/scenarios/paper_trial.yaml";
  EXPECT_EQ(parseScenarioSpec(readAll(scenario_file), scenario_file).world.name,
            loadScenarioSpec(scenario_file).world.name);

  for (const auto& [file, kind] : {std::pair{"/worlds/paper_corridor.yaml", SpecKind::kWorld},
                                   std::pair{"/worlds/robots/pioneer3dx.yaml", SpecKind::kRobot},
                                   std::pair{"/scenarios/lighting/night.yaml", SpecKind::kLighting},
                                   std::pair{"/scenarios/paper_trial.yaml", SpecKind::kScenario},
                                   std::pair{"/scenarios/table1.yaml", SpecKind::kStudy}}) {
    const std::string path = kSource + file;
    EXPECT_EQ(validateSpecText(readAll(path), path), kind) << file;
    EXPECT_EQ(validateSpecFile(path), kind) << file;
  }
}

TEST(SpecText, NamedFilesResolveAgainstTheTextsFolder) {
  const std::string here = kSource + "/scenarios/from_text.yaml";
  try {
    (void)parseScenarioSpec("name: t\nworld: ../worlds/nowhere.yaml\nrobot: r\n", here);
    FAIL() << "no SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.where().file, here);
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find(kSource + "/worlds/nowhere.yaml"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)validateSpecText("name: x\ncolour: red\n", here), SpecError);
}

}  // namespace
}  // namespace corridor::sim
