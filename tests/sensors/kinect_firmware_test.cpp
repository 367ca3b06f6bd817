// The Kinect firmware's projector restart: the pattern check on a frame's counts, the hang's
// length in frame slots, and a sunlit wall whose lost share is set by the window's geometry.
#include "sensors/kinect_firmware.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sensors/kinect.h"
#include "tests/sensors/facing_plane_caster.h"

namespace corridor::sensors {
namespace {

KinectFrameStats lostStats(std::int64_t lost_per_thousand) {
  KinectFrameStats s;
  s.pixels = 1200;
  s.no_surface = 200;  // seen by no pixel: not part of the check
  s.pattern_hidden = lost_per_thousand;
  s.saturated = 1000;  // what the depth lost does not count: the pattern may still be seen
  return s;
}

// Which of `slots` frame slots deliver, judging each delivered frame with `stats`.
std::vector<bool> deliveries(KinectFirmware& firmware, const KinectFrameStats& stats, int slots) {
  std::vector<bool> delivered;
  for (int i = 0; i < slots; ++i) {
    delivered.push_back(firmware.deliversSlot());
    if (delivered.back()) firmware.judge(stats);
  }
  return delivered;
}

TEST(KinectFirmware, LostFractionCountsHiddenPatternOverPixelsWithASurface) {
  EXPECT_DOUBLE_EQ(patternLostFraction(lostStats(400)), 0.4);
  EXPECT_EQ(patternLostFraction(KinectFrameStats{}), 0.0);
}

TEST(KinectFirmware, ALostFrameHangsTheNextSlotsForTheRestart) {
  KinectFirmwareParams p;
  p.pattern_lost_fraction = 0.5;
  p.restart_s = 0.5;  // 15 slots at 30 Hz
  KinectFirmware firmware(p, 30.0);
  const std::vector<bool> d = deliveries(firmware, lostStats(501), 33);
  std::vector<bool> expected(33, false);
  expected[0] = expected[16] = expected[32] = true;
  EXPECT_EQ(d, expected);
  EXPECT_EQ(firmware.restarts(), 3);
}

TEST(KinectFirmware, AFrameAtOrBelowTheTriggerNeverRestarts) {
  KinectFirmwareParams p;
  p.pattern_lost_fraction = 0.5;
  KinectFirmware firmware(p, 30.0);
  EXPECT_EQ(deliveries(firmware, lostStats(500), 60), std::vector<bool>(60, true));
  EXPECT_EQ(firmware.restarts(), 0);
}

TEST(KinectFirmware, TheTriggerWantsThatManyLostFramesInARow) {
  KinectFirmwareParams p;
  p.pattern_lost_frames = 3;
  p.restart_s = 0.1;  // 3 slots
  KinectFirmware firmware(p, 30.0);
  const KinectFrameStats lost = lostStats(900), found = lostStats(100);
  for (const auto& stats : {lost, lost, found, lost, lost}) {
    ASSERT_TRUE(firmware.deliversSlot());
    firmware.judge(stats);
  }
  EXPECT_FALSE(firmware.restarting());
  ASSERT_TRUE(firmware.deliversSlot());
  firmware.judge(lost);
  EXPECT_TRUE(firmware.restarting());
  EXPECT_EQ(deliveries(firmware, found, 4), (std::vector<bool>{false, false, false, true}));
}

TEST(KinectFirmware, SwitchedOffItNeverRestarts) {
  KinectFirmwareParams p;
  p.restart_on_pattern_lost = false;
  KinectFirmware firmware(p, 30.0);
  EXPECT_EQ(deliveries(firmware, lostStats(1000), 30), std::vector<bool>(30, true));
}

TEST(KinectFirmware, AHangIsAtLeastOneSlot) {
  KinectFirmwareParams p;
  p.restart_s = 0.001;
  KinectFirmware firmware(p, 30.0);
  EXPECT_EQ(deliveries(firmware, lostStats(1000), 4),
            (std::vector<bool>{true, false, true, false}));
}

// A level camera 1.5 m from a wall (x = 1.5) with the sun straight behind it, entering through
// a window in the plane x = -1 that spans every height and the lateral band y > edge_y: the sun
// lights the wall exactly where y > edge_y, i.e. the image columns left of that edge.
class SunlitWall : public ::testing::Test {
 protected:
  static constexpr double kWallM = 1.5;
  static constexpr double kEdgeYm = -0.1;

  static KinectParams params(double trigger) {
    KinectParams p;
    p.resolution = KinectResolution::kQvga;
    p.faults.lateral_noise = false;
    p.faults.grazing_dropout = false;
    p.faults.edge_dropout = false;
    p.faults.projector_shadows = false;
    p.firmware.pattern_lost_fraction = trigger;
    p.firmware.restart_s = 0.2;  // 6 slots at 30 Hz
    return p;
  }

  static nav::CameraMount levelMount() {
    nav::CameraMount m;
    m.pitch_down_rad = 0.0;
    return m;
  }

