#pragma once

#include <string>
#include <vector>

#include "sim/experiment/study_report.h"
#include "sim/render/plot_files.h"
#include "sim/render/rgb_image.h"

namespace corridor::sim::render {

/// One point of a sweep plot: a condition's value on the sweep axis, its success rate and the
/// Wilson 95 % interval of that rate, and the counts behind them.
struct SweepPoint {
  double x = 0.0;     ///< the condition's sweep value
  double rate = 0.0;  ///< successes / trials, in [0, 1]
  double low = 0.0;   ///< Wilson 95 % interval, lower end
  double high = 1.0;  ///< Wilson 95 % interval, upper end
  int successes = 0;  ///< successful trials
  int trials = 0;     ///< trials run (at least 1)
};

/// The points of a sweep study's summaries: one per condition that has a sweep value and at least
/// one trial (a shard may own none of a condition's trials), sorted by sweep value.
[[nodiscard]] std::vector<SweepPoint> sweepPoints(
    const std::vector<experiment::ConditionSummary>& summaries);

/// Where a sweep plot puts its data: the plot area in pixels and the data ranges it spans. Split
/// out of the drawing so that tests can find a point's pixels.
struct SweepPlotFrame {
  int left = 0;         ///< x pixel of the plot area's left edge (x_min)
  int right = 0;        ///< x pixel of its right edge (x_max)
  int top = 0;          ///< y pixel of its top edge (rate 1)
  int bottom = 0;       ///< y pixel of its bottom edge (rate 0)
  double x_min = 0.0;   ///< sweep value at the left edge
  double x_max = 1.0;   ///< sweep value at the right edge
  double x_tick = 1.0;  ///< distance between x ticks, a "nice" 1, 2 or 5 times a power of ten

  /// The pixel column of sweep value `x`.
  [[nodiscard]] double px(double x) const;
  /// The pixel row of rate `rate` (0 at the bottom, 1 at the top).
  [[nodiscard]] double py(double rate) const;
};

/// The frame drawSweepPlot uses for `points` in a width x height image: the x range covers every
/// point with a margin, the y range is the whole of [0, 1]. Throws std::invalid_argument for no
/// points, a non-finite value, or an image too small for the axes.
[[nodiscard]] SweepPlotFrame sweepPlotFrame(const std::vector<SweepPoint>& points, int width,
                                            int height);

/// A label's rectangle in pixels.
struct LabelBox {
  double left = 0.0;
  double top = 0.0;
  double right = 0.0;
  double bottom = 0.0;
  /// Whether the two rectangles, each grown by `margin`, share any area.
  [[nodiscard]] bool intersects(const LabelBox& other, double margin = 0.0) const;
};

/// Where the plot writes each point's count ("7/10"), in the points' order: beside its dot, inside
/// the plot area, never on another label, and clear of every dot and interval bar where any place
/// near the dot is (it tries both sides, then further above and below).
[[nodiscard]] std::vector<LabelBox> sweepLabelBoxes(const std::vector<SweepPoint>& points,
                                                    const SweepPlotFrame& frame);

/// Draws success rate against the sweep axis with Cairo: a white image with `title` on top, a
/// legend, axes with ticks and tick labels, `x_label` under the x axis, and per point a dot at its
/// rate, a vertical bar with caps over its Wilson interval and its count where sweepLabelBoxes
/// puts it; consecutive rates are joined by a thin line. Throws as sweepPlotFrame does.
[[nodiscard]] RgbImage drawSweepPlot(const std::vector<SweepPoint>& points,
                                     const std::string& title, const std::string& x_label,
                                     int width = 960, int height = 600);

/// The same plot as `stem`.png, `stem`.svg and `stem`.pdf (see writePlotFiles), and which of
/// them were written. Throws std::invalid_argument as sweepPlotFrame does.
[[nodiscard]] PlotFiles writeSweepPlot(const std::vector<SweepPoint>& points,
                                       const std::string& title, const std::string& x_label,
                                       const std::string& stem, int width = 960, int height = 600);

}  // namespace corridor::sim::render
