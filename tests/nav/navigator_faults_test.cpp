// Frames and poses a real robot can deliver on a bad day: no valid depth at all (sunlight, a wall
// closer than the Kinect's minimum range), a single valid pixel, odometry gone to NaN. The stack
// never throws or commands anything non-finite: it stops, or drives on what it still knows.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nav/navigator.h"

namespace corridor::nav {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

DepthFrame qvgaFrame(float fill) {
  DepthFrame frame;
  frame.intrinsics = {320, 240, 285.63, 285.63, 159.5, 119.5};
  frame.depth_m.assign(320u * 240u, fill);
  return frame;
}

void expectFiniteStop(const NavigatorOutput& out) {
  EXPECT_TRUE(std::isfinite(out.command.linear_mps));
  EXPECT_TRUE(std::isfinite(out.command.angular_radps));
  EXPECT_EQ(out.command.linear_mps, 0.0) << name(out.status);
}

TEST(NavigatorFaults, FramesWithNoValidDepthStopTheRobotWithoutThrowing) {
  Navigator navigator;
  DepthFrame frame = qvgaFrame(kNaN);  // 100 % dropout
  for (int i = 0; i < 90; ++i) {
    frame.stamp_s = i / 30.0;
    const NavigatorOutput& out = navigator.step(frame, CameraMount{}, {0.0, 0.0, 0.0});
    EXPECT_EQ(out.perception_status, PerceptionStatus::kEmptyFrame);
    // Blind from the first frame: it never drives into what it cannot see.
    if (out.status != NavStatus::kLostWalls) {
      EXPECT_EQ(out.status, NavStatus::kBlind);
    }
    expectFiniteStop(out);
  }
  // Three seconds without a wall: lost, and stopped.
  EXPECT_EQ(navigator.output().status, NavStatus::kLostWalls);
  expectFiniteStop(navigator.output());
}

TEST(NavigatorFaults, AWallCloserThanTheMinimumRangeIsNoDepthAtAll) {
  // The Kinect reports nothing below 0.5 m; a frame of 0.2 m readings is what a broken range
  // filter would pass on. Perception must drop them, not build a floor from them.
  Navigator navigator;
  DepthFrame frame = qvgaFrame(0.2f);
  for (int i = 0; i < 90; ++i) {
    frame.stamp_s = i / 30.0;
    const NavigatorOutput& out = navigator.step(frame, CameraMount{}, {});
    EXPECT_EQ(out.perception_status, PerceptionStatus::kEmptyFrame);
    expectFiniteStop(out);
  }
  expectFiniteStop(navigator.output());
}

TEST(NavigatorFaults, OneValidPixelIsAnEmptyFrame) {
  Navigator navigator;
  DepthFrame frame = qvgaFrame(kNaN);
  frame.depth_m[200 * 320 + 160] = 1.5f;
  const NavigatorOutput& out = navigator.step(frame, CameraMount{}, {});
  EXPECT_TRUE(out.perception_status == PerceptionStatus::kEmptyFrame ||
              out.perception_status == PerceptionStatus::kNoFloor)
      << name(out.perception_status);
  EXPECT_TRUE(std::isfinite(out.command.linear_mps));
  EXPECT_TRUE(std::isfinite(out.command.angular_radps));
}

TEST(NavigatorFaults, NanOdometryStopsAndTheNextGoodPoseRecovers) {
  Navigator navigator;
  OccupancyGrid grid;
  const SkirtingLine none;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Pose2 bad : {Pose2{nan, 0.0, 0.0}, Pose2{0.0, nan, 0.0}, Pose2{0.0, 0.0, nan},
                          Pose2{std::numeric_limits<double>::infinity(), 0.0, 0.0}}) {
    const NavigatorOutput& out = navigator.control(none, none, grid, bad, 0.1);
    EXPECT_EQ(out.status, NavStatus::kBadOdometry);
    EXPECT_EQ(name(out.status), "bad_odometry");
    expectFiniteStop(out);
    EXPECT_EQ(out.command.angular_radps, 0.0);
  }
  const NavigatorOutput& again = navigator.control(none, none, grid, {0.0, 0.0, 0.0}, 0.2);
  EXPECT_NE(again.status, NavStatus::kBadOdometry);
  EXPECT_TRUE(std::isfinite(again.command.linear_mps));
}

}  // namespace
}  // namespace corridor::nav
