#include "sim/render/top_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/render/palette.h"
#include "sim/render/text.h"

namespace corridor::sim::render {

namespace {

// Heights at which flat overlays lie on the floor, above it and one another, below any solid.
constexpr double kSunZ = 0.001;
constexpr double kLineZ = 0.002;
constexpr double kReferenceZ = 0.003;

// Room around the corridor, so that walls and what happens just outside show.
constexpr double kMarginM = 0.6;

std::vector<Eigen::Vector3d> footprintOutline(const spec::FootprintSpec& f, double x, double y,
                                              double yaw, double z) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double half = 0.5 * f.width_m;
  std::vector<Eigen::Vector3d> outline;
  for (const auto& [fx, fy] :
       {std::pair{f.front_m, half}, std::pair{-f.rear_m, half}, std::pair{-f.rear_m, -half},
        std::pair{f.front_m, -half}, std::pair{f.front_m, half}}) {
    outline.emplace_back(x + c * fx - s * fy, y + s * fx + c * fy, z);
  }
  return outline;
}

void drawCross(GlCanvas& canvas, double x, double y, double half_m, double px_per_m) {
  const std::vector<Eigen::Vector3d> ends = {{x - half_m, y - half_m, 0.0},
                                             {x + half_m, y + half_m, 0.0},
                                             {x - half_m, y + half_m, 0.0},
                                             {x + half_m, y - half_m, 0.0}};
  const double width = std::max(3.0, 0.06 * px_per_m);
  canvas.drawSegments(ends, palette::kTextBackground, width + 3.0, true);
  canvas.drawSegments(ends, palette::kFailureMark, width, true);
}

bool finiteSample(const experiment::TrajectorySample& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

// Each failure's caption above and right of its cross, kept inside the picture: drawn after the
// read-back, as the bitmap font draws straight into the image.
void drawCaptions(RgbImage& image, const TopViewFraming& framing,
                  const std::vector<TrajectoryOverlay>& trajectories, int text_scale) {
  for (const auto& t : trajectories) {
    if (!t.mark_end || t.caption.empty()) continue;
    const auto last = std::find_if(t.samples.rbegin(), t.samples.rend(), finiteSample);
    if (last == t.samples.rend()) continue;
    const Eigen::Vector2d at = framing.toPixel(last->x_m, last->y_m);
    const int offset = static_cast<int>(std::lround(0.15 * framing.px_per_m)) + 2;
    const int w = textWidth(t.caption, text_scale);
    const int h = textHeight(t.caption, text_scale);
    const int x = std::clamp(static_cast<int>(std::lround(at.x())) + offset, 2,
                             std::max(2, image.width() - w - 2));
    const int y = std::clamp(static_cast<int>(std::lround(at.y())) - offset - h, 2,
                             std::max(2, image.height() - h - 2));
    drawLabel(image, x, y, t.caption, palette::kText, palette::kTextBackground, text_scale);
  }
}

double recessDepth(const spec::WorldSpec& world) {
  double depth = 0.0;
  for (const auto& d : world.door_recesses) depth = std::max(depth, d.depth_m);
  return depth;
}

}  // namespace

TrajectoryOverlay overlayOf(const experiment::TrialRecord& record) {
  const bool failed = record.outcome != experiment::TrialOutcome::kSuccess;
  return {record.trajectory, outcomeColour(record.outcome), failed,
          failed ? std::string(experiment::name(record.cause)) : std::string()};
}

void TopViewOptions::validate() const {
  if (width_px < 16 || width_px > 8192) {
    throw std::invalid_argument("width_px must be in [16, 8192], got " + std::to_string(width_px));
  }
  if (height_px < 16 || height_px > 8192) {
    throw std::invalid_argument("height_px must be in [16, 8192], got " +
                                std::to_string(height_px));
  }
  if (!std::isfinite(footprint_period_s) || footprint_period_s < 0.0) {
    throw std::invalid_argument("footprint_period_s must be finite and >= 0, got " +
                                std::to_string(footprint_period_s));
  }
}

TopViewFraming TopViewFraming::fit(const spec::WorldSpec& world, int width_px, int height_px) {
  const double x_min = std::min({0.0, world.entrance_x_m}) - kMarginM;
  const double x_max = std::max({world.corridor.length_m, world.exit_x_m}) + kMarginM;
  const double half_y = 0.5 * world.corridor.width_m + world.corridor.wall_thickness_m +
                        recessDepth(world) + kMarginM;
  TopViewFraming f;
  f.width_px = width_px;
  f.height_px = height_px;
  f.px_per_m = std::min(width_px / (x_max - x_min), height_px / (2.0 * half_y));
  // Centred: the spare room goes equally to both sides of the fitted axis.
  f.left_m = 0.5 * (x_min + x_max) - 0.5 * width_px / f.px_per_m;
  f.top_m = 0.5 * height_px / f.px_per_m;
  return f;
}

RgbImage renderTopView(GlCanvas& canvas, const Scene& scene,
                       const std::vector<TrajectoryOverlay>& trajectories,
                       const TopViewOptions& options) {
  options.validate();
  const spec::WorldSpec& world = scene.world;
  const TopViewFraming framing = TopViewFraming::fit(world, options.width_px, options.height_px);
  const double s = framing.px_per_m;
  canvas.begin(options.width_px, options.height_px, palette::kBackground);
  // Looking down the world z axis: eye coordinates are world coordinates, heights -1..10 m.
  canvas.setCamera(
      GlCanvas::orthographic(framing.left_m, framing.left_m + options.width_px / s,
                             framing.top_m - options.height_px / s, framing.top_m, -10.0, 1.0),
      Eigen::Matrix4d::Identity());

  // The floor first; the sun patches lie on it and solids standing on it cover them.
  for (const SceneSolid& solid : scene.solids) {
    if (solid.kind == physics::SolidKind::kFloor) {
      canvas.drawBox(solid.pose_world, solid.half_extents_m, palette::kFloor);
    }
  }
  for (const auto& patch : sunlitFloorPatches(world, scene.lighting)) {
    std::vector<Eigen::Vector3d> corners;
    for (const auto& p : patch) corners.emplace_back(p.x(), p.y(), kSunZ);
    canvas.drawPolygon(corners, palette::kSunlit);
  }
  for (const SceneSolid& solid : scene.solids) {
    if (solid.kind == physics::SolidKind::kFloor) continue;
    canvas.drawBox(solid.pose_world, solid.half_extents_m, solidColour(solid.kind));
    // A 15 mm board is under a pixel at corridor scale: outline it so that it always shows.
    if (solid.kind == physics::SolidKind::kSkirting) {
      const Eigen::Vector3d& h = solid.half_extents_m;
      std::vector<Eigen::Vector3d> outline;
      for (const auto& [sx, sy] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1},
                                   std::pair{-1, 1}, std::pair{-1, -1}}) {
        outline.push_back(solid.pose_world * Eigen::Vector3d(sx * h.x(), sy * h.y(), h.z()));
      }
      canvas.drawPolyline(outline, palette::kSkirting, 2.0);
    }
  }
  // Windows are holes through the wall pieces, invisible from above: mark them on the wall top.
  const double half_width = 0.5 * world.corridor.width_m;
  const double wall_top = world.corridor.wall_height_m + 0.01;
  for (const auto& w : world.windows) {
    const double sign = w.side == spec::WallSide::kLeft ? 1.0 : -1.0;
    const double inner = sign * half_width;
    const double outer = sign * (half_width + world.corridor.wall_thickness_m);
    const double x0 = w.center_x_m - 0.5 * w.width_m;
    const double x1 = w.center_x_m + 0.5 * w.width_m;
    canvas.drawPolygon({{x0, inner, wall_top},
                        {x1, inner, wall_top},
                        {x1, outer, wall_top},
                        {x0, outer, wall_top}},
                       palette::kWindow);
  }
  const double line_px = std::max(2.0, 0.04 * s);
  canvas.drawPolyline(
      {{world.entrance_x_m, -half_width, kLineZ}, {world.entrance_x_m, half_width, kLineZ}},
      palette::kEntrance, line_px);
  canvas.drawPolyline({{world.exit_x_m, -half_width, kLineZ}, {world.exit_x_m, half_width, kLineZ}},
                      palette::kExit, line_px);
  if (scene.reference_y_m) {
    // Dashed, so that it reads as a guide and not as a trajectory.
    std::vector<Eigen::Vector3d> dashes;
    for (double x = 0.0; x < world.corridor.length_m; x += 0.5) {
      dashes.emplace_back(x, *scene.reference_y_m, kReferenceZ);
      dashes.emplace_back(std::min(x + 0.3, world.corridor.length_m), *scene.reference_y_m,
                          kReferenceZ);
    }
    canvas.drawSegments(dashes, palette::kReference, std::max(1.5, 0.02 * s));
  }

  std::optional<spec::FootprintSpec> footprint = options.footprint;
  if (!footprint && scene.robot) footprint = scene.robot->spec.footprint;
  const double trajectory_px = std::max(2.0, 0.03 * s);
  // A trial ended by a numerical error may have recorded a non-finite pose: draw the rest.
  const auto finite = finiteSample;
  for (const auto& t : trajectories) {
    std::vector<Eigen::Vector3d> path;
    path.reserve(t.samples.size());
    for (const auto& p : t.samples) {
      if (finite(p)) path.emplace_back(p.x_m, p.y_m, 0.0);
    }
    canvas.drawPolyline(path, t.colour, trajectory_px, true);
    if (footprint && options.footprint_period_s > 0.0 && !t.samples.empty()) {
      double next_s = t.samples.front().t_s;
      for (const auto& p : t.samples) {
        if (!finite(p) || p.t_s + 1e-9 < next_s) continue;
        canvas.drawPolyline(footprintOutline(*footprint, p.x_m, p.y_m, p.yaw_rad, 0.0), t.colour,
                            1.0, true);
        next_s += options.footprint_period_s;
      }
    }
  }
  // Crosses last, so that no later trajectory hides where a trial failed.
  for (const auto& t : trajectories) {
    if (!t.mark_end) continue;
    const auto last = std::find_if(t.samples.rbegin(), t.samples.rend(), finite);
    if (last != t.samples.rend()) drawCross(canvas, last->x_m, last->y_m, 0.12, s);
  }
  if (options.draw_robot && scene.robot) {
    const Eigen::Isometry3d& pose = scene.robot->pose_world_base;
    const double yaw = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
    canvas.drawPolyline(footprintOutline(scene.robot->spec.footprint, pose.translation().x(),
                                         pose.translation().y(), yaw, 0.0),
                        palette::kRobot, std::max(2.0, 0.04 * s), true);
  }
  RgbImage image = canvas.finish();

  // Labels after the read-back: the bitmap font draws straight into the picture. The title and
  // the legend share the top row (the margin above the corridor), wrapping when it is full.
  const int text_scale = options.width_px >= 900 ? 2 : 1;
  const int pad = 6 * text_scale;
  drawCaptions(image, framing, trajectories, text_scale);
  int x = pad;
  int y = pad;
  if (!options.title.empty()) {
    drawLabel(image, x, y, options.title, palette::kText, palette::kTextBackground, text_scale);
    x += textWidth(options.title, text_scale) + 4 * pad;
  }
  for (const auto& [text, colour] : options.legend) {
    const int swatch = kGlyphHeight * text_scale;
    const int entry = swatch + 4 * text_scale + textWidth(text, text_scale);
    if (x > pad && x + entry > options.width_px - pad) {
      x = pad;
      y += (kLineAdvance + 3) * text_scale;
    }
    image.fillRect(x - 2, y - 2, entry + 4, swatch + 4, palette::kTextBackground);
    image.fillRect(x, y, swatch, swatch, colour);
    drawText(image, x + swatch + 4 * text_scale, y, text, palette::kText, text_scale);
    x += entry + 2 * pad;
  }
  // A 1 m scale bar at the bottom left.
  const int bar_y = options.height_px - 8 * text_scale;
  const int bar_x = 8 * text_scale;
  const int bar_len = static_cast<int>(std::lround(s));
  if (bar_len > 4 && bar_len < options.width_px / 2) {
    image.fillRect(bar_x - 3, bar_y - kLineAdvance * text_scale - 4,
                   bar_len + 6 + textWidth(" 1 m", text_scale), kLineAdvance * text_scale + 8,
                   palette::kTextBackground);
    image.fillRect(bar_x, bar_y - 2, bar_len, 3, palette::kText);
    image.fillRect(bar_x, bar_y - 6, 2, 7, palette::kText);
    image.fillRect(bar_x + bar_len - 2, bar_y - 6, 2, 7, palette::kText);
    drawText(image, bar_x + bar_len + 4, bar_y - kGlyphHeight * text_scale, "1 m", palette::kText,
             text_scale);
  }
  return image;
}

}  // namespace corridor::sim::render
