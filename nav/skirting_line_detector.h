#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "nav/param_fields.h"
#include "nav/skirting_line.h"

namespace corridor::nav {

/// Parameters of the wall-floor boundary extraction (Section III.B): the Hough quantisation of
/// Eq. 3 and the least-squares refinement of each peak.
struct SkirtingLineParams {
  /// N_rho of Eq. 3. The bins cover the signed range [-L, L] (L = the largest point distance),
  /// so delta_rho = 2 L / N_rho: 2 cm at L = 4 m.
  int n_rho = 400;
  /// N_theta of Eq. 3 over [0, pi): delta_theta = pi / N_theta, 1 deg.
  int n_theta = 180;
  int min_votes = 15;               ///< an accumulator peak needs at least this many points
  double inlier_distance_m = 0.03;  ///< points this close to a line refine it
  int refine_iterations = 4;        ///< weighted least-squares fits per line
  /// The line's offset comes from the foot points, up to this height above the floor where the
  /// wall actually meets it; the points above (on the wall behind a skirting board, a board's
  /// thickness further out) only help with the direction.
  double foot_max_height_m = 0.08;
  double fit_distance_m = 0.02;  ///< after the first fit, points this close to it refit it
  int min_inliers = 20;          ///< a refined line needs at least this many inliers
  double min_length_m = 0.5;     ///< and its inliers must span at least this length
  int confident_inliers = 80;    ///< inlier count at which confidence saturates
  int max_candidates = 8;        ///< peaks tried per side, strongest first

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;
  /// The field list (see nav/param_fields.h): keys as a scenario's `perception.lines` mapping.
  /// The caps on counts keep a file from asking for unbounded work or memory.
  template <class Self, class V>
  requires FieldsOf<Self, SkirtingLineParams>
  static void fields(Self& self, V& v) {
    v.number("n_rho", self.n_rho, Unit::kNone, Bounds::closed(2, 100000));
    v.number("n_theta", self.n_theta, Unit::kNone, Bounds::closed(2, 100000));
    v.number("min_votes", self.min_votes, Unit::kNone, Bounds::closed(2, 1e6));
    v.number("inlier_distance_m", self.inlier_distance_m, Unit::kMetres, Bounds::above(0.0));
    v.number("refine_iterations", self.refine_iterations, Unit::kNone, Bounds::closed(1, 100));
    v.number("foot_max_height_m", self.foot_max_height_m, Unit::kMetres, Bounds::above(0.0));
    v.number("fit_distance_m", self.fit_distance_m, Unit::kMetres, Bounds::above(0.0));
    v.number("min_inliers", self.min_inliers, Unit::kNone, Bounds::closed(2, 1e6));
    v.number("min_length_m", self.min_length_m, Unit::kMetres, Bounds::atLeast(0.0));
    v.number("confident_inliers", self.confident_inliers, Unit::kNone, Bounds::closed(1, 1e6));
    v.number("max_candidates", self.max_candidates, Unit::kNone, Bounds::closed(1, 1000));
  }
};

/// Finds the left and right wall-floor boundary lines among points near the floor (base frame,
/// x forward, y left, z height above the floor), projected on the ground plane: a Hough transform
/// quantised as Eq. 3, then the strongest local peak on each side of the robot that refines
/// (total least squares on its inliers) to a long enough line. Reuses its buffers across calls;
/// deterministic.
class SkirtingLineDetector {
 public:
  /// Throws std::invalid_argument when `params` is invalid.
  explicit SkirtingLineDetector(const SkirtingLineParams& params = {});

  /// Runs the detection on `points_base`; either side may come out missing.
  void detect(const std::vector<Eigen::Vector3f>& points_base);

  /// The line on one side from the last detect().
  [[nodiscard]] const SkirtingLine& line(WallSide side) const {
    return side == WallSide::kLeft ? left_ : right_;
  }
  /// Indices into the last input of the inliers of that side's line (empty when missing).
  [[nodiscard]] const std::vector<int>& inlierIndices(WallSide side) const {
    return side == WallSide::kLeft ? left_inliers_ : right_inliers_;
  }
  /// delta_rho of the last detect() (Eq. 3 with L from the data); 0 before any points.
  [[nodiscard]] double rhoStep() const { return rho_step_m_; }

 private:
  struct Peak {
    int theta_index;
    int rho_index;
    std::uint32_t votes;
  };

  // The stages of detect(): the Hough votes of every point (rho within +-half_range), the
  // accumulator's local maxima strongest first, and on each side the first peak that refines to
  // a line.
  void vote(const std::vector<Eigen::Vector3f>& points_base, double half_range);
  void findPeaks();
  void pickLines(const std::vector<Eigen::Vector3f>& points_base, double half_range);
  // Refines a Hough line into `line`; false when it ends too short or with too few inliers.
  bool refine(const std::vector<Eigen::Vector3f>& points, double theta, double rho,
              SkirtingLine& line, std::vector<int>& inliers) const;

  SkirtingLineParams params_;
  std::vector<double> cos_table_;
  std::vector<double> sin_table_;
  std::vector<std::uint32_t> accumulator_;
  std::vector<Peak> peaks_;
  double rho_step_m_ = 0.0;
  SkirtingLine left_;
  SkirtingLine right_;
  std::vector<int> left_inliers_;
  std::vector<int> right_inliers_;
  mutable std::vector<int> scratch_inliers_;
};

}  // namespace corridor::nav
