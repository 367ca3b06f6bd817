#pragma once

/// CORRIDOR_VECTOR_CLONES marks a function whose loops are written to vectorise: it is compiled
/// three times, for AVX-512 (x86-64-v4), AVX2 and baseline x86-64, and the loader picks the best
/// the CPU runs. The clones do the same IEEE operations (no FMA where the caller builds with
/// -ffp-contract=off, no approximate reciprocals without -ffast-math), so their results are
/// bit-identical whichever runs.
///
/// ThreadSanitizer instruments the clones' ifunc resolver, which runs during relocation, before
/// its runtime exists, and crashes there: its build uses the baseline code only.
#if defined(__SANITIZE_THREAD__)
#define CORRIDOR_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CORRIDOR_THREAD_SANITIZER 1
#endif
#endif

#if defined(CORRIDOR_THREAD_SANITIZER)
#define CORRIDOR_VECTOR_CLONES
#define CORRIDOR_VECTOR_CLONES_AVX2
#else
#define CORRIDOR_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
/// CORRIDOR_VECTOR_CLONES_AVX2 is the same without the AVX-512 clone, for a loop that GCC 12
/// vectorises with -march=x86-64-v4 but not in an arch=x86-64-v4 clone (a min or max reduction
/// over doubles: the clone stays scalar and branches).
#define CORRIDOR_VECTOR_CLONES_AVX2 __attribute__((target_clones("avx2", "default")))
#endif
