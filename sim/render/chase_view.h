#pragma once

#include <string>
#include <vector>

#include "sim/experiment/trial_record.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/rgb_image.h"
#include "sim/render/scene.h"

namespace corridor::sim::render {

/// Where the chase camera sits relative to the robot, and the picture.
struct ChaseViewOptions {
  int width_px = 960;         ///< picture size
  int height_px = 540;        ///< picture size
  double behind_m = 2.2;      ///< camera this far behind the robot's axle centre
  double above_m = 1.6;       ///< and this high above the floor
  double look_ahead_m = 1.5;  ///< looking at the floor this far ahead of the robot
  double fov_y_rad = 1.0;     ///< vertical field of view (about 57 deg)
  std::string title;          ///< drawn at the top left (empty: none)

  /// Throws std::invalid_argument naming the field and the bad value.
  void validate() const;
};

/// Draws the scene in perspective from behind and above its robot: floor with a 1 m grid, sunlit
/// patches, every solid lit by face (windows are the holes in the walls), the robot's chassis and
/// wheels, and `trail` (the trajectory so far) on the floor. Throws std::invalid_argument for bad
/// options or a scene without a robot.
[[nodiscard]] RgbImage renderChaseView(GlCanvas& canvas, const Scene& scene,
                                       const std::vector<experiment::TrajectorySample>& trail,
                                       const ChaseViewOptions& options);

}  // namespace corridor::sim::render
