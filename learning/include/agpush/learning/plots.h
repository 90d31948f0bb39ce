#pragma once
/// @file
/// PNG figures for reports, drawn with OpenCV (imgproc, Hershey fonts) and
/// written with imgcodecs: confusion heatmaps, importance bars as in the
/// paper's Fig. 4, and line plots for sweeps. Every figure is
/// kPlotWidth × kPlotHeight pixels, 8-bit colour.
///
/// Each writer throws std::invalid_argument for bad input (naming it) and
/// std::runtime_error naming the path when the file cannot be written. Files
/// are written to "<path>.tmp.<pid>" and renamed, so a failed run leaves an
/// earlier figure intact.

#include "agpush/learning/metrics.h"

#include <string>
#include <utility>
#include <vector>

namespace agpush::learning {

constexpr int kPlotWidth = 900;
constexpr int kPlotHeight = 700;

/// A rectangle in image pixels: columns x..x+width-1, rows y..y+height-1.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

/// Heatmap of counts: rows = truth, columns = prediction, each cell shaded
/// from white (0) to dark blue (the largest count) with its count printed.
/// `class_names` has one name per row.
void WriteConfusionPng(const std::string& path, const ConfusionMatrix& confusion,
                       const std::vector<std::string>& class_names, const std::string& title);

/// Where WriteConfusionPng draws cell (row, col) of an n × n matrix.
PixelRect ConfusionCellRect(int n_classes, int row, int col);

/// Colour (R, G, B) of a heatmap cell holding `fraction` (0..1) of the
/// largest count.
std::vector<int> HeatmapRgb(double fraction);

/// Horizontal bars, largest (first) at the top, with names and values, as
/// TopImportances returns them. Values must be finite; negative ones (raw
/// permutation importance) extend left of a zero line.
void WriteImportancePng(const std::string& path, const std::vector<std::pair<std::string, float>>& ranked,
                        const std::string& title);

/// Colour (R, G, B) of the importance bars.
std::vector<int> ImportanceBarRgb();

struct LineSeries {
  std::string name;      ///< legend entry
  std::vector<double> x; ///< finite, same length as y, >= 1 point
  std::vector<double> y;
  bool connect = true;   ///< false: markers only (a scatter), smaller
};

/// Lines with point markers, axes with ticks and labels, and a legend in a
/// column right of the plot.
void WriteLinePlotPng(const std::string& path, const std::string& title, const std::string& x_label,
                      const std::string& y_label, const std::vector<LineSeries>& series);

struct BarSeries {
  std::string name;            ///< legend entry
  std::vector<double> values;  ///< one per group, finite, >= 0
  /// Empty, or one interval per group drawn as a whisker (e.g. a 95 %
  /// confidence interval), lo <= hi, finite.
  std::vector<double> lo, hi;
};

/// Vertical bars, one cluster per group along x (named below it), one bar
/// per series in each cluster in SeriesRgb colours, rising from 0 on a y axis
/// up to max(1, the largest value or whisker), and a legend right of the plot.
void WriteBarChartPng(const std::string& path, const std::string& title, const std::string& y_label,
                      const std::vector<std::string>& groups, const std::vector<BarSeries>& series);

/// Colour (R, G, B) of series i (cycling through ten).
std::vector<int> SeriesRgb(int i);

}  // namespace agpush::learning
