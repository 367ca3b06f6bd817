#include <algorithm>
#include <cmath>
#include <set>

#include "sim/geometry/footprint_geometry.h"
#include "sim/spec/world_spec.h"
#include "sim/spec/yaml_reader.h"

namespace corridor::sim::spec {

const char* wallSideName(WallSide side) { return side == WallSide::kLeft ? "left" : "right"; }

namespace {

using yaml::kNonNegative;
using yaml::kPositive;
using yaml::MapReader;
using yaml::NodeRef;

std::string formatMetres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g m", value);
  return text;
}

WallSide readSide(MapReader& map) {
  return map.choice("wall", {"left", "right"}) == "left" ? WallSide::kLeft : WallSide::kRight;
}

CorridorSpec readCorridor(const NodeRef& node) {
  MapReader map(node);
  CorridorSpec c;
  c.length_m = map.number("length_m", kPositive);
  c.width_m = map.number("width_m", kPositive);
  c.wall_height_m = map.number("wall_height_m", kPositive);
  c.wall_thickness_m = map.numberOr("wall_thickness_m", c.wall_thickness_m, kPositive);
  map.rejectUnknownKeys();
  return c;
}

SkirtingSpec readSkirting(const NodeRef& node, const CorridorSpec& corridor) {
  MapReader map(node);
  SkirtingSpec s;
  s.height_m = map.number("height_m", kPositive);
  if (s.height_m >= corridor.wall_height_m) {
    map.required("height_m")
        .fail("must be below the wall height (" + formatMetres(corridor.wall_height_m) + ")");
  }
  s.thickness_m = map.number("thickness_m", kPositive);
  if (s.thickness_m >= 0.25 * corridor.width_m) {
    map.required("thickness_m")
        .fail("must be well under the corridor width (" + formatMetres(corridor.width_m) + ")");
  }
  map.rejectUnknownKeys();
  return s;
}

// The x-range [center - width/2, center + width/2] must lie inside the corridor.
void requireAlongCorridor(MapReader& map, double center_x_m, double width_m,
                          const CorridorSpec& corridor) {
  if (center_x_m - 0.5 * width_m < 0.0 || center_x_m + 0.5 * width_m > corridor.length_m) {
    map.required("center_x_m")
        .fail("spans x " + formatMetres(center_x_m - 0.5 * width_m) + " to " +
              formatMetres(center_x_m + 0.5 * width_m) + ", outside the wall (0 to " +
              formatMetres(corridor.length_m) + ")");
  }
}

BoxSpec readBox(const NodeRef& node, std::size_t index, const CorridorSpec& corridor,
                const SkirtingSpec& skirting) {
  MapReader map(node);
  BoxSpec b;
  b.where = node.location();
  b.name = map.stringOr("name", "box_" + std::to_string(index + 1));
  b.size_m = map.required("size_m").asNumbers<3>(kPositive);
  const auto position = map.required("position_m").asNumbers<2>();
  b.x_m = position[0];
  b.y_m = position[1];
  b.yaw_rad = map.angleDegOr("yaw_deg", 0.0, {-360.0, 360.0});
  b.mass_kg = map.numberOr("mass_kg", 0.0, kNonNegative);
  // Every footprint corner must stand on the corridor floor, clear of the skirting.
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const double hx = 0.5 * b.size_m[0], hy = 0.5 * b.size_m[1];
  const double half_free = 0.5 * corridor.width_m - skirting.thickness_m;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const double x = b.x_m + c * sx * hx - s * sy * hy;
      const double y = b.y_m + s * sx * hx + c * sy * hy;
      if (x < 0.0 || x > corridor.length_m || std::abs(y) > half_free + 1e-9) {
        map.required("position_m")
            .fail("the box reaches outside the corridor (a corner at x " + formatMetres(x) +
                  ", y " + formatMetres(y) + "; the floor between the skirting boards is x 0 to " +
                  formatMetres(corridor.length_m) + ", |y| <= " + formatMetres(half_free) + ")");
      }
    }
  }
  map.rejectUnknownKeys();
  return b;
}

