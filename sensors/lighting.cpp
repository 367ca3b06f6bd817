#include "sensors/lighting.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace corridor::sensors {

void Lighting::validate() const {
  auto fail = [](const char* field, double value) {
    throw std::invalid_argument(std::string(field) + ": out of range, got " +
                                std::to_string(value));
  };
  if (!(std::isfinite(ambient_irradiance_w_m2) && ambient_irradiance_w_m2 >= 0.0)) {
    fail("ambient_irradiance_w_m2", ambient_irradiance_w_m2);
  }
  if (!(std::isfinite(sun_irradiance_w_m2) && sun_irradiance_w_m2 >= 0.0)) {
    fail("sun_irradiance_w_m2", sun_irradiance_w_m2);
  }
  if (!std::isfinite(sun_azimuth_rad)) fail("sun_azimuth_rad", sun_azimuth_rad);
  if (!(std::isfinite(sun_elevation_rad) && std::abs(sun_elevation_rad) <= std::numbers::pi / 2)) {
    fail("sun_elevation_rad", sun_elevation_rad);
  }
}

Eigen::Vector3d Lighting::sunDirection() const {
  const double c = std::cos(sun_elevation_rad);
  return {c * std::cos(sun_azimuth_rad), c * std::sin(sun_azimuth_rad),
          std::sin(sun_elevation_rad)};
}

bool WindowOpening::crossing(const Eigen::Vector3d& point, const Eigen::Vector3d& direction,
                             Eigen::Vector3d& at) const {
  const double towards = direction.dot(outward);
  if (towards <= 1e-9) return false;
  const double t = (corner - point).dot(outward) / towards;
  if (t <= 0.0) return false;
  at = point + t * direction;
  const Eigen::Vector3d local = at - corner;
  const double a = local.dot(edge_a) / edge_a.squaredNorm();
  const double b = local.dot(edge_b) / edge_b.squaredNorm();
  return a >= 0.0 && a <= 1.0 && b >= 0.0 && b <= 1.0;
}

WindowsTowards::WindowsTowards(const std::vector<WindowOpening>& windows,
                               const Eigen::Vector3d& direction)
    : direction_(direction) {
  for (const WindowOpening& window : windows) {
    const double towards = direction.dot(window.outward);
    if (towards <= 1e-9) continue;  // crossing() refuses such a window for every point
    // With t = (corner - p) . outward / towards, (p + t direction - corner) . edge is
    // (p - corner) . (edge - (direction . edge / towards) outward).
    auto gradient = [&](const Eigen::Vector3d& edge) -> Eigen::Vector3d {
      return (edge - (direction.dot(edge) / towards) * window.outward) / edge.squaredNorm();
    };
    facing_.push_back({window, gradient(window.edge_a), gradient(window.edge_b)});
  }
}

namespace {
// The linear forms differ from crossing()'s quotients by rounding only (about 1e-14 for points
// within tens of metres), so a margin of 1e-9 never rejects a window crossing() takes.
constexpr double kMargin = 1e-9;
// Points taken together by firstCrossings: consecutive pixels of a row, close in space.
constexpr std::size_t kRunPoints = 64;

bool mayCross(double a, double b) {
  return a >= -kMargin && a <= 1.0 + kMargin && b >= -kMargin && b <= 1.0 + kMargin;
}

// The least and greatest of (p - corner) . gradient over the box [lo, hi]: a linear form takes
// them at corners, coordinate by coordinate. Rounding here differs from the pointwise value's by
// far less than kMargin, which absorbs it.
std::pair<double, double> rangeOver(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                    const Eigen::Vector3d& corner,
                                    const Eigen::Vector3d& gradient) {
  double least = 0.0, greatest = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double from_lo = (lo[i] - corner[i]) * gradient[i];
    const double from_hi = (hi[i] - corner[i]) * gradient[i];
    least += std::min(from_lo, from_hi);
    greatest += std::max(from_lo, from_hi);
  }
  return {least, greatest};
}

bool rangesMayCross(std::pair<double, double> a, std::pair<double, double> b) {
  return a.second >= -kMargin && a.first <= 1.0 + kMargin && b.second >= -kMargin &&
         b.first <= 1.0 + kMargin;
}
}  // namespace

bool WindowsTowards::crosses(const Facing& f, const Eigen::Vector3d& point,
                             Eigen::Vector3d& at) const {
  const Eigen::Vector3d offset = point - f.window.corner;
  return mayCross(offset.dot(f.gradient_a), offset.dot(f.gradient_b)) &&
         f.window.crossing(point, direction_, at);
}

bool WindowsTowards::firstCrossing(const Eigen::Vector3d& point, Eigen::Vector3d& at) const {
  for (const Facing& f : facing_) {
    if (crosses(f, point, at)) return true;
  }
  return false;
}

void WindowsTowards::firstCrossings(std::span<const Eigen::Vector3d> points,
                                    std::vector<std::uint8_t>& crossed,
                                    std::vector<Eigen::Vector3d>& at) const {
  crossed.assign(points.size(), 0);
  at.resize(points.size());
  for (std::size_t begin = 0; begin < points.size(); begin += kRunPoints) {
    const std::size_t end = std::min(points.size(), begin + kRunPoints);
    Eigen::Vector3d lo = points[begin], hi = points[begin];
    for (std::size_t i = begin + 1; i < end; ++i) {
      lo = lo.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
    }
    // Window by window in their order, each point taking the first that it crosses: the answer
    // of firstCrossing, which tries the windows in the same order.
    for (const Facing& f : facing_) {
      if (!rangesMayCross(rangeOver(lo, hi, f.window.corner, f.gradient_a),
                          rangeOver(lo, hi, f.window.corner, f.gradient_b))) {
        continue;
      }
      for (std::size_t i = begin; i < end; ++i) {
        if (crossed[i] == 0 && crosses(f, points[i], at[i])) crossed[i] = 1;
      }
    }
  }
}

}  // namespace corridor::sensors
