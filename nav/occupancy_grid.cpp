#include "nav/occupancy_grid.h"

#include <algorithm>
#include <cmath>

namespace corridor::nav {
namespace {

constexpr std::uint8_t kNoEvidence = 0;
constexpr std::uint8_t kFree = 1;
constexpr std::uint8_t kObstacle = 2;

}  // namespace

void OccupancyGridParams::validate() const { checkFields(*this, "OccupancyGridParams"); }

OccupancyGrid::OccupancyGrid(const OccupancyGridParams& params) : params_(params) {
  params_.validate();
  cells_ = static_cast<int>(std::lround(params_.size_m / params_.cell_m));
  const std::size_t n = static_cast<std::size_t>(cells_) * cells_;
  log_odds_.assign(n, 0.0f);
  scratch_.assign(n, 0.0f);
  evidence_.assign(n, kNoEvidence);
  touched_.reserve(n);
  reset();
}

void OccupancyGrid::setPose(const Pose2& pose_odom_base) {
  pose_ = pose_odom_base;
  cos_yaw_ = std::cos(pose_.yaw_rad);
  sin_yaw_ = std::sin(pose_.yaw_rad);
}

void OccupancyGrid::reset(const Pose2& pose_odom_base) {
  std::fill(log_odds_.begin(), log_odds_.end(), 0.0f);
  std::fill(evidence_.begin(), evidence_.end(), kNoEvidence);
  touched_.clear();
  setPose(pose_odom_base);
  origin_ix_ = static_cast<std::int64_t>(std::floor(pose_.x_m / params_.cell_m)) - cells_ / 2;
  origin_iy_ = static_cast<std::int64_t>(std::floor(pose_.y_m / params_.cell_m)) - cells_ / 2;
}

void OccupancyGrid::moveTo(const Pose2& pose_odom_base) {
  setPose(pose_odom_base);
  const std::int64_t new_ix =
      static_cast<std::int64_t>(std::floor(pose_.x_m / params_.cell_m)) - cells_ / 2;
  const std::int64_t new_iy =
      static_cast<std::int64_t>(std::floor(pose_.y_m / params_.cell_m)) - cells_ / 2;
  const std::int64_t shift_x = new_ix - origin_ix_;
  const std::int64_t shift_y = new_iy - origin_iy_;
  if (shift_x == 0 && shift_y == 0) return;
  // Scroll by whole cells: window cell (i, j) now shows what was at (i + shift_x, j + shift_y).
  std::fill(scratch_.begin(), scratch_.end(), 0.0f);
  if (std::abs(shift_x) < cells_ && std::abs(shift_y) < cells_) {
    const int sx = static_cast<int>(shift_x);
    const int sy = static_cast<int>(shift_y);
    for (int j = std::max(0, -sy); j < std::min(cells_, cells_ - sy); ++j) {
      const float* src = &log_odds_[static_cast<std::size_t>(j + sy) * cells_];
      float* dst = &scratch_[static_cast<std::size_t>(j) * cells_];
      for (int i = std::max(0, -sx); i < std::min(cells_, cells_ - sx); ++i) dst[i] = src[i + sx];
    }
  }
  log_odds_.swap(scratch_);
  origin_ix_ = new_ix;
  origin_iy_ = new_iy;
  // Evidence is per frame and refers to window indices: drop what was not committed.
  for (const std::int32_t index : touched_) evidence_[index] = kNoEvidence;
  touched_.clear();
}

std::int64_t OccupancyGrid::indexOfOdom(double x, double y) const {
  if (!(std::isfinite(x) && std::isfinite(y))) return -1;
  const std::int64_t ix = static_cast<std::int64_t>(std::floor(x / params_.cell_m)) - origin_ix_;
  const std::int64_t iy = static_cast<std::int64_t>(std::floor(y / params_.cell_m)) - origin_iy_;
  if (ix < 0 || iy < 0 || ix >= cells_ || iy >= cells_) return -1;
  return iy * cells_ + ix;
}

std::int64_t OccupancyGrid::indexOfBase(const Eigen::Vector2d& point_base) const {
  const double c = cos_yaw_;
  const double s = sin_yaw_;
  return indexOfOdom(pose_.x_m + c * point_base.x() - s * point_base.y(),
                     pose_.y_m + s * point_base.x() + c * point_base.y());
}

void OccupancyGrid::mark(std::int64_t index, std::uint8_t evidence) {
  if (index < 0) return;
  std::uint8_t& cell = evidence_[static_cast<std::size_t>(index)];
  if (cell == kNoEvidence) touched_.push_back(static_cast<std::int32_t>(index));
  cell = std::max(cell, evidence);
}

void OccupancyGrid::addObstacle(const Eigen::Vector2d& point_base) {
  mark(indexOfBase(point_base), kObstacle);
}

void OccupancyGrid::addFree(const Eigen::Vector2d& point_base) {
  mark(indexOfBase(point_base), kFree);
}

void OccupancyGrid::commitFrame() {
  for (const std::int32_t index : touched_) {
    float& value = log_odds_[index];
    value += evidence_[index] == kObstacle ? params_.log_odds_hit : params_.log_odds_miss;
    value = std::clamp(value, params_.log_odds_min, params_.log_odds_max);
    evidence_[index] = kNoEvidence;
  }
  touched_.clear();
}

float OccupancyGrid::logOdds(const Eigen::Vector2d& point_base) const {
  const std::int64_t index = indexOfBase(point_base);
  return index < 0 ? 0.0f : log_odds_[static_cast<std::size_t>(index)];
}

double OccupancyGrid::probability(const Eigen::Vector2d& point_base) const {
  return 1.0 / (1.0 + std::exp(-static_cast<double>(logOdds(point_base))));
}

bool OccupancyGrid::isOccupied(const Eigen::Vector2d& point_base) const {
  return logOdds(point_base) > params_.occupied_log_odds;
}

Eigen::Vector2d OccupancyGrid::cellCentreBase(int ix, int iy) const {
  const double x = (static_cast<double>(origin_ix_ + ix) + 0.5) * params_.cell_m - pose_.x_m;
  const double y = (static_cast<double>(origin_iy_ + iy) + 0.5) * params_.cell_m - pose_.y_m;
  const double c = cos_yaw_;
  const double s = sin_yaw_;
  return {c * x + s * y, -s * x + c * y};
}

Eigen::Vector2d OccupancyGrid::cellNearestPointBase(int ix, int iy) const {
  // Clamp the robot's odometry position into the cell's square, then rotate into the base frame.
  const double x0 = static_cast<double>(origin_ix_ + ix) * params_.cell_m;
  const double y0 = static_cast<double>(origin_iy_ + iy) * params_.cell_m;
  const double x = std::clamp(pose_.x_m, x0, x0 + params_.cell_m) - pose_.x_m;
  const double y = std::clamp(pose_.y_m, y0, y0 + params_.cell_m) - pose_.y_m;
  const double c = cos_yaw_;
  const double s = sin_yaw_;
  return {c * x + s * y, -s * x + c * y};
}

int OccupancyGrid::occupiedCount() const {
  return static_cast<int>(std::count_if(log_odds_.begin(), log_odds_.end(),
                                        [&](float v) { return v > params_.occupied_log_odds; }));
}

}  // namespace corridor::nav
