#include "sim/geometry/exact_box.h"

#include <limits>

namespace corridor::sim::geometry {

namespace {

// The parametric interval of a line inside a box, with the axes whose faces bound it.
struct Slab {
  double enter = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  int enter_axis = -1;
  int exit_axis = -1;
  double direction_in_box[3] = {0.0, 0.0, 0.0};
};

// The slab of one box axis: a line at `o` along `d` in that axis' coordinate. Selects rather than
// branches (a branch on these comparisons is a coin toss per pixel).
inline bool clipToSlab(double o, double d, double h, int axis, Slab& slab) {
  slab.direction_in_box[axis] = d;
  if (d == 0.0) return o >= -h && o <= h;
  const double t_low = (-h - o) / d;
  const double t_high = (h - o) / d;
  const double near = t_low < t_high ? t_low : t_high;
  const double far = t_low < t_high ? t_high : t_low;
  const bool later_entry = near > slab.enter;
  const bool earlier_exit = far < slab.exit;
  slab.enter = later_entry ? near : slab.enter;
  slab.enter_axis = later_entry ? axis : slab.enter_axis;
  slab.exit = earlier_exit ? far : slab.exit;
  slab.exit_axis = earlier_exit ? axis : slab.exit_axis;
  return true;
}

// The coordinate along box axis `a` of the vector (x, y, z) given relative to the box: written
// component by component so that no library or vector code changes the order of the operations.
// A box whose axes are the world's skips the rotation, which gives the same bits (1 x + 0 y + 0 z
// is x).
inline double alongAxis(const ExactBox& box, int a, double x, double y, double z) {
  if (box.axis_aligned) return a == 0 ? x : (a == 1 ? y : z);
  return box.axes(0, a) * x + box.axes(1, a) * y + box.axes(2, a) * z;
}

// The line's interval inside the box; false when it misses.
bool lineInBox(const ExactBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
               Slab& slab) {
  const Eigen::Vector3d local = originInBox(box, origin);
  bool inside = true;
  for (int a = 0; a < 3 && inside; ++a) {
    const double d = alongAxis(box, a, direction.x(), direction.y(), direction.z());
    inside = clipToSlab(local[a], d, box.half_extents[a], a, slab);
  }
  return inside && slab.enter <= slab.exit;
}

// The normal of the face of `axis` that a ray with that axis' direction component meets first.
Eigen::Vector3d faceNormalTowards(const ExactBox& box, int axis, double direction_in_box) {
  const double sign = direction_in_box > 0.0 ? -1.0 : 1.0;
  return sign * box.axes.col(axis);
}

}  // namespace

ExactBox makeExactBox(const Eigen::Matrix3d& axes, const Eigen::Vector3d& center,
                      const Eigen::Vector3d& half_extents, int body_id) {
  return {axes, center, half_extents, body_id, axes == Eigen::Matrix3d::Identity()};
}

bool rayMeetsBox(const ExactBox& box, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, ExactBoxHit& hit) {
  Slab slab;
  if (!lineInBox(box, origin, direction, slab)) return false;
  int axis = -1;
  if (slab.enter > 0.0) {
    hit.distance = slab.enter;
    axis = slab.enter_axis;
  } else if (slab.exit > 0.0) {
    hit.distance = slab.exit;
    axis = slab.exit_axis;
  }
  if (axis < 0) return false;  // behind the origin, or a direction parallel to every face
  hit.normal = faceNormalTowards(box, axis, slab.direction_in_box[axis]);
  return true;
}

Eigen::Vector3d originInBox(const ExactBox& box, const Eigen::Vector3d& origin) {
  const double rx = origin.x() - box.center.x();
  const double ry = origin.y() - box.center.y();
  const double rz = origin.z() - box.center.z();
  return {alongAxis(box, 0, rx, ry, rz), alongAxis(box, 1, rx, ry, rz),
          alongAxis(box, 2, rx, ry, rz)};
}

namespace {

// clipToSlab's nearer end: the low face's when the ray runs up the axis.
inline double entryDistance(double o, double d, double h) {
  return d > 0.0 ? (-h - o) / d : (h - o) / d;
}

}  // namespace

ExactBoxHit entryThroughFace(const ExactBox& box, const Eigen::Vector3d& origin_in_box,
                             const Eigen::Vector3d& direction, int axis) {
  const double d = alongAxis(box, axis, direction.x(), direction.y(), direction.z());
  ExactBoxHit hit;
  hit.distance = entryDistance(origin_in_box[axis], d, box.half_extents[axis]);
  hit.normal = faceNormalTowards(box, axis, d);
  return hit;
}

BoxFaceEntry boxFaceEntry(const ExactBox& box, const Eigen::Vector3d& origin_in_box, int axis) {
  BoxFaceEntry face;
  face.axis_direction = box.axes.col(axis);
  face.half_extent = box.half_extents[axis];
  face.origin_along_axis = origin_in_box[axis];
  face.axis = axis;
  face.axis_aligned = box.axis_aligned;
  const Eigen::Vector3d down = faceNormalTowards(box, axis, -1.0);
  const Eigen::Vector3d up = faceNormalTowards(box, axis, 1.0);
  for (int k = 0; k < 3; ++k) {
    face.normal_running_down[k] = static_cast<float>(down[k]);
    face.normal_running_up[k] = static_cast<float>(up[k]);
  }
  return face;
}

void entriesThroughFaces(const BoxFaceEntry* faces, const std::int32_t* face_of_ray,
                         const float* direction_x, const float* direction_y,
                         const float* direction_z, std::size_t count, float* distance,
                         float* normal_x, float* normal_y, float* normal_z) {
  for (std::size_t k = 0; k < count; ++k) {
    if (face_of_ray[k] < 0) continue;
    const BoxFaceEntry& face = faces[face_of_ray[k]];
    const double x = direction_x[k], y = direction_y[k], z = direction_z[k];
    // alongAxis, from the face's column of axes.
    const double d = face.axis_aligned ? (face.axis == 0 ? x : (face.axis == 1 ? y : z))
                                       : face.axis_direction.x() * x + face.axis_direction.y() * y +
                                             face.axis_direction.z() * z;
    distance[k] = static_cast<float>(entryDistance(face.origin_along_axis, d, face.half_extent));
    const float* normal = d > 0.0 ? face.normal_running_up : face.normal_running_down;
    normal_x[k] = normal[0];
    normal_y[k] = normal[1];
    normal_z[k] = normal[2];
  }
}

bool segmentCrossesBox(const ExactBox& box, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& direction, double end_fraction) {
  Slab slab;
  if (!lineInBox(box, from, direction, slab)) return false;
  const auto within = [end_fraction](double t) { return t >= 0.0 && t <= end_fraction; };
  return within(slab.enter) || within(slab.exit);
}

}  // namespace corridor::sim::geometry
