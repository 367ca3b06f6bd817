#include "sim/render/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "sim/render/cairo_plot.h"
#include "sim/render/cairo_typeface.h"
#include "sim/render/text.h"

namespace corridor::sim::render {

namespace {

// Every label at font scale 2: 10 x 16 pixel glyphs read well at the README's display width.
constexpr int kScale = kPlotTextScale;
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

constexpr double kLabelGap = 10.0;     // from a dot's centre to its label's near edge
constexpr double kLabelSpacing = 4.0;  // kept between a label and anything else

std::string countLabel(const SweepPoint& p) {
  return std::to_string(p.successes) + "/" + std::to_string(p.trials);
}

// A label's box with its top-left corner at (x, y).
LabelBox boxAt(double x, double y, const std::string& text) {
  return {x, y, x + textWidth(text, kScale), y + kGlyphHeight * kScale};
}

// Places that a label may take beside its dot, best first: below a high rate and above a low one
// (away from the bar's far end), right then left, then stepping further away vertically.
std::vector<LabelBox> candidates(const SweepPoint& p, const SweepPlotFrame& f) {
  const std::string text = countLabel(p);
  const double x = f.px(p.x), y = f.py(p.rate);
  const double w = textWidth(text, kScale), h = kGlyphHeight * kScale;
  // Just off the dot (radius 6.5, marked as 7) and the spacing kept from it.
  const double off_dot = 7.0 + kLabelSpacing + 1.0;
  const double below = y + off_dot, above = y - off_dot - h;
  const bool prefer_below = p.rate > 0.5;
  std::vector<LabelBox> boxes;
  for (int step = 0; step <= 12; ++step) {
    const double away = step * (h + kLabelSpacing);
    for (const double top :
         {prefer_below ? below + away : above - away, prefer_below ? above - away : below + away}) {
      boxes.push_back(boxAt(x + kLabelGap, top, text));
      boxes.push_back(boxAt(x - kLabelGap - w, top, text));
    }
  }
  return boxes;
}

// The dots, and the interval bars with their caps: what a label keeps clear of.
std::vector<LabelBox> dotBoxes(const std::vector<SweepPoint>& points, const SweepPlotFrame& f) {
  std::vector<LabelBox> boxes;
  for (const auto& p : points) {
    const double x = f.px(p.x), y = f.py(p.rate);
    boxes.push_back({x - 7.0, y - 7.0, x + 7.0, y + 7.0});
  }
  return boxes;
}

std::vector<LabelBox> barBoxes(const std::vector<SweepPoint>& points, const SweepPlotFrame& f) {
  std::vector<LabelBox> boxes;
  for (const auto& p : points) {
    const double x = f.px(p.x);
    boxes.push_back({x - 8.0, f.py(p.high) - 2.0, x + 8.0, f.py(p.low) + 2.0});
  }
  return boxes;
}

bool clearOf(const LabelBox& box, const std::vector<LabelBox>& others) {
  for (const auto& other : others) {
    if (box.intersects(other, kLabelSpacing)) return false;
  }
  return true;
}

bool insidePlot(const LabelBox& b, const SweepPlotFrame& f) {
  return b.left >= f.left + 2 && b.right <= f.right - 2 && b.top >= f.top + 2 &&
         b.bottom <= f.bottom - 2;
}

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

bool LabelBox::intersects(const LabelBox& other, double margin) const {
  return left < other.right + margin && other.left < right + margin &&
         top < other.bottom + margin && other.top < bottom + margin;
}

std::vector<LabelBox> sweepLabelBoxes(const std::vector<SweepPoint>& points,
                                      const SweepPlotFrame& frame) {
  const std::vector<LabelBox> dots = dotBoxes(points, frame);
  const std::vector<LabelBox> bars = barBoxes(points, frame);
  std::vector<LabelBox> placed;
  for (const auto& p : points) {
    const std::vector<LabelBox> options = candidates(p, frame);
    // First choice: next to the dot (the first two steps) and clear of every label, dot and bar;
    // else the nearest place clear of the labels and dots (crossing a neighbour's bar rather than
    // wandering off); else clear of the labels alone. The plot area holds all three.
    constexpr std::size_t kNearPlaces = 8;  // two steps of four places
    const auto first = [&](std::size_t count, auto&& fits) -> const LabelBox* {
      for (std::size_t k = 0; k < std::min(count, options.size()); ++k) {
        if (insidePlot(options[k], frame) && clearOf(options[k], placed) && fits(options[k]))
          return &options[k];
      }
      return nullptr;
    };
    const LabelBox* chosen =
        first(kNearPlaces, [&](const LabelBox& b) { return clearOf(b, dots) && clearOf(b, bars); });
    if (chosen == nullptr)
      chosen = first(options.size(), [&](const LabelBox& b) { return clearOf(b, dots); });
    if (chosen == nullptr) chosen = first(options.size(), [](const LabelBox&) { return true; });
    placed.push_back(chosen != nullptr ? *chosen : options.front());
  }
  return placed;
}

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

namespace {

void paintAxes(cairo_t* cr, const SweepPlotFrame& f) {
  for (int k = 0; k <= 5; ++k) {
    const double y = std::round(f.py(0.2 * k)) + 0.5;  // on pixel centres: crisp 1 px lines
    if (k > 0 && k < 5) line(cr, f.left, y, f.right, y, kGrid, 1.0);
    line(cr, f.left - 6, y, f.left, y, kInk, 1.0);
    const std::string label = tickLabel(0.2 * k, 0.2);
    words(cr, f.left - 10 - textWidth(label, kScale), y - kGlyphHeight * kScale / 2.0, label, kInk);
  }
  for (double k = std::ceil(f.x_min / f.x_tick - 1e-9); k * f.x_tick <= f.x_max + 1e-9; k += 1) {
    const double x = std::round(f.px(k * f.x_tick)) + 0.5;
    line(cr, x, f.bottom, x, f.bottom + 6, kInk, 1.0);
    const std::string label = tickLabel(k * f.x_tick, f.x_tick);
    words(cr, x - textWidth(label, kScale) / 2.0, f.bottom + 12, label, kInk);
  }
  setColour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.left + 0.5, f.top + 0.5, f.right - f.left, f.bottom - f.top);
  cairo_stroke(cr);
}

void paintData(cairo_t* cr, const std::vector<SweepPoint>& points, const SweepPlotFrame& f) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    line(cr, f.px(points[i - 1].x), f.py(points[i - 1].rate), f.px(points[i].x),
         f.py(points[i].rate), kJoin, 2.0);
  }
  for (const auto& p : points) {
    const double x = f.px(p.x);
    line(cr, x, f.py(p.low), x, f.py(p.high), kInterval, 3.0);
    line(cr, x - 7, f.py(p.low), x + 7, f.py(p.low), kInterval, 3.0);
    line(cr, x - 7, f.py(p.high), x + 7, f.py(p.high), kInterval, 3.0);
    setColour(cr, kRate);
    cairo_arc(cr, x, f.py(p.rate), 6.5, 0.0, 2.0 * M_PI);
    cairo_fill(cr);
  }
  const std::vector<LabelBox> labels = sweepLabelBoxes(points, f);
  for (std::size_t i = 0; i < points.size(); ++i) {
    words(cr, labels[i].left, labels[i].top, countLabel(points[i]), kInk);
  }
}

