#include <algorithm>

#include "sim/spec/spec_fragments.h"
#include "sim/spec/study_spec.h"
#include "sim/spec/yaml_reader.h"

namespace corridor::sim::spec {

namespace {

using yaml::MapReader;
using yaml::NodeRef;

// A label the plots write: non-empty printable ASCII (their font has no other letters).
std::string printableLabel(const NodeRef& node) {
  std::string label = node.asString();
  const bool printable =
      std::all_of(label.begin(), label.end(), [](char ch) { return ch >= ' ' && ch <= '~'; });
  if (label.empty() || !printable) {
    node.fail(
        "a plot label must be non-empty printable ASCII (the plot's font has no other letters)");
  }
  return label;
}

StudyCondition readCondition(const NodeRef& node, const ScenarioSpec& base) {
  MapReader map(node);
  StudyCondition c;
  c.name = map.string("name");
  if (c.name.empty() || c.name.find_first_of(" \t\n\"/,") != std::string::npos) {
    map.required("name").fail(
        "a condition name must be a non-empty word (no spaces, quotes, commas or slashes)");
  }
  c.scenario = base;
  if (auto lighting = map.optional("lighting")) spec::readLighting(*lighting, c.scenario);
  if (auto overrides = map.optional("lighting_overrides")) {
    spec::readLightingOverrides(*overrides, c.scenario);
  }
  if (auto sun = map.optional("sun_range")) {
    MapReader s(*sun);
    auto& r = c.scenario.randomise;
    const auto world_azimuth = s.optional("azimuth_deg");
    const auto compass_azimuth = s.optional("compass_azimuth_deg");
    if (world_azimuth && compass_azimuth) {
      compass_azimuth->fail("give azimuth_deg (in the world) or compass_azimuth_deg, not both");
    }
    if (world_azimuth || compass_azimuth) {
      r.sun_azimuth = true;
      r.sun_azimuth_compass = compass_azimuth.has_value();
      r.sun_azimuth_rad = spec::readDegreeRange(compass_azimuth ? *compass_azimuth : *world_azimuth,
                                                {-360.0, 360.0});
    }
    if (auto el = s.optional("elevation_deg")) {
      r.sun_elevation = true;
      r.sun_elevation_rad = spec::readDegreeRange(*el, {0.0, 90.0});
    }
    s.rejectUnknownKeys();
  }
  if (auto navigation = map.optional("navigation")) {
    spec::readNavigationOverrides(*navigation, c.scenario);
  }
  if (auto kinect = map.optional("kinect")) spec::readKinectOverrides(*kinect, c.scenario.kinect);
  if (auto controller = map.optional("controller")) {
    spec::readController(*controller, c.scenario.controller);
  }
  if (auto sweep = map.optional("sweep_value")) c.sweep_value = sweep->asNumber();
  if (auto point = map.optional("map")) {
    MapReader m(*point);
    c.map_point = MapPoint{printableLabel(m.required("panel")), m.required("x").asNumber(),
                           m.required("y").asNumber()};
    m.rejectUnknownKeys();
  }
  if (auto baseline = map.optional("baseline")) c.baseline = baseline->asString();
  if (auto paper = map.optional("paper")) {
    MapReader p(*paper);
    c.paper.trials = p.required("trials").asInteger(1, 1000000);
    c.paper.successes = p.required("successes").asInteger(0, c.paper.trials);
    p.rejectUnknownKeys();
  }
  map.rejectUnknownKeys();
  return c;
}

// Each baseline must name another condition of the study.
void checkBaselines(const NodeRef& nodes, const std::vector<StudyCondition>& conditions) {
  const std::vector<NodeRef> elements = nodes.elements();
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const std::string& baseline = conditions[i].baseline;
    if (baseline.empty()) continue;
    const bool known = std::any_of(conditions.begin(), conditions.end(),
                                   [&](const StudyCondition& c) { return c.name == baseline; });
    if (!known || baseline == conditions[i].name) {
      MapReader(elements[i])
          .required("baseline")
          .fail(known ? "a condition cannot be its own baseline"
                      : "no condition of the study is named '" + baseline + "'");
    }
  }
}

StudySpec readStudy(const NodeRef& root) {
  MapReader map(root);
  if (!map.has("conditions") && map.has("world") && map.has("robot")) {
    root.fail(
        "this is a scenario file, not a study (a study names a 'scenario' and lists "
        "'conditions'); run it with 'corridor-sim run'");
  }
  StudySpec s;
  s.source_file = root.file();
  s.name = map.string("name");
  if (auto axis = map.optional("sweep_axis")) s.sweep_axis = printableLabel(*axis);
  if (auto axes = map.optional("map_axes")) {
    MapReader a(*axes);
    s.map_x_axis = printableLabel(a.required("x"));
    s.map_y_axis = printableLabel(a.required("y"));
    a.rejectUnknownKeys();
  }
  ScenarioSpec base = loadScenarioSpec(spec::namedFile(map.required("scenario")));
  // The Kinect's settings for every condition, e.g. the same study at VGA.
  if (auto kinect = map.optional("kinect")) spec::readKinectOverrides(*kinect, base.kinect);
  s.trials = map.required("trials").asInteger(1, 1000000);
  if (auto seed = map.optional("seed")) s.seed = seed->asSeed();
  if (auto worlds = map.optional("worlds")) {
    for (const NodeRef& w : worlds->elements())
      s.worlds.push_back(loadWorldSpec(spec::namedFile(w)));
  }
  const NodeRef conditions = map.required("conditions");
  for (const NodeRef& c : conditions.elements()) {
    s.conditions.push_back(readCondition(c, base));
    const StudyCondition& added = s.conditions.back();
    for (std::size_t k = 0; k + 1 < s.conditions.size(); ++k) {
      if (s.conditions[k].name == added.name) {
        MapReader(c).required("name").fail("the condition '" + added.name + "' is listed twice");
      }
    }
    // A sweep is all or nothing: a plot with some conditions missing would mislead.
    if (!s.sweep_axis.empty() && !added.sweep_value) {
      c.fail("the study has a sweep_axis, so every condition needs a sweep_value");
    }
    if (s.sweep_axis.empty() && added.sweep_value) {
      MapReader(c).required("sweep_value").fail("a sweep_value needs the study's sweep_axis");
    }
    if (s.map_x_axis.empty() && added.map_point) {
      MapReader(c).required("map").fail("a map point needs the study's map_axes");
    }
    for (std::size_t k = 0; added.map_point && k + 1 < s.conditions.size(); ++k) {
      if (s.conditions[k].map_point == added.map_point) {
        MapReader(c).required("map").fail("condition '" + s.conditions[k].name +
                                          "' has the same panel, x and y");
      }
    }
    for (std::size_t k = 0; added.sweep_value && k + 1 < s.conditions.size(); ++k) {
      if (s.conditions[k].sweep_value == added.sweep_value) {
        MapReader(c)
            .required("sweep_value")
            .fail("condition '" + s.conditions[k].name + "' has the same sweep_value");
      }
    }
  }
  if (s.conditions.empty()) conditions.fail("a study needs at least one condition");
  checkBaselines(conditions, s.conditions);
  map.rejectUnknownKeys();
  return s;
}

}  // namespace

StudySpec loadStudySpec(const std::string& path) { return readStudy(NodeRef::loadFile(path)); }

StudySpec parseStudySpec(const std::string& text, const std::string& file_name) {
  return readStudy(NodeRef::loadString(text, file_name));
}

}  // namespace corridor::sim::spec
