// The navigation stack run offline on a trial's own bag: frame for frame the trial's commands and
// situations; 16UC1 and 32FC1 images of the same depths, and /tf or /odom odometry of the same
// poses, give the same records.
#include "sim/rosbag/bag_navigation.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/io/depth_export.h"
#include "sim/io/navigator_record_json.h"
#include "sim/rosbag/bag_reader.h"
#include "sim/rosbag/bag_writer.h"
#include "tests/sim/rosbag/recorded_trial.h"

namespace corridor::sim::rosbag {
namespace {

using testing::RecordedTrial;

struct Navigated {
  std::vector<nav::NavigatorOutput> outputs;
  std::vector<nav::Pose2> odometry;  // the pose each frame was navigated at
  std::vector<std::string> records;  // nav.jsonl's lines
};

Navigated navigate(const std::string& bag, const spec::ScenarioSpec& scenario,
                   const std::string& odometry_topic = "/odom") {
  BagNavigationOptions options;
  options.navigation = scenario.navigation;
  options.mount = scenario.robot.kinect;
  options.odometry_topic = odometry_topic;
  Navigated n;
  const BagNavigationCounts counts = navigateBag(bag, options, [&](const BagNavigationStep& s) {
    n.outputs.push_back(s.navigator.output());
    n.odometry.push_back(s.odometry);
    n.records.push_back(io::navigatorRecordJson(
        s.navigator.output(), s.navigator.perception().result(), io::JsonLayout::kOneLine));
  });
  EXPECT_EQ(counts.without_odometry, 0u);
  EXPECT_EQ(counts.frames, n.outputs.size());
  return n;
}

// A copy of `from` with only the depth images, their camera info and the odometry (or /tf);
// the images as 32FC1 metres decoded from 16UC1 as navigate decodes them, when asked.
void copyInputs(const std::string& from, const std::string& to, bool images_in_metres,
                bool odometry_as_tf) {
  BagWriter writer(to);
  BagVisitor visitor;
  visitor.depth_image = [&](const std::string& topic, double t, const BagDepthImage& image) {
    BagDepthImage copy = image;
    if (images_in_metres) {
      copy.metres.clear();
      for (const std::uint16_t mm : image.millimetres)
        copy.metres.push_back(io::depthFromSample16(mm, io::DepthPngScale::kMillimetre));
      copy.millimetres.clear();
    }
    writer.writeDepthImage(topic, t, copy);
  };
  visitor.camera_info = [&](const std::string& topic, double t, const BagCameraInfo& info) {
    writer.writeCameraInfo(topic, t, info);
  };
  visitor.odometry = [&](const std::string& topic, double t, const BagOdometry& o) {
    if (odometry_as_tf) {
      writer.writeTransforms("/tf", t, {{o.frame_id, o.child_frame_id, o.pose}});
    } else {
      writer.writeOdometry(topic, t, o);
    }
  };
  BagReader(from).read({"/camera/depth/image_raw", "/camera/depth/camera_info", "/odom"}, visitor);
  writer.close();
}

TEST(BagNavigation, ATrialsOwnBagGivesItsCommandsAndSituationsFrameForFrame) {
  RecordedTrial t;
  testing::recordTrial(t, "bag_navigation_own", {.points_every = 0, .depth_in_metres = true});
  const Navigated n = navigate(t.bag, t.scenario);
  ASSERT_EQ(n.outputs.size(), t.frames.size());
  for (std::size_t k = 0; k < n.outputs.size(); ++k) {
    const nav::NavigatorOutput& out = n.outputs[k];
    const RecordedTrial::Frame& f = t.frames[k];
    EXPECT_NEAR(n.odometry[k].x_m, f.odometry.x_m, 1e-15) << "frame " << k;
    EXPECT_NEAR(n.odometry[k].y_m, f.odometry.y_m, 1e-15) << "frame " << k;
    EXPECT_NEAR(n.odometry[k].yaw_rad, f.odometry.yaw_rad, 1e-15) << "frame " << k;
    EXPECT_EQ(nav::name(out.status), f.status) << "frame " << k;
    EXPECT_EQ(out.situationName(), f.situation) << "frame " << k;
    // The odometry's heading goes through a quaternion and back: a few ulps.
    EXPECT_NEAR(out.command.linear_mps, f.command.linear_mps, 1e-12) << "frame " << k;
    EXPECT_NEAR(out.command.angular_radps, f.command.angular_radps, 1e-12) << "frame " << k;
  }
}

TEST(BagNavigation, SixteenBitAndFloatImagesOfTheSameDepthsGiveTheSameRecords) {
  RecordedTrial t;
  testing::recordTrial(t, "bag_navigation_encodings", {.points_every = 0});
  const std::string metres = t.dir + "/metres.bag";
  copyInputs(t.bag, metres, true, false);
  const Navigated from_mm = navigate(t.bag, t.scenario);
  EXPECT_EQ(from_mm.records.size(), t.frames.size());
  EXPECT_EQ(navigate(metres, t.scenario).records, from_mm.records);
}

TEST(BagNavigation, OdometryFromTfGivesTheSameRecordsAsFromOdom) {
  RecordedTrial t;
  testing::recordTrial(t, "bag_navigation_tf", {.points_every = 0});
  const std::string tf_only = t.dir + "/tf_only.bag";
  copyInputs(t.bag, tf_only, false, true);
  for (const BagTopic& topic : BagReader(tf_only).topics()) EXPECT_NE(topic.name, "/odom");
  EXPECT_EQ(navigate(tf_only, t.scenario, "/tf").records, navigate(t.bag, t.scenario).records);
}

}  // namespace
}  // namespace corridor::sim::rosbag
