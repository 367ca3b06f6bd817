#include <filesystem>

#include "sim/lighting_spec.h"
#include "sim/spec_fragments.h"
#include "sim/study_spec.h"
#include "sim/yaml_reader.h"

namespace corridor::sim {

namespace {

using yaml::MapReader;
using yaml::NodeRef;

StudyCondition readCondition(const NodeRef& node, const ScenarioSpec& base) {
  MapReader map(node);
  StudyCondition c;
  c.name = map.string("name");
  if (c.name.empty() || c.name.find_first_of(" \t\n\"/,") != std::string::npos) {
    map.required("name").fail(
        "a condition name must be a non-empty word (no spaces, quotes, commas or slashes)");
  }
  c.scenario = base;
  if (auto lighting = map.optional("lighting")) {
    c.scenario.lighting = loadLighting(spec::namedFile(*lighting));
    c.scenario.lighting_name = std::filesystem::path(lighting->asString()).stem().string();
  }
  if (auto overrides = map.optional("lighting_overrides")) {
    spec::readLightingOverrides(*overrides, c.scenario.lighting);
  }
  if (auto sun = map.optional("sun_range")) {
    MapReader s(*sun);
    auto& r = c.scenario.randomise;
    if (auto az = s.optional("azimuth_deg")) {
      r.sun_azimuth = true;
      r.sun_azimuth_rad = spec::readDegreeRange(*az, {-360.0, 360.0});
    }
    if (auto el = s.optional("elevation_deg")) {
      r.sun_elevation = true;
      r.sun_elevation_rad = spec::readDegreeRange(*el, {0.0, 90.0});
    }
    s.rejectUnknownKeys();
  }
  if (auto paper = map.optional("paper")) {
    MapReader p(*paper);
    c.paper.trials = p.required("trials").asInteger(1, 1000000);
    c.paper.successes = p.required("successes").asInteger(0, c.paper.trials);
    p.rejectUnknownKeys();
  }
  map.rejectUnknownKeys();
  return c;
}

StudySpec readStudy(const NodeRef& root) {
  MapReader map(root);
  StudySpec s;
  s.source_file = root.file();
  s.name = map.string("name");
  const ScenarioSpec base = loadScenarioSpec(spec::namedFile(map.required("scenario")));
  s.trials = map.required("trials").asInteger(1, 1000000);
  if (auto seed = map.optional("seed"))
    s.seed = static_cast<std::uint64_t>(seed->asInteger(0, 2147483647));
  if (auto worlds = map.optional("worlds")) {
    for (const NodeRef& w : worlds->elements())
      s.worlds.push_back(loadWorldSpec(spec::namedFile(w)));
  }
  const NodeRef conditions = map.required("conditions");
  for (const NodeRef& c : conditions.elements()) {
    s.conditions.push_back(readCondition(c, base));
    for (std::size_t k = 0; k + 1 < s.conditions.size(); ++k) {
      if (s.conditions[k].name == s.conditions.back().name) {
        MapReader(c).required("name").fail("the condition '" + s.conditions.back().name +
                                           "' is listed twice");
      }
    }
  }
  if (s.conditions.empty()) conditions.fail("a study needs at least one condition");
  map.rejectUnknownKeys();
  return s;
}

}  // namespace

StudySpec loadStudySpec(const std::string& path) { return readStudy(NodeRef::loadFile(path)); }

StudySpec parseStudySpec(const std::string& text, const std::string& file_name) {
  return readStudy(NodeRef::loadString(text, file_name));
}

}  // namespace corridor::sim
