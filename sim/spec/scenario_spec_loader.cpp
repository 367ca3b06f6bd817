#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "sim/spec/lighting_spec.h"
#include "sim/spec/scenario_spec.h"
#include "sim/spec/spec_fragments.h"
#include "sim/spec/yaml_reader.h"

namespace corridor::sim::spec {

namespace {

using yaml::Bounds;
using yaml::kAnyFinite;
using yaml::kNonNegative;
using yaml::kPositive;
using yaml::MapReader;
using yaml::NodeRef;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// One YAML key mapped onto a field of a parameter struct. Keys ending in _deg hold radians.
template <typename T>
struct Field {
  const char* key;
  std::variant<double T::*, float T::*, int T::*, bool T::*> member;
  Bounds bounds = kAnyFinite;
};

template <typename T>
void readFields(MapReader& map, T& target, std::initializer_list<Field<T>> fields) {
  for (const Field<T>& field : fields) {
    const auto node = map.optional(field.key);
    if (!node) continue;
    const std::string key = field.key;
    const bool degrees = key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0;
    const double scale = degrees ? kDegToRad : 1.0;
    if (auto d = std::get_if<double T::*>(&field.member)) {
      target.*(*d) = node->asNumber(field.bounds) * scale;
    } else if (auto f = std::get_if<float T::*>(&field.member)) {
      target.*(*f) = static_cast<float>(node->asNumber(field.bounds) * scale);
    } else if (auto i = std::get_if<int T::*>(&field.member)) {
      target.*(*i) = node->asInteger(static_cast<int>(std::max(-1e9, field.bounds.min)),
                                     static_cast<int>(std::min(1e9, field.bounds.max)));
    } else if (auto b = std::get_if<bool T::*>(&field.member)) {
      target.*(*b) = node->asBool();
    }
  }
  map.rejectUnknownKeys();
}

// The node a navigation parameter was written at, as deep as the file goes along `path` (so an
// error points at the key the user wrote, or at the nearest section that holds it).
NodeRef deepestNode(const NodeRef& from, std::initializer_list<const char*> path) {
  NodeRef node = from;
  for (const char* key : path) {
    if (!node.node().IsMap()) break;
    MapReader map(node);
    const auto child = map.optional(key);
    if (!child) break;
    node = *child;
  }
  return node;
}

// nav's validate() says "StructName.field: rule, got value"; this fails at that field's key.
[[noreturn]] void failAtNavigationField(const NodeRef& navigation, const std::string& message) {
  static const std::pair<const char*, std::vector<const char*>> kSections[] = {
      {"FollowWallParams.", {"follow_wall"}},
      {"NdParams.", {"nd"}},
      {"VelocityParams.", {"velocity"}},
      {"SkirtingLineParams.", {"perception", "lines"}},
      {"OccupancyGridParams.", {"perception", "grid"}},
      {"PerceptionParams.", {"perception"}},
      {"NavigatorParams.", {}}};
  for (const auto& [prefix, sections] : kSections) {
    if (message.rfind(prefix, 0) != 0) continue;
    const std::string rest = message.substr(std::string(prefix).size());
    const std::string field = rest.substr(0, rest.find(':'));
    NodeRef node = navigation;
    bool complete = true;
    for (const char* section : sections) {
      const NodeRef next = deepestNode(node, {section});
      complete = complete && next.keyPath() != node.keyPath();
      node = next;
    }
    if (complete) {
      const NodeRef leaf = deepestNode(node, {field.c_str()});
      if (leaf.keyPath() != node.keyPath()) leaf.fail(rest.substr(rest.find(':') + 2));
    }
    node.fail(rest);
  }
  navigation.fail(message);
}

// Loads another spec file named by `node`, re-raising its errors unchanged (they name that file).
template <typename Loader>
auto loadNamed(const NodeRef& node, Loader&& loader) {
  return loader(spec::namedFile(node));
}

void readNavigation(const NodeRef& node, nav::NavigatorParams& n) {
  MapReader map(node);
  if (auto fw = map.optional("follow_wall")) {
    MapReader m(*fw);
    if (auto side = m.optional("side")) {
      n.follow_wall.side = side->asChoice({"left", "right"}) == "left" ? nav::WallSide::kLeft
                                                                       : nav::WallSide::kRight;
    }
    using P = nav::FollowWallParams;
    readFields<P>(m, n.follow_wall,
                  {{"target_distance_m", &P::target_distance_m, kNonNegative},
                   {"corridor_width_m", &P::corridor_width_m, kPositive},
                   {"look_ahead_m", &P::look_ahead_m, kPositive},
                   {"parallel_slope", &P::parallel_slope, kPositive},
                   {"perpendicular_angle_deg", &P::perpendicular_angle_rad, {0.0, 90.0}},
                   {"lost_walls_timeout_s", &P::lost_walls_timeout_s, kPositive}});
  }
  if (auto nd = map.optional("nd")) {
    MapReader m(*nd);
    using P = nav::NdParams;
    readFields<P>(m, n.nd,
                  {{"sectors", &P::sectors, {8.0, 3600.0}},
                   {"max_range_m", &P::max_range_m, kPositive},
                   {"security_distance_m", &P::security_distance_m, kPositive},
                   {"wide_valley_fraction", &P::wide_valley_fraction, {0.0, 1.0, true, false}},
                   {"discontinuity_m", &P::discontinuity_m, kNonNegative}});
  }
  if (auto velocity = map.optional("velocity")) {
    MapReader m(*velocity);
    using P = nav::VelocityParams;
    readFields<P>(m, n.velocity,
                  {{"max_linear_mps", &P::max_linear_mps, kPositive},
                   {"max_angular_deg_s", &P::max_angular_radps, kPositive}});
  }
  if (auto perception = map.optional("perception")) {
    MapReader m(*perception);
    using P = nav::PerceptionParams;
    if (auto lines = m.optional("lines")) {
      MapReader l(*lines);
      using L = nav::SkirtingLineParams;
      readFields<L>(l, n.perception.lines,
                    {{"n_rho", &L::n_rho, {2.0, 100000.0}},
                     {"n_theta", &L::n_theta, {2.0, 100000.0}},
                     {"min_votes", &L::min_votes, {1.0, 1e6}},
                     {"inlier_distance_m", &L::inlier_distance_m, kPositive},
                     {"refine_iterations", &L::refine_iterations, {1.0, 100.0}},
                     {"foot_max_height_m", &L::foot_max_height_m, kPositive},
                     {"fit_distance_m", &L::fit_distance_m, kPositive},
                     {"min_inliers", &L::min_inliers, {2.0, 1e6}},
                     {"min_length_m", &L::min_length_m, kNonNegative},
                     {"confident_inliers", &L::confident_inliers, {1.0, 1e6}},
                     {"max_candidates", &L::max_candidates, {1.0, 1000.0}}});
    }
    if (auto grid = m.optional("grid")) {
      MapReader g(*grid);
      using G = nav::OccupancyGridParams;
      readFields<G>(g, n.perception.grid,
                    {{"size_m", &G::size_m, kPositive},
                     {"cell_m", &G::cell_m, kPositive},
                     {"log_odds_hit", &G::log_odds_hit},
                     {"log_odds_miss", &G::log_odds_miss},
                     {"log_odds_min", &G::log_odds_min},
                     {"log_odds_max", &G::log_odds_max},
                     {"occupied_log_odds", &G::occupied_log_odds}});
    }
    readFields<P>(
        m, n.perception,
        {{"voxel_leaf_m", &P::voxel_leaf_m, kPositive},
         {"subsample_stride_px", &P::subsample_stride_px, {0.0, 64.0}},
         {"min_depth_m", &P::min_depth_m, kPositive},
         {"max_depth_m", &P::max_depth_m, kPositive},
         {"ransac_distance_m", &P::ransac_distance_m, kPositive},
         {"ransac_max_iterations", &P::ransac_max_iterations, {1.0, 1e6}},
         {"ransac_probability", &P::ransac_probability, {0.0, 1.0, true, true}},
         {"floor_normal_tolerance_deg", &P::floor_normal_tolerance_rad, {0.0, 90.0, true, false}},
         {"floor_height_tolerance_m", &P::floor_height_tolerance_m, kPositive},
         {"floor_min_inliers", &P::floor_min_inliers, {3.0, 1e6}},
         {"max_planes", &P::max_planes, {1.0, 20.0}},
         {"floor_band_m", &P::floor_band_m, kPositive},
         {"boundary_height_fraction", &P::boundary_height_fraction, {0.0, 1.0, true, false}},
         {"obstacle_max_height_m", &P::obstacle_max_height_m, kPositive}});
  }
  using N = nav::NavigatorParams;
  readFields<N>(map, n,
                {{"stop_when_lost", &N::stop_when_lost},
                 {"no_valley_turn_fraction", &N::no_valley_turn_fraction, {0.0, 1.0}}});
  try {
    n.validate();
  } catch (const std::invalid_argument& e) {
    failAtNavigationField(node, e.what());
  }
}

// The navigation parameters must suit the robot and the corridor. `at` is the navigation mapping
// (or the file's root when it has none); an error points at the key written under it.
void checkNavigationFits(const NodeRef& at, const ScenarioSpec& s) {
  if (s.navigation.velocity.max_linear_mps > s.robot.limits.max_speed_mps + 1e-9) {
    deepestNode(at, {"velocity", "max_linear_mps"})
        .fail("exceeds the robot's max_speed_mps (" +
              yaml::formatNumber(s.robot.limits.max_speed_mps) + " m/s)");
  }
  if (s.navigation.follow_wall.target_distance_m +
          2.0 * s.navigation.follow_wall.robot_half_width_m >=
      s.world.corridor.width_m) {
    deepestNode(at, {"follow_wall", "target_distance_m"})
        .fail("leaves no room for the robot in this " +
              yaml::formatNumber(s.world.corridor.width_m) + " m corridor");
  }
}

void readRandomisation(const NodeRef& node, RandomisationSpec& r) {
  MapReader map(node);
  r.start_x_jitter_m = map.numberOr("start_x_jitter_m", 0.0, kNonNegative);
  r.start_y_jitter_m = map.numberOr("start_y_jitter_m", 0.0, kNonNegative);
  r.heading_jitter_rad = map.angleDegOr("heading_jitter_deg", 0.0, {0.0, 90.0});
  r.box_jitter_m = map.numberOr("box_jitter_m", 0.0, {0.0, 2.0});
  if (auto az = map.optional("sun_azimuth_deg")) {
    r.sun_azimuth = true;
    r.sun_azimuth_rad = spec::readDegreeRange(*az, {-360.0, 360.0});
  }
  if (auto el = map.optional("sun_elevation_deg")) {
    r.sun_elevation = true;
    r.sun_elevation_rad = spec::readDegreeRange(*el, {0.0, 90.0});
  }
  map.rejectUnknownKeys();
}

ScenarioSpec readScenario(const NodeRef& root) {
  MapReader map(root);
  ScenarioSpec s;
  s.source_file = root.file();
  s.name = map.string("name");
  const NodeRef world = map.required("world");
  s.world_file = spec::namedFile(world);
  s.world = loadNamed(world, [](const std::string& p) { return loadWorldSpec(p); });
  const NodeRef robot = map.required("robot");
  s.robot_file = spec::namedFile(robot);
  s.robot = loadNamed(robot, [](const std::string& p) { return loadRobotSpec(p); });
  const NodeRef lighting = map.required("lighting");
  s.lighting_name = std::filesystem::path(lighting.asString()).stem().string();
  s.lighting = loadNamed(lighting, [](const std::string& p) { return loadLighting(p); });
  if (auto overrides = map.optional("lighting_overrides"))
    spec::readLightingOverrides(*overrides, s.lighting);

  // The robot's own footprint bounds the obstacle avoidance and the wall gap.
  s.navigation.nd.footprint = {s.robot.footprint.front_m, s.robot.footprint.rear_m,
                               0.5 * s.robot.footprint.width_m};
  s.navigation.follow_wall.robot_half_width_m = 0.5 * s.robot.footprint.width_m;
  // Eqs. 9-10's v_max and w_max are "the maximum robot traversing / rotational velocity": the
  // robot's own limits, unless the scenario lowers them.
  s.navigation.velocity.max_linear_mps = s.robot.limits.max_speed_mps;
  s.navigation.velocity.max_angular_radps = s.robot.limits.max_turn_rate_radps;
  if (auto kinect = map.optional("kinect")) spec::readKinectOverrides(*kinect, s.kinect);
  if (auto navigation = map.optional("navigation")) {
    spec::readNavigationOverrides(*navigation, s);
  } else {
    checkNavigationFits(root, s);
  }
  const double half_width = 0.5 * s.world.corridor.width_m;

  MapReader start(map.required("start"));
  s.start.x_m = start.number("x_m", {0.0, s.world.exit_x_m, false, true});
  s.start.y_m = start.number("y_m", {-half_width, half_width});
  s.start.yaw_rad = start.angleDegOr("yaw_deg", 0.0, {-180.0, 180.0});
  start.rejectUnknownKeys();
  // The footprint must start clear of the walls (every corner, at the start heading) and of
  // every box.
  const double reach = std::max(s.robot.footprint.front_m, s.robot.footprint.rear_m);
  const double c = std::cos(s.start.yaw_rad), sn = std::sin(s.start.yaw_rad);
  for (const double along : {s.robot.footprint.front_m, -s.robot.footprint.rear_m}) {
    for (const double across : {-0.5, 0.5}) {
      const double y = s.start.y_m + sn * along + c * across * s.robot.footprint.width_m;
      if (std::abs(y) > half_width - s.world.skirting.thickness_m)
        map.required("start").fail("the robot's footprint overlaps a wall at this start");
    }
  }
  for (const auto& box : s.world.boxes) {
    const double clearance = std::hypot(box.x_m - s.start.x_m, box.y_m - s.start.y_m) -
                             0.5 * std::hypot(box.size_m[0], box.size_m[1]) -
                             std::hypot(reach, 0.5 * s.robot.footprint.width_m);
    if (clearance < 0.0)
      map.required("start").fail("the robot starts inside or against box '" + box.name + "'");
  }

  if (auto success = map.optional("success")) {
    MapReader m(*success);
    using R = SuccessRule;
    readFields<R>(m, s.success,
                  {{"time_limit_s", &R::time_limit_s, kPositive},
                   {"stuck_time_s", &R::stuck_time_s, kPositive},
                   {"stuck_progress_m", &R::stuck_progress_m, kNonNegative},
                   {"tipped_uprightness", &R::tipped_uprightness, {-1.0, 1.0}}});
  }
  if (auto seed = map.optional("seed")) s.seed = seed->asSeed();
  if (auto randomise = map.optional("randomise")) readRandomisation(*randomise, s.randomise);
  map.rejectUnknownKeys();
  return s;
}

}  // namespace

std::string namedFile(const NodeRef& node) {
  const std::filesystem::path base = std::filesystem::path(node.file()).parent_path();
  const std::string path = (base / node.asString()).lexically_normal().string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) node.fail("is a directory, not a file: " + path);
  if (!std::filesystem::is_regular_file(path, ec)) node.fail("no such file: " + path);
  return path;
}

