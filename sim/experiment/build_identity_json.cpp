#include "sim/experiment/build_identity_json.h"

#include "sim/experiment/build_identity.h"

namespace corridor::sim::experiment {

nlohmann::ordered_json buildIdentityJson() {
  const BuildIdentity& b = buildIdentity();
  nlohmann::ordered_json j;
  j["commit"] = b.commit;
  j["compiler"] = b.compiler;
  j["embree"] = b.embree_version;
  j["vector_isa"] = b.vector_isa;
  j["embree_isa"] = b.embree_isa;
  j["arithmetic_class"] = b.arithmetic_class;
  return j;
}

std::string arithmeticClassOf(const nlohmann::ordered_json& build) {
  if (!build.is_object() || !build.contains("arithmetic_class")) return "unrecorded";
  return build.at("arithmetic_class").get<std::string>();
}

}  // namespace corridor::sim::experiment