// Whether the footprints of two boxes overlap. Touching is allowed (each footprint is shrunk by
// a micrometre); interpenetrating bodies would be thrown apart by the physics.
bool footprintsOverlap(const BoxSpec& a, const BoxSpec& b) {
  constexpr double kTouchM = 1e-6;
  auto footprint = [](const BoxSpec& box) {
    return geometry::rectangle({box.x_m, box.y_m}, box.yaw_rad, 0.5 * box.size_m[0] - kTouchM,
                               0.5 * box.size_m[1] - kTouchM);
  };
  return geometry::polygonDistance(footprint(a), footprint(b)) == 0.0;
}

WindowSpec readWindow(const NodeRef& node, std::size_t index, const CorridorSpec& corridor,
                      const SkirtingSpec& skirting) {
  MapReader map(node);
  WindowSpec w;
  w.where = node.location();
  w.name = map.stringOr("name", "window_" + std::to_string(index + 1));
  w.side = readSide(map);
  w.center_x_m = map.number("center_x_m");
  w.width_m = map.number("width_m", kPositive);
  requireAlongCorridor(map, w.center_x_m, w.width_m, corridor);
  w.sill_height_m = map.number("sill_height_m", kNonNegative);
  if (w.sill_height_m < skirting.height_m) {
    map.required("sill_height_m")
        .fail("must be at or above the skirting height (" + formatMetres(skirting.height_m) + ")");
  }
  w.height_m = map.number("height_m", kPositive);
  if (w.sill_height_m + w.height_m > corridor.wall_height_m) {
    map.required("height_m")
        .fail("the window's top (" + formatMetres(w.sill_height_m + w.height_m) +
              ") is above the wall (" + formatMetres(corridor.wall_height_m) + ")");
  }
  map.rejectUnknownKeys();
  return w;
}

DoorRecessSpec readDoorRecess(const NodeRef& node, std::size_t index,
                              const CorridorSpec& corridor) {
  MapReader map(node);
  DoorRecessSpec d;
  d.where = node.location();
  d.name = map.stringOr("name", "door_" + std::to_string(index + 1));
  d.side = readSide(map);
  d.center_x_m = map.number("center_x_m");
  d.width_m = map.number("width_m", kPositive);
  requireAlongCorridor(map, d.center_x_m, d.width_m, corridor);
  d.depth_m = map.number("depth_m", {0.0, 2.0, true, false});
  map.rejectUnknownKeys();
  return d;
}

PillarSpec readPillar(const NodeRef& node, std::size_t index, const CorridorSpec& corridor,
                      const SkirtingSpec& skirting) {
  MapReader map(node);
  PillarSpec p;
  p.where = node.location();
  p.name = map.stringOr("name", "pillar_" + std::to_string(index + 1));
  p.side = readSide(map);
  p.center_x_m = map.number("center_x_m");
  p.width_m = map.number("width_m", kPositive);
  requireAlongCorridor(map, p.center_x_m, p.width_m, corridor);
  p.depth_m = map.number("depth_m", kPositive);
  if (p.depth_m + skirting.thickness_m >= 0.5 * corridor.width_m) {
    map.required("depth_m").fail("a pillar may take at most half the corridor width (" +
                                 formatMetres(0.5 * corridor.width_m) + ")");
  }
  map.rejectUnknownKeys();
  return p;
}

// One stretch of wall taken by a window, door recess or pillar, for the overlap check.
struct WallFeature {
  const std::string* name;
  const char* kind;
  WallSide side;
  double x_min, x_max;
  const SpecLocation* where;
};

void rejectOverlappingFeatures(const WorldSpec& spec) {
  std::vector<WallFeature> features;
  for (const auto& w : spec.windows) {
    features.push_back({&w.name, "window", w.side, w.center_x_m - 0.5 * w.width_m,
                        w.center_x_m + 0.5 * w.width_m, &w.where});
  }
  for (const auto& d : spec.door_recesses) {
    features.push_back({&d.name, "door recess", d.side, d.center_x_m - 0.5 * d.width_m,
                        d.center_x_m + 0.5 * d.width_m, &d.where});
  }
  for (const auto& p : spec.pillars) {
    features.push_back({&p.name, "pillar", p.side, p.center_x_m - 0.5 * p.width_m,
                        p.center_x_m + 0.5 * p.width_m, &p.where});
  }
  for (std::size_t i = 0; i < features.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const auto& a = features[i];
      const auto& b = features[j];
      if (a.side == b.side && a.x_min < b.x_max && b.x_min < a.x_max) {
        throw SpecError(*a.where, std::string("this ") + a.kind + " overlaps " + b.kind + " '" +
                                      *b.name + "' on the " + wallSideName(a.side) + " wall");
      }
    }
  }
}

