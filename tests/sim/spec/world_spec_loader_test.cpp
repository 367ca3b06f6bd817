#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/spec/spec_error.h"
#include "sim/spec/world_spec.h"

namespace corridor::sim {
namespace {

const std::string kWorlds = std::string(CORRIDOR_SOURCE_DIR) + "/worlds/";

// A small valid world; each bad case changes one line of it. Its walls run on 4.5 m past the
// exit line.
const std::string kValid = R"(name: test
corridor:
  length_m: 14.0
  width_m: 2.0
  wall_height_m: 2.5
skirting:
  height_m: 0.1
  thickness_m: 0.02
entrance_x_m: 0.5
exit_x_m: 9.5
boxes:
  - {name: b1, size_m: [0.4, 0.4, 0.5], position_m: [5.0, 0.0]}
windows:
  - {wall: left, center_x_m: 3.0, width_m: 1.0, sill_height_m: 0.9, height_m: 1.0}
)";

std::string replaceLine(const std::string& text, int line, const std::string& replacement) {
  std::string out;
  int current = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string row = text.substr(start, end - start);
    out += (current == line ? replacement : row) + "\n";
    ++current;
    start = end + 1;
  }
  return out;
}

// Expects a SpecError at `line` whose message contains `key_path` and `problem`.
void expectError(const std::string& text, int line, const std::string& key_path,
                 const std::string& problem) {
  try {
    (void)spec::parseWorldSpec(text, "w.yaml");
    FAIL() << "accepted a bad world; expected " << problem;
  } catch (const spec::SpecError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().line, line) << what;
    EXPECT_EQ(e.where().key_path, key_path) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
    EXPECT_EQ(what.rfind("w.yaml:" + std::to_string(line) + ":", 0), 0u) << what;
  }
}

TEST(WorldSpecLoader, BearingIsReadInDegreesAndDefaultsToNorth) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  EXPECT_EQ(spec::parseWorldSpec(kValid, "w.yaml").bearing_rad, 0.0);
  EXPECT_NEAR(spec::parseWorldSpec(kValid + "bearing_deg: 290\n", "w.yaml").bearing_rad,
              290.0 * kDeg, 1e-12);
  expectError(kValid + "bearing_deg: 360\n", 15, "bearing_deg", "[0, 360)");
  expectError(kValid + "bearing_deg: -10\n", 15, "bearing_deg", "[0, 360)");
}

TEST(WorldSpecLoader, ShippedWorldsLoadAsWritten) {
  const spec::WorldSpec paper = spec::loadWorldSpec(kWorlds + "paper_corridor.yaml");
  EXPECT_EQ(paper.name, "paper_corridor");
  EXPECT_DOUBLE_EQ(paper.corridor.length_m, 19.0);
  EXPECT_DOUBLE_EQ(paper.corridor.width_m, 2.5);
  EXPECT_EQ(paper.windows.size(), 4u);
  for (const auto& w : paper.windows) EXPECT_EQ(w.side, spec::WallSide::kLeft);
  ASSERT_EQ(paper.boxes.size(), 2u);
  EXPECT_EQ(paper.boxes[0].name, "box_on_path");
  EXPECT_DOUBLE_EQ(paper.boxes[0].y_m, -0.95);  // on the 0.3 m reference line
  EXPECT_NEAR(paper.boxes[1].yaw_rad, 10.0 * 3.14159265358979 / 180.0, 1e-9);

  const spec::WorldSpec narrow = spec::loadWorldSpec(kWorlds + "narrow_doors_corridor.yaml");
  EXPECT_LT(narrow.corridor.width_m, paper.corridor.width_m);
  EXPECT_GT(narrow.corridor.length_m, paper.corridor.length_m);
  EXPECT_FALSE(narrow.door_recesses.empty());

  const spec::WorldSpec wide = spec::loadWorldSpec(kWorlds + "wide_pillars_corridor.yaml");
  EXPECT_GT(wide.corridor.width_m, paper.corridor.width_m);
  EXPECT_FALSE(wide.pillars.empty());
}

