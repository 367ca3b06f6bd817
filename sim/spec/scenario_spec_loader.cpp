#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "sim/geometry/solar_position.h"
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

// Loads another spec file named by `node`, re-raising its errors unchanged (they name that file).
template <typename Loader>
auto loadNamed(const NodeRef& node, Loader&& loader) {
  return loader(spec::namedFile(node));
}

// Reads a parameter struct from its mapping through the struct's field list (nav/param_fields.h),
// so that a file is checked by the very bounds and rules that validate() checks. A key the file
// writes is read, converted from its written unit and checked at its own node; a field the file
// leaves out (or may not set) keeps its value and is checked too, failing at the nearest node the
// file wrote. finish() then rejects the keys no field asked for.
class FieldReader {
 public:
  /// Reads the mapping `map` (fails unless it is one).
  explicit FieldReader(const NodeRef& map) : map_(std::in_place, map), at_(map) {}

  /// A number: written as asNumber() or asInteger() reads it, held as written times the unit's
  /// factor, then checked against `bounds`.
  template <class T>
  void number(std::string_view key, T& value, nav::Unit unit, const nav::Bounds& bounds,
              nav::Access access = nav::Access::kFile) {
    constexpr bool kIntegral = std::is_integral_v<T>;
    const auto node = written(key, access);
    double shown = static_cast<double>(value) / nav::heldPerWritten(unit);
    if (node) {
      if constexpr (kIntegral) {
        value = static_cast<T>(
            node->asInteger(static_cast<int>(std::ceil(std::max(-1e9, bounds.min))),
                            static_cast<int>(std::floor(std::min(1e9, bounds.max)))));
        shown = static_cast<double>(value);
      } else {
        shown = node->asNumber();
        value = static_cast<T>(shown * nav::heldPerWritten(unit));
      }
    }
    // The converted value is checked, as validate() checks it: a float that overflows fails.
    if (bounds.contains(static_cast<double>(value))) return;
    fail(node, key,
         nav::describe(bounds, unit, kIntegral) + ", got " + nav::formatValue(shown, kIntegral));
  }

  /// A bool, when written.
  void flag(std::string_view key, bool& value, nav::Access access = nav::Access::kFile) {
    if (const auto node = written(key, access)) value = node->asBool();
  }

  /// An enumeration, written as one of its names.
  template <class E, std::size_t N>
  void choice(std::string_view key, E& value, const nav::Choice<E> (&choices)[N]) {
    const auto node = written(key, nav::Access::kFile);
    if (!node) return;
    std::vector<std::string> names;
    for (const nav::Choice<E>& c : choices) names.emplace_back(c.name);
    const std::string name = node->asChoice(names);
    for (const nav::Choice<E>& c : choices) {
      if (c.name == name) value = c.value;
    }
  }

  /// A nested struct, read from its own mapping through its own list (or checked as it is).
  template <class P>
  void group(std::string_view key, P& part, nav::Access access = nav::Access::kFile) {
    if (const auto node = written(key, access)) {
      FieldReader inner(*node);
      P::fields(part, inner);
      inner.finish();
    } else {
      FieldReader inner(at_, prefix_ + std::string(key) + ".");
      P::fields(part, inner);
    }
  }

  /// A rule across fields: fails at `key` (or, left out, at the nearest mapping written).
  template <class T>
  void check(std::string_view key, const T& value, bool ok, std::string_view rule) {
    if (ok) return;
    fail(written(key, nav::Access::kFile), key,
         std::string(rule) + ", got " + nav::formatValue(value, std::is_integral_v<T>));
  }

  /// Rejects the keys of the mapping that no field read.
  void finish() const {
    if (map_) map_->rejectUnknownKeys();
  }

 private:
  // A group the file leaves out: its fields are checked, errors pointing at `at`.
  FieldReader(NodeRef at, std::string prefix) : at_(std::move(at)), prefix_(std::move(prefix)) {}

  std::optional<NodeRef> written(std::string_view key, nav::Access access) {
    if (access == nav::Access::kCodeOnly || !map_) return std::nullopt;
    return map_->optional(std::string(key));
  }

  [[noreturn]] void fail(const std::optional<NodeRef>& node, std::string_view key,
                         const std::string& problem) const {
    if (node) node->fail(problem);
    at_.fail(prefix_ + std::string(key) + ": " + problem);
  }

  std::optional<MapReader> map_;  // empty for a group the file leaves out
  NodeRef at_;                    // where errors about fields the file did not write point
  std::string prefix_;            // the keys from at_ to this struct, each followed by '.'
};

