#pragma once

#include <cstdint>
#include <vector>

namespace corridor::sensors {

/// Which code marks the shadows: the best the CPU runs, or the baseline x86-64 code (both give
/// the same bytes; the choice is there so that a test can compare them).
enum class ShadowCode { kBest, kBaseline };

/// Marks the surface points that the Kinect's IR projector cannot light, for `rows` consecutive
/// image rows of `width` pixels (`true_depth_m` and `shadowed` start at the first row's first
/// pixel; NaN depth: no point). The projector sits `fb` / f beside the camera on the same
/// baseline, so each image row is one of its epipolar lines: where the projector sees a point
/// is its projector column u - fb / z, and sweeping the row away from the projector, a point
/// whose projector column falls behind (by more than 1e-3 px) one already passed is hidden from
/// it. `projector_right`: the projector is on the camera's +x side. Writes 1 to `shadowed` for
/// such a point, 0 elsewhere. `column` is scratch.
void markProjectorShadowRows(const float* true_depth_m, int width, int rows, float fb,
                             bool projector_right, std::vector<float>& column,
                             std::uint8_t* shadowed, ShadowCode code = ShadowCode::kBest);

}  // namespace corridor::sensors
