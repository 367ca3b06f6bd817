#include "sim/casting/raster_faces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace corridor::sim::casting {

namespace {

constexpr double kBoundsClipM = 1e-3;  // the near plane of the faces' pixel bounds only
// A face whose plane passes nearer the camera than this is seen edge-on: never trusted.
constexpr double kEdgeOnM = 1e-9;

using Corners = std::array<Eigen::Vector3d, 4>;

// The face's corners in the optical frame, in order around it.
Corners opticalCorners(const geometry::ExactBox& box, int axis, double sign,
                       const Eigen::Matrix3d& camera_from_world, const Eigen::Vector3d& origin) {
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  const Eigen::Vector3d centre = box.center + sign * box.half_extents[axis] * box.axes.col(axis);
  const Eigen::Vector3d e1 = box.half_extents[a1] * box.axes.col(a1);
  const Eigen::Vector3d e2 = box.half_extents[a2] * box.axes.col(a2);
  const Eigen::Vector3d world[4] = {centre + e1 + e2, centre - e1 + e2, centre - e1 - e2,
                                    centre + e1 - e2};
  Corners out;
  for (int k = 0; k < 4; ++k) out[k] = camera_from_world * (world[k] - origin);
  return out;
}

// The unit planes through the camera and each edge, facing the face's inside.
void setEdges(const Corners& p, RasterFace& face) {
  const Eigen::Vector3d inside = p[0] + p[1] + p[2] + p[3];
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3d n = p[k].cross(p[(k + 1) % 4]);
    if (n.dot(inside) < 0.0) n = -n;
    n /= n.norm();
    face.a[k] = static_cast<float>(n.x());
    face.b[k] = static_cast<float>(n.y());
    face.c[k] = static_cast<float>(n.z());
  }
}

// 1/z over the face's plane, n . P = d in the optical frame.
void setDepthPlane(const Eigen::Vector3d& normal, const Eigen::Vector3d& corner, RasterFace& face) {
  const double d = normal.dot(corner);
  const double p = normal.x() / d, q = normal.y() / d, s = normal.z() / d;
  face.p = static_cast<float>(p);
  face.q = static_cast<float>(q);
  face.s = static_cast<float>(s);
  const bool edge_on = !(std::abs(d) > kEdgeOnM);
  face.depth_band =
      edge_on ? std::numeric_limits<float>::infinity()
              : static_cast<float>(kDepthBandFraction * (std::abs(p) + std::abs(q) + std::abs(s)));
  if (edge_on) face.p = face.q = face.s = 0.0f;
}

// The columns and rows the face may cover, from its part at least kBoundsClipM in front, a pixel
// wider on every side; false when that part is empty or off the image.
bool setPixelBounds(const Corners& p, const sensors::PinholeCamera& camera, RasterFace& face) {
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
  double v_min = u_min, v_max = u_max;
  auto extend = [&](const Eigen::Vector3d& q) {
    const double u = camera.intrinsics.fx_px * q.x() / q.z() + camera.intrinsics.cx_px;
    const double v = camera.intrinsics.fy_px * q.y() / q.z() + camera.intrinsics.cy_px;
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
  };
  for (int k = 0; k < 4; ++k) {  // Sutherland-Hodgman against z = kBoundsClipM
    const Eigen::Vector3d& from = p[k];
    const Eigen::Vector3d& to = p[(k + 1) % 4];
    if (from.z() >= kBoundsClipM) extend(from);
    if ((from.z() >= kBoundsClipM) != (to.z() >= kBoundsClipM)) {
      const double t = (kBoundsClipM - from.z()) / (to.z() - from.z());
      extend(from + t * (to - from));
    }
  }
  if (!(u_min <= u_max)) return false;
  auto clampTo = [](double x, int last) {
    return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(last) + 1.0));
  };
  face.col_first = std::max(clampTo(std::floor(u_min) - 1.0, camera.intrinsics.width - 1), 0);
  face.col_last = std::min(clampTo(std::ceil(u_max) + 1.0, camera.intrinsics.width - 1),
                           camera.intrinsics.width - 1);
  face.row_first = std::max(clampTo(std::floor(v_min) - 1.0, camera.intrinsics.height - 1), 0);
  face.row_last = std::min(clampTo(std::ceil(v_max) + 1.0, camera.intrinsics.height - 1),
                           camera.intrinsics.height - 1);
  return face.col_first <= face.col_last && face.row_first <= face.row_last && u_max >= -1.0 &&
         u_min <= camera.intrinsics.width && v_max >= -1.0 && v_min <= camera.intrinsics.height;
}

}  // namespace

void cameraFaces(const std::vector<geometry::ExactBox>& boxes, const sensors::PinholeCamera& camera,
                 std::vector<RasterFace>& faces) {
  const Eigen::Matrix3d camera_from_world = camera.world_from_camera.cast<double>().transpose();
  const Eigen::Vector3d origin = camera.origin.cast<double>();
  faces.clear();
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const geometry::ExactBox& box = boxes[b];
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {-1.0, 1.0}) {
        const Eigen::Vector3d normal = sign * box.axes.col(axis);
        const Eigen::Vector3d centre =
            box.center + sign * box.half_extents[axis] * box.axes.col(axis);
        if (!(normal.dot(origin - centre) > 0.0)) continue;  // a back face, or edge-on
        const Corners corners = opticalCorners(box, axis, sign, camera_from_world, origin);
        RasterFace face{};
        if (!setPixelBounds(corners, camera, face)) continue;
        setEdges(corners, face);
        setDepthPlane(camera_from_world * normal, corners[0], face);
        face.box = static_cast<int>(b);
        face.axis = axis;
        faces.push_back(face);
      }
    }
  }
}

double distanceToBox(const geometry::ExactBox& box, const Eigen::Vector3d& point) {
  const Eigen::Vector3d local = geometry::originInBox(box, point);
  Eigen::Vector3d outside;
  for (int a = 0; a < 3; ++a) outside[a] = std::max(std::abs(local[a]) - box.half_extents[a], 0.0);
  return outside.norm();
}

}  // namespace corridor::sim::casting
