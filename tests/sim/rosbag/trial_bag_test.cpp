// A trial recorded into a ROS bag and read back with librosbag: the topics, their types, counts,
// stamps and frames, the depth images against the trial's depth.png, and the tf chain.
#include "sim/rosbag/trial_bag.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "sim/io/depth_export.h"
#include "sim/io/io_error.h"
#include "sim/rosbag/bag_poses.h"
#include "sim/rosbag/bag_reader.h"
#include "sim/rosbag/bag_writer.h"
#include "sim/spec/scenario_spec.h"
#include "tests/sim/rosbag/recorded_trial.h"

namespace corridor::sim::rosbag {
namespace {

using testing::RecordedTrial;

const RecordedTrial& trial() {
  static RecordedTrial recorded;
  if (recorded.frames.empty())
    testing::recordTrial(recorded, "trial_bag_test", {.points_every = 4});
  return recorded;
}

TEST(TrialBag, HoldsEveryTopicWithItsTypeAndOneMessageAFrame) {
  const RecordedTrial& t = trial();
  ASSERT_GT(t.frames.size(), 20u);
  const std::size_t n = t.frames.size();
  const std::map<std::string, std::pair<std::string, std::size_t>> expected = {
      {"/tf", {"tf2_msgs/TFMessage", n}},
      {"/camera/depth/image_raw", {"sensor_msgs/Image", n}},
      {"/camera/depth/camera_info", {"sensor_msgs/CameraInfo", n}},
      {"/camera/depth/points", {"sensor_msgs/PointCloud2", (n + 3) / 4}},
      {"/odom", {"nav_msgs/Odometry", n}},
      {"/cmd_vel", {"geometry_msgs/Twist", n}},
      {"/ground_truth/pose", {"geometry_msgs/PoseStamped", n}},
      {"/corridor/local_map", {"nav_msgs/OccupancyGrid", n}},
      {"/corridor/skirting_lines", {"visualization_msgs/MarkerArray", n}},
      {"/corridor/nd", {"visualization_msgs/MarkerArray", n}}};
  std::map<std::string, std::pair<std::string, std::size_t>> found;
  for (const BagTopic& topic : BagReader(t.bag).topics()) {
    found[topic.name] = {topic.type, topic.messages};
  }
  EXPECT_EQ(found, expected);
}

TEST(TrialBag, StampsAreTheFramesTimesAndFramesAreNamed) {
  const RecordedTrial& t = trial();
  std::map<std::string, std::vector<double>> stamps;
  std::set<std::string> depth_frames, odometry_frames, tf_edges, marker_frames;
  BagVisitor visitor;
  visitor.depth_image = [&](const std::string& topic, double s, const BagDepthImage& image) {
    stamps[topic].push_back(s);
    depth_frames.insert(image.frame_id);
  };
  visitor.camera_info = [&](const std::string& topic, double s, const BagCameraInfo& info) {
    stamps[topic].push_back(s);
    depth_frames.insert(info.frame_id);
  };
  visitor.odometry = [&](const std::string& topic, double s, const BagOdometry& o) {
    stamps[topic].push_back(s);
    odometry_frames.insert(o.frame_id + ">" + o.child_frame_id);
  };
  visitor.transform = [&](const std::string&, double, const BagTransform& e) {
    tf_edges.insert(e.parent + ">" + e.child);
  };
  visitor.markers = [&](const std::string& topic, double s, const std::vector<BagMarker>& m) {
    stamps[topic].push_back(s);
    for (const BagMarker& marker : m) marker_frames.insert(marker.frame_id);
  };
  BagReader(t.bag).read({"/camera/depth/image_raw", "/camera/depth/camera_info", "/odom", "/tf",
                         "/corridor/skirting_lines", "/corridor/nd"},
                        visitor);
  for (const auto& [topic, times] : stamps) {
    ASSERT_EQ(times.size(), t.frames.size()) << topic;
    for (std::size_t k = 0; k < times.size(); ++k) {
      // ROS stamps hold whole nanoseconds.
      EXPECT_NEAR(times[k], t.frames[k].stamp_s, 1e-9) << topic << " frame " << k;
      if (k > 0) {
        EXPECT_GT(times[k], times[k - 1]) << topic << " frame " << k;
      }
    }
  }
  EXPECT_EQ(depth_frames, std::set<std::string>{"camera_depth_optical_frame"});
  EXPECT_EQ(odometry_frames, std::set<std::string>{"odom>base_link"});
  EXPECT_EQ(tf_edges, (std::set<std::string>{"map>odom", "odom>base_link",
                                             "base_link>camera_depth_optical_frame"}));
  EXPECT_EQ(marker_frames, std::set<std::string>{"base_link"});
}

TEST(TrialBag, DepthImagesHoldTheSamplesOfTheFramesDepthPng) {
  const RecordedTrial& t = trial();
  std::size_t k = 0;
  std::size_t checked = 0;
  BagVisitor visitor;
  visitor.depth_image = [&](const std::string&, double, const BagDepthImage& image) {
    const nav::DepthFrame& frame = t.frames[k].depth;
    if (k % 10 == 0) {  // a PNG of every tenth frame: the round trip is the same for all
      const std::string png = t.dir + "/depth_" + std::to_string(k) + ".png";
      io::writeDepthPng(frame, png);
      const nav::DepthFrame read = io::readDepthPng(png, frame.intrinsics);
      ASSERT_EQ(image.millimetres.size(), read.depth_m.size());
      std::size_t valid = 0;
      for (std::size_t i = 0; i < read.depth_m.size(); ++i) {
        const std::uint16_t sample = image.millimetres[i];
        ASSERT_EQ(sample, io::depthSample16(read.depth_m[i], io::DepthPngScale::kMillimetre));
        valid += sample != 0;
      }
      EXPECT_GT(valid, read.depth_m.size() / 4);  // the comparison saw depths, not just holes
      ++checked;
    }
    ++k;
  };
  BagReader(t.bag).read({"/camera/depth/image_raw"}, visitor);
  EXPECT_EQ(k, t.frames.size());
  EXPECT_GE(checked, 3u);
}

// Composing the tf edges of a frame's time: camera -> base_link -> odom is the odometry pose
// the navigator had with the nominal mount, and map -> odom -> base_link is the true pose.
TEST(TrialBag, TheTfChainResolvesTheCameraInOdomAndMapAtEveryFrame) {
  const RecordedTrial& t = trial();
  std::map<double, std::map<std::string, Eigen::Isometry3d>> edges;
  BagVisitor visitor;
  visitor.transform = [&](const std::string&, double s, const BagTransform& e) {
    const auto& p = e.pose;
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.translate(Eigen::Vector3d(p.position[0], p.position[1], p.position[2]));
    transform.rotate(
        Eigen::Quaterniond(p.orientation[3], p.orientation[0], p.orientation[1], p.orientation[2]));
    edges[s][e.parent + ">" + e.child] = transform;
  };
  BagReader(t.bag).read({"/tf"}, visitor);
  ASSERT_EQ(edges.size(), t.frames.size());
  const Eigen::Isometry3d mount = t.scenario.robot.kinect.T_base_camera();
  std::size_t k = 0;
  for (const auto& [stamp, at] : edges) {
    const RecordedTrial::Frame& f = t.frames[k++];
    ASSERT_EQ(at.size(), 3u) << "at " << stamp << " s";
    const Eigen::Isometry3d odom_camera =
        at.at("odom>base_link") * at.at("base_link>camera_depth_optical_frame");
    EXPECT_TRUE(odom_camera.isApprox(isometryOf(f.odometry) * mount, 1e-12)) << "at " << stamp;
    // Bullet's single-precision rotation is orthonormal to about 1e-7; its quaternion is exact.
    const Eigen::Isometry3d map_base = at.at("map>odom") * at.at("odom>base_link");
    EXPECT_TRUE(map_base.isApprox(f.ground_truth, 1e-6)) << "at " << stamp;
    EXPECT_LT((map_base.translation() - f.ground_truth.translation()).norm(), 1e-6);
  }
}

// Each cell of the last local map, placed by the message's own origin and resolution and taken
// into the base frame at the odometry pose, holds the occupancy the navigator's grid has there.
TEST(TrialBag, TheLocalMapsCellsLieWhereTheNavigatorsGridHasThem) {
  const RecordedTrial& t = trial();
  std::optional<BagGrid> last;
  BagVisitor visitor;
  visitor.grid = [&](const std::string&, double, const BagGrid& g) { last = g; };
  BagReader(t.bag).read({"/corridor/local_map"}, visitor);
  ASSERT_TRUE(last && t.last_grid);
  EXPECT_EQ(last->frame_id, "odom");
  EXPECT_EQ(last->origin.orientation, (std::array<double, 4>{0.0, 0.0, 0.0, 1.0}));
  const nav::Pose2 odom_from_base = t.frames.back().odometry;
  int occupied = 0, unknown = 0;
  for (int iy = 0; iy < last->height; ++iy) {
    for (int ix = 0; ix < last->width; ++ix) {
      const Eigen::Vector2d odom(last->origin.position[0] + (ix + 0.5) * last->resolution_m,
                                 last->origin.position[1] + (iy + 0.5) * last->resolution_m);
      const nav::Pose2 in_base = odom_from_base.inverse().compose({odom.x(), odom.y(), 0.0});
      const float log_odds = t.last_grid->logOdds({in_base.x_m, in_base.y_m});
      const int expected = log_odds == 0.0f
                               ? -1
                               : static_cast<int>(std::lround(100.0 / (1.0 + std::exp(-log_odds))));
      ASSERT_EQ(last->cells[static_cast<std::size_t>(iy) * last->width + ix], expected)
          << "cell " << ix << ", " << iy;
      occupied += expected > 50;
      unknown += expected < 0;
    }
  }
  EXPECT_GT(occupied, 20);  // walls and a box were seen
  EXPECT_GT(unknown, 100);  // and not everything
}

TEST(TrialBag, AStalledSlotHasNoFrameButItsFlagAndTheRobotsTopics) {
  // Every frame restarts the projector for 0.5 s: one frame, 15 slots without, over and over.
  spec::ScenarioSpec scenario =
      spec::loadScenarioSpec(std::string(CORRIDOR_SOURCE_DIR) + "/scenarios/paper_trial.yaml");
  scenario.kinect.firmware.pattern_lost_fraction = 0.0;
  scenario.kinect.firmware.restart_s = 0.5;
  scenario.success.time_limit_s = 3.0;
  const std::string dir = testing::scratchFolder("trial_bag_stalled");
  experiment::Trial trial(scenario, 1);
  const experiment::TrialRecord& r = runTrialIntoBag(trial, dir + "/stalled.bag", {});
  ASSERT_GT(r.frames_stalled, 0);
  std::map<std::string, std::size_t> count;
  for (const BagTopic& topic : BagReader(dir + "/stalled.bag").topics()) {
    count[topic.name] = topic.messages;
    if (topic.name == "/corridor/kinect_stalled") {
      EXPECT_EQ(topic.type, "std_msgs/Bool");
    }
  }
  const auto frames = static_cast<std::size_t>(r.frames);
  const auto slots = frames + static_cast<std::size_t>(r.frames_stalled);
  EXPECT_EQ(count["/corridor/kinect_stalled"], static_cast<std::size_t>(r.frames_stalled));
  EXPECT_EQ(count["/camera/depth/image_raw"], frames);
  EXPECT_EQ(count["/corridor/nd"], frames);
  EXPECT_EQ(count["/odom"], slots);
  EXPECT_EQ(count["/ground_truth/pose"], slots);
  EXPECT_EQ(count["/cmd_vel"], frames) << "the paper's client sends nothing without a frame";
  std::filesystem::remove_all(dir);
}

TEST(TrialBag, AFailedWriteLeavesNoFile) {
  const std::string dir = testing::scratchFolder("trial_bag_no_file");
  const std::string path = dir + "/missing_folder/trial.bag";
  EXPECT_THROW(TrialBagRecorder recorder(path), std::runtime_error);
  {
    TrialBagRecorder unfinished(dir + "/unfinished.bag");
  }  // destroyed without finish(): the partial file goes with it
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

// Closes, behind librosbag's back, every descriptor of this process open on `path`: what a
// failed fclose leaves, a FILE whose descriptor is gone.
void closeDescriptorsOf(const std::string& path) {
  struct stat target {};
  ASSERT_EQ(::stat(path.c_str(), &target), 0);
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    const int fd = std::stoi(entry.path().filename().string());
    struct stat s {};
    if (fd > 2 && ::fstat(fd, &s) == 0 && s.st_dev == target.st_dev && s.st_ino == target.st_ino)
      ::close(fd);
  }
}

TEST(TrialBag, ABagThatLostItsFileIsGivenUpWithoutACrashAndLeavesNoFile) {
  const std::string dir = testing::scratchFolder("trial_bag_lost_file");
  const std::string path = dir + "/lost.bag";
  {
    BagWriter writer(path);
    writer.writeBool("/flag", 1.0, true);
    closeDescriptorsOf(path + ".partial");
    // Its index cannot be written and no descriptor is left to point elsewhere: the Bag is kept
    // aside, never closed again, and the error names the bag.
    try {
      writer.close();
      ADD_FAILURE() << "a bag without its file was finished";
    } catch (const io::IoError& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot finish the bag: ", 0), 0u) << e.what();
    }
    EXPECT_THROW(writer.writeBool("/flag", 2.0, true), io::IoError);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace corridor::sim::rosbag
