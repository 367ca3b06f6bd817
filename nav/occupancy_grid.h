#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "nav/param_fields.h"
#include "nav/pose2.h"

namespace corridor::nav {

/// Size, resolution and log-odds increments of a local occupancy grid (Section III.C).
struct OccupancyGridParams {
  double size_m = 6.0;             ///< side of the square window centred on the robot
  double cell_m = 0.05;            ///< side of one cell
  float log_odds_hit = 0.85f;      ///< added to a cell that holds an obstacle point this frame
  float log_odds_miss = -0.4f;     ///< added to a cell that only holds floor points this frame
  float log_odds_min = -2.0f;      ///< clamp, so that a cell can change its mind quickly
  float log_odds_max = 3.5f;       ///< clamp
  float occupied_log_odds = 0.5f;  ///< isOccupied() threshold (probability 0.62)

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;
  /// The field list (see nav/param_fields.h): keys as a scenario's `perception.grid` mapping.
  template <class Self, class V>
  requires FieldsOf<Self, OccupancyGridParams>
  static void fields(Self& self, V& v) {
    v.number("size_m", self.size_m, Unit::kMetres, Bounds::above(0.0));
    v.number("cell_m", self.cell_m, Unit::kMetres, Bounds::closed(0.005, 1.0));
    v.number("log_odds_hit", self.log_odds_hit, Unit::kNone, Bounds::above(0.0));
    v.number("log_odds_miss", self.log_odds_miss, Unit::kNone, Bounds::below(0.0));
    v.number("log_odds_min", self.log_odds_min, Unit::kNone, Bounds::below(0.0));
    v.number("log_odds_max", self.log_odds_max, Unit::kNone, Bounds::above(0.0));
    v.number("occupied_log_odds", self.occupied_log_odds, Unit::kNone, Bounds::finite());
    // The window is a square of whole cells, 2 to 4096 a side.
    v.check("size_m", self.size_m,
            self.size_m >= 2.0 * self.cell_m && self.size_m / self.cell_m <= 4096.0,
            "must hold 2 to 4096 cells of cell_m per side");
    v.check(
        "occupied_log_odds", self.occupied_log_odds,
        self.occupied_log_odds >= self.log_odds_min && self.occupied_log_odds < self.log_odds_max,
        "must lie in [log_odds_min, log_odds_max)");
  }
};

/// A robot-centred probabilistic occupancy grid in log-odds (0 = unknown, > 0 occupied). The
/// window stays centred on the robot as it moves by wheel odometry, so what the camera saw stays
/// in memory after it leaves the camera's view. Cells are aligned with the odometry frame and the
/// window scrolls by whole cells: moving never resamples (and so never blurs) the memory. Queries
/// take points in the robot base frame at the latest pose. Cells that scroll out are forgotten.
class OccupancyGrid {
 public:
  /// Throws std::invalid_argument when `params` is invalid. Starts all unknown at the origin.
  explicit OccupancyGrid(const OccupancyGridParams& params = {});

  /// Forgets everything and centres the window on `pose_odom_base`.
  void reset(const Pose2& pose_odom_base = {});

  /// Moves the window with the robot to its new odometry pose; cells that fall outside are lost,
  /// cells that enter are unknown.
  void moveTo(const Pose2& pose_odom_base);

  /// Records evidence for this frame at a base-frame point (x forward, y left): an obstacle, or
  /// free floor. Within one frame a cell with any obstacle evidence counts as a hit only; each
  /// cell changes at most once per frame however many points fall in it. Outside: ignored.
  void addObstacle(const Eigen::Vector2d& point_base);
  /// See addObstacle().
  void addFree(const Eigen::Vector2d& point_base);
  /// Applies this frame's evidence to the log-odds and clears it.
  void commitFrame();

  /// Log-odds of the cell holding a base-frame point; 0 (unknown) outside the window.
  [[nodiscard]] float logOdds(const Eigen::Vector2d& point_base) const;
  /// Occupancy probability of that cell, 1 / (1 + exp(-log-odds)).
  [[nodiscard]] double probability(const Eigen::Vector2d& point_base) const;
  /// True when that cell's log-odds exceeds `occupied_log_odds`.
  [[nodiscard]] bool isOccupied(const Eigen::Vector2d& point_base) const;

  /// Cells per side.
  [[nodiscard]] int cellsPerSide() const { return cells_; }
  /// Log-odds of cell (ix, iy) of the window; ix grows along odometry x, iy along odometry y.
  [[nodiscard]] float cellLogOdds(int ix, int iy) const {
    return log_odds_[static_cast<std::size_t>(iy) * cells_ + ix];
  }
  /// Centre of cell (ix, iy) in the robot base frame.
  [[nodiscard]] Eigen::Vector2d cellCentreBase(int ix, int iy) const;
  /// The point of cell (ix, iy) nearest the robot's origin, in the robot base frame.
  [[nodiscard]] Eigen::Vector2d cellNearestPointBase(int ix, int iy) const;
  /// Number of cells above the occupied threshold.
  [[nodiscard]] int occupiedCount() const;
  /// The robot pose the window is centred on.
  [[nodiscard]] const Pose2& pose() const { return pose_; }
  /// The parameters.
  [[nodiscard]] const OccupancyGridParams& params() const { return params_; }

 private:
  // Window index of the cell holding an odometry-frame point, or -1 outside.
  [[nodiscard]] std::int64_t indexOfOdom(double x, double y) const;
  [[nodiscard]] std::int64_t indexOfBase(const Eigen::Vector2d& point_base) const;
  void mark(std::int64_t index, std::uint8_t evidence);
  void setPose(const Pose2& pose_odom_base);

  OccupancyGridParams params_;
  int cells_ = 0;
  Pose2 pose_;
  // The pose's rotation, kept with it: every point of a frame is rotated by it.
  double cos_yaw_ = 1.0;
  double sin_yaw_ = 0.0;
  // Odometry-frame cell index of window cell (0, 0).
  std::int64_t origin_ix_ = 0;
  std::int64_t origin_iy_ = 0;
  std::vector<float> log_odds_;
  std::vector<float> scratch_;
  std::vector<std::uint8_t> evidence_;
  std::vector<std::int32_t> touched_;
};

}  // namespace corridor::nav
