#include "agpush/sim/table_surface.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace agpush::sim {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

std::vector<int> All(const Cloud& cloud) {
  std::vector<int> out(cloud.size());
  std::iota(out.begin(), out.end(), 0);
  return out;
}

// A slow ripple of ±3 mm, like the disparity pattern's lift of a table patch.
double Ripple(double x, double y) { return 0.003 * std::sin(2 * M_PI * x / 0.4) * std::cos(2 * M_PI * y / 0.5); }

// A 60 × 40 cm table at z = 0 sampled every 5 mm, lifted by the ripple.
Cloud RippledTable() {
  Cloud cloud;
  for (double x = -0.3; x <= 0.3 + 1e-9; x += 0.005)
    for (double y = 0.4; y <= 0.8 + 1e-9; y += 0.005)
      cloud.push_back(pcl::PointXYZ(static_cast<float>(x), static_cast<float>(y), static_cast<float>(Ripple(x, y))));
  return cloud;
}

// The correction follows the ripple: bilinear over 3 cm cells of a
// sinusoid 40 cm long is within 0.4 mm of it (cell means of a curved
// function plus the interpolation), where the plane alone is off by 3 mm.
TEST(FitTableSurface, FollowsASlowRippleOfTheTable) {
  const Cloud cloud = RippledTable();
  const TableSurface table = FitTableSurface(cloud, All(cloud), Eigen::Vector4d(0, 0, 1, 0), {});
  EXPECT_EQ(table.cols, 21);  // 60 cm / 3 cm cells, the last holding the edge
  EXPECT_EQ(table.rows, 14);
  EXPECT_NEAR(table.max_offset, 0.003, 0.0006);
  EXPECT_NEAR(table.min_offset, -0.003, 0.0006);
  double worst = 0;
  for (const auto& p : cloud) {
    if (std::abs(p.x) > 0.27 || p.y < 0.43 || p.y > 0.77) continue;  // the border cells clamp
    worst = std::max(worst, std::abs(table.Height(p.getVector3fMap().cast<double>())));
  }
  EXPECT_LT(worst, 0.0004);
  // A point 2 cm above the lifted table is 2 cm above it, not 2 cm + 3 mm.
  const double x = 0.1, y = 0.6;
  EXPECT_NEAR(table.Height(Eigen::Vector3d(x, y, Ripple(x, y) + 0.02)), 0.02, 0.0004);
}

// An object's lower rim (0 to band high, evenly spread) over a cell's table
// points leaves the cell's level where the table is: the mode, not the mean.
TEST(FitTableSurface, AnObjectsRimDoesNotLiftTheLevel) {
  Cloud cloud;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> in_cell(0.0, 0.03), rim(0.0, 0.01);
  for (int i = 0; i < 200; ++i)
    cloud.push_back(pcl::PointXYZ(static_cast<float>(in_cell(rng)), static_cast<float>(in_cell(rng)), 0.002f));
  for (int i = 0; i < 120; ++i) {
    cloud.push_back(pcl::PointXYZ(static_cast<float>(in_cell(rng)), static_cast<float>(in_cell(rng)),
                                  static_cast<float>(rim(rng))));
  }
  const TableSurface table = FitTableSurface(cloud, All(cloud), Eigen::Vector4d(0, 0, 1, 0), {});
  ASSERT_EQ(table.offset.size(), 1u);
  // Within the refine window (4 bins of 1 mm) some rim points stay in: 120
  // spread over 10 mm put ~9.6 of their ~108 in [0, 6] mm there.
  EXPECT_NEAR(table.offset[0], 0.002, 0.0006);
  // The plain mean of the candidates would be 200·2 + 120·5 mm over 320.
  EXPECT_GT(std::abs(table.offset[0] - (200 * 0.002 + 120 * 0.005) / 320), 0.0005);
}

