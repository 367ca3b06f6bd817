#include "sim/rosbag/navigator_messages.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/rosbag/bag_poses.h"

namespace corridor::sim::rosbag {

namespace {

// The obstacle grid in the odometry frame its cells are aligned with: -1 where nothing was seen,
// else the occupancy probability in percent.
BagGrid localMap(const nav::OccupancyGrid& grid) {
  const int n = grid.cellsPerSide();
  const double cell = grid.params().cell_m;
  const nav::Pose2& pose = grid.pose();
  const Eigen::Vector2d first_base = grid.cellCentreBase(0, 0);
  const Eigen::Vector2d first_odom =
      Eigen::Rotation2Dd(pose.yaw_rad) * first_base + Eigen::Vector2d(pose.x_m, pose.y_m);
  BagGrid map;
  map.frame_id = kOdomFrame;
  map.resolution_m = cell;
  map.width = n;
  map.height = n;
  map.origin = bagPose(nav::Pose2{first_odom.x() - 0.5 * cell, first_odom.y() - 0.5 * cell, 0.0});
  map.cells.resize(static_cast<std::size_t>(n) * n);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      const float log_odds = grid.cellLogOdds(ix, iy);
      const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(log_odds)));
      map.cells[static_cast<std::size_t>(iy) * n + ix] =
          log_odds == 0.0f ? std::int8_t{-1} : static_cast<std::int8_t>(std::lround(100.0 * p));
    }
  }
  return map;
}

BagMarker deleteAll() {
  BagMarker m;
  m.type = BagMarker::Type::kDeleteAll;
  m.frame_id = kBaseFrame;
  return m;
}

BagMarker lineMarker(const nav::SkirtingLine& line, const char* ns, std::array<float, 4> rgba) {
  BagMarker m;
  m.type = BagMarker::Type::kLineList;
  m.frame_id = kBaseFrame;
  m.ns = ns;
  m.scale = {0.03, 0.0, 0.0};
  m.rgba = rgba;
  m.points = {{line.start_m.x(), line.start_m.y(), 0.0}, {line.end_m.x(), line.end_m.y(), 0.0}};
  return m;
}

std::vector<BagMarker> skirtingMarkers(const nav::NavigatorOutput& out) {
  std::vector<BagMarker> markers{deleteAll()};
  if (out.left.found) markers.push_back(lineMarker(out.left, "left", {0.1f, 0.8f, 0.2f, 1.0f}));
  if (out.right.found) markers.push_back(lineMarker(out.right, "right", {0.2f, 0.4f, 1.0f, 1.0f}));
  return markers;
}

// The ND's goal, its direction of motion theta_v, the chosen region as a fan of its sectors'
// bisectors, and the situation as text above the robot.
std::vector<BagMarker> ndMarkers(const nav::NavigatorOutput& out, const nav::NdParams& params) {
  const int sectors = params.sectors;
  std::vector<BagMarker> markers{deleteAll()};
  BagMarker goal;
  goal.type = BagMarker::Type::kSphere;
  goal.frame_id = kBaseFrame;
  goal.ns = "goal";
  goal.pose =
      bagPose(nav::Pose2{out.follow_wall.goal_base.x(), out.follow_wall.goal_base.y(), 0.0});
  goal.scale = {0.12, 0.12, 0.12};
  goal.rgba = {1.0f, 0.6f, 0.0f, 1.0f};
  markers.push_back(goal);
  BagMarker theta;
  theta.type = BagMarker::Type::kArrow;
  theta.frame_id = kBaseFrame;
  theta.ns = "theta_v";
  theta.pose = bagPose(nav::Pose2{0.0, 0.0, out.nd.theta_v_rad});
  theta.scale = {0.8, 0.05, 0.05};
  theta.rgba = {1.0f, 0.1f, 0.1f, 1.0f};
  markers.push_back(theta);
  const auto& regions = out.nd.regions;
  if (out.nd.chosen_region >= 0 && out.nd.chosen_region < static_cast<int>(regions.size())) {
    const nav::NdRegion& region = regions[static_cast<std::size_t>(out.nd.chosen_region)];
    BagMarker fan;
    fan.type = BagMarker::Type::kLineStrip;
    fan.frame_id = kBaseFrame;
    fan.ns = "chosen_region";
    fan.scale = {0.02, 0.0, 0.0};
    fan.rgba = {0.9f, 0.9f, 0.2f, 0.8f};
    constexpr double kFanRadiusM = 1.5;
    fan.points.push_back({0.0, 0.0, 0.0});
    for (int k = 0; k < std::min(region.width, sectors); ++k) {
      const double a = params.sectorBisector((region.first + k) % sectors);
      fan.points.push_back({kFanRadiusM * std::cos(a), kFanRadiusM * std::sin(a), 0.0});
    }
    fan.points.push_back({0.0, 0.0, 0.0});
    markers.push_back(fan);
  }
  BagMarker text;
  text.type = BagMarker::Type::kText;
  text.frame_id = kBaseFrame;
  text.ns = "situation";
  text.pose = bagPose(nav::Pose2{});
  text.pose.position[2] = 0.8;
  text.scale = {0.0, 0.0, 0.15};
  text.text = std::string(nav::name(out.status)) + " " + std::string(out.situationName());
  markers.push_back(text);
  return markers;
}

}  // namespace

void writeNavigatorMessages(BagWriter& writer, const NavigatorTopics& topics, double stamp_s,
                            const nav::Navigator& navigator) {
  const nav::NavigatorOutput& out = navigator.output();
  writer.writeTwist(topics.cmd_vel, stamp_s, out.command.linear_mps, out.command.angular_radps);
  writer.writeGrid(topics.local_map, stamp_s,
                   localMap(navigator.perception().result().obstacle_grid));
  writer.writeMarkers(topics.skirting_lines, stamp_s, skirtingMarkers(out));
  writer.writeMarkers(topics.nd, stamp_s, ndMarkers(out, navigator.params().nd));
}

}  // namespace corridor::sim::rosbag
