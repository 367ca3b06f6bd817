// `corridor-sim navigate` on bags it cannot use: each ends with exit 2, one line that names the
// bag and what is wrong, and no nav.jsonl.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "sim/rosbag/bag_reader.h"
#include "sim/rosbag/bag_writer.h"
#include "tests/tools/cli_runner.h"

namespace corridor::testing {
namespace {

using sim::rosbag::BagCameraInfo;
using sim::rosbag::BagDepthImage;
using sim::rosbag::BagImage;
using sim::rosbag::BagOdometry;
using sim::rosbag::BagWriter;

// How to spoil the small bag below.
struct Spoil {
  bool rgb_image = false;      // an rgb8 image on the depth topic
  bool stamps_back = false;    // the third frame stamped before the second
  bool wrong_size = false;     // camera info for another size than the images'
  bool info_late = false;      // the camera info only after the first frame
  bool odometry_back = false;  // odometry stamps that go back
};

// Three 8x6 depth frames at 10 Hz with their camera info and odometry.
void writeSmallBag(const std::string& path, const Spoil& spoil = {}) {
  BagWriter bag(path);
  const int w = 8, h = 6;
  const BagCameraInfo info{
      "camera_depth_optical_frame", spoil.wrong_size ? 16 : w, h, 10.0, 10.0, 3.5, 2.5};
  for (int k = 0; k < 3; ++k) {
    const double t = 0.1 * (k + 1);
    // Spoilt stamps: the message still arrives third (filed under its receipt time).
    const double image_t = spoil.stamps_back && k == 2 ? 0.15 : t;
    if (!spoil.info_late || k > 0) bag.writeCameraInfo("/camera/depth/camera_info", t, info);
    bag.fileNextAt(t);
    if (spoil.rgb_image) {
      bag.writeImage("/camera/depth/image_raw", image_t,
                     {"camera_depth_optical_frame", w, h, "rgb8", 3 * w,
                      std::vector<std::uint8_t>(static_cast<std::size_t>(3 * w * h), 0)});
    } else {
      BagDepthImage image{"camera_depth_optical_frame",
                          w,
                          h,
                          std::vector<std::uint16_t>(static_cast<std::size_t>(w * h), 1500),
                          {}};
      bag.writeDepthImage("/camera/depth/image_raw", image_t, image);
    }
    const double odometry_t = spoil.odometry_back && k == 2 ? 0.05 : t;
    bag.fileNextAt(t);
    bag.writeOdometry("/odom", odometry_t, BagOdometry{"odom", "base_link", {}, 0.0, 0.0});
    bag.writeTransforms("/tf", t, {{"odom", "base_link", {}}});
  }
  bag.close();
}

class NavigateCli : public ScratchFolderTest {
 protected:
  // Runs navigate on `bag` with `flags`: exit 2, one line holding `expected`, nothing written.
  void expectRefused(const std::string& bag, const std::string& flags,
                     const std::string& expected) {
    const CliResult r =
        runCli("navigate " + bag + " --out " + (dir_ / "out").string() + " " + flags);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "nav.jsonl"));
  }
  std::string bag(const std::string& name, const Spoil& spoil = {}) {
    const std::string path = (dir_ / name).string();
    writeSmallBag(path, spoil);
    return path;
  }
};

TEST_F(NavigateCli, TheSmallBagItselfIsNavigated) {
  const std::string path = bag("good.bag");
  const std::string bag_out = (dir_ / "decided.bag").string();
  const CliResult r =
      runCli("navigate " + path + " --out " + (dir_ / "out").string() + " --bag-out " + bag_out);
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string records = readWholeFile(dir_ / "out" / "nav.jsonl");
  EXPECT_EQ(std::count(records.begin(), records.end(), '\n'), 3) << records;
  std::map<std::string, std::size_t> counts;
  for (const auto& topic : sim::rosbag::BagReader(bag_out).topics())
    counts[topic.name] = topic.messages;
  EXPECT_EQ(counts, (std::map<std::string, std::size_t>{{"/cmd_vel", 3},
                                                        {"/corridor/local_map", 3},
                                                        {"/corridor/nd", 3},
                                                        {"/corridor/skirting_lines", 3},
                                                        {"/tf", 3}}));
}

