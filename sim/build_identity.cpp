#include "sim/build_identity.h"

#include <embree3/rtcore_config.h>

#include "sensors/kernel_paths.h"
#include "sim/build_commit.h"  // generated at every build by cmake/WriteBuildCommit.cmake

namespace corridor::sim {

namespace {

std::string compilerName() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

BuildIdentity identify() {
  const sensors::KernelPaths& paths = sensors::kernelPaths();
  return {CORRIDOR_BUILD_COMMIT, compilerName(),
          RTC_VERSION_STRING,    sensors::vectorIsaName(paths.vector),
          paths.embree_isa,      paths.arithmetic_class};
}

}  // namespace

const BuildIdentity& buildIdentity() {
  static const BuildIdentity identity = identify();
  return identity;
}

}  // namespace corridor::sim
