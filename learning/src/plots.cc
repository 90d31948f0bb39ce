#include "agpush/learning/plots.h"

#include "agpush/figures/drawing.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace agpush::learning {
namespace {

using namespace figures;  // NOLINT: the shared drawing primitives

void PutTitle(cv::Mat& image, const std::string& title) {
  const double scale = FitScale(title, 0.8, 2, kPlotWidth - 40);
  PutText(image, title, kPlotWidth / 2, 28, scale, kBlack, 2, Align::kCenter);
}

// Text turned 90° counter-clockwise, centred at (x, y): the y-axis label.
void PutVerticalText(cv::Mat& image, const std::string& text, int x, int y, double scale) {
  const cv::Size size = TextSize(text, scale, 1);
  cv::Mat strip(size.height + 10, size.width + 4, CV_8UC3, kWhite);
  PutText(strip, text, 2, strip.rows / 2, scale, kBlack);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect target(x - turned.cols / 2, y - turned.rows / 2, turned.cols, turned.rows);
  const cv::Rect clipped = target & cv::Rect(0, 0, image.cols, image.rows);
  turned(cv::Rect(clipped.x - target.x, clipped.y - target.y, clipped.width, clipped.height))
      .copyTo(image(clipped));
}

// Widens an empty range [v, v] so that it can be drawn.
void WidenEmptyRange(double* lo, double* hi) {
  if (*hi - *lo >= 1e-12 * std::max(1.0, std::abs(*lo))) return;
  const double pad = std::abs(*lo) > 0 ? 0.1 * std::abs(*lo) : 1.0;
  *lo -= pad;
  *hi += pad;
}

// Tick positions at multiples of 1, 2 or 5 × 10^k inside [lo, hi] (lo < hi),
// about `target` intervals apart.
std::vector<double> NiceTicks(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double i = std::ceil(lo / step - 1e-9); i * step <= hi + step * 1e-9; i += 1) {
    ticks.push_back(std::abs(i) < 0.5 ? 0.0 : i * step);
  }
  return ticks;
}

std::string TickLabel(double value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", value);
  return buf;
}

std::string ValueLabel(float value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4f", value);
  return buf;
}

// Confusion layout: square cells under the title and column names, row names
// on the left.
constexpr int kConfusionTop = 130;
constexpr int kConfusionLeft = 230;
constexpr int kConfusionBottom = 50;

int ConfusionCellSize(int n) {
  const int by_width = (kPlotWidth - kConfusionLeft - 40) / n;
  const int by_height = (kPlotHeight - kConfusionTop - kConfusionBottom) / n;
  return std::max(1, std::min(by_width, by_height));
}

// A plot with its legend in a column on the right, so that the legend never
// hides the data: where the plot area lies for these legend entries.
struct LegendLayout {
  int left = 100, right = 0, top = 60, bottom = kPlotHeight - 80, legend_width = 0;
};
constexpr double kLegendScale = 0.5;

template <typename Series>
std::vector<std::string> SeriesNames(const std::vector<Series>& series) {
  std::vector<std::string> names;
  for (const Series& s : series) names.push_back(s.name);
  return names;
}

LegendLayout LayoutBesideLegend(const std::vector<std::string>& names) {
  int text = 0;
  for (const std::string& n : names) text = std::max(text, TextSize(n, kLegendScale, 1).width);
  LegendLayout l;
  l.legend_width = std::min(text, 260) + 50;
  l.right = kPlotWidth - l.legend_width - 30;
  return l;
}

// The legend box, one row per name; `symbol(k, x, y)` draws entry k's key
// in the 26 px from x, centred on row height y.
template <typename Symbol>
void DrawLegend(cv::Mat& image, const LegendLayout& l, const std::vector<std::string>& names, Symbol symbol) {
  const int row_height = 22;
  const cv::Rect box(l.right + 15, l.top, l.legend_width, row_height * static_cast<int>(names.size()) + 8);
  cv::rectangle(image, box, kAxis, 1);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int y = box.y + 4 + row_height * static_cast<int>(k) + row_height / 2;
    symbol(static_cast<int>(k), box.x + 8, y);
    PutText(image, names[k], box.x + 42, y, FitScale(names[k], kLegendScale, 1, l.legend_width - 48), kBlack);
  }
}

}  // namespace