  static KinectEnvironment environment() {
    KinectEnvironment e;
    e.lighting.sun = true;
    e.lighting.sun_azimuth_rad = std::numbers::pi;  // towards the sun: -x
    e.lighting.sun_elevation_rad = 0.0;
    e.windows.push_back(WindowOpening{Eigen::Vector3d(-1.0, kEdgeYm, -10.0),
                                      Eigen::Vector3d(0.0, 20.0, 0.0),
                                      Eigen::Vector3d(0.0, 0.0, 20.0), -Eigen::Vector3d::UnitX()});
    return e;
  }

  // The share of the image the sun reaches, from the geometry alone: column u sees the wall at
  // y = -(u - cx) / fx * (wall distance from the camera).
  static double sunlitShare(const nav::CameraIntrinsics& k, double camera_x_m) {
    int sunlit = 0;
    for (int u = 0; u < k.width; ++u) {
      sunlit += -(u - k.cx_px) / k.fx_px * (kWallM - camera_x_m) > kEdgeYm;
    }
    return static_cast<double>(sunlit) / k.width;
  }

  // Which of `slots` frame slots the stream delivers.
  static std::vector<bool> stream(Kinect& kinect, int slots) {
    testing::FacingPlaneCaster caster(kWallM);
    nav::DepthFrame frame;
    std::vector<bool> delivered;
    for (int i = 0; i < slots; ++i) {
      delivered.push_back(kinect.stream(caster, Eigen::Isometry3d::Identity(),
                                        static_cast<std::uint64_t>(i), i / 30.0, frame));
    }
    return delivered;
  }
};

TEST_F(SunlitWall, TheSunlitShareIsWhatThePatternLoses) {
  Kinect kinect(params(0.99), levelMount(), 1);
  kinect.setEnvironment(environment());
  ASSERT_EQ(stream(kinect, 1), std::vector<bool>{true});
  const double share =
      sunlitShare(kinect.intrinsics(), kinect.mount().T_base_camera().translation().x());
  ASSERT_GT(share, 0.5);
  ASSERT_LT(share, 0.7);
  // The sun on a white wall 1.5 m away is far above the dots: every sunlit pixel loses them.
  EXPECT_NEAR(kinect.firmware().lastLostFraction(), share, 0.01);
}

TEST_F(SunlitWall, MoreThanTheTriggerRestartsForTheConfiguredLength) {
  Kinect probe(params(0.99), levelMount(), 1);
  const double share =
      sunlitShare(probe.intrinsics(), probe.mount().T_base_camera().translation().x());
  Kinect kinect(params(share - 0.03), levelMount(), 1);
  kinect.setEnvironment(environment());
  const std::vector<bool> expected = {true, false, false, false, false, false, false, true};
  EXPECT_EQ(stream(kinect, 8), expected);
}

TEST_F(SunlitWall, JustBelowTheTriggerNothingRestarts) {
  Kinect probe(params(0.99), levelMount(), 1);
  const double share =
      sunlitShare(probe.intrinsics(), probe.mount().T_base_camera().translation().x());
  Kinect kinect(params(share + 0.03), levelMount(), 1);
  kinect.setEnvironment(environment());
  EXPECT_EQ(stream(kinect, 8), std::vector<bool>(8, true));
  EXPECT_EQ(kinect.firmware().restarts(), 0);
}

TEST_F(SunlitWall, InTheDarkTheWallKeepsItsPattern) {
  Kinect kinect(params(0.01), levelMount(), 1);
  EXPECT_EQ(stream(kinect, 8), std::vector<bool>(8, true));
  EXPECT_LT(kinect.firmware().lastLostFraction(), 0.01);
}

TEST_F(SunlitWall, DotsClippedOnANearWallInTheDarkStillShowThePattern) {
  // A white wall 0.4 m away in the dark: 0.5 * 590 / 0.16 = 1844 counts a dot, far past full
  // scale, so the depth is lost to saturation; the gaps stay dark and the pattern stays seen.
  KinectParams p = params(0.5);
  p.min_depth_m = 0.1;
  Kinect kinect(p, levelMount(), 1);
  testing::FacingPlaneCaster caster(0.4);
  nav::DepthFrame frame;
  ASSERT_TRUE(kinect.stream(caster, Eigen::Isometry3d::Identity(), 0, 0.0, frame));
  const KinectFrameStats& s = kinect.lastStats();
  EXPECT_GT(s.saturated, s.pixels / 2);
  EXPECT_EQ(s.pattern_hidden, 0);
  EXPECT_EQ(kinect.firmware().restarts(), 0);
  // In the sun the same wall hides the pattern where it is lit, with the light fault on...
  Kinect sunlit(p, levelMount(), 1);
  sunlit.setEnvironment(environment());
  ASSERT_TRUE(sunlit.stream(caster, Eigen::Isometry3d::Identity(), 0, 0.0, frame));
  EXPECT_GT(sunlit.lastStats().pattern_hidden, s.pixels / 4);
  // ...and with it off nothing hides the pattern.
  p.faults.light = false;
  Kinect unlit(p, levelMount(), 1);
  unlit.setEnvironment(environment());
  ASSERT_TRUE(unlit.stream(caster, Eigen::Isometry3d::Identity(), 0, 0.0, frame));
  EXPECT_EQ(unlit.lastStats().pattern_hidden, 0);
}

}  // namespace
}  // namespace corridor::sensors