TEST_F(NavigateCli, RefusesAMissingFileAndOneThatIsNoBag) {
  expectRefused((dir_ / "none.bag").string(), "", "none.bag: not a readable ROS bag");
  expectRefused(write("text.bag", "#ROSBAG V2.0 is not enough\n"), "",
                "text.bag: not a readable ROS bag");
}

TEST_F(NavigateCli, RefusesATruncatedBag) {
  const std::string whole = readWholeFile(bag("whole.bag"));
  expectRefused(write("cut.bag", whole.substr(0, whole.size() / 2)), "", "cut.bag: ");
}

TEST_F(NavigateCli, RefusesAMissingTopicAndATopicOfAnotherType) {
  const std::string path = bag("small.bag");
  expectRefused(path, "--depth-topic /camera/depth/image",
                "small.bag: no topic /camera/depth/image");
  expectRefused(path, "--depth-topic /odom",
                "small.bag: topic /odom holds nav_msgs/Odometry, not sensor_msgs/Image");
  expectRefused(path, "--odom-topic /camera/depth/camera_info",
                "topic /camera/depth/camera_info holds sensor_msgs/CameraInfo, not "
                "nav_msgs/Odometry or tf2_msgs/TFMessage");
}

TEST_F(NavigateCli, RefusesADepthEncodingItCannotRead) {
  expectRefused(bag("rgb.bag", {.rgb_image = true}), "",
                "rgb.bag: /camera/depth/image_raw: depth encoding rgb8 (16UC1 or 32FC1 expected)");
}

TEST_F(NavigateCli, RefusesStampsThatGoBack) {
  expectRefused(bag("back.bag", {.stamps_back = true}), "",
                "back.bag: /camera/depth/image_raw: stamps do not increase");
  expectRefused(bag("odom_back.bag", {.odometry_back = true}), "",
                "odom_back.bag: /odom: odometry stamps go back");
}

TEST_F(NavigateCli, RefusesImagesWithoutTheirCameraInfo) {
  expectRefused(bag("size.bag", {.wrong_size = true}), "",
                "size.bag: /camera/depth/image_raw: a 8x6 image, but its camera info says 16x6");
  expectRefused(bag("late.bag", {.info_late = true}), "",
                "late.bag: /camera/depth/image_raw: a frame at 0.100000 s before any camera info");
}

TEST_F(NavigateCli, RefusesTfWithoutTheOdometryEdge) {
  const std::string path = bag("small.bag");
  EXPECT_EQ(runCli("navigate " + path + " --odom-topic /tf --out " + (dir_ / "tf").string()).status,
            0);
  expectRefused(path, "--odom-topic /tf --odom-frame world",
                "small.bag: /tf has no world -> base_link pose");
}

TEST_F(NavigateCli, ABadBagLeavesEarlierResultsInPlaceEvenWithOverwrite) {
  std::filesystem::create_directories(dir_ / "out");
  write("out/nav.jsonl", "earlier\n");
  const CliResult r = runCli("navigate " + bag("rgb.bag", {.rgb_image = true}) + " --out " +
                             (dir_ / "out").string() + " --overwrite");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(readWholeFile(dir_ / "out" / "nav.jsonl"), "earlier\n");
  const CliResult good =
      runCli("navigate " + bag("good.bag") + " --out " + (dir_ / "out").string() + " --overwrite");
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_NE(readWholeFile(dir_ / "out" / "nav.jsonl"), "earlier\n");
}

TEST_F(NavigateCli, RefusesABagOutInAMissingFolder) {
  expectRefused(bag("small.bag"), "--bag-out " + (dir_ / "missing" / "out.bag").string(),
                "out.bag: no folder");
}

}  // namespace
}  // namespace corridor::testing
