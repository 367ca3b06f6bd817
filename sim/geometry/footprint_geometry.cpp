#include "sim/geometry/footprint_geometry.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace corridor::sim::geometry {

namespace {

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Whether some edge normal of `a` separates the two corner sets (both convex, in order).
template <class A, class B>
bool separatedAlongEdges(const A& a, const B& b) {
  const std::size_t n = a.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d edge = a[(i + 1) % n] - a[i];
    const Eigen::Vector2d normal(edge.y(), -edge.x());
    double min_a = std::numeric_limits<double>::infinity(), max_a = -min_a;
    double min_b = min_a, max_b = -min_a;
    for (const auto& p : a) {
      min_a = std::min(min_a, p.dot(normal));
      max_a = std::max(max_a, p.dot(normal));
    }
    for (const auto& p : b) {
      min_b = std::min(min_b, p.dot(normal));
      max_b = std::max(max_b, p.dot(normal));
    }
    if (max_a < min_b || max_b < min_a) return true;
  }
  return false;
}

}  // namespace

Polygon rectangle(const Eigen::Vector2d& center, double yaw, double half_x, double half_y) {
  const Eigen::Rotation2Dd r(yaw);
  return {center + r * Eigen::Vector2d(half_x, half_y),
          center + r * Eigen::Vector2d(-half_x, half_y),
          center + r * Eigen::Vector2d(-half_x, -half_y),
          center + r * Eigen::Vector2d(half_x, -half_y)};
}

double polygonDistance(const Polygon& a, const Polygon& b) {
  if (!separatedAlongEdges(a, b) && !separatedAlongEdges(b, a)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      d = std::min(d, pointSegmentDistance(a[i], b[j], b[(j + 1) % 4]));
      d = std::min(d, pointSegmentDistance(b[i], a[j], a[(j + 1) % 4]));
    }
  }
  return d;
}

bool convexOverlap(const std::vector<Eigen::Vector2d>& a, const Polygon& b) {
  if (a.size() < 3) return false;
  return !separatedAlongEdges(a, b) && !separatedAlongEdges(b, a);
}

}  // namespace corridor::sim::geometry