std::vector<int> HeatmapRgb(double fraction) {
  // A white-to-navy ramp (ColorBrewer "Blues" end points).
  const double f = std::clamp(fraction, 0.0, 1.0);
  const int light[3] = {247, 251, 255}, dark[3] = {8, 48, 107};
  std::vector<int> rgb(3);
  for (int i = 0; i < 3; ++i) rgb[i] = static_cast<int>(std::lround(light[i] + f * (dark[i] - light[i])));
  return rgb;
}

std::vector<int> ImportanceBarRgb() { return {70, 130, 180}; }

std::vector<int> SeriesRgb(int i) {
  // Matplotlib's "tab10" palette: distinct under common colour blindness.
  static const int kPalette[10][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},
                                      {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
                                      {188, 189, 34},  {23, 190, 207}};
  const int k = ((i % 10) + 10) % 10;
  return {kPalette[k][0], kPalette[k][1], kPalette[k][2]};
}

PixelRect ConfusionCellRect(int n_classes, int row, int col) {
  if (n_classes < 1 || row < 0 || row >= n_classes || col < 0 || col >= n_classes) {
    throw std::invalid_argument("confusion cell (" + std::to_string(row) + ", " + std::to_string(col) +
                                ") is outside a " + std::to_string(n_classes) + "-class matrix");
  }
  const int cell = ConfusionCellSize(n_classes);
  return PixelRect{kConfusionLeft + col * cell, kConfusionTop + row * cell, cell, cell};
}

void WriteConfusionPng(const std::string& path, const ConfusionMatrix& confusion,
                       const std::vector<std::string>& class_names, const std::string& title) {
  CheckPngPath(path);
  const int n = static_cast<int>(confusion.rows());
  if (n == 0 || confusion.cols() != n) {
    throw std::invalid_argument(path + ": the confusion matrix must be square and non-empty, got " +
                                std::to_string(confusion.rows()) + "x" + std::to_string(confusion.cols()));
  }
  if (static_cast<int>(class_names.size()) != n) {
    throw std::invalid_argument(path + ": " + std::to_string(class_names.size()) + " class names for a " +
                                std::to_string(n) + "-class matrix");
  }
  if (confusion.minCoeff() < 0) throw std::invalid_argument(path + ": the confusion matrix has a negative count");

  cv::Mat image(kPlotHeight, kPlotWidth, CV_8UC3, kWhite);
  PutTitle(image, title);
  const int cell = ConfusionCellSize(n);
  const int max_count = std::max(1, confusion.maxCoeff());
  const PixelRect first = ConfusionCellRect(n, 0, 0);
  const int grid_width = n * cell;
  PutText(image, "Prediction", first.x + grid_width / 2, 64, 0.7, kBlack, 1, Align::kCenter);
  PutVerticalText(image, "Truth", 60, first.y + grid_width / 2, 0.7);
  for (int c = 0; c < n; ++c) {
    const double scale = FitScale(class_names[c], 0.6, 1, cell - 6);
    PutText(image, class_names[c], first.x + c * cell + cell / 2, kConfusionTop - 22, scale, kBlack, 1, Align::kCenter);
  }
  for (int r = 0; r < n; ++r) {
    const double scale = FitScale(class_names[r], 0.6, 1, kConfusionLeft - 60);
    PutText(image, class_names[r], kConfusionLeft - 10, first.y + r * cell + cell / 2, scale, kBlack, 1, Align::kRight);
    for (int c = 0; c < n; ++c) {
      const PixelRect rect = ConfusionCellRect(n, r, c);
      const double fraction = static_cast<double>(confusion(r, c)) / max_count;
      cv::rectangle(image, cv::Rect(rect.x, rect.y, rect.width, rect.height), Bgr(HeatmapRgb(fraction)), cv::FILLED);
      const std::string count = std::to_string(confusion(r, c));
      const double text_scale = FitScale(count, std::min(1.0, cell / 110.0), 2, cell - 8);
      PutText(image, count, rect.x + rect.width / 2, rect.y + rect.height / 2, text_scale,
              fraction > 0.5 ? kWhite : kBlack, 2, Align::kCenter);
    }
  }
  for (int i = 0; i <= n; ++i) {  // cell borders
    cv::line(image, {first.x, first.y + i * cell}, {first.x + grid_width, first.y + i * cell}, kAxis, 1);
    cv::line(image, {first.x + i * cell, first.y}, {first.x + i * cell, first.y + grid_width}, kAxis, 1);
  }
  WritePng(path, image);
}

