// Trial videos decoded back with libavformat: the frame count, the size, and each frame against
// the picture of that moment drawn directly.
#include "sim/video/trial_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "sim/spec/scenario_spec.h"
#include "sim/video/video_encoder.h"
#include "tests/sim/video/video_reader.h"

namespace corridor::sim::video {
namespace {

using testing::decodeVideo;
using testing::psnrDb;

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("corridor_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A smooth picture with a light square that moves with `k` (its edges in brightness, which 4:2:0
// keeps at full resolution, as the views' are mostly).
render::RgbImage testPicture(int k) {
  render::RgbImage image(64, 48);
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      image.setPixel(x, y,
                     {static_cast<std::uint8_t>(4 * x), static_cast<std::uint8_t>(5 * y), 90});
    }
  }
  image.fillRect(4 + 3 * k, 10, 12, 12, {235, 235, 225});
  return image;
}

TEST(VideoEncoder, FramesComeBackInOrderAtTheirSizeAndRate) {
  const auto dir = scratch("video_encoder");
  const std::string path = (dir / "test.mp4").string();
  VideoEncoder encoder(path, 64, 48, 8);
  EXPECT_EQ(encoder.codecName(), "libx264");  // Debian's libavcodec links libx264
  for (int k = 0; k < 12; ++k) encoder.addFrame(testPicture(k));
  encoder.finish();
  const testing::DecodedVideo video = decodeVideo(path);
  ASSERT_EQ(video.frames.size(), 12u);
  EXPECT_EQ(video.frames[0].width(), 64);
  EXPECT_EQ(video.frames[0].height(), 48);
  EXPECT_DOUBLE_EQ(video.fps, 8.0);
  EXPECT_NEAR(video.duration_s, 12.0 / 8.0, 1e-3);
  for (int k = 0; k < 12; ++k) {
    EXPECT_GE(psnrDb(testPicture(k), video.frames[k]), 30.0) << "frame " << k;
    if (k > 0) {  // and not its neighbour's: the order is kept
      EXPECT_GT(psnrDb(testPicture(k), video.frames[k]),
                psnrDb(testPicture(k - 1), video.frames[k]));
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(VideoEncoder, RefusesOddSizesAndLeavesNoFileWhenUnfinished) {
  const auto dir = scratch("video_encoder_refusals");
  EXPECT_THROW(VideoEncoder((dir / "odd.mp4").string(), 63, 48, 10), std::invalid_argument);
  EXPECT_THROW(VideoEncoder((dir / "rate.mp4").string(), 64, 48, 0), std::invalid_argument);
  EXPECT_THROW(VideoEncoder((dir / "missing" / "x.mp4").string(), 64, 48, 10), std::runtime_error);
  {
    VideoEncoder unfinished((dir / "unfinished.mp4").string(), 64, 48, 10);
    unfinished.addFrame(testPicture(0));
    EXPECT_THROW(unfinished.addFrame(render::RgbImage(32, 48)), std::invalid_argument);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

spec::ScenarioSpec twoSecondTrial() {
  spec::ScenarioSpec s =
      spec::loadScenarioSpec(std::string(CORRIDOR_SOURCE_DIR) + "/scenarios/paper_trial.yaml");
  s.kinect.resolution = sensors::KinectResolution::kQvga;
  s.success.time_limit_s = 2.0;
  return s;
}

// A 2 s trial (ended by its time limit) at 5 fps: frames at 0, 0.2, ..., 2.0 s.
TEST(TrialVideo, HoldsAFrameEveryPeriodThatMatchesThePictureOfThatMoment) {
  const auto dir = scratch("trial_video");
  const std::string path = (dir / "trial.mp4").string();
  constexpr int kFps = 5;
  experiment::Trial trial(twoSecondTrial(), 1);
  const experiment::TrialRecord& r = runTrialIntoVideo(trial, path, {VideoView::kPanel, kFps, {}});
  ASSERT_EQ(r.outcome, experiment::TrialOutcome::kTimeout);
  const testing::DecodedVideo video = decodeVideo(path);
  const std::size_t expected = static_cast<std::size_t>(std::lround(r.time_s * kFps)) + 1;
  ASSERT_EQ(video.frames.size(), expected);
  EXPECT_NEAR(video.duration_s, static_cast<double>(expected) / kFps, 1e-3);
  EXPECT_EQ(video.frames[0].width(), 2240);
  EXPECT_EQ(video.frames[0].height(), 540);
  render::GlCanvas canvas;
  for (const int k : {3, 7}) {
    experiment::Trial again(twoSecondTrial(), 1);
    again.runUntil(static_cast<double>(k) / kFps);
    const render::RgbImage picture = trialVideoFrame(canvas, again, VideoView::kPanel);
    EXPECT_GE(psnrDb(picture, video.frames[k]), 30.0) << "frame " << k;
    // The frame is of its moment, not its neighbour's.
    EXPECT_GT(psnrDb(picture, video.frames[k]), psnrDb(picture, video.frames[k + 1])) << k;
  }
  std::filesystem::remove_all(dir);
}

TEST(TrialVideo, ChaseAndTopViewsHaveTheirSizes) {
  for (const auto& [name, width, height] :
       {std::tuple{"chase", 960, 540}, std::tuple{"top", 1280, 720}}) {
    VideoView view{};
    ASSERT_TRUE(parseVideoView(name, view));
    render::GlCanvas canvas;
    experiment::Trial trial(twoSecondTrial(), 1);
    trial.runUntil(0.5);
    const render::RgbImage frame = trialVideoFrame(canvas, trial, view);
    EXPECT_EQ(frame.width(), width) << name;
    EXPECT_EQ(frame.height(), height) << name;
  }
  VideoView view{};
  EXPECT_FALSE(parseVideoView("side", view));
}

}  // namespace
}  // namespace corridor::sim::video
