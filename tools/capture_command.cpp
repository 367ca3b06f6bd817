#include "tools/capture_command.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "sensors/kinect.h"
#include "sim/casting/bullet_ray_caster.h"
#include "sim/casting/embree_ray_caster.h"
#include "sim/casting/kinect_environment.h"
#include "sim/casting/raster_ray_caster.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/io/atomic_file.h"
#include "sim/io/depth_export.h"
#include "sim/physics/world.h"
#include "sim/spec/robot_spec.h"
#include "sim/spec/spec_error.h"
#include "tools/cli_flags.h"
#include "tools/frame_stats_text.h"
#include "tools/io_failure.h"
#include "tools/output_folder.h"

namespace corridor::tools {

int runCapture(const CaptureOptions& options, std::ostream& out, std::ostream& errors) {
  sim::spec::WorldSpec world_spec;
  sim::spec::RobotSpec robot_spec;
  sensors::Lighting lighting;
  try {
    world_spec = sim::spec::loadWorldSpec(options.world_file);
    robot_spec = sim::spec::loadRobotSpec(options.robot_file);
    if (!options.lighting_file.empty()) {
      lighting = sim::spec::loadLighting(options.lighting_file, world_spec);
    }
  } catch (const sim::spec::SpecError& e) {
    errors << e.what() << '\n';
    return 2;
  }
  const int made = prepareResultFolder(options.out_dir, options.overwrite, errors);
  if (made != 0) return made;

  sim::physics::World world(world_spec);
  std::unique_ptr<sensors::RayCaster> caster;
  if (options.caster == "bullet") {
    caster = std::make_unique<sim::casting::BulletRayCaster>(world);
  } else if (options.caster == "embree") {
    caster = std::make_unique<sim::casting::EmbreeRayCaster>(world);
  } else {
    caster = std::make_unique<sim::casting::RasterRayCaster>(world);
  }
  sensors::KinectParams params;
  params.resolution = options.resolution == "qvga" ? sensors::KinectResolution::kQvga
                                                   : sensors::KinectResolution::kVga;
  if (!options.faults) params.faults = {false, false, false, false, false, false, false, false};
  sensors::Kinect kinect(params, robot_spec.kinect, options.seed);
  kinect.setEnvironment(sim::casting::makeKinectEnvironment(world, lighting));
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.translation() = Eigen::Vector3d(options.x_m, options.y_m, 0.0);
  T_world_base.linear() = Eigen::AngleAxisd(options.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  nav::DepthFrame frame;
  kinect.capture(*caster, T_world_base, 0, 0.0, frame);

  const std::filesystem::path dir(options.out_dir);
  const sensors::KinectFrameStats& s = kinect.lastStats();
  try {
    sim::io::writeDepthPng(frame, (dir / "depth.png").string());
    sim::io::writeDepthPreviewPng(frame, (dir / "preview.png").string(), params.min_depth_m,
                                  params.max_depth_m);
    sim::io::writeCloudPcd(frame, (dir / "cloud.pcd").string());
    sim::io::writeFileAtomically((dir / "stats.txt").string(), frameStatsText(s));
  } catch (const sim::io::IoError& e) {
    return reportIoError("capture", e, errors);
  }
  out << "captured " << frame.intrinsics.width << "x" << frame.intrinsics.height << " in "
      << world_spec.name << ": " << s.valid << " valid pixels ("
      << 100.0 * (1.0 - s.dropoutFraction()) << " %), " << s.sunlit << " sunlit (" << s.sunlit_kept
      << " kept depth), " << s.saturated << " saturated, " << s.low_contrast << " low contrast, "
      << s.indirect_lit
      << " lit by the bounce; wrote depth.png, preview.png, cloud.pcd, stats.txt in "
      << options.out_dir << '\n';
  return 0;
}

Subcommand addCaptureCommand(CLI::App& app) {
  struct Flags {
    CaptureOptions options;
    double yaw_deg = 0.0;
    bool no_faults = false;
  };
  auto flags = std::make_shared<Flags>();
  CaptureOptions& o = flags->options;
  auto* command = app.add_subcommand(
      "capture",
      "Take one simulated Kinect frame from a pose; write depth.png, preview.png, cloud.pcd");
  command->add_option("world", o.world_file, "world YAML")->required();
  command->add_option("robot", o.robot_file, "robot YAML (its Kinect mount)")->required();
  command->add_option("--lighting", o.lighting_file,
                      "lighting preset YAML (scenarios/lighting/*.yaml; default: ambient only)");
  command->add_option("--x", o.x_m, "robot x, m")->capture_default_str()->check(finiteNumber());
  command->add_option("--y", o.y_m, "robot y, m")->capture_default_str()->check(finiteNumber());
  command->add_option("--yaw-deg", flags->yaw_deg, "robot heading, deg")
      ->capture_default_str()
      ->check(finiteNumber());
  command->add_option("--resolution", o.resolution, "vga or qvga")
      ->check(CLI::IsMember({"vga", "qvga"}))
      ->capture_default_str();
  command
      ->add_option("--caster", o.caster,
                   "raster (default; segments by Embree), embree or bullet (references)")
      ->check(CLI::IsMember({"raster", "embree", "bullet"}))
      ->capture_default_str();
  command->add_flag("--no-faults", flags->no_faults, "ideal depth: every Kinect fault off");
  command->add_option("--seed", o.seed, "noise seed")->capture_default_str()->check(wholeSeed());
  command->add_option("--out", o.out_dir, "output folder")->required();
  addOverwriteFlag(*command, o.overwrite);
  return {command, [flags] {
            flags->options.yaw_rad = flags->yaw_deg * std::numbers::pi / 180.0;
            flags->options.faults = !flags->no_faults;
            return runCapture(flags->options, std::cout, std::cerr);
          }};
}

}  // namespace corridor::tools
