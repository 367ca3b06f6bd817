#include "sim/render/success_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/render/cairo_plot.h"
#include "sim/render/text.h"

namespace corridor::sim::render {

namespace {

constexpr int kScale = kPlotTextScale;
constexpr int kMarginTop = 170;    // title, colour bar, legend and the panel names
constexpr int kMarginBottom = 80;  // tick labels and the x axis label
constexpr int kPanelLeft = 80;     // room for the y tick labels
constexpr int kPanelRight = 30;
constexpr int kMinGrid = 80;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{30, 30, 30};
constexpr Rgb kPaleInk{250, 250, 250};
constexpr Rgb kLow{247, 251, 255};  // rate 0
constexpr Rgb kHigh{8, 48, 107};    // rate 1
constexpr Rgb kConsistent{235, 125, 20};
constexpr Rgb kContour{210, 25, 25};

Rgb shade(double rate) {
  const auto mix = [&](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * std::clamp(rate, 0.0, 1.0)));
  };
  return {mix(kLow.r, kHigh.r), mix(kLow.g, kHigh.g), mix(kLow.b, kHigh.b)};
}

std::string valueLabel(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

double rateOf(const MapCell& c) { return static_cast<double>(c.successes) / c.trials; }

// The cell of `layout` at column i, row j, if any.
const MapCell* cellAt(const std::vector<MapCell>& cells, const MapPanelLayout& layout, int i,
                      int j) {
  for (const MapCell& c : cells) {
    if (c.point.panel == layout.panel && c.point.x == layout.xs[static_cast<std::size_t>(i)] &&
        c.point.y == layout.ys[static_cast<std::size_t>(j)]) {
      return &c;
    }
  }
  return nullptr;
}

// Each cell's shade; with `labels`, its outline (when the paper's count is consistent with it)
// and its count instead.
void paintCells(cairo_t* cr, const std::vector<MapCell>& cells, const MapPanelLayout& p,
                bool labels) {
  const double w = static_cast<double>(p.right - p.left) / p.xs.size();
  const double h = static_cast<double>(p.bottom - p.top) / p.ys.size();
  for (int i = 0; i < static_cast<int>(p.xs.size()); ++i) {
    for (int j = 0; j < static_cast<int>(p.ys.size()); ++j) {
      const MapCell* c = cellAt(cells, p, i, j);
      if (c == nullptr) continue;
      const double x0 = p.cellX(i) - w / 2, y0 = p.cellY(j) - h / 2;
      const double rate = rateOf(*c);
      if (!labels) {
        setColour(cr, shade(rate));
        cairo_rectangle(cr, x0, y0, w, h);
        cairo_fill(cr);
        continue;
      }
      if (c->fisher_p >= 0.05) {
        setColour(cr, kConsistent);
        cairo_set_line_width(cr, 4.0);
        cairo_rectangle(cr, x0 + 4, y0 + 4, w - 8, h - 8);
        cairo_stroke(cr);
      }
      const std::string count = std::to_string(c->successes) + "/" + std::to_string(c->trials);
      words(cr, p.cellX(i) - textWidth(count, kScale) / 2.0,
            p.cellY(j) - kGlyphHeight * kScale / 2.0, count, rate > 0.55 ? kPaleInk : kInk);
    }
  }
}

// Where the rate crosses `level` between two cell centres, as a fraction of the way from a to b;
// NaN when it does not (the level counts as above).
double crossing(double a, double b, double level) {
  if (std::isnan(a) || std::isnan(b) || (a >= level) == (b >= level)) return kNaN;
  return (level - a) / (b - a);
}

// The contour by marching squares over the cell centres: per square of four centres, the points
// where the rate crosses `level` on its edges, joined in pairs.
void paintContour(cairo_t* cr, const std::vector<MapCell>& cells, const MapPanelLayout& p,
                  double level) {
  const auto rate = [&](int i, int j) {
    const MapCell* c = cellAt(cells, p, i, j);
    return c == nullptr ? kNaN : rateOf(*c);
  };
  setColour(cr, kContour);
  cairo_set_line_width(cr, 3.0);
  for (int i = 0; i + 1 < static_cast<int>(p.xs.size()); ++i) {
    for (int j = 0; j + 1 < static_cast<int>(p.ys.size()); ++j) {
      // Corners counter-clockwise from the bottom left; edge k runs from corner k to k + 1.
      const std::array<std::array<int, 2>, 4> corner = {
          {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
      std::vector<std::array<double, 2>> points;
      for (int k = 0; k < 4; ++k) {
        const auto& a = corner[static_cast<std::size_t>(k)];
        const auto& b = corner[static_cast<std::size_t>((k + 1) % 4)];
        const double t = crossing(rate(a[0], a[1]), rate(b[0], b[1]), level);
        if (std::isnan(t)) continue;
        points.push_back({p.cellX(a[0]) + t * (p.cellX(b[0]) - p.cellX(a[0])),
                          p.cellY(a[1]) + t * (p.cellY(b[1]) - p.cellY(a[1]))});
      }
      for (std::size_t k = 0; k + 1 < points.size(); k += 2) {
        cairo_move_to(cr, points[k][0], points[k][1]);
        cairo_line_to(cr, points[k + 1][0], points[k + 1][1]);
      }
      cairo_stroke(cr);
    }
  }
}

void paintPanelAxes(cairo_t* cr, const MapPanelLayout& p, const std::string& x_label,
                    const std::string& y_label) {
  const double glyph_h = kGlyphHeight * kScale;
  setColour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, p.left + 0.5, p.top + 0.5, p.right - p.left, p.bottom - p.top);
  cairo_stroke(cr);
  for (int i = 0; i < static_cast<int>(p.xs.size()); ++i) {
    const std::string label = valueLabel(p.xs[static_cast<std::size_t>(i)]);
    words(cr, p.cellX(i) - textWidth(label, kScale) / 2.0, p.bottom + 10, label, kInk);
  }
  for (int j = 0; j < static_cast<int>(p.ys.size()); ++j) {
    const std::string label = valueLabel(p.ys[static_cast<std::size_t>(j)]);
    words(cr, p.left - 10 - textWidth(label, kScale), p.cellY(j) - glyph_h / 2.0, label, kInk);
  }
  words(cr, (p.left + p.right - textWidth(x_label, kScale)) / 2.0, p.bottom + 22 + glyph_h, x_label,
        kInk);
  words(cr, p.left - 70, p.top - glyph_h - 8, y_label, kInk);
  words(cr, (p.left + p.right - textWidth(p.panel, kScale)) / 2.0, p.top - 2 * glyph_h - 16,
        p.panel, kInk);
}

// The colour bar from rate 0 to 1 with the contour's level marked, and the legend beside it.
void paintKey(cairo_t* cr, int width, double level) {
  const double glyph_h = kGlyphHeight * kScale;
  const double left = 80, right = 380, top = 20 + 2 * glyph_h, bar_h = 14;
  for (int x = 0; x < static_cast<int>(right - left); ++x) {
    setColour(cr, shade(x / (right - left - 1)));
    cairo_rectangle(cr, left + x, top, 1, bar_h);
    cairo_fill(cr);
  }
  words(cr, left - 10 - textWidth("0", kScale), top - 1, "0", kInk);
  words(cr, right + 8, top - 1, "1  success rate", kInk);
  if (!std::isnan(level)) {
    const double x = left + level * (right - left);
    line(cr, x, top - 4, x, top + bar_h + 4, kContour, 3.0);
  }
  const std::string legend =
      std::isnan(level) ? "each cell: successes/trials"
                        : "each cell: successes/trials   red line: the paper's rate   orange box: "
                          "the paper's count not rejected (Fisher p >= 0.05)";
  words(cr, std::max(10.0, (width - textWidth(legend, kScale)) / 2.0), top + bar_h + 10, legend,
        kInk);
}

void paintMap(cairo_t* cr, const std::vector<MapCell>& cells,
              const std::vector<MapPanelLayout>& panels, const std::string& title,
              const std::string& x_label, const std::string& y_label, double level, int width) {
  setColour(cr, kBackground);
  cairo_paint(cr);
  words(cr, (width - textWidth(title, kScale)) / 2.0, 10, title, kInk);
  paintKey(cr, width, level);
  for (const MapPanelLayout& p : panels) {
    paintCells(cr, cells, p, false);
    if (!std::isnan(level)) paintContour(cr, cells, p, level);
    paintCells(cr, cells, p, true);
    paintPanelAxes(cr, p, x_label, y_label);
  }
}

}  // namespace

double MapPanelLayout::cellX(int i) const {
  return left + (i + 0.5) * (right - left) / static_cast<double>(xs.size());
}

double MapPanelLayout::cellY(int j) const {
  return bottom - (j + 0.5) * (bottom - top) / static_cast<double>(ys.size());
}

std::vector<MapCell> successMapCells(const std::vector<experiment::ConditionSummary>& summaries,
                                     const std::map<std::string, spec::MapPoint>& points) {
  std::vector<MapCell> cells;
  for (const auto& s : summaries) {
    const auto point = points.find(s.name);
    if (point == points.end() || s.trials == 0) continue;
    cells.push_back({point->second, s.successes, s.trials, s.fisher_p});
  }
  return cells;
}

double paperContourLevel(const std::vector<experiment::ConditionSummary>& summaries,
                         const std::map<std::string, spec::MapPoint>& points) {
  for (const auto& s : summaries) {
    if (points.count(s.name) != 0 && s.paper.successes >= 0 && s.paper.trials > 0) {
      return static_cast<double>(s.paper.successes) / s.paper.trials;
    }
  }
  return kNaN;
}

std::vector<MapPanelLayout> successMapLayout(const std::vector<MapCell>& cells, int width,
                                             int height) {
  if (cells.empty()) throw std::invalid_argument("a success map needs at least one cell");
  std::vector<MapPanelLayout> panels;
  for (const MapCell& c : cells) {
    auto it = std::find_if(panels.begin(), panels.end(),
                           [&](const MapPanelLayout& p) { return p.panel == c.point.panel; });
    if (it == panels.end()) {
      it = panels.insert(panels.end(), MapPanelLayout{});
      it->panel = c.point.panel;
    }
    it->xs.push_back(c.point.x);
    it->ys.push_back(c.point.y);
  }
  const int n = static_cast<int>(panels.size());
  const int panel_width = width / n;
  const int grid_width = panel_width - kPanelLeft - kPanelRight;
  const int grid_height = height - kMarginTop - kMarginBottom;
  if (grid_width < kMinGrid || grid_height < kMinGrid) {
    throw std::invalid_argument("a success map of " + std::to_string(n) +
                                " panels needs more than " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels");
  }
  for (int k = 0; k < n; ++k) {
    MapPanelLayout& p = panels[static_cast<std::size_t>(k)];
    for (auto* values : {&p.xs, &p.ys}) {
      std::sort(values->begin(), values->end());
      values->erase(std::unique(values->begin(), values->end()), values->end());
    }
    p.left = k * panel_width + kPanelLeft;
    p.right = p.left + grid_width;
    p.top = kMarginTop;
    p.bottom = kMarginTop + grid_height;
  }
  return panels;
}

RgbImage drawSuccessMap(const std::vector<MapCell>& cells, const std::string& title,
                        const std::string& x_label, const std::string& y_label, double level,
                        int width, int height) {
  const auto panels = successMapLayout(cells, width, height);
  return paintImage(width, height, [&](cairo_t* cr) {
    paintMap(cr, cells, panels, title, x_label, y_label, level, width);
  });
}

PlotFiles writeSuccessMap(const std::vector<MapCell>& cells, const std::string& title,
                          const std::string& x_label, const std::string& y_label, double level,
                          const std::string& stem, int width, int height) {
  const auto panels = successMapLayout(cells, width, height);
  return writePlotFiles(stem, width, height, [&](cairo_t* cr) {
    paintMap(cr, cells, panels, title, x_label, y_label, level, width);
  });
}

}  // namespace corridor::sim::render
