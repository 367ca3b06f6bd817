#pragma once

#include <string>

namespace corridor::sensors {

/// The instruction sets the hand-vectorised passes are built for (see vector_clones.h).
enum class VectorIsa { kBaseline, kAvx2, kAvx512 };

/// Which code computes a frame, decided once per process from the CPU and two environment
/// variables: CORRIDOR_VECTOR_ISA (avx512, avx2, baseline) forces the vectorised passes' path and
/// CORRIDOR_EMBREE_ISA (avx512, avx2, sse4.2, sse2) Embree's kernels, so that tests can compare
/// every path on one machine. By default both are pinned to AVX2 on every CPU of the reference
/// class, whatever more the CPU offers.
struct KernelPaths {
  /// The vectorised passes' path.
  VectorIsa vector = VectorIsa::kBaseline;
  /// Embree's `isa=` device setting.
  std::string embree_isa;
  /// True on a CPU of the reference arithmetic class (x86-64-v3: AVX2, FMA, BMI2), where glibc's
  /// libm takes its FMA variants as well: every such CPU gives the same bits.
  bool reference_class = false;
  /// The arithmetic class's name, "x86-64-v3" or "outside-x86-64-v3 (<missing features>)".
  std::string arithmetic_class;
};

/// The paths of this process. Throws std::invalid_argument naming the variable when one of the
/// environment variables holds an unknown value or asks for an instruction set the CPU lacks.
/// Outside the reference class it says so once on stderr.
const KernelPaths& kernelPaths();

/// Shorthand for kernelPaths().vector.
VectorIsa vectorIsa();

/// The path's name as the environment variable spells it.
const char* vectorIsaName(VectorIsa isa);

}  // namespace corridor::sensors
