// Projector shadows along the rows, the projector's epipolar lines: the baseline sweep, and an
// AVX2 one that sweeps eight rows in the lanes of a vector. Both make the same comparisons of the
// same floats, so they write the same bytes.
#include "sensors/projector_shadows.h"

#include <immintrin.h>

#include <cstring>
#include <limits>

#include "sensors/kernel_paths.h"
#include "sensors/kinect_pixel_passes.h"

namespace corridor::sensors {

namespace {

constexpr float kTolerancePx = 1e-3f;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The sweep over `Rows` consecutive rows of projector columns (`width` apart) at once: each row's
// running extreme is a chain of dependent min (or max) operations, and interleaving the rows lets
// them overlap. The extreme is taken over every point (NaN compares false and leaves it), which
// equals taking it over the points not in shadow: a point in shadow lies beyond it.
template <bool kProjectorRight, int Rows>
void sweepProjectorShadows(const float* column, int width, std::uint8_t* shadowed) {
  constexpr float kStart = kProjectorRight ? kInfinity : -kInfinity;
  float extreme[Rows];
  for (int r = 0; r < Rows; ++r) extreme[r] = kStart;
  for (int k = 0; k < width; ++k) {
    const int u = kProjectorRight ? width - 1 - k : k;
    for (int r = 0; r < Rows; ++r) {
      const std::size_t i = static_cast<std::size_t>(r) * width + u;
      const float c = column[i];
      const float e = extreme[r];
      shadowed[i] = kProjectorRight ? c > e + kTolerancePx : c < e - kTolerancePx;
      extreme[r] = kProjectorRight ? (c < e ? c : e) : (c > e ? c : e);
    }
  }
}

template <bool kProjectorRight>
void sweepRows(const float* column, int width, int rows, std::uint8_t* shadowed) {
  constexpr int kInterleaved = 8;
  int r = 0;
  for (; r + kInterleaved <= rows; r += kInterleaved) {
    const std::size_t at = static_cast<std::size_t>(r) * width;
    sweepProjectorShadows<kProjectorRight, kInterleaved>(column + at, width, shadowed + at);
  }
  for (; r < rows; ++r) {
    const std::size_t at = static_cast<std::size_t>(r) * width;
    sweepProjectorShadows<kProjectorRight, 1>(column + at, width, shadowed + at);
  }
}

void markBaseline(const float* true_depth, int width, int rows, float fb, bool projector_right,
                  std::vector<float>& column, std::uint8_t* shadowed) {
  const auto count = static_cast<std::size_t>(rows) * width;
  column.resize(count);
  projectorColumns(true_depth, width, count, fb, column.data());
  if (projector_right) {
    sweepRows<true>(column.data(), width, rows, shadowed);
  } else {
    sweepRows<false>(column.data(), width, rows, shadowed);
  }
}

#if defined(__x86_64__)
#define CORRIDOR_SHADOWS_AVX2 __attribute__((target("avx2,bmi2")))

// Transposes the 8x8 block whose rows are m[0..7]: afterwards lane r of m[k] is what lane k of
// m[r] was.
CORRIDOR_SHADOWS_AVX2 inline void transpose8x8(__m256 (&m)[8]) {
  const __m256 t0 = _mm256_unpacklo_ps(m[0], m[1]), t1 = _mm256_unpackhi_ps(m[0], m[1]);
  const __m256 t2 = _mm256_unpacklo_ps(m[2], m[3]), t3 = _mm256_unpackhi_ps(m[2], m[3]);
  const __m256 t4 = _mm256_unpacklo_ps(m[4], m[5]), t5 = _mm256_unpackhi_ps(m[4], m[5]);
  const __m256 t6 = _mm256_unpacklo_ps(m[6], m[7]), t7 = _mm256_unpackhi_ps(m[6], m[7]);
  constexpr int kLow = _MM_SHUFFLE(1, 0, 1, 0), kHigh = _MM_SHUFFLE(3, 2, 3, 2);
  const __m256 s0 = _mm256_shuffle_ps(t0, t2, kLow), s1 = _mm256_shuffle_ps(t0, t2, kHigh);
  const __m256 s2 = _mm256_shuffle_ps(t1, t3, kLow), s3 = _mm256_shuffle_ps(t1, t3, kHigh);
  const __m256 s4 = _mm256_shuffle_ps(t4, t6, kLow), s5 = _mm256_shuffle_ps(t4, t6, kHigh);
  const __m256 s6 = _mm256_shuffle_ps(t5, t7, kLow), s7 = _mm256_shuffle_ps(t5, t7, kHigh);
  m[0] = _mm256_permute2f128_ps(s0, s4, 0x20);
  m[1] = _mm256_permute2f128_ps(s1, s5, 0x20);
  m[2] = _mm256_permute2f128_ps(s2, s6, 0x20);
  m[3] = _mm256_permute2f128_ps(s3, s7, 0x20);
  m[4] = _mm256_permute2f128_ps(s0, s4, 0x31);
  m[5] = _mm256_permute2f128_ps(s1, s5, 0x31);
  m[6] = _mm256_permute2f128_ps(s2, s6, 0x31);
  m[7] = _mm256_permute2f128_ps(s3, s7, 0x31);
}

// Eight rows (`width` a multiple of 8) swept together, one row per lane: each 8x8 block of
// projector columns is turned so that a vector holds one column of the eight rows, swept column
// by column with the baseline's operations (vmaxps(c, e) is `c > e ? c : e` and keeps e for a
// NaN c; vminps likewise), and the block of shadow masks turned back into rows of bytes.
template <bool kProjectorRight>
CORRIDOR_SHADOWS_AVX2 void sweepEightRowsAvx2(const float* true_depth, int width, float fb,
                                              std::uint8_t* shadowed) {
  const __m256 fb_lanes = _mm256_set1_ps(fb);
  const __m256 tolerance = _mm256_set1_ps(kTolerancePx);
  const __m256i lane_index = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256 extreme = _mm256_set1_ps(kProjectorRight ? kInfinity : -kInfinity);
  const int blocks = width / 8;
  for (int b = 0; b < blocks; ++b) {
    const int u0 = kProjectorRight ? width - 8 * (b + 1) : 8 * b;
    const __m256 u = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(u0), lane_index));
    __m256 block[8];
    for (int r = 0; r < 8; ++r) {
      const __m256 z = _mm256_loadu_ps(true_depth + static_cast<std::size_t>(r) * width + u0);
      block[r] = _mm256_sub_ps(u, _mm256_div_ps(fb_lanes, z));  // projectorColumns' u - fb / z
    }
    transpose8x8(block);
    for (int j = 0; j < 8; ++j) {
      const int k = kProjectorRight ? 7 - j : j;
      const __m256 c = block[k];
      if constexpr (kProjectorRight) {
        block[k] = _mm256_cmp_ps(c, _mm256_add_ps(extreme, tolerance), _CMP_GT_OQ);
        extreme = _mm256_min_ps(c, extreme);
      } else {
        block[k] = _mm256_cmp_ps(c, _mm256_sub_ps(extreme, tolerance), _CMP_LT_OQ);
        extreme = _mm256_max_ps(c, extreme);
      }
    }
    transpose8x8(block);
    for (int r = 0; r < 8; ++r) {
      const auto bits = static_cast<unsigned>(_mm256_movemask_ps(block[r]));
      const std::uint64_t bytes = _pdep_u64(bits, 0x0101010101010101ULL);  // bit k -> byte k
      std::memcpy(shadowed + static_cast<std::size_t>(r) * width + u0, &bytes, sizeof(bytes));
    }
  }
}

#endif

}  // namespace

void markProjectorShadowRows(const float* true_depth_m, int width, int rows, float fb,
                             bool projector_right, std::vector<float>& column,
                             std::uint8_t* shadowed, ShadowCode code) {
  int done = 0;
#if defined(__x86_64__)
  if (code == ShadowCode::kBest && width % 8 == 0 && vectorIsa() != VectorIsa::kBaseline) {
    for (; done + 8 <= rows; done += 8) {
      const std::size_t at = static_cast<std::size_t>(done) * width;
      if (projector_right) {
        sweepEightRowsAvx2<true>(true_depth_m + at, width, fb, shadowed + at);
      } else {
        sweepEightRowsAvx2<false>(true_depth_m + at, width, fb, shadowed + at);
      }
    }
  }
#endif
  if (done == rows) return;
  const std::size_t at = static_cast<std::size_t>(done) * width;
  markBaseline(true_depth_m + at, width, rows - done, fb, projector_right, column, shadowed + at);
}

}  // namespace corridor::sensors
