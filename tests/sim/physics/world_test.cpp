#include "sim/physics/world.h"

#include <gtest/gtest.h>

#include <string>

namespace corridor::sim {
namespace {

const std::string kWorlds = std::string(CORRIDOR_SOURCE_DIR) + "/worlds/";

TEST(World, EverySolidBecomesANamedBody) {
  const spec::WorldSpec spec = spec::loadWorldSpec(kWorlds + "paper_corridor.yaml");
  physics::World world(spec);
  ASSERT_EQ(world.bodyCount(), static_cast<int>(world.solids().size()));
  for (int id = 0; id < world.bodyCount(); ++id) {
    EXPECT_EQ(world.bodyName(id), world.solids()[static_cast<std::size_t>(id)].name);
  }
  EXPECT_GE(world.findBody("box_on_path"), 0);
  EXPECT_EQ(world.findBody("no_such_body"), -1);
  EXPECT_THROW((void)world.bodyName(world.bodyCount()), std::out_of_range);
}

TEST(World, DynamicBoxRestsOnTheFloorAndStaticWallsStay) {
  const spec::WorldSpec spec = spec::loadWorldSpec(kWorlds + "paper_corridor.yaml");
  physics::World world(spec);
  const int box = world.findBody("box_on_path");
  const int wall = world.findBody("wall_right_1");
  ASSERT_GE(wall, 0);
  const Eigen::Isometry3d wall_start = world.bodyPose(wall);
  for (int i = 0; i < 480; ++i) world.step();
  EXPECT_NEAR(world.time(), 2.0, 1e-9);
  const Eigen::Isometry3d box_pose = world.bodyPose(box);
  EXPECT_NEAR(box_pose.translation().z(), 0.225, 0.005);  // half its 0.45 m height
  EXPECT_NEAR(box_pose.translation().x(), 6.0, 1e-3);
  EXPECT_TRUE(world.bodyPose(wall).isApprox(wall_start));
}

TEST(World, RejectsBadPhysicsSettings) {
  const spec::WorldSpec spec = spec::loadWorldSpec(kWorlds + "paper_corridor.yaml");
  physics::PhysicsParams physics;
  physics.dt_s = 0.0;
  EXPECT_THROW(physics::World(spec, physics), std::invalid_argument);
}

}  // namespace
}  // namespace corridor::sim
