#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/experiment/study_report.h"
#include "sim/render/plot_files.h"
#include "sim/render/rgb_image.h"
#include "sim/spec/study_spec.h"

namespace corridor::sim::render {

/// One cell of a success map: a condition's place on the grid, its count and its Fisher p
/// against the paper's count (NaN without one).
struct MapCell {
  spec::MapPoint point;
  int successes = 0;
  int trials = 0;
  double fisher_p = 0.0;
};

/// The cells of a map study's summaries: one per condition with a map point and at least one
/// trial, in the summaries' order.
[[nodiscard]] std::vector<MapCell> successMapCells(
    const std::vector<experiment::ConditionSummary>& summaries,
    const std::map<std::string, spec::MapPoint>& points);

/// The rate the map draws its contour at: the paper's successes / trials of the first mapped
/// condition that has a paper count; NaN when none has.
[[nodiscard]] double paperContourLevel(const std::vector<experiment::ConditionSummary>& summaries,
                                       const std::map<std::string, spec::MapPoint>& points);

/// Where one panel of a success map sits: its grid's pixel rectangle and the values of its
/// columns and rows. Split out of the drawing so that tests can find a cell's pixels.
struct MapPanelLayout {
  std::string panel;
  int left = 0;            ///< x pixel of the grid's left edge
  int right = 0;           ///< of its right edge
  int top = 0;             ///< y pixel of its top edge (the largest y value's row)
  int bottom = 0;          ///< of its bottom edge
  std::vector<double> xs;  ///< the columns' x values, ascending
  std::vector<double> ys;  ///< the rows' y values, ascending (bottom row first)

  /// The pixel centre of the cell in column `i` and row `j`.
  [[nodiscard]] double cellX(int i) const;
  /// See cellX.
  [[nodiscard]] double cellY(int j) const;
};

/// The panels drawSuccessMap draws for `cells` in a width x height image, side by side in the
/// order their names first appear. Throws std::invalid_argument for no cells or an image too
/// small for the panels.
[[nodiscard]] std::vector<MapPanelLayout> successMapLayout(const std::vector<MapCell>& cells,
                                                           int width, int height);

/// Draws the success rate over a two-axis grid with Cairo, one panel per panel name (in the
/// cells' order): each panel's columns are its distinct x values and its rows its distinct y
/// values (smallest at the bottom), equally spaced and labelled with the values; each cell is
/// shaded by its rate and carries its count; cells whose count the paper's is consistent with
/// (Fisher p >= 0.05) are outlined; the contour of rate `level` (linear between cell centres;
/// none for NaN) is drawn across the cells. A colour bar and a legend sit under the title.
/// Throws std::invalid_argument for no cells or an image too small for the panels.
[[nodiscard]] RgbImage drawSuccessMap(const std::vector<MapCell>& cells, const std::string& title,
                                      const std::string& x_label, const std::string& y_label,
                                      double level, int width = 1280, int height = 640);

/// The same map as `stem`.png, `stem`.svg and `stem`.pdf (see writePlotFiles), and which of them
/// were written. Throws as drawSuccessMap does.
[[nodiscard]] PlotFiles writeSuccessMap(const std::vector<MapCell>& cells, const std::string& title,
                                        const std::string& x_label, const std::string& y_label,
                                        double level, const std::string& stem, int width = 1280,
                                        int height = 640);

}  // namespace corridor::sim::render
