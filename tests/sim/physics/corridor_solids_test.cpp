#include "sim/physics/corridor_solids.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace corridor::sim {
namespace {

const std::string kWorlds = std::string(CORRIDOR_SOURCE_DIR) + "/worlds/";

double minY(const physics::Solid& s) { return s.center_m.y() - s.half_extents_m.y(); }
double maxY(const physics::Solid& s) { return s.center_m.y() + s.half_extents_m.y(); }
double minX(const physics::Solid& s) { return s.center_m.x() - s.half_extents_m.x(); }
double maxX(const physics::Solid& s) { return s.center_m.x() + s.half_extents_m.x(); }

TEST(CorridorSolids, PaperCorridorHasWallsSkirtingAndBoxesWhereSpecified) {
  const spec::WorldSpec spec = spec::loadWorldSpec(kWorlds + "paper_corridor.yaml");
  const auto solids = physics::buildCorridorSolids(spec);
  std::set<std::string> names;
  double right_wall_length = 0.0, right_skirting_length = 0.0, left_skirting_length = 0.0;
  int boxes = 0;
  for (const auto& s : solids) {
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate name " << s.name;
    if (s.kind == physics::SolidKind::kWall && s.center_m.y() < 0) {
      right_wall_length += 2 * s.half_extents_m.x();
      EXPECT_NEAR(maxY(s), -1.25, 1e-9);  // wall face on the corridor edge
      EXPECT_NEAR(2 * s.half_extents_m.z(), 2.7, 1e-9);
    }
    if (s.kind == physics::SolidKind::kSkirting) {
      EXPECT_NEAR(2 * s.half_extents_m.z(), 0.10, 1e-9);
      EXPECT_NEAR(s.center_m.z(), 0.05, 1e-9);
      if (s.center_m.y() < 0) {
        right_skirting_length += 2 * s.half_extents_m.x();
        EXPECT_NEAR(minY(s), -1.25, 1e-9);
        EXPECT_NEAR(maxY(s), -1.235, 1e-9);
      } else {
        left_skirting_length += 2 * s.half_extents_m.x();
        EXPECT_NEAR(minY(s), 1.235, 1e-9);
      }
    }
    if (s.kind == physics::SolidKind::kBox) ++boxes;
  }
  EXPECT_NEAR(right_wall_length, 19.0, 1e-9);
  // Skirting runs the whole length on both sides, under the windows too.
  EXPECT_NEAR(right_skirting_length, 19.0, 1e-9);
  EXPECT_NEAR(left_skirting_length, 19.0, 1e-9);
  EXPECT_EQ(boxes, 2);
  EXPECT_EQ(solids.front().kind, physics::SolidKind::kFloor);
  EXPECT_NEAR(solids.front().center_m.z() + solids.front().half_extents_m.z(), 0.0, 1e-12);
}

TEST(CorridorSolids, WindowsAreOpeningsInTheWall) {
  const spec::WorldSpec spec = spec::loadWorldSpec(kWorlds + "paper_corridor.yaml");
  const auto solids = physics::buildCorridorSolids(spec);
  const spec::WindowSpec& w = spec.windows[0];
  // No wall solid covers the middle of the window opening.
  const Eigen::Vector3d inside_opening(w.center_x_m, 1.25 + 0.06,
                                       w.sill_height_m + 0.5 * w.height_m);
  for (const auto& s : solids) {
    if (s.kind != physics::SolidKind::kWall) continue;
    const Eigen::Vector3d d = (inside_opening - s.center_m).cwiseAbs();
    EXPECT_FALSE((d.array() <= s.half_extents_m.array()).all()) << s.name << " fills the window";
  }
}

TEST(CorridorSolids, DoorRecessesAndPillarsMoveTheSkirting) {
  const spec::WorldSpec doors = spec::loadWorldSpec(kWorlds + "narrow_doors_corridor.yaml");
  const spec::DoorRecessSpec& d = doors.door_recesses[0];  // right wall
  bool found_door = false, found_back_skirting = false;
  for (const auto& s : physics::buildCorridorSolids(doors)) {
    if (s.name == d.name + "_door") {
      found_door = true;
      EXPECT_EQ(s.kind, physics::SolidKind::kDoor);
      EXPECT_NEAR(maxY(s), -(0.5 * doors.corridor.width_m + d.depth_m), 1e-9);
    }
    if (s.name == d.name + "_skirting_back") {
      found_back_skirting = true;
      EXPECT_NEAR(minY(s), -(0.5 * doors.corridor.width_m + d.depth_m), 1e-9);
      EXPECT_NEAR(minX(s), d.center_x_m - 0.5 * d.width_m, 1e-9);
      EXPECT_NEAR(maxX(s), d.center_x_m + 0.5 * d.width_m, 1e-9);
    }
  }
  EXPECT_TRUE(found_door);
  EXPECT_TRUE(found_back_skirting);

  const spec::WorldSpec pillars = spec::loadWorldSpec(kWorlds + "wide_pillars_corridor.yaml");
  const spec::PillarSpec& p = pillars.pillars[1];  // left wall
  bool found_front = false;
  for (const auto& s : physics::buildCorridorSolids(pillars)) {
    if (s.name == p.name + "_skirting_front") {
      found_front = true;
      EXPECT_NEAR(maxY(s), 0.5 * pillars.corridor.width_m - p.depth_m, 1e-9);
    }
    // The wall's own skirting does not run behind the pillar.
    if (s.kind == physics::SolidKind::kSkirting && s.center_m.y() > 0 &&
        s.name.rfind("skirting_left", 0) == 0) {
      EXPECT_TRUE(maxX(s) <= p.center_x_m - 0.5 * p.width_m + 1e-9 ||
                  minX(s) >= p.center_x_m + 0.5 * p.width_m - 1e-9)
          << s.name;
    }
  }
  EXPECT_TRUE(found_front);
}

}  // namespace
}  // namespace corridor::sim