// A cell with no table (under an object) takes the mean of its measured
// neighbours, ring by ring; a table with no candidate at all is the plane.
TEST(FitTableSurface, UnmeasuredCellsTakeTheirNeighboursLevel) {
  Cloud cloud;
  // 3 × 3 cells of 1 cm with levels 0, 1, 2 mm by column, each point well
  // inside its cell (the grid starts at the first point, the corner); the
  // middle cell empty.
  cloud.push_back(pcl::PointXYZ(0, 0, 0));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 10 && !(r == 1 && c == 1); ++k)
        cloud.push_back(pcl::PointXYZ(0.002f + 0.01f * c + 0.0006f * k, 0.002f + 0.01f * r + 0.0006f * k, 0.001f * c));
  TableSurfaceOptions options;
  options.cell_size = 0.01;
  const TableSurface table = FitTableSurface(cloud, All(cloud), Eigen::Vector4d(0, 0, 1, 0), options);
  ASSERT_EQ(table.cols, 3);
  ASSERT_EQ(table.rows, 3);
  EXPECT_NEAR(table.offset[4], 0.001, 1e-6);  // (3·0 + 2·1 + 3·2 mm) / 8
  EXPECT_NEAR(table.offset[3], 0.0, 1e-6);
  EXPECT_NEAR(table.offset[5], 0.002, 1e-6);

  Cloud high;
  high.push_back(pcl::PointXYZ(0, 0, 0.05f));
  const TableSurface none = FitTableSurface(high, All(high), Eigen::Vector4d(0, 0, 1, 0), options);
  EXPECT_EQ(none.offset, std::vector<float>{0});
  EXPECT_DOUBLE_EQ(none.Height(Eigen::Vector3d(1, 2, 0.05)), 0.05);
}

// A tilted plane: heights are along its unit normal, whatever the scale of
// the coefficients given.
TEST(FitTableSurface, HeightsAreAlongTheUnitNormalOfATiltedPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, 0, 1).normalized();
  Cloud cloud;
  for (double x = 0; x < 0.3; x += 0.005)
    for (double y = 0; y < 0.3; y += 0.005) {
      const Eigen::Vector3d p(x, y, -0.1 * x + 0.001);  // 1 mm above the plane along z
      cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    }
  const TableSurface table = FitTableSurface(cloud, All(cloud), Eigen::Vector4d(0.2, 0, 2, 0), {});
  EXPECT_NEAR(table.plane_W.head<3>().dot(n), 1.0, 1e-12);
  EXPECT_NEAR(table.min_offset, 0.001 * n.z(), 2e-5);
  EXPECT_NEAR(table.max_offset, 0.001 * n.z(), 2e-5);
  EXPECT_NEAR(table.Height(Eigen::Vector3d(0.1, 0.1, -0.01 + 0.001) + 0.03 * n), 0.03, 2e-5);
}

// Every point tested on its own: plane height, then the offset under it.
std::vector<int> AbovePerPoint(const TableSurface& table, const Eigen::Vector4d& plane, const Cloud& cloud,
                               const std::vector<int>& indices, double min_height) {
  std::vector<int> above;
  for (int i : indices) {
    const auto& p = cloud[static_cast<std::size_t>(i)];
    const double h = plane[0] * p.x + plane[1] * p.y + plane[2] * p.z + plane[3];
    if (h - table.Offset(p.getVector3fMap().cast<double>()) >= min_height) above.push_back(i);
  }
  return above;
}

