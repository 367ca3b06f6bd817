#include "sim/navigator_record_json.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace corridor::sim {

namespace {

using Json = nlohmann::ordered_json;

// JSON has no NaN or infinity: keep them distinguishable as strings, as trials.jsonl does.
Json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

Json lineJson(const nav::SkirtingLine& line) {
  Json j;
  j["found"] = line.found;
  j["offset_m"] = number(line.offset_m);
  j["direction_rad"] = number(line.direction_rad);
  j["inliers"] = line.inliers;
  j["confidence"] = number(line.confidence);
  return j;
}

}  // namespace

std::string navigatorRecordJson(const nav::NavigatorOutput& output,
                                const nav::PerceptionResult& perception) {
  Json j;
  j["stamp_s"] = number(output.stamp_s);
  j["status"] = std::string(nav::name(output.status));
  j["perception_status"] = std::string(nav::name(output.perception_status));
  j["floor"] = {{"found", perception.floor.found},
                {"height_m", number(perception.height_m)},
                {"pitch_down_rad", number(perception.pitch_down_rad)},
                {"used_nominal_mount", perception.used_nominal_mount}};
  j["lines"] = {{"left", lineJson(output.left)}, {"right", lineJson(output.right)}};
  const nav::FollowWallResult& fw = output.follow_wall;
  j["follow_wall"] = {{"status", std::string(nav::name(fw.status))},
                      {"case", std::string(nav::name(fw.which))},
                      {"goal_base_m", {number(fw.goal_base.x()), number(fw.goal_base.y())}},
                      {"reference",
                       {{"valid", fw.reference_valid},
                        {"slope", number(fw.reference_slope)},
                        {"intercept_m", number(fw.reference_intercept_m)}}}};
  const nav::NdResult& nd = output.nd;
  j["nd"] = {{"situation", std::string(output.situationName())},
             {"theta_v_rad", number(nd.theta_v_rad)},
             {"goal_angle_rad", number(nd.goal_angle_rad)},
             {"nearest_boundary_m", number(nd.nearest_boundary_m)},
             {"low_safety", nd.low_safety}};
  j["command"] = {{"v_mps", number(output.command.linear_mps)},
                  {"w_radps", number(output.command.angular_radps)}};
  return j.dump(2) + "\n";
}

}  // namespace corridor::sim
