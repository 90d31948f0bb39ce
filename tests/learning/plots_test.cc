#include "agpush/learning/plots.h"

#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace agpush::learning {
namespace {

const std::vector<std::string> kClasses = {"topple", "translate", "rotate_left", "rotate_right"};

cv::Mat Load(const std::string& path) {
  cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  EXPECT_FALSE(image.empty()) << path;
  return image;
}

bool Near(const cv::Vec3b& bgr, const std::vector<int>& rgb, int tolerance) {
  return std::abs(bgr[2] - rgb[0]) <= tolerance && std::abs(bgr[1] - rgb[1]) <= tolerance &&
         std::abs(bgr[0] - rgb[2]) <= tolerance;
}

ConfusionMatrix TableIII() {
  ConfusionMatrix m(4, 4);
  m << 280, 50, 0, 0, 10, 410, 0, 0, 0, 0, 320, 0, 0, 0, 0, 270;
  return m;
}

TEST(WriteConfusionPng, ShadesEachCellByItsCountWithTheDarkestAtTheLargest) {
  const std::string path = test::MakeScratchDir() + "/agosf3.png";
  WriteConfusionPng(path, TableIII(), kClasses, "AGOSF-3, 10 x 10 CV (paper, Table III)");
  const cv::Mat image = Load(path);
  ASSERT_EQ(image.cols, kPlotWidth);
  ASSERT_EQ(image.rows, kPlotHeight);
  ASSERT_EQ(image.type(), CV_8UC3);
  // A pixel near each cell's corner shows the fill, clear of border and text.
  auto fill = [&](int r, int c) {
    const PixelRect rect = ConfusionCellRect(4, r, c);
    return image.at<cv::Vec3b>(rect.y + 4, rect.x + 4);
  };
  EXPECT_TRUE(Near(fill(1, 1), HeatmapRgb(1.0), 0));       // 410, the largest
  EXPECT_TRUE(Near(fill(0, 2), HeatmapRgb(0.0), 0));       // 0
  EXPECT_TRUE(Near(fill(0, 0), HeatmapRgb(280.0 / 410), 0));
  EXPECT_TRUE(Near(fill(1, 0), HeatmapRgb(10.0 / 410), 0));
  int darkest_r = -1, darkest_c = -1, darkest = 3 * 256;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const cv::Vec3b px = fill(r, c);
      if (px[0] + px[1] + px[2] < darkest) {
        darkest = px[0] + px[1] + px[2];
        darkest_r = r;
        darkest_c = c;
      }
    }
  }
  EXPECT_EQ(darkest_r, 1);
  EXPECT_EQ(darkest_c, 1);
  // The count is printed in the cell centre (white on dark, black on light).
  const PixelRect big = ConfusionCellRect(4, 1, 1);
  int text_pixels = 0;
  for (int y = big.y + big.height / 3; y < big.y + 2 * big.height / 3; ++y) {
    for (int x = big.x + big.width / 4; x < big.x + 3 * big.width / 4; ++x) {
      text_pixels += !Near(image.at<cv::Vec3b>(y, x), HeatmapRgb(1.0), 40);
    }
  }
  EXPECT_GT(text_pixels, 50);
}

TEST(WriteConfusionPng, RejectsBadInputAndUnwritablePaths) {
  const std::string dir = test::MakeScratchDir();
  EXPECT_THROW(WriteConfusionPng(dir + "/a.jpg", TableIII(), kClasses, "t"), std::invalid_argument);
  EXPECT_THROW(WriteConfusionPng(dir + "/a.png", TableIII(), {"a", "b"}, "t"), std::invalid_argument);
  EXPECT_THROW(WriteConfusionPng(dir + "/a.png", ConfusionMatrix(2, 3), {"a", "b"}, "t"), std::invalid_argument);
  EXPECT_THROW_MESSAGE(WriteConfusionPng(dir + "/missing/a.png", TableIII(), kClasses, "t"), std::runtime_error,
                       dir + "/missing/a.png: cannot write: No such file or directory");
}

