#include "sim/video/trial_video.h"

#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>

#include "sim/io/io_error.h"
#include "sim/render/trial_views.h"
#include "sim/video/video_encoder.h"

namespace corridor::sim::video {

namespace {

std::string stateLine(const experiment::Trial& trial) {
  const nav::NavigatorOutput& out = trial.navigation();
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << "t " << trial.time() << " s   v "
       << out.command.linear_mps << " m/s   w " << out.command.angular_radps << " rad/s   "
       << nav::name(out.status) << ", " << out.situationName();
  if (!out.frame_delivered) line << "   NO FRAME (projector restart)";
  return line.str();
}

// `left` and `right` (of one height) side by side.
render::RgbImage sideBySide(const render::RgbImage& left, const render::RgbImage& right) {
  render::RgbImage both(left.width() + right.width(), left.height());
  const auto row_of = [](const render::RgbImage& image, int y) {
    return image.data().data() + 3 * static_cast<std::size_t>(y) * image.width();
  };
  for (int y = 0; y < left.height(); ++y) {
    std::uint8_t* out = both.data().data() + 3 * static_cast<std::size_t>(y) * both.width();
    std::memcpy(out, row_of(left, y), 3 * static_cast<std::size_t>(left.width()));
    std::memcpy(out + 3 * left.width(), row_of(right, y),
                3 * static_cast<std::size_t>(right.width()));
  }
  return both;
}

}  // namespace

bool parseVideoView(std::string_view name, VideoView& view) {
  if (name == "panel")
    view = VideoView::kPanel;
  else if (name == "chase")
    view = VideoView::kChase;
  else if (name == "top")
    view = VideoView::kTop;
  else
    return false;
  return true;
}

render::RgbImage trialVideoFrame(render::GlCanvas& canvas, const experiment::Trial& trial,
                                 VideoView view) {
  switch (view) {
    case VideoView::kChase: {
      render::ChaseViewOptions chase;
      chase.title = stateLine(trial);
      return render::trialChaseView(canvas, trial, chase);
    }
    case VideoView::kTop: {
      render::TopViewOptions top;
      top.title = stateLine(trial);
      return render::trialTopView(canvas, trial, top);
    }
    case VideoView::kPanel:
      break;
  }
  const render::RgbImage panel = render::trialFramePanel(canvas, trial);
  render::ChaseViewOptions beside;
  beside.height_px = panel.height();
  beside.title = stateLine(trial);
  const render::RgbImage chase = render::trialChaseView(canvas, trial, beside);
  return sideBySide(panel, chase);
}

const experiment::TrialRecord& runTrialIntoVideo(experiment::Trial& trial, const std::string& path,
                                                 const TrialVideoOptions& options) {
  render::GlCanvas canvas;
  if (trial.record().frames == 0) trial.step();  // the first Kinect frame, for the panel
  render::RgbImage frame = trialVideoFrame(canvas, trial, options.view);
  const double limit_s = trial.scenario().success.time_limit_s;
  auto encoder = std::make_unique<VideoEncoder>(path, frame.width(), frame.height(), options.fps);
  try {
    for (int k = 1;; ++k) {
      encoder->addFrame(frame);
      if (options.progress) options.progress(trial.time(), limit_s, trial.finished());
      if (trial.finished()) break;
      trial.runUntil(static_cast<double>(k) / options.fps);
      frame = trialVideoFrame(canvas, trial, options.view);
    }
    encoder->finish();
  } catch (const io::IoError&) {
    // The trial's outcome is still worth reporting; the partial file goes with the encoder.
    encoder.reset();
    trial.run();
    throw;
  }
  return trial.record();
}

}  // namespace corridor::sim::video
