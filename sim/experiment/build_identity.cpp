#include "sim/experiment/build_identity.h"

#include "sensors/kernel_paths.h"
#include "sim/build_commit.h"  // generated at every build by cmake/WriteBuildCommit.cmake
#include "sim/casting/embree_ray_caster.h"

namespace corridor::sim::experiment {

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
  return {CORRIDOR_BUILD_COMMIT,    compilerName(),
          casting::embreeVersion(), sensors::vectorIsaName(paths.vector),
          paths.embree_isa,         paths.arithmetic_class};
}

}  // namespace

const BuildIdentity& buildIdentity() {
  static const BuildIdentity identity = identify();
  return identity;
}

}  // namespace corridor::sim::experiment
