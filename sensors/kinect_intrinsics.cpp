#include "sensors/kinect_intrinsics.h"

namespace corridor::sensors {

nav::CameraIntrinsics kinectIntrinsics(KinectResolution resolution) {
  constexpr double kVgaFocalPx = 571.26;
  const int scale = resolution == KinectResolution::kVga ? 1 : 2;
  nav::CameraIntrinsics k;
  k.width = 640 / scale;
  k.height = 480 / scale;
  k.fx_px = kVgaFocalPx / scale;
  k.fy_px = kVgaFocalPx / scale;
  k.cx_px = 0.5 * (k.width - 1);
  k.cy_px = 0.5 * (k.height - 1);
  return k;
}

CameraRayTables cameraRayTables(const nav::CameraIntrinsics& k) {
  CameraRayTables tables;
  tables.x.resize(static_cast<std::size_t>(k.width));
  tables.y.resize(static_cast<std::size_t>(k.height));
  for (int u = 0; u < k.width; ++u) tables.x[u] = static_cast<float>((u - k.cx_px) / k.fx_px);
  for (int v = 0; v < k.height; ++v) tables.y[v] = static_cast<float>((v - k.cy_px) / k.fy_px);
  return tables;
}

PinholeCamera pinholeCamera(const nav::CameraIntrinsics& k, const CameraRayTables& tables) {
  PinholeCamera camera;
  camera.ray_x = tables.x.data();
  camera.ray_y = tables.y.data();
  camera.intrinsics = k;
  return camera;
}

}  // namespace corridor::sensors
