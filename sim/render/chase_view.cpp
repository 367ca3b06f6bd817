#include "sim/render/chase_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/render/palette.h"
#include "sim/render/text.h"

namespace corridor::sim::render {

namespace {

constexpr Rgb kSky{150, 180, 210};  // seen through the windows
constexpr Rgb kGrid{176, 170, 156};

void requireRange(const char* field, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    throw std::invalid_argument(std::string(field) + " must be in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got " + std::to_string(value));
  }
}

}  // namespace

void ChaseViewOptions::validate() const {
  requireRange("width_px", width_px, 16, 8192);
  requireRange("height_px", height_px, 16, 8192);
  requireRange("behind_m", behind_m, 0.0, 50.0);
  requireRange("above_m", above_m, 0.05, 50.0);
  requireRange("look_ahead_m", look_ahead_m, 0.0, 50.0);
  requireRange("fov_y_rad", fov_y_rad, 0.1, 2.5);
}

RgbImage renderChaseView(GlCanvas& canvas, const Scene& scene,
                         const std::vector<experiment::TrajectorySample>& trail,
                         const ChaseViewOptions& options) {
  options.validate();
  if (!scene.robot) throw std::invalid_argument("renderChaseView: the scene has no robot");
  const Eigen::Isometry3d& base = scene.robot->pose_world_base;
  const double yaw = std::atan2(base.linear()(1, 0), base.linear()(0, 0));
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d robot(base.translation().x(), base.translation().y(), 0.0);
  Eigen::Vector3d eye = robot - options.behind_m * heading + Eigen::Vector3d(0, 0, options.above_m);
  // Kept between the walls: a robot turned towards a wall would otherwise have the camera behind
  // the other one, looking at the back of its faces.
  const double inside_m = 0.5 * scene.world.corridor.width_m - 0.15;
  eye.y() = std::clamp(eye.y(), -inside_m, inside_m);
  const Eigen::Vector3d target = robot + options.look_ahead_m * heading;

  canvas.begin(options.width_px, options.height_px, kSky);
  canvas.setCamera(
      GlCanvas::perspective(options.fov_y_rad,
                            static_cast<double>(options.width_px) / options.height_px, 0.05, 60.0),
      GlCanvas::lookAt(eye, target, Eigen::Vector3d::UnitZ()));

  for (const SceneSolid& solid : scene.solids) {
    canvas.drawBox(solid.pose_world, solid.half_extents_m, solidColour(solid.kind),
                   solid.kind == physics::SolidKind::kFloor ? Shading::kFlat : Shading::kFaceLit);
  }
  // A metre grid on the floor gives distance to the eye.
  const spec::WorldSpec& world = scene.world;
  const double half_width = 0.5 * world.corridor.width_m;
  std::vector<Eigen::Vector3d> grid;
  for (double x = 0.0; x <= world.corridor.length_m + 1e-9; x += 1.0) {
    grid.emplace_back(x, -half_width, 0.0005);
    grid.emplace_back(x, half_width, 0.0005);
  }
  for (double y = -std::floor(half_width); y <= half_width; y += 1.0) {
    grid.emplace_back(0.0, y, 0.0005);
    grid.emplace_back(world.corridor.length_m, y, 0.0005);
  }
  canvas.drawSegments(grid, kGrid, 1.0);
  for (const auto& patch : sunlitFloorPatches(world, scene.lighting)) {
    std::vector<Eigen::Vector3d> corners;
    for (const auto& p : patch) corners.emplace_back(p.x(), p.y(), 0.001);
    canvas.drawPolygon(corners, palette::kSunlit);
  }
  if (scene.reference_y_m) {
    canvas.drawPolyline({{0.0, *scene.reference_y_m, 0.002},
                         {world.corridor.length_m, *scene.reference_y_m, 0.002}},
                        palette::kReference, 2.0);
  }
  std::vector<Eigen::Vector3d> path;
  for (const auto& p : trail) path.emplace_back(p.x_m, p.y_m, 0.003);
  canvas.drawPolyline(path, palette::kSuccess, 3.0);

  // The robot: its chassis above the ground clearance, and the drive wheels at the track.
  const spec::RobotSpec& spec = scene.robot->spec;
  const spec::ChassisSpec& chassis = spec.chassis;
  const Eigen::Isometry3d chassis_pose =
      base * Eigen::Translation3d(chassis.center_forward_m, 0.0,
                                  chassis.ground_clearance_m + 0.5 * chassis.height_m);
  canvas.drawBox(chassis_pose,
                 {0.5 * chassis.length_m, 0.5 * chassis.width_m, 0.5 * chassis.height_m},
                 palette::kRobot, Shading::kFaceLit);
  const double r = 0.5 * spec.wheels.diameter_m;
  for (const double side : {-1.0, 1.0}) {
    const Eigen::Isometry3d wheel =
        base * Eigen::Translation3d(0.0, side * 0.5 * spec.wheels.track_m, r);
    canvas.drawBox(wheel, {r, 0.5 * spec.wheels.width_m, r}, palette::kWheel, Shading::kFaceLit);
  }
  // The Kinect on its mount, a dark bar across the robot.
  const Eigen::Isometry3d kinect =
      base *
      Eigen::Translation3d(spec.kinect.forward_m, spec.kinect.lateral_m, spec.kinect.height_m);
  canvas.drawBox(kinect, {0.03, 0.14, 0.025}, palette::kWheel, Shading::kFaceLit);

  RgbImage image = canvas.finish();
  if (!options.title.empty()) {
    const int scale = options.width_px >= 720 ? 2 : 1;
    drawLabel(image, 6 * scale, 6 * scale, options.title, palette::kText, palette::kTextBackground,
              scale);
  }
  return image;
}

}  // namespace corridor::sim::render