// Rows of the image whose bar-coloured pixel count is non-zero, grouped into
// runs: one run per bar, with its width in pixels.
std::vector<int> BarWidths(const cv::Mat& image) {
  std::vector<int> widths;
  bool in_bar = false;
  for (int y = 0; y < image.rows; ++y) {
    int count = 0;
    for (int x = 0; x < image.cols; ++x) count += Near(image.at<cv::Vec3b>(y, x), ImportanceBarRgb(), 0);
    if (count > 0 && !in_bar) widths.push_back(count);
    in_bar = count > 0;
  }
  return widths;
}

TEST(WriteImportancePng, DrawsOneBarPerFeatureLongestFirstInProportion) {
  const std::string path = test::MakeScratchDir() + "/importance.png";
  WriteImportancePng(path, {{"agosf-3.l0.c0.centroid_y", 0.08f}, {"agosf-3.l1.c3.centroid_z", 0.04f}, {"b", 0.02f}},
                     "AGOSF-3: top importances");
  const cv::Mat image = Load(path);
  ASSERT_EQ(image.cols, kPlotWidth);
  ASSERT_EQ(image.rows, kPlotHeight);
  const std::vector<int> widths = BarWidths(image);
  ASSERT_EQ(widths.size(), 3u);
  EXPECT_NEAR(widths[0], 2.0 * widths[1], 2.0);
  EXPECT_NEAR(widths[1], 2.0 * widths[2], 2.0);
  EXPECT_GT(widths[2], 20);
}

TEST(WriteImportancePng, DrawsNegativeValuesLeftOfTheZeroLine) {
  // Raw permutation importance can be negative; bars keep their proportions.
  const std::string path = test::MakeScratchDir() + "/importance.png";
  WriteImportancePng(path, {{"a", 0.04f}, {"b", -0.02f}}, "t");
  const cv::Mat image = Load(path);
  const std::vector<int> widths = BarWidths(image);
  ASSERT_EQ(widths.size(), 2u);
  EXPECT_NEAR(widths[0], 2.0 * widths[1], 2.0);
  // The leftmost pixel column of each bar: b lies left of where a starts.
  std::vector<int> lefts;
  bool in_bar = false;
  for (int y = 0; y < image.rows; ++y) {
    int leftmost = -1;
    for (int x = 0; x < image.cols && leftmost < 0; ++x) {
      if (Near(image.at<cv::Vec3b>(y, x), ImportanceBarRgb(), 0)) leftmost = x;
    }
    if (leftmost >= 0 && !in_bar) lefts.push_back(leftmost);
    in_bar = leftmost >= 0;
  }
  ASSERT_EQ(lefts.size(), 2u);
  EXPECT_NEAR(lefts[1] + widths[1], lefts[0], 2.0);
}

TEST(WriteImportancePng, RejectsEmptyOrNonFiniteValues) {
  const std::string dir = test::MakeScratchDir();
  EXPECT_THROW(WriteImportancePng(dir + "/a.png", {}, "t"), std::invalid_argument);
  EXPECT_THROW(WriteImportancePng(dir + "/a.png", {{"a", std::numeric_limits<float>::infinity()}}, "t"),
               std::invalid_argument);
}

TEST(WriteLinePlotPng, DrawsEachSeriesInItsColourWhereItsValuesAre) {
  const std::string path = test::MakeScratchDir() + "/sweep.png";
  // Rising and falling lines that cross in the middle.
  const LineSeries rising{"agosf", {1, 2, 3, 4, 5, 6}, {0.5, 0.6, 0.7, 0.8, 0.9, 1.0}};
  const LineSeries falling{"omsegi", {1, 2, 3, 4, 5, 6}, {1.0, 0.9, 0.8, 0.7, 0.6, 0.5}};
  WriteLinePlotPng(path, "F1 against octree depth", "octree levels D", "macro F1", {rising, falling});
  const cv::Mat image = Load(path);
  ASSERT_EQ(image.cols, kPlotWidth);
  ASSERT_EQ(image.rows, kPlotHeight);
  // Mean row of each colour in the left fifth, right of the y axis: the
  // rising line starts low (large row), the falling one high.
  auto mean_row = [&](int series, int x0, int x1) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = x0; x < x1; ++x) {
        if (Near(image.at<cv::Vec3b>(y, x), SeriesRgb(series), 8)) {
          sum += y;
          ++n;
        }
      }
    }
    EXPECT_GT(n, 20) << "series " << series;
    return n > 0 ? sum / n : 0.0;
  };
  EXPECT_GT(mean_row(0, 100, 250), mean_row(1, 100, 250) + 200);
  EXPECT_NE(SeriesRgb(0), SeriesRgb(1));
}