void WriteImportancePng(const std::string& path, const std::vector<std::pair<std::string, float>>& ranked,
                        const std::string& title) {
  CheckPngPath(path);
  if (ranked.empty()) throw std::invalid_argument(path + ": no importances to plot");
  float max_value = 0, min_value = 0;
  for (const auto& [name, value] : ranked) {
    if (!std::isfinite(value)) {
      throw std::invalid_argument(path + ": importance of '" + name + "' must be finite, got " +
                                  std::to_string(value));
    }
    max_value = std::max(max_value, value);
    min_value = std::min(min_value, value);
  }

  cv::Mat image(kPlotHeight, kPlotWidth, CV_8UC3, kWhite);
  PutTitle(image, title);
  const int n = static_cast<int>(ranked.size());
  const int top = 60, bottom = kPlotHeight - 70, right = kPlotWidth - 90;
  int left = 0;
  double name_scale = std::min(0.55, 0.9 * (bottom - top) / n / 22.0);
  for (const auto& entry : ranked) left = std::max(left, TextSize(entry.first, name_scale, 1).width);
  left = std::min(left + 20, kPlotWidth / 2);
  // Permutation importance can be negative: the axis then starts below 0 and
  // bars grow left or right from the zero line.
  const double lo = min_value, hi = max_value > min_value ? max_value : min_value + 1.0;
  const std::vector<double> ticks = NiceTicks(lo, hi, 5);
  auto to_x = [&](double v) { return left + static_cast<int>(std::lround((v - lo) / (hi - lo) * (right - left))); };
  for (double t : ticks) {
    cv::line(image, {to_x(t), top}, {to_x(t), bottom}, kGrid, 1);
    cv::line(image, {to_x(t), bottom}, {to_x(t), bottom + 5}, kAxis, 1);
    PutText(image, TickLabel(t), to_x(t), bottom + 18, 0.45, kBlack, 1, Align::kCenter);
  }
  PutText(image, "variable importance", (left + right) / 2, bottom + 45, 0.6, kBlack, 1, Align::kCenter);
  const double slot = static_cast<double>(bottom - top) / n;
  const int bar_height = std::max(1, static_cast<int>(slot * 0.7));
  for (int i = 0; i < n; ++i) {
    const int middle = top + static_cast<int>(slot * (i + 0.5));
    const int zero = to_x(0), end = to_x(ranked[i].second);
    const int from = std::min(zero, end) + (zero <= end ? 1 : 0), to = std::max(zero, end);
    if (to > from) {
      cv::rectangle(image, cv::Rect(from, middle - bar_height / 2, to - from, bar_height), Bgr(ImportanceBarRgb()),
                    cv::FILLED);
    }
    const double scale = FitScale(ranked[i].first, name_scale, 1, left - 14);
    PutText(image, ranked[i].first, left - 8, middle, scale, kBlack, 1, Align::kRight);
    PutText(image, ValueLabel(ranked[i].second), std::max(zero, end) + 5, middle, std::min(0.45, name_scale), kAxis);
  }
  cv::line(image, {left, top}, {left, bottom}, kAxis, 1);
  if (lo < 0) cv::line(image, {to_x(0), top}, {to_x(0), bottom}, kAxis, 1);
  cv::line(image, {left, bottom}, {right, bottom}, kAxis, 1);
  WritePng(path, image);
}

namespace {

// The data range of a line plot.
struct PlotRange {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
};

// The range of all the series' points, which must be finite and come in
// (x, y) pairs.
PlotRange CheckedLineRange(const std::string& path, const std::vector<LineSeries>& series) {
  PlotRange r;
  for (const LineSeries& s : series) {
    if (s.x.empty() || s.x.size() != s.y.size()) {
      throw std::invalid_argument(path + ": series '" + s.name + "' has " + std::to_string(s.x.size()) + " x and " +
                                  std::to_string(s.y.size()) + " y values; need the same number, >= 1");
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        throw std::invalid_argument(path + ": series '" + s.name + "' point " + std::to_string(i) + " is not finite");
      }
      r.x_lo = std::min(r.x_lo, s.x[i]);
      r.x_hi = std::max(r.x_hi, s.x[i]);
      r.y_lo = std::min(r.y_lo, s.y[i]);
      r.y_hi = std::max(r.y_hi, s.y[i]);
    }
  }
  return r;
}