TEST(WorldSpecLoader, ReadsEveryKeyOfTheSmallWorld) {
  const spec::WorldSpec w = spec::parseWorldSpec(kValid, "w.yaml");
  EXPECT_EQ(w.name, "test");
  EXPECT_DOUBLE_EQ(w.corridor.wall_height_m, 2.5);
  EXPECT_DOUBLE_EQ(w.corridor.wall_thickness_m, 0.12);  // default
  EXPECT_DOUBLE_EQ(w.skirting.thickness_m, 0.02);
  EXPECT_DOUBLE_EQ(w.entrance_x_m, 0.5);
  EXPECT_DOUBLE_EQ(w.exit_x_m, 9.5);
  EXPECT_DOUBLE_EQ(w.boxes[0].size_m[2], 0.5);
  EXPECT_DOUBLE_EQ(w.boxes[0].mass_kg, 0.0);
  EXPECT_EQ(w.windows[0].name, "window_1");  // default name
  EXPECT_DOUBLE_EQ(w.windows[0].sill_height_m, 0.9);
}

// kValid with a second box, b2, written after b1.
std::string withSecondBox(const std::string& box) {
  const std::string b1 = "position_m: [5.0, 0.0]}\n";
  std::string text = kValid;
  return text.insert(text.find(b1) + b1.size(),
                     "  - {name: b2, size_m: [0.4, 0.4, 0.5], " + box + "}\n");
}

TEST(WorldSpecLoader, BoxesMayTouchButNotOverlap) {
  // b1 spans x 4.8-5.2; a box from 5.2 on touches it, one turned 45 deg at 5.45 reaches 5.17.
  EXPECT_EQ(spec::parseWorldSpec(withSecondBox("position_m: [5.4, 0.0]"), "w.yaml").boxes.size(),
            2u);
  EXPECT_THROW(
      (void)spec::parseWorldSpec(withSecondBox("position_m: [5.45, 0.0], yaw_deg: 45"), "w.yaml"),
      spec::SpecError);
  EXPECT_EQ(spec::parseWorldSpec(withSecondBox("position_m: [5.5, 0.0], yaw_deg: 45"), "w.yaml")
                .boxes.size(),
            2u);
}

TEST(WorldSpecLoader, UnknownKeyIsNamedWithASuggestion) {
  // A misspelt required key is pointed at as the likely culprit.
  expectError(replaceLine(kValid, 3, "  lenght_m: 14.0"), 3, "corridor.length_m",
              "required key is missing (is 'lenght_m' a misspelling?)");
  // Otherwise a missing key points at the mapping that lacks it (its first line).
  expectError(replaceLine(kValid, 3, "  height_m: 14.0"), 3, "corridor.length_m",
              "required key is missing");
  expectError(replaceLine(kValid, 4, "  width_m: 2.0\n  colour: red"), 5, "corridor.colour",
              "unknown key");
  expectError(replaceLine(kValid, 9, "entrance_xm: 0.5"), 9, "entrance_x_m",
              "is 'entrance_xm' a misspelling?");
  expectError(kValid + "door_recess:\n  - {wall: left, center_x_m: 7, width_m: 1, depth_m: 0.2}\n",
              15, "door_recess", "unknown key (did you mean 'door_recesses'?)");
}

TEST(WorldSpecLoader, WrongTypesAreRejected) {
  expectError(replaceLine(kValid, 3, "  length_m: long"), 3, "corridor.length_m",
              "expected a number, got 'long'");
  expectError(replaceLine(kValid, 3, "  length_m: \"14\""), 3, "corridor.length_m", "quoted text");
  expectError(replaceLine(kValid, 2, "corridor: 5\nold_corridor:"), 2, "corridor",
              "expected a mapping, got '5'");
  expectError(replaceLine(kValid, 12, "  - {name: b1, size_m: [0.4, 0.4], position_m: [5.0, 0.0]}"),
              12, "boxes[0].size_m", "expected a sequence of 3 numbers, got 2 elements");
  expectError(replaceLine(kValid, 11, "boxes: {a: 1}\nold_boxes:"), 11, "boxes",
              "expected a sequence, got a mapping");
}

TEST(WorldSpecLoader, OutOfRangeAndNonFiniteNumbersAreRejected) {
  expectError(replaceLine(kValid, 4, "  width_m: -2.0"), 4, "corridor.width_m",
              "must be > 0, got -2");
  expectError(replaceLine(kValid, 5, "  wall_height_m: .nan"), 5, "corridor.wall_height_m",
              "must be a finite number");
  expectError(replaceLine(kValid, 5, "  wall_height_m: .inf"), 5, "corridor.wall_height_m",
              "must be a finite number");
  expectError(
      replaceLine(kValid, 12, "  - {name: b1, size_m: [0.4, -0.4, 0.5], position_m: [5.0, 0.0]}"),
      12, "boxes[0].size_m[1]", "must be > 0");
  expectError(replaceLine(kValid, 10, "exit_x_m: 0.2"), 10, "exit_x_m",
              "must be beyond entrance_x_m");
  expectError(replaceLine(kValid, 10, "exit_x_m: 15"), 10, "exit_x_m", "must lie in [0, 14]");
}

