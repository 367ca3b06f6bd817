#include "sim/experiment/proportion_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace corridor::sim::experiment {
namespace {

void requireCount(int successes, int trials, const char* successes_name, const char* trials_name) {
  if (trials < 0) {
    throw std::invalid_argument(std::string(trials_name) + " must be >= 0, got " +
                                std::to_string(trials));
  }
  if (successes < 0 || successes > trials) {
    throw std::invalid_argument(std::string(successes_name) + " must be in [0, " + trials_name +
                                " = " + std::to_string(trials) + "], got " +
                                std::to_string(successes));
  }
}

double logChoose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

}  // namespace

ConfidenceInterval wilsonInterval(int successes, int trials, double z) {
  requireCount(successes, trials, "successes", "trials");
  if (!std::isfinite(z) || z <= 0.0) {
    throw std::invalid_argument("z must be finite and > 0, got " + std::to_string(z));
  }
  if (trials == 0) return {0.0, 1.0};
  const double n = trials;
  const double p = successes / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half_width = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // At 0/n and n/n one end is exactly 0 or 1 in exact arithmetic; rounding must not leave [0, 1].
  ConfidenceInterval ci{std::clamp(centre - half_width, 0.0, 1.0),
                        std::clamp(centre + half_width, 0.0, 1.0)};
  if (successes == 0) ci.low = 0.0;
  if (successes == trials) ci.high = 1.0;
  return ci;
}

double fisherExactTwoSided(int successes_a, int trials_a, int successes_b, int trials_b) {
  requireCount(successes_a, trials_a, "successes_a", "trials_a");
  requireCount(successes_b, trials_b, "successes_b", "trials_b");
  // With the margins fixed, the table is determined by its top-left cell x, which is
  // hypergeometric: P(x) = C(trials_a, x) C(trials_b, s - x) / C(n, s).
  const int n = trials_a + trials_b;
  const int s = successes_a + successes_b;
  const int x_min = std::max(0, s - trials_b);
  const int x_max = std::min(s, trials_a);
  const double log_total = logChoose(n, s);
  const auto logP = [&](int x) {
    return logChoose(trials_a, x) + logChoose(trials_b, s - x) - log_total;
  };
  // The tolerance keeps tables that tie with the observed one in exact arithmetic (symmetric
  // margins) from being dropped by rounding in lgamma.
  const double log_threshold = logP(successes_a) + std::log1p(1e-7);
  double p = 0.0;
  for (int x = x_min; x <= x_max; ++x) {
    const double log_px = logP(x);
    if (log_px <= log_threshold) p += std::exp(log_px);
  }
  return std::min(p, 1.0);
}

}  // namespace corridor::sim::experiment