// Pads the data range so that markers clear the axes.
void PadRange(PlotRange* r) {
  WidenEmptyRange(&r->x_lo, &r->x_hi);
  WidenEmptyRange(&r->y_lo, &r->y_hi);
  const double x_pad = 0.03 * (r->x_hi - r->x_lo), y_pad = 0.03 * (r->y_hi - r->y_lo);
  r->x_lo -= x_pad;
  r->x_hi += x_pad;
  r->y_lo -= y_pad;
  r->y_hi += y_pad;
}

// Where a line plot's data land in the image.
struct LineFrame {
  PlotRange range;
  int left, right, top, bottom;
  cv::Point ToPixel(double x, double y) const {
    const double u = (x - range.x_lo) / (range.x_hi - range.x_lo), v = (y - range.y_lo) / (range.y_hi - range.y_lo);
    return cv::Point(left + static_cast<int>(std::lround(u * (right - left))),
                     bottom - static_cast<int>(std::lround(v * (bottom - top))));
  }
};

// The grid, ticks, frame and axis labels.
void DrawLineAxes(cv::Mat& image, const LineFrame& f, const std::string& x_label, const std::string& y_label) {
  const PlotRange& r = f.range;
  for (double t : NiceTicks(r.x_lo, r.x_hi, 8)) {
    const cv::Point p = f.ToPixel(t, r.y_lo);
    cv::line(image, {p.x, f.top}, {p.x, f.bottom}, kGrid, 1);
    cv::line(image, {p.x, f.bottom}, {p.x, f.bottom + 5}, kAxis, 1);
    PutText(image, TickLabel(t), p.x, f.bottom + 18, 0.45, kBlack, 1, Align::kCenter);
  }
  for (double t : NiceTicks(r.y_lo, r.y_hi, 6)) {
    const cv::Point p = f.ToPixel(r.x_lo, t);
    cv::line(image, {f.left, p.y}, {f.right, p.y}, kGrid, 1);
    cv::line(image, {f.left - 5, p.y}, {f.left, p.y}, kAxis, 1);
    PutText(image, TickLabel(t), f.left - 9, p.y, 0.45, kBlack, 1, Align::kRight);
  }
  cv::rectangle(image, cv::Rect(f.left, f.top, f.right - f.left + 1, f.bottom - f.top + 1), kAxis, 1);
  PutText(image, x_label, (f.left + f.right) / 2, f.bottom + 48, 0.6, kBlack, 1, Align::kCenter);
  PutVerticalText(image, y_label, 22, (f.top + f.bottom) / 2, 0.6);
}

void DrawLineSeries(cv::Mat& image, const LineFrame& f, const std::vector<LineSeries>& series) {
  for (std::size_t k = 0; k < series.size(); ++k) {
    const cv::Scalar colour = Bgr(SeriesRgb(static_cast<int>(k)));
    const LineSeries& s = series[k];
    for (std::size_t i = 1; s.connect && i < s.x.size(); ++i) {
      cv::line(image, f.ToPixel(s.x[i - 1], s.y[i - 1]), f.ToPixel(s.x[i], s.y[i]), colour, 2, cv::LINE_AA);
    }
    const int radius = s.connect ? 4 : 2;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      cv::circle(image, f.ToPixel(s.x[i], s.y[i]), radius, colour, cv::FILLED, cv::LINE_AA);
    }
  }
}

}  // namespace

void WriteLinePlotPng(const std::string& path, const std::string& title, const std::string& x_label,
                      const std::string& y_label, const std::vector<LineSeries>& series) {
  CheckPngPath(path);
  if (series.empty()) throw std::invalid_argument(path + ": no series to plot");
  PlotRange range = CheckedLineRange(path, series);
  PadRange(&range);

  cv::Mat image(kPlotHeight, kPlotWidth, CV_8UC3, kWhite);
  PutTitle(image, title);
  const std::vector<std::string> names = SeriesNames(series);
  const LegendLayout layout = LayoutBesideLegend(names);
  const LineFrame frame{range, layout.left, layout.right, layout.top, layout.bottom};
  DrawLineAxes(image, frame, x_label, y_label);
  DrawLineSeries(image, frame, series);
  DrawLegend(image, layout, names, [&](int k, int x, int y) {
    const cv::Scalar colour = Bgr(SeriesRgb(k));
    cv::line(image, {x, y}, {x + 26, y}, colour, 2, cv::LINE_AA);
    cv::circle(image, {x + 13, y}, 4, colour, cv::FILLED, cv::LINE_AA);
  });
  WritePng(path, image);
}