// The rippled table with Kinect-like scatter (σ 2 mm), a tilted plane and
// a box standing on it, plus points placed on the threshold itself: at the
// offset under them plus min_height, and a float step either side, which
// only the exact test settles.
TEST(PointsAboveSurface, EqualsTheTestOfEveryPointOnItsOwn) {
  const Eigen::Vector4d plane = Eigen::Vector4d(0.02, -0.01, 1, -0.7).normalized();
  const Eigen::Vector3d n = plane.head<3>();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> scatter(0, 0.002);
  Cloud cloud;
  auto add = [&](double x, double y, double height) {
    const Eigen::Vector3d foot(x, y, (-plane[3] - plane[0] * x - plane[1] * y) / plane[2]);
    const Eigen::Vector3d p = foot + height * n;
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  };
  for (double x = -0.3; x <= 0.3; x += 0.003)
    for (double y = 0.4; y <= 0.8; y += 0.003) add(x, y, Ripple(x, y) + scatter(rng));
  for (double x = 0.0; x <= 0.06; x += 0.004)
    for (double h = 0.0; h <= 0.1; h += 0.004) add(x, 0.6, h);
  const TableSurface table = FitTableSurface(cloud, All(cloud), plane, {});
  ASSERT_GT(table.max_offset - table.min_offset, 0.003);
  const double min_height = 0.005;
  const std::size_t table_points = cloud.size();
  for (std::size_t i = 0; i < table_points; i += 97) {
    const Eigen::Vector3d p = cloud[i].getVector3fMap().cast<double>();
    const double h = plane.head<3>().dot(p) + plane[3];
    const Eigen::Vector3d on = p + (table.Offset(p) + min_height - h) * n;
    for (const float step : {-1.0f, 0.0f, 1.0f}) {
      pcl::PointXYZ q(static_cast<float>(on.x()), static_cast<float>(on.y()), static_cast<float>(on.z()));
      q.z = std::nextafter(q.z, q.z + step);
      cloud.push_back(q);
    }
  }
  const std::vector<int> all = All(cloud);
  const std::vector<int> expected = AbovePerPoint(table, plane, cloud, all, min_height);
  EXPECT_EQ(PointsAboveSurface(table, plane, cloud, all, min_height), expected);
  // Some on-threshold points land on each side, and the box is in.
  const auto on_threshold = std::count_if(expected.begin(), expected.end(),
                                          [&](int i) { return static_cast<std::size_t>(i) >= table_points; });
  EXPECT_GT(on_threshold, 0);
  EXPECT_LT(on_threshold, static_cast<long>(cloud.size() - table_points));
  // A subset in another order keeps that order.
  std::vector<int> some;
  for (int i = static_cast<int>(cloud.size()) - 1; i >= 0; i -= 7) some.push_back(i);
  EXPECT_EQ(PointsAboveSurface(table, plane, cloud, some, min_height), AbovePerPoint(table, plane, cloud, some, min_height));
}

// With no correction (one cell, offset 0) it is the plane test.
TEST(PointsAboveSurface, WithoutACorrectionIsThePlaneTest) {
  const Cloud cloud = RippledTable();
  TableSurface flat;
  const Eigen::Vector4d plane(0, 0, 1, 0);
  const std::vector<int> above = PointsAboveSurface(flat, plane, cloud, All(cloud), 0.002);
  std::vector<int> expected;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (static_cast<double>(cloud[i].z) >= 0.002) expected.push_back(static_cast<int>(i));
  EXPECT_EQ(above, expected);
  EXPECT_FALSE(expected.empty());
  flat.offset.clear();
  EXPECT_THROW_MESSAGE(PointsAboveSurface(flat, plane, cloud, All(cloud), 0.002), std::invalid_argument,
                       testing::HasSubstr("0 offsets for 1 x 1 cells"));
}

TEST(FitTableSurface, BadInputNamesTheFieldOrTheIndex) {
  const Cloud cloud = RippledTable();
  TableSurfaceOptions options;
  options.cell_size = 0.001;
  EXPECT_THROW_MESSAGE(FitTableSurface(cloud, All(cloud), Eigen::Vector4d(0, 0, 1, 0), options),
                       std::invalid_argument, testing::HasSubstr("cell_size"));
  options = {};
  options.min_cell_points = 0;
  EXPECT_THROW_MESSAGE(FitTableSurface(cloud, All(cloud), Eigen::Vector4d(0, 0, 1, 0), options),
                       std::invalid_argument, testing::HasSubstr("min_cell_points"));
  EXPECT_THROW_MESSAGE(FitTableSurface(cloud, {0, static_cast<int>(cloud.size())}, Eigen::Vector4d(0, 0, 1, 0), {}),
                       std::invalid_argument, testing::HasSubstr("index " + std::to_string(cloud.size())));
}

}  // namespace
}  // namespace agpush::sim
