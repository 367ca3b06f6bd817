#include "sim/exact_box.h"

#include <limits>

namespace corridor::sim {

namespace {

// The parametric interval of a line inside a box, with the axes whose faces bound it.
struct Slab {
  double enter = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  int enter_axis = -1;
  int exit_axis = -1;
  double direction_in_box[3] = {0.0, 0.0, 0.0};
};

// The line's interval inside the box; false when it misses. Written component by component so
// that no library or vector code changes the order of the operations.
bool lineInBox(const ExactBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
               Slab& slab) {
  const double rx = origin.x() - box.center.x();
  const double ry = origin.y() - box.center.y();
  const double rz = origin.z() - box.center.z();
  for (int a = 0; a < 3; ++a) {
    const double o = box.axes(0, a) * rx + box.axes(1, a) * ry + box.axes(2, a) * rz;
    const double d = box.axes(0, a) * direction.x() + box.axes(1, a) * direction.y() +
                     box.axes(2, a) * direction.z();
    slab.direction_in_box[a] = d;
    const double h = box.half_extents[a];
    if (d == 0.0) {
      if (o < -h || o > h) return false;
      continue;
    }
    const double t_low = (-h - o) / d;
    const double t_high = (h - o) / d;
    const double near = t_low < t_high ? t_low : t_high;
    const double far = t_low < t_high ? t_high : t_low;
    if (near > slab.enter) {
      slab.enter = near;
      slab.enter_axis = a;
    }
    if (far < slab.exit) {
      slab.exit = far;
      slab.exit_axis = a;
    }
  }
  return slab.enter <= slab.exit;
}

}  // namespace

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

}  // namespace corridor::sim
