#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "sim/experiment/trial.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/rgb_image.h"

namespace corridor::sim::video {

/// What a trial video shows.
enum class VideoView {
  kPanel,  ///< the Fig. 8-like frame panel (cloud and local map) beside the chase view, 2240x540
  kChase,  ///< the chase view, 960x540
  kTop,    ///< the top view, 1280x720
};

/// "panel", "chase" or "top" as a view; false for another name.
[[nodiscard]] bool parseVideoView(std::string_view name, VideoView& view);

/// How a trial becomes a video.
struct TrialVideoOptions {
  VideoView view = VideoView::kPanel;
  int fps = 10;
  /// Called after each frame with the simulated time, the trial's time limit and whether the
  /// trial has ended (the last call).
  std::function<void(double t_s, double limit_s, bool ended)> progress;
};

/// The trial as it stands, as one video frame: the chosen view with the time, v, w, the
/// navigator's status and ND's situation written on it.
[[nodiscard]] render::RgbImage trialVideoFrame(render::GlCanvas& canvas,
                                               const experiment::Trial& trial, VideoView view);

/// Runs `trial` to its end into an MP4 at `path` (see VideoEncoder): frame k shows the trial at
/// k / fps s (the first after its first physics step, when it has a Kinect frame), up to the first
/// frame at or after its end, which shows the end. Returns the trial's record. A video that
/// cannot be created throws io::IoError at once; one that fails later removes its partial file,
/// runs the trial on to its end without filming (trial.record() then holds the outcome) and
/// throws the io::IoError. std::runtime_error when OSMesa or the encoder fails.
const experiment::TrialRecord& runTrialIntoVideo(experiment::Trial& trial, const std::string& path,
                                                 const TrialVideoOptions& options = {});

}  // namespace corridor::sim::video
