#include "sensors/lighting.h"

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

bool WindowsTowards::firstCrossing(const Eigen::Vector3d& point, Eigen::Vector3d& at) const {
  // The linear forms differ from crossing()'s quotients by rounding only (about 1e-14 for points
  // within tens of metres), so a margin of 1e-9 never rejects a window crossing() takes.
  constexpr double kMargin = 1e-9;
  for (const Facing& f : facing_) {
    const Eigen::Vector3d offset = point - f.window.corner;
    const double a = offset.dot(f.gradient_a);
    const double b = offset.dot(f.gradient_b);
    if (a < -kMargin || a > 1.0 + kMargin || b < -kMargin || b > 1.0 + kMargin) continue;
    if (f.window.crossing(point, direction_, at)) return true;
  }
  return false;
}

}  // namespace corridor::sensors