// The keys of NavigationAdditions' switches, from its field list.
struct AdditionKeys {
  std::vector<std::string> keys;
  void flag(std::string_view key, const bool&, nav::Access = nav::Access::kFile) {
    keys.emplace_back(key);
  }
};

// paper_strict turns every addition off: an addition written true beside it in the same
// mapping contradicts it, and fails at that key.
void rejectAdditionsAgainstPaperStrict(const NodeRef& node) {
  MapReader navigation(node);
  const auto strict = navigation.optional("paper_strict");
  const auto additions = navigation.optional("additions");
  if (!strict || !additions || !strict->asBool() || !additions->node().IsMap()) return;
  AdditionKeys names;
  const nav::NavigationAdditions defaults;
  nav::NavigationAdditions::fields(defaults, names);
  MapReader written(*additions);
  for (const std::string& key : names.keys) {
    const auto value = written.optional(key);
    if (value && value->asBool()) {
      value->fail("cannot be true beside paper_strict: true, which turns every addition off");
    }
  }
}

// The paper states no client timeout: one written beside paper_strict contradicts it.
void rejectClientTimeoutAgainstPaperStrict(const NodeRef& node) {
  MapReader navigation(node);
  const auto strict = navigation.optional("paper_strict");
  const auto frame_loss = navigation.optional("frame_loss");
  if (!strict || !frame_loss || !strict->asBool() || !frame_loss->node().IsMap()) return;
  const auto timeout = MapReader(*frame_loss).optional("client_timeout_s");
  if (timeout && timeout->asNumber() > 0.0) {
    timeout->fail("cannot be set beside paper_strict: true (the paper states no client timeout)");
  }
}

// Applies a `navigation` mapping through NavigatorParams' field list.
void readNavigation(const NodeRef& node, nav::NavigatorParams& n) {
  FieldReader reader(node);
  nav::NavigatorParams::fields(n, reader);
  reader.finish();
  rejectAdditionsAgainstPaperStrict(node);
  rejectClientTimeoutAgainstPaperStrict(node);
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
  spec::readLighting(map.required("lighting"), s);
  if (auto overrides = map.optional("lighting_overrides"))
    spec::readLightingOverrides(*overrides, s);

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
  if (auto controller = map.optional("controller")) spec::readController(*controller, s.controller);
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

void turnSunToWorld(ScenarioSpec& scenario) {
  if (!scenario.sun_compass_azimuth_rad) return;
  scenario.lighting.sun_azimuth_rad =
      geometry::worldAzimuthRad(scenario.world.bearing_rad, *scenario.sun_compass_azimuth_rad);
}

void readLighting(const NodeRef& node, ScenarioSpec& scenario) {
  const LightingSpec lighting = loadLightingSpec(spec::namedFile(node));
  scenario.lighting_name = std::filesystem::path(node.asString()).stem().string();
  scenario.lighting = lighting.inWorld(scenario.world);
  scenario.sun_compass_azimuth_rad = lighting.sun_compass_azimuth_rad;
}

void readLightingOverrides(const NodeRef& node, ScenarioSpec& scenario) {
  MapReader map(node);
  sensors::Lighting& light = scenario.lighting;
  // A world-frame azimuth replaces the place-and-time one: moving worlds must not undo it.
  if (map.has("sun_azimuth_deg")) scenario.sun_compass_azimuth_rad.reset();
  light.ambient_spectral_irradiance_w_m2_nm =
      map.numberOr("ambient_spectral_irradiance_w_m2_nm", light.ambient_spectral_irradiance_w_m2_nm,
                   kNonNegative);
  light.sun_azimuth_rad = map.angleDegOr("sun_azimuth_deg", light.sun_azimuth_rad, {-360.0, 360.0});
  light.sun_elevation_rad =
      map.angleDegOr("sun_elevation_deg", light.sun_elevation_rad, {0.0, 90.0});
  light.sun_spectral_irradiance_w_m2_nm = map.numberOr(
      "sun_spectral_irradiance_w_m2_nm", light.sun_spectral_irradiance_w_m2_nm, kNonNegative);
  light.window_transmission =
      map.numberOr("window_transmission", light.window_transmission, {0.0, 1.0, false, false});
  map.rejectUnknownKeys();
}

void readKinectOverrides(const NodeRef& node, sensors::KinectParams& k) {
  FieldReader reader(node);
  sensors::KinectParams::fields(k, reader);
  reader.finish();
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
