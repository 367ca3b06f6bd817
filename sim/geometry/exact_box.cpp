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

// The line's interval inside the box; false when it misses. Written component by component so
// that no library or vector code changes the order of the operations. A box whose axes are the
// world's skips the rotation, which gives the same bits (1 x + 0 y + 0 z is x).
bool lineInBox(const ExactBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
               Slab& slab) {
  const double rx = origin.x() - box.center.x();
  const double ry = origin.y() - box.center.y();
  const double rz = origin.z() - box.center.z();
  bool inside = true;
  if (box.axis_aligned) {
    inside = clipToSlab(rx, direction.x(), box.half_extents.x(), 0, slab) &&
             clipToSlab(ry, direction.y(), box.half_extents.y(), 1, slab) &&
             clipToSlab(rz, direction.z(), box.half_extents.z(), 2, slab);
  } else {
    for (int a = 0; a < 3 && inside; ++a) {
      const double o = box.axes(0, a) * rx + box.axes(1, a) * ry + box.axes(2, a) * rz;
      const double d = box.axes(0, a) * direction.x() + box.axes(1, a) * direction.y() +
                       box.axes(2, a) * direction.z();
      inside = clipToSlab(o, d, box.half_extents[a], a, slab);
    }
  }
  return inside && slab.enter <= slab.exit;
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
  const double sign = slab.direction_in_box[axis] > 0.0 ? -1.0 : 1.0;
  hit.normal = sign * box.axes.col(axis);
  return true;
}

bool segmentCrossesBox(const ExactBox& box, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& direction, double end_fraction) {
  Slab slab;
  if (!lineInBox(box, from, direction, slab)) return false;
  const auto within = [end_fraction](double t) { return t >= 0.0 && t <= end_fraction; };
  return within(slab.enter) || within(slab.exit);
}

}  // namespace corridor::sim::geometry
