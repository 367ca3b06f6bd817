// Speed of one simulated Kinect frame with every fault on, in the paper's corridor in daylight.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sensors/kinect.h"
#include "sensors/kinect_intrinsics.h"
#include "sim/casting/bullet_ray_caster.h"
#include "sim/casting/embree_ray_caster.h"
#include "sim/casting/kinect_environment.h"
#include "sim/casting/raster_ray_caster.h"
#include "sim/physics/world.h"
#include "sim/spec/robot_spec.h"

namespace {

const std::string kSourceDir = CORRIDOR_SOURCE_DIR;

enum class Caster { kRaster, kEmbree, kBullet };

std::unique_ptr<corridor::sensors::RayCaster> makeCaster(
    Caster which, const corridor::sim::physics::World& world) {
  using namespace corridor::sim::casting;
  switch (which) {
    case Caster::kRaster:
      return std::make_unique<RasterRayCaster>(world);
    case Caster::kEmbree:
      return std::make_unique<EmbreeRayCaster>(world);
    case Caster::kBullet:
      break;
  }
  return std::make_unique<BulletRayCaster>(world);
}

// The robot's pose in the benchmarks: in the paper's corridor, looking down it.
Eigen::Isometry3d benchPose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(3.5, -0.6, 0.0);
  return pose;
}

void BM_KinectFrame(benchmark::State& state, Caster which,
                    corridor::sensors::KinectResolution resolution, int threads, bool faults,
                    const char* lighting = "daylight") {
  using namespace corridor;
  sim::physics::World world(sim::spec::loadWorldSpec(kSourceDir + "/worlds/paper_corridor.yaml"));
  const auto robot = sim::spec::loadRobotSpec(kSourceDir + "/worlds/robots/pioneer2at.yaml");
  const std::unique_ptr<sensors::RayCaster> caster = makeCaster(which, world);
  sensors::KinectParams params;
  params.resolution = resolution;
  params.threads = threads;
  if (!faults)
    params.faults = sensors::KinectFaults{false, false, false, false, false, false, false, false};
  sensors::Kinect kinect(params, robot.kinect, 1);
  kinect.setEnvironment(sim::casting::makeKinectEnvironment(
      world, sim::spec::loadLighting(kSourceDir + "/scenarios/lighting/" + lighting + ".yaml",
                                     world.spec())));
  const Eigen::Isometry3d pose = benchPose();
  nav::DepthFrame frame;
  std::uint64_t index = 0;
  for (auto _ : state) {
    kinect.capture(*caster, pose, index++, 0.0, frame);
    benchmark::DoNotOptimize(frame.depth_m.data());
  }
  state.counters["valid_fraction"] = 1.0 - kinect.lastStats().dropoutFraction();
  state.counters["sunlit_fraction"] = static_cast<double>(kinect.lastStats().sunlit) /
                                      static_cast<double>(kinect.lastStats().pixels);
}

// Primary visibility alone: the camera's rows cast as the Kinect casts them (strips of 8 rows,
// the camera prepared once per frame), the world rays made beforehand.
void BM_PrimaryVisibility(benchmark::State& state, Caster which,
                          corridor::sensors::KinectResolution resolution) {
  using namespace corridor;
  sim::physics::World world(sim::spec::loadWorldSpec(kSourceDir + "/worlds/paper_corridor.yaml"));
  const auto robot = sim::spec::loadRobotSpec(kSourceDir + "/worlds/robots/pioneer2at.yaml");
  const std::unique_ptr<sensors::RayCaster> caster = makeCaster(which, world);
  const nav::CameraIntrinsics k = sensors::kinectIntrinsics(resolution);
  const sensors::CameraRayTables tables = sensors::cameraRayTables(k);
  const Eigen::Isometry3d T_world_camera = benchPose() * robot.kinect.T_base_camera();
  sensors::PinholeCamera camera = sensors::pinholeCamera(k, tables);
  camera.origin = T_world_camera.translation().cast<float>();
  camera.world_from_camera = T_world_camera.linear().cast<float>();
  constexpr int kStripRows = 8;
  std::vector<sensors::RayDirections> strips;
  for (int first = 0; first < k.height; first += kStripRows) {
    sensors::RayDirections rays;
    rays.resize(static_cast<std::size_t>(std::min(kStripRows, k.height - first)) * k.width);
    std::size_t i = 0;
    for (int v = first; v < first + kStripRows && v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u, ++i) {
        const Eigen::Vector3f d =
            camera.world_from_camera * Eigen::Vector3f(tables.x[u], tables.y[v], 1.0f).normalized();
        rays.x[i] = d.x();
        rays.y[i] = d.y();
        rays.z[i] = d.z();
      }
    }
    strips.push_back(std::move(rays));
  }
  sensors::HitImage hits;
  hits.resize(static_cast<std::size_t>(kStripRows) * k.width);
  caster->sync();
  for (auto _ : state) {
    caster->prepareCamera(camera);
    for (std::size_t s = 0; s < strips.size(); ++s) {
      const int first = static_cast<int>(s) * kStripRows;
      hits.resize(strips[s].size());
      caster->castCameraRows(camera, first, std::min(first + kStripRows, k.height), strips[s],
                             hits);
    }
    benchmark::DoNotOptimize(hits.distance_m.data());
  }
}

using corridor::sensors::KinectResolution;
BENCHMARK_CAPTURE(BM_KinectFrame, raster / vga, Caster::kRaster, KinectResolution::kVga, 1, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinectFrame, raster / qvga, Caster::kRaster, KinectResolution::kQvga, 1, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinectFrame, raster / vga_mt, Caster::kRaster, KinectResolution::kVga, 2, true)
    ->Unit(benchmark::kMillisecond);
// Every fault switched off. The pixel passes still run (a switched-off fault is a neutral value,
// not a branch), so this shows that a frame costs the same whichever faults are on.
BENCHMARK_CAPTURE(BM_KinectFrame, raster / vga_faults_off, Caster::kRaster, KinectResolution::kVga,
                  1, false)
    ->Unit(benchmark::kMillisecond);
// Noon sun through the windows onto the floor in view: every surface point facing the sun gets a
// visibility ray towards it (through Embree).
BENCHMARK_CAPTURE(BM_KinectFrame, raster / vga_direct_sun, Caster::kRaster, KinectResolution::kVga,
                  1, true, "direct_sunlight")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinectFrame, embree / vga, Caster::kEmbree, KinectResolution::kVga, 1, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinectFrame, embree / qvga, Caster::kEmbree, KinectResolution::kQvga, 1, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinectFrame, bullet / vga, Caster::kBullet, KinectResolution::kVga, 1, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinectFrame, bullet / qvga, Caster::kBullet, KinectResolution::kQvga, 1, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PrimaryVisibility, raster / vga, Caster::kRaster, KinectResolution::kVga)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PrimaryVisibility, raster / qvga, Caster::kRaster, KinectResolution::kQvga)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PrimaryVisibility, embree / vga, Caster::kEmbree, KinectResolution::kVga)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PrimaryVisibility, embree / qvga, Caster::kEmbree, KinectResolution::kQvga)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PrimaryVisibility, bullet / vga, Caster::kBullet, KinectResolution::kVga)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PrimaryVisibility, bullet / qvga, Caster::kBullet, KinectResolution::kQvga)
    ->Unit(benchmark::kMillisecond);

}  // namespace
