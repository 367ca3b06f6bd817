#include "sim/spec/lighting_spec.h"
#include "sim/spec/yaml_reader.h"

namespace corridor::sim::spec {

namespace {

sensors::Lighting readLighting(const yaml::NodeRef& root) {
  yaml::MapReader map(root);
  sensors::Lighting light;
  (void)map.string("name");
  light.ambient_irradiance_w_m2 = map.number("ambient_irradiance_w_m2", yaml::kNonNegative);
  if (auto sun = map.optional("sun")) {
    yaml::MapReader s(*sun);
    light.sun = true;
    light.sun_azimuth_rad = s.angleDeg("azimuth_deg", {-360.0, 360.0});
    light.sun_elevation_rad = s.angleDeg("elevation_deg", {0.0, 90.0});
    light.sun_irradiance_w_m2 = s.number("irradiance_w_m2", yaml::kNonNegative);
    s.rejectUnknownKeys();
  }
  map.rejectUnknownKeys();
  return light;
}

}  // namespace

sensors::Lighting loadLighting(const std::string& path) {
  return readLighting(yaml::NodeRef::loadFile(path));
}

sensors::Lighting parseLighting(const std::string& text, const std::string& file_name) {
  return readLighting(yaml::NodeRef::loadString(text, file_name));
}

}  // namespace corridor::sim::spec
