#pragma once

#include "sensors/kernel_paths.h"

/// CORRIDOR_VECTOR_KERNEL(name, (parameters), (arguments)) defines `void name(parameters)` from
/// an always-inline `nameBody` whose loops are written to vectorise: the body is compiled three
/// times, for AVX-512, AVX2 and baseline x86-64, and each call runs the path kernelPaths()
/// chose (AVX2 on every CPU of the reference class unless CORRIDOR_VECTOR_ISA forces another).
/// The paths do the same IEEE operations (no FMA: the files build with -ffp-contract=off; no
/// approximate reciprocals without -ffast-math), and the golden-study test runs each of them and
/// compares the bytes. A dispatch of our own, rather than GCC's target_clones, so that a test can
/// choose the path and ThreadSanitizer sees no ifunc resolver.
#define CORRIDOR_AVX2_TARGET "avx2,fma,bmi,bmi2,lzcnt,movbe,popcnt,f16c"
#define CORRIDOR_AVX512_TARGET CORRIDOR_AVX2_TARGET ",avx512f,avx512vl,avx512bw,avx512dq,avx512cd"

#define CORRIDOR_VECTOR_KERNEL(name, parameters, arguments)                               \
  __attribute__((target(CORRIDOR_AVX512_TARGET))) static void name##OnAvx512 parameters { \
    name##Body arguments;                                                                 \
  }                                                                                       \
  CORRIDOR_VECTOR_KERNEL_FROM_AVX2(name, parameters, arguments, name##OnAvx512)

/// The same without an AVX-512 build: that path runs the AVX2 code (for a loop GCC 12 vectorises
/// for AVX2 but keeps scalar and branching when AVX-512 is enabled).
#define CORRIDOR_VECTOR_KERNEL_AVX2(name, parameters, arguments) \
  CORRIDOR_VECTOR_KERNEL_FROM_AVX2(name, parameters, arguments, name##OnAvx2)

#define CORRIDOR_VECTOR_KERNEL_FROM_AVX2(name, parameters, arguments, on_avx512)      \
  __attribute__((target(CORRIDOR_AVX2_TARGET))) static void name##OnAvx2 parameters { \
    name##Body arguments;                                                             \
  }                                                                                   \
  void name parameters {                                                              \
    switch (::corridor::sensors::vectorIsa()) {                                       \
      case ::corridor::sensors::VectorIsa::kAvx512:                                   \
        on_avx512 arguments;                                                          \
        return;                                                                       \
      case ::corridor::sensors::VectorIsa::kAvx2:                                     \
        name##OnAvx2 arguments;                                                       \
        return;                                                                       \
      case ::corridor::sensors::VectorIsa::kBaseline:                                 \
        break;                                                                        \
    }                                                                                 \
    name##Body arguments;                                                             \
  }