// The Kinect v1's 4 m maximum range: the stack never sees the walls end before the exit line.
constexpr double kExitRunoutM = 4.0;

// No trial is decided by where the walls end (a nanometre's slack forgives rounding: 5.1 - 1.1).
void requireExitRunout(MapReader& map, const WorldSpec& spec) {
  const double runout_m = spec.corridor.length_m - spec.exit_x_m;
  if (runout_m < kExitRunoutM - 1e-9) {
    map.required("exit_x_m")
        .fail("the walls must go on at least " + formatMetres(kExitRunoutM) +
              " past the exit line (they end " + formatMetres(runout_m) + " past it at length_m " +
              formatMetres(spec.corridor.length_m) + ")");
  }
}

void rejectDuplicateNames(const WorldSpec& spec) {
  std::set<std::string> names;
  auto check = [&](const std::string& name, const SpecLocation& where) {
    if (!names.insert(name).second) {
      SpecLocation at = where;
      at.key_path += ".name";
      throw SpecError(at, "the name '" + name + "' is already used in this world");
    }
  };
  for (const auto& b : spec.boxes) check(b.name, b.where);
  for (const auto& w : spec.windows) check(w.name, w.where);
  for (const auto& d : spec.door_recesses) check(d.name, d.where);
  for (const auto& p : spec.pillars) check(p.name, p.where);
}

WorldSpec readWorld(const NodeRef& root) {
  MapReader map(root);
  WorldSpec spec;
  spec.source_file = root.file();
  spec.name = map.string("name");
  spec.corridor = readCorridor(map.required("corridor"));
  spec.skirting = readSkirting(map.required("skirting"), spec.corridor);
  spec.entrance_x_m = map.number("entrance_x_m", {0.0, spec.corridor.length_m});
  spec.exit_x_m = map.number("exit_x_m", {0.0, spec.corridor.length_m});
  if (spec.exit_x_m <= spec.entrance_x_m) {
    map.required("exit_x_m")
        .fail("must be beyond entrance_x_m (" + formatMetres(spec.entrance_x_m) + ")");
  }
  requireExitRunout(map, spec);
  spec.bearing_rad = map.angleDegOr("bearing_deg", 0.0, {0.0, 360.0, false, true});
  if (auto boxes = map.optional("boxes")) {
    const auto items = boxes->elements();
    for (std::size_t i = 0; i < items.size(); ++i) {
      spec.boxes.push_back(readBox(items[i], i, spec.corridor, spec.skirting));
      for (std::size_t k = 0; k + 1 < spec.boxes.size(); ++k) {
        if (footprintsOverlap(spec.boxes[k], spec.boxes.back())) {
          MapReader(items[i])
              .required("position_m")
              .fail("the box overlaps box '" + spec.boxes[k].name + "'");
        }
      }
    }
  }
  if (auto windows = map.optional("windows")) {
    const auto items = windows->elements();
    for (std::size_t i = 0; i < items.size(); ++i) {
      spec.windows.push_back(readWindow(items[i], i, spec.corridor, spec.skirting));
    }
  }
  if (auto recesses = map.optional("door_recesses")) {
    const auto items = recesses->elements();
    for (std::size_t i = 0; i < items.size(); ++i) {
      spec.door_recesses.push_back(readDoorRecess(items[i], i, spec.corridor));
    }
  }
  if (auto pillars = map.optional("pillars")) {
    const auto items = pillars->elements();
    for (std::size_t i = 0; i < items.size(); ++i) {
      spec.pillars.push_back(readPillar(items[i], i, spec.corridor, spec.skirting));
    }
  }
  map.rejectUnknownKeys();
  rejectOverlappingFeatures(spec);
  rejectDuplicateNames(spec);
  return spec;
}

}  // namespace

WorldSpec loadWorldSpec(const std::string& path) { return readWorld(NodeRef::loadFile(path)); }

WorldSpec parseWorldSpec(const std::string& text, const std::string& file_name) {
  return readWorld(NodeRef::loadString(text, file_name));
}

}  // namespace corridor::sim::spec
