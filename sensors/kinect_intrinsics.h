#pragma once

#include <vector>

#include "nav/depth_frame.h"
#include "sensors/ray_caster.h"

namespace corridor::sensors {

/// The Kinect v1 depth stream formats (all at 30 Hz).
enum class KinectResolution { kVga, kQvga };

/// Native depth intrinsics of a Kinect v1: focal 571.26 px at 640x480 (285.63 px at 320x240,
/// Kinect for Windows SDK), i.e. a 58.5 x 45.6 deg field of view, principal point at the centre.
nav::CameraIntrinsics kinectIntrinsics(KinectResolution resolution);

/// The unnormalised rays (x, y, 1) of a camera's pixels as two tables: x = (u - cx) / fx per
/// column u and y = (v - cy) / fy per row v, in float.
struct CameraRayTables {
  std::vector<float> x;
  std::vector<float> y;
};

/// The ray tables of intrinsics `k`.
CameraRayTables cameraRayTables(const nav::CameraIntrinsics& k);

/// The camera of intrinsics `k` whose rays are `tables` (which must outlive it), at the world's
/// origin: the caller sets its pose.
PinholeCamera pinholeCamera(const nav::CameraIntrinsics& k, const CameraRayTables& tables);

}  // namespace corridor::sensors
