#include "sim/render/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/render/bitmap_font.h"

namespace corridor::sim::render {

namespace {

// Every label at font scale 2: 10 x 16 pixel glyphs read well at the README's display width.
constexpr int kScale = 2;
constexpr int kMarginLeft = 90;  // room for "0.8" and a gap
constexpr int kMarginRight = 40;
constexpr int kMarginTop = 110;    // title, legend and the y axis label
constexpr int kMarginBottom = 80;  // tick labels and the x axis label
constexpr int kMinPlotSize = 100;

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{30, 30, 30};
constexpr Rgb kGrid{225, 225, 225};
constexpr Rgb kJoin{170, 185, 210};
constexpr Rgb kInterval{40, 110, 180};
constexpr Rgb kRate{205, 75, 25};

// 1, 2 or 5 times a power of ten, near span / 6: five to ten ticks, on round values.
double niceStep(double span) {
  const double raw = span / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double normalised = raw / magnitude;
  const double nice = normalised < 1.5   ? 1.0
                      : normalised < 3.5 ? 2.0
                      : normalised < 7.5 ? 5.0
                                         : 10.0;
  return nice * magnitude;
}

// A tick value with as many decimals as the step needs, so 0.1 * 3 prints as 0.3, not as the
// binary fraction's full expansion.
std::string tickLabel(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  // A tick at k * step that should be zero may come out as -1e-17: no "-0" label.
  if (std::abs(value) < 1e-6 * step) value = 0.0;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

int round(double v) { return static_cast<int>(std::lround(v)); }

}  // namespace

std::vector<SweepPoint> sweepPoints(const std::vector<experiment::ConditionSummary>& summaries) {
  std::vector<SweepPoint> points;
  for (const auto& s : summaries) {
    if (!s.sweep_value || s.trials == 0) continue;
    points.push_back(
        {*s.sweep_value, s.rate, s.wilson95.low, s.wilson95.high, s.successes, s.trials});
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const SweepPoint& a, const SweepPoint& b) { return a.x < b.x; });
  return points;
}

double SweepPlotFrame::px(double x) const {
  return left + (x - x_min) / (x_max - x_min) * (right - left);
}

double SweepPlotFrame::py(double rate) const { return bottom - rate * (bottom - top); }

SweepPlotFrame sweepPlotFrame(const std::vector<SweepPoint>& points, int width, int height) {
  if (points.empty()) throw std::invalid_argument("a sweep plot needs at least one point");
  SweepPlotFrame f;
  f.left = kMarginLeft;
  f.right = width - 1 - kMarginRight;
  f.top = kMarginTop;
  f.bottom = height - 1 - kMarginBottom;
  if (f.right - f.left < kMinPlotSize || f.bottom - f.top < kMinPlotSize) {
    throw std::invalid_argument(
        "a sweep plot needs at least " + std::to_string(kMarginLeft + kMarginRight + kMinPlotSize) +
        " x " + std::to_string(kMarginTop + kMarginBottom + kMinPlotSize) + " pixels, got " +
        std::to_string(width) + " x " + std::to_string(height));
  }
  double lo = points.front().x, hi = points.front().x;
  for (const auto& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.rate) || !std::isfinite(p.low) ||
        !std::isfinite(p.high)) {
      throw std::invalid_argument("a sweep point has a non-finite value");
    }
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
  }
  // One point (or all at one value) still needs an axis of some width around it.
  const double span = hi > lo ? hi - lo : std::max(1.0, 0.2 * std::abs(lo));
  const double pad = hi > lo ? 0.06 * span : 0.5 * span;
  f.x_min = lo - pad;
  f.x_max = hi + pad;
  f.x_tick = niceStep(f.x_max - f.x_min);
  return f;
}

RgbImage drawSweepPlot(const std::vector<SweepPoint>& points, const std::string& title,
                       const std::string& x_label, int width, int height) {
  const SweepPlotFrame f = sweepPlotFrame(points, width, height);
  RgbImage image(width, height, kBackground);
  const int glyph_h = kGlyphHeight * kScale;

  // Horizontal grid and y ticks every 0.2 of rate.
  for (int k = 0; k <= 5; ++k) {
    const double rate = 0.2 * k;
    const int y = round(f.py(rate));
    if (k > 0 && k < 5) image.drawLine(f.left, y, f.right, y, kGrid);
    image.drawLine(f.left - 6, y, f.left, y, kInk);
    const std::string label = tickLabel(rate, 0.2);
    drawText(image, f.left - 10 - textWidth(label, kScale), y - glyph_h / 2, label, kInk, kScale);
  }
  // x ticks on multiples of the step inside the range.
  for (double k = std::ceil(f.x_min / f.x_tick - 1e-9); k * f.x_tick <= f.x_max + 1e-9; k += 1) {
    const double value = k * f.x_tick;
    const int x = round(f.px(value));
    image.drawLine(x, f.bottom, x, f.bottom + 6, kInk);
    const std::string label = tickLabel(value, f.x_tick);
    drawText(image, x - textWidth(label, kScale) / 2, f.bottom + 12, label, kInk, kScale);
  }

  // The axes box under the data, so that a rate of 0 or 1 shows its dot on the edge.
  image.drawLine(f.left, f.top, f.right, f.top, kInk);
  image.drawLine(f.left, f.bottom, f.right, f.bottom, kInk);
  image.drawLine(f.left, f.top, f.left, f.bottom, kInk);
  image.drawLine(f.right, f.top, f.right, f.bottom, kInk);
  // The data: joining line first, so bars and dots stay on top of it.
  for (std::size_t i = 1; i < points.size(); ++i) {
    image.drawLine(f.px(points[i - 1].x), f.py(points[i - 1].rate), f.px(points[i].x),
                   f.py(points[i].rate), kJoin, 2.0);
  }
  for (const auto& p : points) {
    const double x = f.px(p.x);
    image.drawLine(x, f.py(p.low), x, f.py(p.high), kInterval, 3.0);
    image.drawLine(x - 7, f.py(p.low), x + 7, f.py(p.low), kInterval, 3.0);
    image.drawLine(x - 7, f.py(p.high), x + 7, f.py(p.high), kInterval, 3.0);
    image.disc(x, f.py(p.rate), 6.5, kRate);
    const std::string count = std::to_string(p.successes) + "/" + std::to_string(p.trials);
    // Beside the dot, clear of the bar's caps and of the plot's edges: under it for a high rate,
    // over it for a low one; left of it near the right edge.
    int label_x = round(x) + 10;
    if (label_x + textWidth(count, kScale) > f.right - 2)
      label_x = round(x) - 10 - textWidth(count, kScale);
    const int dot_y = round(f.py(p.rate));
    drawText(image, label_x, p.rate > 0.5 ? dot_y + 8 : dot_y - 8 - glyph_h, count, kInk, kScale);
  }

  // The words.
  drawText(image, (width - textWidth(title, kScale)) / 2, 14, title, kInk, kScale);
  const std::string legend = "dot: success rate (successes/trials)   bar: Wilson 95 % interval";
  drawText(image, (width - textWidth(legend, kScale)) / 2, 14 + 2 * glyph_h - 4, legend, kInterval,
           kScale);
  drawText(image, f.left - 60, f.top - glyph_h - 20, "success rate", kInk, kScale);
  drawText(image, (f.left + f.right - textWidth(x_label, kScale)) / 2, f.bottom + 16 + glyph_h + 12,
           x_label, kInk, kScale);
  return image;
}

}  // namespace corridor::sim::render