void readLightingOverrides(const NodeRef& node, sensors::Lighting& light) {
  MapReader map(node);
  light.ambient_irradiance_w_m2 =
      map.numberOr("ambient_irradiance_w_m2", light.ambient_irradiance_w_m2, kNonNegative);
  light.sun_azimuth_rad = map.angleDegOr("sun_azimuth_deg", light.sun_azimuth_rad, {-360.0, 360.0});
  light.sun_elevation_rad =
      map.angleDegOr("sun_elevation_deg", light.sun_elevation_rad, {0.0, 90.0});
  light.sun_irradiance_w_m2 =
      map.numberOr("sun_irradiance_w_m2", light.sun_irradiance_w_m2, kNonNegative);
  map.rejectUnknownKeys();
}

void readKinectOverrides(const NodeRef& node, sensors::KinectParams& k) {
  MapReader map(node);
  if (auto r = map.optional("resolution")) {
    k.resolution = r->asChoice({"vga", "qvga"}) == "vga" ? sensors::KinectResolution::kVga
                                                         : sensors::KinectResolution::kQvga;
  }
  if (auto faults = map.optional("faults")) {
    MapReader f(*faults);
    readFields<sensors::KinectFaults>(
        f, k.faults,
        {{"disparity_quantisation", &sensors::KinectFaults::disparity_quantisation},
         {"axial_noise", &sensors::KinectFaults::axial_noise},
         {"lateral_noise", &sensors::KinectFaults::lateral_noise},
         {"range_limits", &sensors::KinectFaults::range_limits},
         {"grazing_dropout", &sensors::KinectFaults::grazing_dropout},
         {"edge_dropout", &sensors::KinectFaults::edge_dropout},
         {"projector_shadows", &sensors::KinectFaults::projector_shadows},
         {"light", &sensors::KinectFaults::light}});
  }
  using P = sensors::KinectParams;
  readFields<P>(map, k,
                {{"rate_hz", &P::rate_hz, {1.0, 120.0}},
                 {"threads", &P::threads, {1.0, 64.0}},
                 {"min_depth_m", &P::min_depth_m, kPositive},
                 {"max_depth_m", &P::max_depth_m, kPositive}});
  try {
    k.validate();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
}

void readNavigationOverrides(const NodeRef& node, ScenarioSpec& scenario) {
  readNavigation(node, scenario.navigation);
  checkNavigationFits(node, scenario);
}

UniformRange readDegreeRange(const NodeRef& node, Bounds bounds_deg) {
  const auto values = node.asNumbers<2>(bounds_deg);
  if (values[1] < values[0]) node.fail("expected [min, max] with min <= max");
  return {values[0] * kDegToRad, values[1] * kDegToRad};
}

ScenarioSpec loadScenarioSpec(const std::string& path) {
  return readScenario(NodeRef::loadFile(path));
}

ScenarioSpec parseScenarioSpec(const std::string& text, const std::string& file_name) {
  return readScenario(NodeRef::loadString(text, file_name));
}

}  // namespace corridor::sim::spec
