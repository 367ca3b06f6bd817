#include "nav/skirting_line_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace corridor::nav {
namespace {

// Wraps a line direction into (-pi/2, pi/2]: a line has no orientation, so pick the one that
// runs forward.
double wrapDirection(double angle_rad) {
  double wrapped = std::remainder(angle_rad, std::numbers::pi);
  if (wrapped <= -std::numbers::pi / 2) wrapped += std::numbers::pi;
  return wrapped;
}

}  // namespace

void SkirtingLineParams::validate() const { checkFields(*this, "SkirtingLineParams"); }

SkirtingLineDetector::SkirtingLineDetector(const SkirtingLineParams& params) : params_(params) {
  params_.validate();
  // Bin centres of Eq. 3: theta_n = (n - 1/2) delta_theta.
  const double theta_step = std::numbers::pi / params_.n_theta;
  cos_table_.resize(params_.n_theta);
  sin_table_.resize(params_.n_theta);
  for (int n = 0; n < params_.n_theta; ++n) {
    const double theta = (n + 0.5) * theta_step;
    cos_table_[n] = std::cos(theta);
    sin_table_[n] = std::sin(theta);
  }
  accumulator_.resize(static_cast<std::size_t>(params_.n_rho) * params_.n_theta);
}

void SkirtingLineDetector::detect(const std::vector<Eigen::Vector3f>& points_base) {
  left_ = SkirtingLine{};
  right_ = SkirtingLine{};
  left_inliers_.clear();
  right_inliers_.clear();
  peaks_.clear();
  rho_step_m_ = 0.0;

  // L of Eq. 3 from the data.
  double max_radius = 0.0;
  for (const Eigen::Vector3f& p : points_base) {
    max_radius = std::max(max_radius, static_cast<double>(p.head<2>().norm()));
  }
  if (points_base.size() < static_cast<std::size_t>(params_.min_votes) || max_radius <= 0.0) {
    return;
  }
  // Signed rho: with theta in [0, pi) a non-negative rho covers only the lines on one side.
  const double half_range = max_radius * (1.0 + 1e-9);
  rho_step_m_ = 2.0 * half_range / params_.n_rho;
  vote(points_base, half_range);
  findPeaks();
  pickLines(points_base, half_range);
}

void SkirtingLineDetector::vote(const std::vector<Eigen::Vector3f>& points_base,
                                double half_range) {
  const int n_rho = params_.n_rho;
  const int n_theta = params_.n_theta;
  const double inverse_step = 1.0 / rho_step_m_;
  // Voting: each point adds one to the cell of every theta bin its curve passes.
  std::fill(accumulator_.begin(), accumulator_.end(), 0u);
  for (const Eigen::Vector3f& p : points_base) {
    const double x = p.x();
    const double y = p.y();
    std::uint32_t* row = accumulator_.data();
    for (int t = 0; t < n_theta; ++t, row += n_rho) {
      const double rho = x * cos_table_[t] + y * sin_table_[t];
      const int r = std::clamp(static_cast<int>((rho + half_range) * inverse_step), 0, n_rho - 1);
      ++row[r];
    }
  }
}

