#include "sim/render/chase_view.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/render/palette.h"
#include "sim/spec/world_spec.h"

namespace corridor::sim::render {
namespace {

const char* const kWorld = R"(name: small
corridor: {length_m: 12.0, width_m: 2.0, wall_height_m: 2.5, wall_thickness_m: 0.12}
skirting: {height_m: 0.1, thickness_m: 0.015}
entrance_x_m: 0.5
exit_x_m: 7.5
)";

Scene sceneWithRobot() {
  Scene scene = sceneOfWorld(spec::parseWorldSpec(kWorld, "small.yaml"), {});
  SceneRobot robot;
  robot.pose_world_base.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);
  scene.robot = robot;
  return scene;
}

// Where a world point lands in the picture, with the same camera the view sets up.
Eigen::Vector2d project(const ChaseViewOptions& o, const Eigen::Vector3d& eye,
                        const Eigen::Vector3d& target, const Eigen::Vector3d& p) {
  const Eigen::Matrix4d m =
      GlCanvas::perspective(o.fov_y_rad, static_cast<double>(o.width_px) / o.height_px, 0.05,
                            60.0) *
      GlCanvas::lookAt(eye, target, Eigen::Vector3d::UnitZ());
  const Eigen::Vector4d clip = m * p.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1.0) * 0.5 * o.width_px, (1.0 - ndc.y()) * 0.5 * o.height_px};
}

TEST(ChaseView, ShowsTheRobotWhereTheCameraLooksAndTheFloorAhead) {
  GlCanvas canvas;
  ChaseViewOptions options;
  options.width_px = 240;
  options.height_px = 160;
  const Scene scene = sceneWithRobot();
  const RgbImage image = renderChaseView(canvas, scene, {}, options);
  ASSERT_EQ(image.width(), 240);
  ASSERT_EQ(image.height(), 160);
  const Eigen::Vector3d eye(3.0 - options.behind_m, 0.0, options.above_m);
  const Eigen::Vector3d target(3.0 + options.look_ahead_m, 0.0, 0.0);
  // The top of the chassis, just behind the Kinect bar: lit red.
  const spec::RobotSpec spec;
  const double top = spec.chassis.ground_clearance_m + spec.chassis.height_m;
  const Eigen::Vector2d body = project(options, eye, target, {3.0 - 0.12, 0.0, top});
  const Rgb c = image.pixel(static_cast<int>(body.x()), static_cast<int>(body.y()));
  EXPECT_GT(c.r, 150) << int(c.r) << "," << int(c.g) << "," << int(c.b);
  EXPECT_LT(c.g, 80);
  // The floor 3 m ahead, between grid lines: the floor colour, unshaded.
  const Eigen::Vector2d floor = project(options, eye, target, {6.5, 0.5, 0.0});
  EXPECT_EQ(image.pixel(static_cast<int>(floor.x()), static_cast<int>(floor.y())), palette::kFloor);
}

TEST(ChaseView, NeedsARobotAndValidOptions) {
  GlCanvas canvas;
  Scene scene = sceneWithRobot();
  ChaseViewOptions options;
  options.fov_y_rad = 0.0;
  EXPECT_THROW((void)renderChaseView(canvas, scene, {}, options), std::invalid_argument);
  scene.robot.reset();
  EXPECT_THROW((void)renderChaseView(canvas, scene, {}, ChaseViewOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace corridor::sim::render
