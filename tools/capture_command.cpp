#include "tools/capture_command.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "sensors/kinect.h"
#include "sim/casting/bullet_ray_caster.h"
#include "sim/casting/embree_ray_caster.h"
#include "sim/casting/kinect_environment.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/io/depth_export.h"
#include "sim/physics/world.h"
#include "sim/spec/robot_spec.h"
#include "sim/spec/spec_error.h"
#include "tools/output_folder.h"

namespace corridor::tools {

int runCapture(const CaptureOptions& options, std::ostream& out, std::ostream& errors) {
  sim::spec::WorldSpec world_spec;
  sim::spec::RobotSpec robot_spec;
  sensors::Lighting lighting;
  try {
    world_spec = sim::spec::loadWorldSpec(options.world_file);
    robot_spec = sim::spec::loadRobotSpec(options.robot_file);
    if (!options.lighting_file.empty()) lighting = sim::spec::loadLighting(options.lighting_file);
  } catch (const sim::spec::SpecError& e) {
    errors << e.what() << '\n';
    return 2;
  }
  if (!makeResultFolder(options.out_dir, options.overwrite, errors)) return 2;

  sim::physics::World world(world_spec);
  std::unique_ptr<sensors::RayCaster> caster;
  if (options.caster == "bullet") {
    caster = std::make_unique<sim::casting::BulletRayCaster>(world);
  } else {
    caster = std::make_unique<sim::casting::EmbreeRayCaster>(world);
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
  sim::io::writeDepthPng(frame, (dir / "depth.png").string());
  sim::io::writeDepthPreviewPng(frame, (dir / "preview.png").string(), params.min_depth_m,
                                params.max_depth_m);
  sim::io::writeCloudPcd(frame, (dir / "cloud.pcd").string());
  const sensors::KinectFrameStats& s = kinect.lastStats();
  std::ostringstream stats;
  stats << "pixels " << s.pixels << "\nvalid " << s.valid << "\nno_surface " << s.no_surface
        << "\nprojector_shadow " << s.projector_shadow << "\ndropped " << s.dropped
        << "\nout_of_range " << s.out_of_range << "\nsunlit " << s.sunlit << "\ndropout_fraction "
        << s.dropoutFraction() << '\n';
  sim::experiment::writeFileAtomically((dir / "stats.txt").string(), stats.str());
  out << "captured " << frame.intrinsics.width << "x" << frame.intrinsics.height << " in "
      << world_spec.name << ": " << s.valid << " valid pixels ("
      << 100.0 * (1.0 - s.dropoutFraction()) << " %), " << s.sunlit
      << " sunlit; wrote depth.png, preview.png, cloud.pcd, stats.txt in " << options.out_dir
      << '\n';
  return 0;
}

}  // namespace corridor::tools