void SkirtingLineDetector::findPeaks() {
  const int n_rho = params_.n_rho;
  const int n_theta = params_.n_theta;
  // Local maxima over the 8-neighbourhood; across theta = 0 / pi the line (theta, rho) is
  // (theta + pi, -rho), i.e. rho bin r becomes n_rho - 1 - r.
  auto votesAt = [&](int t, int r) -> std::uint32_t {
    if (t < 0) {
      t += n_theta;
      r = n_rho - 1 - r;
    } else if (t >= n_theta) {
      t -= n_theta;
      r = n_rho - 1 - r;
    }
    if (r < 0 || r >= n_rho) return 0u;
    return accumulator_[static_cast<std::size_t>(t) * n_rho + r];
  };
  for (int t = 0; t < n_theta; ++t) {
    for (int r = 0; r < n_rho; ++r) {
      const std::uint32_t v = accumulator_[static_cast<std::size_t>(t) * n_rho + r];
      if (v < static_cast<std::uint32_t>(params_.min_votes)) continue;
      bool is_peak = true;
      // Ties go to the first cell in scan order so that a plateau yields one peak.
      for (int dt = -1; dt <= 1 && is_peak; ++dt) {
        for (int dr = -1; dr <= 1; ++dr) {
          if (dt == 0 && dr == 0) continue;
          const std::uint32_t w = votesAt(t + dt, r + dr);
          const bool before = dt < 0 || (dt == 0 && dr < 0);
          if (w > v || (before && w == v)) {
            is_peak = false;
            break;
          }
        }
      }
      if (is_peak) peaks_.push_back({t, r, v});
    }
  }
  std::sort(peaks_.begin(), peaks_.end(), [](const Peak& a, const Peak& b) {
    if (a.votes != b.votes) return a.votes > b.votes;
    if (a.theta_index != b.theta_index) return a.theta_index < b.theta_index;
    return a.rho_index < b.rho_index;
  });
}

void SkirtingLineDetector::pickLines(const std::vector<Eigen::Vector3f>& points_base,
                                     double half_range) {
  const int n_theta = params_.n_theta;
  // Strongest peak on each side that refines to a real line.
  const double theta_step = std::numbers::pi / n_theta;
  int tried_left = 0;
  int tried_right = 0;
  SkirtingLine candidate;
  for (const Peak& peak : peaks_) {
    if (left_.found && right_.found) break;
    const double theta = (peak.theta_index + 0.5) * theta_step;
    const double rho = -half_range + (peak.rho_index + 0.5) * rho_step_m_;
    // Side of the Hough line: lateral coordinate of its foot point.
    const bool peak_left = rho * sin_table_[peak.theta_index] > 0.0;
    if (peak_left ? (left_.found || tried_left >= params_.max_candidates)
                  : (right_.found || tried_right >= params_.max_candidates)) {
      continue;
    }
    (peak_left ? tried_left : tried_right) += 1;
    if (!refine(points_base, theta, rho, candidate, scratch_inliers_)) continue;
    candidate.hough_votes = static_cast<int>(peak.votes);
    // The refined line decides the side; it cannot take a side already filled.
    const bool left = candidate.offset_m > 0.0;
    if (left && !left_.found) {
      left_ = candidate;
      left_inliers_ = scratch_inliers_;
    } else if (!left && !right_.found) {
      right_ = candidate;
      right_inliers_ = scratch_inliers_;
    }
  }
}