TEST(WriteLinePlotPng, RejectsMalformedSeries) {
  const std::string dir = test::MakeScratchDir();
  EXPECT_THROW(WriteLinePlotPng(dir + "/a.png", "t", "x", "y", {}), std::invalid_argument);
  EXPECT_THROW(WriteLinePlotPng(dir + "/a.png", "t", "x", "y", {{"s", {1, 2}, {1}}}), std::invalid_argument);
  EXPECT_THROW(WriteLinePlotPng(dir + "/a.png", "t", "x", "y", {{"s", {1, NAN}, {1, 2}}}), std::invalid_argument);
  // A single point (zero range on both axes) still plots.
  EXPECT_NO_THROW(WriteLinePlotPng(dir + "/one.png", "t", "x", "y", {{"s", {3}, {0.5}}}));
  EXPECT_EQ(Load(dir + "/one.png").cols, kPlotWidth);
}

// The vertical extent of each run of columns holding series k's colour:
// one (top row, bottom row) per bar, left to right.
std::vector<std::pair<int, int>> BarExtents(const cv::Mat& image, int k) {
  std::vector<std::pair<int, int>> bars;
  bool in_bar = false;
  for (int x = 0; x < image.cols - 200; ++x) {  // left of the legend
    int lo = image.rows, hi = -1;
    for (int y = 0; y < image.rows; ++y) {
      if (Near(image.at<cv::Vec3b>(y, x), SeriesRgb(k), 0)) lo = std::min(lo, y), hi = std::max(hi, y);
    }
    if (hi >= 0 && !in_bar) bars.push_back({lo, hi});
    in_bar = hi >= 0;
  }
  return bars;
}

TEST(WriteBarChartPng, DrawsOneBarPerSeriesAndGroupInProportionFromZero) {
  const std::string path = test::MakeScratchDir() + "/bars.png";
  WriteBarChartPng(path, "success", "rate", {"topple", "translate"},
                   {{"planned", {0.9, 0.45}, {0.8, 0.3}, {0.95, 0.6}}, {"random", {0.3, 0.15}, {}, {}}});
  const cv::Mat image = Load(path);
  ASSERT_EQ(image.cols, kPlotWidth);
  const auto planned = BarExtents(image, 0), random = BarExtents(image, 1);
  ASSERT_EQ(planned.size(), 2u);
  ASSERT_EQ(random.size(), 2u);
  // Every bar stands on the same baseline; heights in proportion to the values.
  const int base = planned[0].second;
  for (const auto& b : {planned[1], random[0], random[1]}) EXPECT_EQ(b.second, base);
  const double unit = (base - planned[0].first) / 0.9;
  EXPECT_NEAR(base - planned[1].first, 0.45 * unit, 2);
  EXPECT_NEAR(base - random[0].first, 0.3 * unit, 2);
  EXPECT_NEAR(base - random[1].first, 0.15 * unit, 2);
}

TEST(WriteBarChartPng, RejectsMalformedSeries) {
  const std::string dir = test::MakeScratchDir();
  EXPECT_THROW_MESSAGE(WriteBarChartPng(dir + "/b.png", "t", "y", {"a", "b"}, {{"s", {1}, {}, {}}}),
                       std::invalid_argument, dir + "/b.png: series 's' needs 2 values (and as many lo and hi, or none)");
  EXPECT_THROW(WriteBarChartPng(dir + "/b.png", "t", "y", {"a"}, {{"s", {-1}, {}, {}}}), std::invalid_argument);
  EXPECT_THROW(WriteBarChartPng(dir + "/b.png", "t", "y", {"a"}, {{"s", {0.5}, {0.6}, {0.4}}}), std::invalid_argument);
  EXPECT_THROW(WriteBarChartPng(dir + "/b.png", "t", "y", {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::learning