// The whole plot in pixel units on any Cairo surface: the PNG's, the SVG's and the PDF's.
void paintSweepPlot(cairo_t* cr, const std::vector<SweepPoint>& points, const std::string& title,
                    const std::string& x_label, const SweepPlotFrame& f, int width) {
  setColour(cr, kBackground);
  cairo_paint(cr);
  paintAxes(cr, f);
  paintData(cr, points, f);
  const double glyph_h = kGlyphHeight * kScale;
  words(cr, (width - textWidth(title, kScale)) / 2.0, 14, title, kInk);
  const std::string legend = "dot: success rate (successes/trials)   bar: Wilson 95 % interval";
  words(cr, (width - textWidth(legend, kScale)) / 2.0, 14 + 2 * glyph_h - 4, legend, kInterval);
  words(cr, f.left - 60, f.top - glyph_h - 20, "success rate", kInk);
  words(cr, (f.left + f.right - textWidth(x_label, kScale)) / 2.0, f.bottom + 16 + glyph_h + 12,
        x_label, kInk);
}

}  // namespace

RgbImage drawSweepPlot(const std::vector<SweepPoint>& points, const std::string& title,
                       const std::string& x_label, int width, int height) {
  const SweepPlotFrame f = sweepPlotFrame(points, width, height);
  return paintImage(width, height,
                    [&](cairo_t* cr) { paintSweepPlot(cr, points, title, x_label, f, width); });
}

PlotFiles writeSweepPlot(const std::vector<SweepPoint>& points, const std::string& title,
                         const std::string& x_label, const std::string& stem, int width,
                         int height) {
  const SweepPlotFrame f = sweepPlotFrame(points, width, height);
  return writePlotFiles(stem, width, height,
                        [&](cairo_t* cr) { paintSweepPlot(cr, points, title, x_label, f, width); });
}

}  // namespace corridor::sim::render