bool SkirtingLineDetector::refine(const std::vector<Eigen::Vector3f>& points, double theta,
                                  double rho, SkirtingLine& line, std::vector<int>& inliers) const {
  Eigen::Vector2d normal(std::cos(theta), std::sin(theta));
  const float foot_top = static_cast<float>(params_.foot_max_height_m);
  // Depth noise of a structured-light camera grows as the square of the range, so its variance
  // as the fourth power: weight each point by 1 / range^4 (range from the base origin, at least
  // the camera's minimum range).
  auto weightOf = [](const Eigen::Vector3f& p) {
    const double r2 = std::max(0.25, static_cast<double>(p.head<2>().squaredNorm()));
    return 1.0 / (r2 * r2);
  };
  // Weighted sums of one group of points.
  struct Group {
    double w = 0.0, x = 0.0, y = 0.0, xx = 0.0, xy = 0.0, yy = 0.0;
    int n = 0;
    void add(const Eigen::Vector3f& p, double weight) {
      const double px = p.x();
      const double py = p.y();
      w += weight;
      x += weight * px;
      y += weight * py;
      xx += weight * px * px;
      xy += weight * px * py;
      yy += weight * py * py;
      ++n;
    }
    [[nodiscard]] Eigen::Vector2d mean() const { return {x / w, y / w}; }
  };
  // Two parallel lines sharing one direction: the foot (where the wall meets the floor, up to
  // foot_max_height_m) and the wall above it, which behind a skirting board stands a board's
  // thickness further out. The direction comes from both groups, each about its own mean (so
  // neither the step nor an occluder that hides more of one group than the other tilts it); the
  // offset from the foot alone. The first fit takes the Hough bin's inlier distance, the next
  // ones fit_distance_m about the refined lines, which also sheds a box face crossing the line.
  const int min_feet = std::max(2, params_.min_inliers / 2);
  double rho_foot = rho;
  double rho_upper = rho;
  bool have_feet = false;
  for (int iteration = 0; iteration < params_.refine_iterations; ++iteration) {
    const double distance = iteration == 0 ? params_.inlier_distance_m : params_.fit_distance_m;
    Group foot;
    Group upper;
    for (const Eigen::Vector3f& p : points) {
      const double along_normal = normal.dot(p.head<2>().cast<double>());
      if (p.z() <= foot_top) {
        if (std::abs(along_normal - rho_foot) <= distance) foot.add(p, weightOf(p));
      } else if (std::abs(along_normal - rho_upper) <= distance) {
        upper.add(p, weightOf(p));
      }
    }
    if (foot.n + upper.n < (iteration == 0 ? params_.min_inliers : min_feet)) {
      if (iteration == 0) return false;
      break;
    }
    double sxx = 0.0;
    double sxy = 0.0;
    double syy = 0.0;
    for (const Group* g : {&foot, &upper}) {
      if (g->n < 2) continue;
      sxx += g->xx - g->x * g->x / g->w;
      sxy += g->xy - g->x * g->y / g->w;
      syy += g->yy - g->y * g->y / g->w;
    }
    const double direction = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    normal = Eigen::Vector2d(-std::sin(direction), std::cos(direction));
    have_feet = foot.n >= min_feet;
    if (have_feet) rho_foot = normal.dot(foot.mean());
    if (upper.n > 0) rho_upper = normal.dot(upper.mean());
    if (!have_feet) rho_foot = rho_upper;
    if (upper.n == 0) rho_upper = rho_foot;
  }
  rho = have_feet ? rho_foot : rho_upper;
  Eigen::Vector2d mean = rho * normal;

  // Final inlier set, residual and extent against the refined line.
  const double direction_rad = wrapDirection(std::atan2(normal.x(), -normal.y()));
  const Eigen::Vector2d along(std::cos(direction_rad), std::sin(direction_rad));
  const Eigen::Vector2d left_normal(-along.y(), along.x());
  const double offset = left_normal.dot(mean);
  inliers.clear();
  double sum_sq = 0.0;
  double s_min = 0.0;
  double s_max = 0.0;
  const Eigen::Vector2d foot = offset * left_normal;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d p = points[i].head<2>().cast<double>();
    const double residual = left_normal.dot(p) - offset;
    if (std::abs(residual) > params_.inlier_distance_m) continue;
    const double s = along.dot(p - foot);
    if (inliers.empty()) {
      s_min = s;
      s_max = s;
    } else {
      s_min = std::min(s_min, s);
      s_max = std::max(s_max, s);
    }
    inliers.push_back(static_cast<int>(i));
    sum_sq += residual * residual;
  }
  if (static_cast<int>(inliers.size()) < params_.min_inliers) return false;
  if (s_max - s_min < params_.min_length_m) return false;

  line = SkirtingLine{};
  line.found = true;
  line.direction_rad = direction_rad;
  line.offset_m = offset;
  line.foot_m = foot;
  line.start_m = foot + s_min * along;
  line.end_m = foot + s_max * along;
  line.inliers = static_cast<int>(inliers.size());
  line.rms_m = std::sqrt(sum_sq / static_cast<double>(inliers.size()));
  const double support =
      std::min(1.0, static_cast<double>(line.inliers) / params_.confident_inliers);
  line.confidence = support * std::max(0.0, 1.0 - line.rms_m / params_.inlier_distance_m);
  return true;
}

}  // namespace corridor::nav