namespace {

void CheckBarSeries(const std::string& path, std::size_t groups, const std::vector<BarSeries>& series) {
  if (groups == 0 || series.empty()) throw std::invalid_argument(path + ": no groups or no series to draw");
  for (const BarSeries& s : series) {
    const bool whiskers = !s.lo.empty() || !s.hi.empty();
    if (s.values.size() != groups || (whiskers && (s.lo.size() != groups || s.hi.size() != groups))) {
      throw std::invalid_argument(path + ": series '" + s.name + "' needs " + std::to_string(groups) +
                                  " values (and as many lo and hi, or none)");
    }
    for (std::size_t g = 0; g < groups; ++g) {
      const bool bad_whisker = whiskers && !(std::isfinite(s.lo[g]) && std::isfinite(s.hi[g]) && s.lo[g] <= s.hi[g]);
      if (!std::isfinite(s.values[g]) || s.values[g] < 0 || bad_whisker) {
        throw std::invalid_argument(path + ": series '" + s.name + "' group " + std::to_string(g) +
                                    ": values must be finite and >= 0, whiskers finite with lo <= hi");
      }
    }
  }
}

}  // namespace

void WriteBarChartPng(const std::string& path, const std::string& title, const std::string& y_label,
                      const std::vector<std::string>& groups, const std::vector<BarSeries>& series) {
  CheckPngPath(path);
  CheckBarSeries(path, groups.size(), series);
  double y_hi = 1;
  for (const BarSeries& s : series) {
    for (double v : s.values) y_hi = std::max(y_hi, v);
    for (double v : s.hi) y_hi = std::max(y_hi, v);
  }
  cv::Mat image(kPlotHeight, kPlotWidth, CV_8UC3, kWhite);
  PutTitle(image, title);
  const std::vector<std::string> names = SeriesNames(series);
  const LegendLayout layout = LayoutBesideLegend(names);
  const int left = layout.left, right = layout.right, top = layout.top, bottom = layout.bottom;
  auto to_y = [&](double v) { return bottom - static_cast<int>(std::lround(v / y_hi * (bottom - top))); };
  for (double t : NiceTicks(0, y_hi, 6)) {
    cv::line(image, {left, to_y(t)}, {right, to_y(t)}, kGrid, 1);
    cv::line(image, {left - 5, to_y(t)}, {left, to_y(t)}, kAxis, 1);
    PutText(image, TickLabel(t), left - 9, to_y(t), 0.45, kBlack, 1, Align::kRight);
  }
  cv::rectangle(image, cv::Rect(left, top, right - left + 1, bottom - top + 1), kAxis, 1);
  PutVerticalText(image, y_label, 22, (top + bottom) / 2, 0.6);
  const int n = static_cast<int>(series.size());
  const double group_width = static_cast<double>(right - left) / static_cast<double>(groups.size());
  const int bar = std::max(2, static_cast<int>(0.8 * group_width / n));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int x0 = left + static_cast<int>(std::lround(group_width * (g + 0.5))) - bar * n / 2;
    for (int k = 0; k < n; ++k) {
      const BarSeries& s = series[static_cast<std::size_t>(k)];
      const int x = x0 + k * bar;
      const cv::Scalar colour = Bgr(SeriesRgb(k));
      cv::rectangle(image, cv::Point(x + 1, to_y(s.values[g])), cv::Point(x + bar - 2, bottom - 1), colour, cv::FILLED);
      if (s.lo.empty()) continue;
      const int mid = x + bar / 2;
      cv::line(image, {mid, to_y(s.lo[g])}, {mid, to_y(s.hi[g])}, kBlack, 1);
      for (double v : {s.lo[g], s.hi[g]}) cv::line(image, {mid - bar / 4, to_y(v)}, {mid + bar / 4, to_y(v)}, kBlack, 1);
    }
    const int centre = left + static_cast<int>(std::lround(group_width * (g + 0.5)));
    PutText(image, groups[g], centre, bottom + 20, FitScale(groups[g], 0.5, 1, static_cast<int>(group_width) - 4),
            kBlack, 1, Align::kCenter);
  }
  DrawLegend(image, layout, names, [&](int k, int x, int y) {
    cv::rectangle(image, cv::Point(x, y - 6), cv::Point(x + 26, y + 6), Bgr(SeriesRgb(k)), cv::FILLED);
  });
  WritePng(path, image);
}

}  // namespace agpush::learning
