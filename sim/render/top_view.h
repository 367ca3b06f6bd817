#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/experiment/trial_record.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/rgb_image.h"
#include "sim/render/scene.h"

namespace corridor::sim::render {

/// A trajectory to draw over a top view.
struct TrajectoryOverlay {
  std::vector<experiment::TrajectorySample> samples;  ///< world frame, in time order
  Rgb colour;
  bool mark_end = false;     ///< put a cross at the last sample (where a failed trial ended)
  std::string caption = {};  ///< with mark_end: written beside the cross (the failure's cause)
};

/// The trajectory of a trial record, coloured by its outcome, its end marked when it failed and
/// captioned with the failure's cause.
[[nodiscard]] TrajectoryOverlay overlayOf(const experiment::TrialRecord& record);

/// What a top view shows besides the world.
struct TopViewOptions {
  int width_px = 1280;  ///< picture size
  int height_px = 720;  ///< picture size
  std::string title;    ///< drawn at the top left (empty: none)
  /// Extra lines under the title, e.g. outcome counts (each with a colour swatch).
  std::vector<std::pair<std::string, Rgb>> legend;
  /// Footprint outlines along each trajectory this often (0: none).
  double footprint_period_s = 1.0;
  /// The footprint drawn along trajectories; default: the scene robot's, else none.
  std::optional<spec::FootprintSpec> footprint;
  bool draw_robot = true;  ///< the scene's robot footprint where it stands, if it has one

  /// Throws std::invalid_argument naming the field and the bad value.
  void validate() const;
};

/// Where world points land in a top view: an orthographic view from above with world x to the
/// right and world y up, the corridor (with a margin) fitted and centred at one scale.
struct TopViewFraming {
  double px_per_m = 1.0;  ///< scale
  double left_m = 0.0;    ///< world x at the picture's left edge
  double top_m = 0.0;     ///< world y at the picture's top edge
  int width_px = 1;       ///< picture size
  int height_px = 1;      ///< picture size

  /// The framing of `world` in a picture of the given size.
  [[nodiscard]] static TopViewFraming fit(const spec::WorldSpec& world, int width_px,
                                          int height_px);
  /// Picture coordinates of a world point: pixel (i, j) spans [i, i+1) x [j, j+1).
  [[nodiscard]] Eigen::Vector2d toPixel(double x_m, double y_m) const {
    return {(x_m - left_m) * px_per_m, (top_m - y_m) * px_per_m};
  }
};

/// Draws the top view: floor, sunlit patches, walls, skirting (at least 2 px wide so that it
/// shows at any scale), boxes, pillars, doors, windows, the entrance (green) and exit (red) lines,
/// the reference line (dashed blue), then the trajectories with footprints and failure crosses
/// (non-finite samples skipped) with their captions, the robot, and the title, legend and a 1 m
/// scale bar. Throws std::invalid_argument for bad options.
[[nodiscard]] RgbImage renderTopView(GlCanvas& canvas, const Scene& scene,
                                     const std::vector<TrajectoryOverlay>& trajectories,
                                     const TopViewOptions& options);

}  // namespace corridor::sim::render