TEST(WorldSpecLoader, WallsMustRunOnAtLeastTheKinectsRangePastTheExitLine) {
  expectError(replaceLine(kValid, 10, "exit_x_m: 13.5"), 10, "exit_x_m",
              "the walls must go on at least 4 m past the exit line (they end 0.5 m past it at "
              "length_m 14 m)");
  // Exactly 4 m is enough, also where the subtraction rounds below it (11.7 - 7.7 < 4).
  EXPECT_DOUBLE_EQ(spec::parseWorldSpec(replaceLine(kValid, 10, "exit_x_m: 10"), "w.yaml").exit_x_m,
                   10.0);
  EXPECT_DOUBLE_EQ(
      spec::parseWorldSpec(
          replaceLine(replaceLine(kValid, 3, "  length_m: 11.7"), 10, "exit_x_m: 7.7"), "w.yaml")
          .exit_x_m,
      7.7);
}

TEST(WorldSpecLoader, EveryShippedWorldLoads) {
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kWorlds)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    ++worlds;
    try {
      const spec::WorldSpec w = spec::loadWorldSpec(entry.path().string());
      EXPECT_EQ(w.name, entry.path().stem().string());
      EXPECT_GE(w.corridor.length_m - w.exit_x_m, 4.0) << w.name;
    } catch (const spec::SpecError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(worlds, 4);  // paper_corridor (and its right-windows twin), narrow_doors, wide_pillars
}

TEST(WorldSpecLoader, GeometryThatCannotBeBuiltIsRejected) {
  expectError(
      replaceLine(kValid, 12, "  - {name: b1, size_m: [0.4, 0.4, 0.5], position_m: [5.0, 0.9]}"),
      12, "boxes[0].position_m", "outside the corridor");
  expectError(
      replaceLine(kValid, 12, "  - {name: b1, size_m: [0.4, 0.4, 0.5], position_m: [13.9, 0.0]}"),
      12, "boxes[0].position_m", "outside the corridor");
  expectError(
      replaceLine(
          kValid, 14,
          "  - {wall: left, center_x_m: 3.0, width_m: 1.0, sill_height_m: 0.9, height_m: 1.8}"),
      14, "windows[0].height_m", "above the wall");
  expectError(
      replaceLine(
          kValid, 14,
          "  - {wall: left, center_x_m: 13.8, width_m: 1.0, sill_height_m: 0.9, height_m: 1.0}"),
      14, "windows[0].center_x_m", "outside the wall");
  expectError(
      replaceLine(
          kValid, 14,
          "  - {wall: up, center_x_m: 3.0, width_m: 1.0, sill_height_m: 0.9, height_m: 1.0}"),
      14, "windows[0].wall", "must be one of left, right");
  expectError(replaceLine(kValid, 7, "  height_m: 3.0"), 7, "skirting.height_m",
              "below the wall height");
}

TEST(WorldSpecLoader, OverlapsAndDuplicatesAreRejected) {
  const std::string two_windows =
      kValid +
      "  - {wall: left, center_x_m: 3.5, width_m: 1.0, sill_height_m: 0.9, height_m: 1.0}\n";
  expectError(two_windows, 15, "windows[1]", "overlaps window 'window_1'");
  const std::string same_name =
      kValid +
      "pillars:\n  - {name: b1, wall: right, center_x_m: 7.0, width_m: 0.3, depth_m: 0.2}\n";
  expectError(same_name, 16, "pillars[0].name", "already used");
  expectError(kValid + "name: again\n", 15, "name", "duplicate key (first given on line 1)");
}

TEST(WorldSpecLoader, BrokenFilesGiveOneLine) {
  expectError("", 1, "", "the file is empty");
  expectError("corridor: [1, 2\n", 2, "", "not valid YAML");
  expectError(std::string("name: a\0b\n", 10), 1, "", "binary data");
  expectError("- just\n- a list\n", 1, "", "expected a mapping, got a sequence");
}

TEST(WorldSpecLoader, UnreadableFilesAreNamed) {
  try {
    (void)spec::loadWorldSpec("/nonexistent/corridor.yaml");
    FAIL();
  } catch (const spec::SpecError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/corridor.yaml:1:1: (root): cannot read: No such file or directory");
  }
  try {
    (void)spec::loadWorldSpec(kWorlds);
    FAIL();
  } catch (const spec::SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace corridor::sim
