#include "sensors/pixel_random.h"

#include <array>
#include <cmath>

namespace corridor::sensors {

namespace {

// Inverse of the standard normal CDF by Newton steps on erfc, from a rational first guess.
double inverseNormalCdf(double p) {
  double x = p < 0.5 ? -std::sqrt(-2.0 * std::log(p)) : std::sqrt(-2.0 * std::log(1.0 - p));
  x = p < 0.5 ? x + 0.7 : x - 0.7;  // rough start, refined below
  for (int i = 0; i < 60; ++i) {
    const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * 3.14159265358979323846);
    const double step = (cdf - p) / pdf;
    x -= step;
    if (std::abs(step) < 1e-13) break;
  }
  return x;
}

struct QuantileTable {
  std::array<float, PixelRandom::kGaussianLevels> value{};
  QuantileTable() {
    for (std::size_t i = 0; i < value.size(); ++i) {
      value[i] = static_cast<float>(
          inverseNormalCdf((static_cast<double>(i) + 0.5) / PixelRandom::kGaussianLevels));
    }
  }
};

// Built during static initialisation, before any frame can be captured.
const QuantileTable kQuantiles;

}  // namespace

const float* PixelRandom::gaussianQuantiles() { return kQuantiles.value.data(); }

}  // namespace corridor::sensors
