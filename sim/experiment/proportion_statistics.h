#pragma once

namespace corridor::sim::experiment {

/// A two-sided confidence interval for a proportion, both ends in [0, 1].
struct ConfidenceInterval {
  double low = 0.0;
  double high = 1.0;
};

/// The Wilson score interval for `successes` out of `trials` at the normal quantile `z` (default:
/// 95 %). Chosen over the Wald interval because it stays inside [0, 1] and keeps its coverage at
/// 0/n and n/n, which a 30-trial study hits. Gives [0, 1] for 0 trials (nothing is known).
/// Throws std::invalid_argument unless 0 <= successes <= trials, or if z is not finite and > 0.
[[nodiscard]] ConfidenceInterval wilsonInterval(int successes, int trials,
                                                double z = 1.959963984540054);

/// The two-sided p-value of Fisher's exact test on the 2x2 table
/// [[successes_a, trials_a - successes_a], [successes_b, trials_b - successes_b]]: the sum of the
/// probabilities of all tables with the same margins that are no more likely than the observed one
/// (within a relative 1e-7, as R's fisher.test). Exact for any n up to several thousand.
/// Throws std::invalid_argument naming the argument unless 0 <= successes <= trials on each side.
[[nodiscard]] double fisherExactTwoSided(int successes_a, int trials_a, int successes_b,
                                         int trials_b);

}  // namespace corridor::sim::experiment
