#include "sensors/kernel_paths.h"

#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string_view>

namespace corridor::sensors {

namespace {

bool cpuHasX86_64V3() {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
         __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
}

bool cpuHasX86_64V4() {
  return cpuHasX86_64V3() && __builtin_cpu_supports("avx512f") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512cd");
}

std::string missingV3Features() {
  std::string missing;
  const auto note = [&missing](bool has, const char* feature) {
    if (!has) missing += (missing.empty() ? "" : ",") + std::string(feature);
  };
  note(__builtin_cpu_supports("avx2"), "avx2");
  note(__builtin_cpu_supports("fma"), "fma");
  note(__builtin_cpu_supports("bmi"), "bmi");
  note(__builtin_cpu_supports("bmi2"), "bmi2");
  return missing;
}

const char* environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : nullptr;
}

VectorIsa chooseVectorIsa(bool v3) {
  const char* forced = environment("CORRIDOR_VECTOR_ISA");
  if (forced == nullptr) return v3 ? VectorIsa::kAvx2 : VectorIsa::kBaseline;
  const std::string_view name = forced;
  if (name == "baseline") return VectorIsa::kBaseline;
  if (name == "avx2" && v3) return VectorIsa::kAvx2;
  if (name == "avx512" && cpuHasX86_64V4()) return VectorIsa::kAvx512;
  if (name == "avx2" || name == "avx512") {
    throw std::invalid_argument("CORRIDOR_VECTOR_ISA: this CPU cannot run '" + std::string(name) +
                                "'");
  }
  throw std::invalid_argument("CORRIDOR_VECTOR_ISA: expected avx512, avx2 or baseline, got '" +
                              std::string(name) + "'");
}

std::string chooseEmbreeIsa(bool v3) {
  const char* forced = environment("CORRIDOR_EMBREE_ISA");
  if (forced == nullptr) return v3 ? "avx2" : "sse4.2";
  const std::string name = forced;
  const bool known = name == "avx512" || name == "avx2" || name == "sse4.2" || name == "sse2";
  if (!known) {
    throw std::invalid_argument(
        "CORRIDOR_EMBREE_ISA: expected avx512, avx2, sse4.2 or sse2, got '" + name + "'");
  }
  const bool runs = name == "sse2" || (name == "sse4.2" && __builtin_cpu_supports("sse4.2")) ||
                    (name == "avx2" && v3) || (name == "avx512" && cpuHasX86_64V4());
  if (!runs) throw std::invalid_argument("CORRIDOR_EMBREE_ISA: this CPU cannot run '" + name + "'");
  return name;
}

KernelPaths decideKernelPaths() {
  KernelPaths paths;
  paths.reference_class = cpuHasX86_64V3();
  paths.arithmetic_class =
      paths.reference_class ? "x86-64-v3" : "outside-x86-64-v3 (lacks " + missingV3Features() + ")";
  paths.vector = chooseVectorIsa(paths.reference_class);
  paths.embree_isa = chooseEmbreeIsa(paths.reference_class);
  if (!paths.reference_class) {
    std::cerr << "corridor-sim: this CPU is outside the reference arithmetic class x86-64-v3 (it "
                 "lacks "
              << missingV3Features()
              << "): results may differ in their last bits from the README's and from other "
                 "machines'\n";
  }
  return paths;
}

}  // namespace

const KernelPaths& kernelPaths() {
  static const KernelPaths paths = decideKernelPaths();
  return paths;
}

VectorIsa vectorIsa() { return kernelPaths().vector; }

const char* vectorIsaName(VectorIsa isa) {
  switch (isa) {
    case VectorIsa::kAvx512:
      return "avx512";
    case VectorIsa::kAvx2:
      return "avx2";
    case VectorIsa::kBaseline:
      break;
  }
  return "baseline";
}

}  // namespace corridor::sensors
