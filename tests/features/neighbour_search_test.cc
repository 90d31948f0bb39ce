#include "agpush/features/neighbour_search.h"

#include "agpush/features/object_cloud.h"

#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <numeric>

namespace agpush::features {
namespace {

float SquaredDistance(const pcl::PointXYZ& a, const pcl::PointXYZ& b) {
  float s = 0;
  for (int d = 0; d < 3; ++d) s += (a.data[d] - b.data[d]) * (a.data[d] - b.data[d]);
  return s;
}

// Every point of the cloud in (squared distance, index) order from q.
std::vector<std::pair<float, int>> AllByDistance(const pcl::PointCloud<pcl::PointXYZ>& cloud, const pcl::PointXYZ& q) {
  std::vector<std::pair<float, int>> all;
  for (std::size_t i = 0; i < cloud.size(); ++i) all.emplace_back(SquaredDistance(q, cloud[i]), static_cast<int>(i));
  std::sort(all.begin(), all.end());
  return all;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr Milk() {
  static const auto cloud = LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd")).points;
  return std::const_pointer_cast<pcl::PointCloud<pcl::PointXYZ>>(cloud);
}

// A 1 cm lattice: every point has 6 neighbours at exactly one distance.
pcl::PointCloud<pcl::PointXYZ>::Ptr Lattice() {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 8; ++x) cloud->push_back(pcl::PointXYZ(0.01f * x, 0.01f * y, 0.01f * z));
  return cloud;
}

void ExpectNearestAreBruteForce(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, int k, std::size_t step) {
  NeighbourSearch search;
  search.setInputCloud(cloud);
  pcl::Indices idx;
  std::vector<float> d2;
  for (std::size_t i = 0; i < cloud->size(); i += step) {
    ASSERT_EQ(search.nearestKSearch((*cloud)[i], k, idx, d2), k);
    const auto all = AllByDistance(*cloud, (*cloud)[i]);
    for (int j = 0; j < k; ++j) {
      ASSERT_EQ(idx[static_cast<std::size_t>(j)], all[static_cast<std::size_t>(j)].second) << "point " << i << " rank " << j;
      ASSERT_EQ(d2[static_cast<std::size_t>(j)], all[static_cast<std::size_t>(j)].first) << "point " << i << " rank " << j;
    }
  }
}

TEST(NeighbourSearch, NearestAreTheFirstInDistanceThenIndexOrderOnAKinectCloud) {
  ExpectNearestAreBruteForce(Milk(), 9, 37);
}

TEST(NeighbourSearch, TiesAreBrokenByIndexOnALattice) {
  const auto cloud = Lattice();
  ExpectNearestAreBruteForce(cloud, 4, 1);  // the point itself and 3 of its (up to) 6 equidistant neighbours
  ExpectNearestAreBruteForce(cloud, 12, 1);
  // Interior point (3, 3, 3): itself, then its 6 face neighbours by index.
  NeighbourSearch search;
  search.setInputCloud(cloud);
  pcl::Indices idx;
  std::vector<float> d2;
  const int centre = 3 + 8 * (3 + 7 * 3);
  search.nearestKSearch((*cloud)[static_cast<std::size_t>(centre)], 4, idx, d2);
  EXPECT_EQ(idx, (pcl::Indices{centre, centre - 56, centre - 8, centre - 1}));
}

TEST(NeighbourSearch, EqualsPclKdTreeWhereThereAreNoTies) {
  const auto cloud = Milk();
  NeighbourSearch ours;
  ours.setInputCloud(cloud);
  pcl::search::KdTree<pcl::PointXYZ> pcl_tree;
  pcl_tree.setInputCloud(cloud);
  pcl::Indices a, b;
  std::vector<float> da, db;
  int compared = 0;
  for (std::size_t i = 0; i < cloud->size(); i += 11) {
    ours.nearestKSearch((*cloud)[i], 10, a, da);
    pcl_tree.nearestKSearch((*cloud)[i], 10, b, db);
    ASSERT_EQ(da, db) << i;  // the same distances, tie or not
    if (std::adjacent_find(db.begin(), db.end()) != db.end()) continue;
    ASSERT_EQ(a, b) << i;
    ++compared;
  }
  EXPECT_GT(compared, 1200);
}

TEST(NeighbourSearch, RadiusSearchEqualsPclsSortedAnswer) {
  const auto cloud = Milk();
  NeighbourSearch ours;
  ours.setInputCloud(cloud);
  pcl::search::KdTree<pcl::PointXYZ> pcl_tree;  // sorted: FLANN orders by (distance, index)
  pcl_tree.setInputCloud(cloud);
  pcl::Indices a, b;
  std::vector<float> da, db;
  std::size_t total = 0;
  for (std::size_t i = 0; i < cloud->size(); i += 97) {
    // Off the points too: a query between two of them.
    pcl::PointXYZ q = (*cloud)[i];
    q.x += 0.0013f;
    for (const double r : {0.004, 0.02}) {
      ours.radiusSearch(q, r, a, da);
      pcl_tree.radiusSearch(q, r, b, db);
      ASSERT_EQ(a, b) << i << " r " << r;
      ASSERT_EQ(da, db) << i << " r " << r;
      const auto all = AllByDistance(*cloud, q);
      const auto inside = std::count_if(all.begin(), all.end(), [&](const auto& e) { return e.first < static_cast<float>(r * r); });
      ASSERT_EQ(static_cast<std::ptrdiff_t>(a.size()), inside);
      total += a.size();
    }
  }
  EXPECT_GT(total, 10000u);
  ours.radiusSearch((*cloud)[0], 0.02, a, da, 5);
  pcl_tree.radiusSearch((*cloud)[0], 0.02, b, db);
  EXPECT_EQ(a, pcl::Indices(b.begin(), b.begin() + 5));
}

TEST(NeighbourSearch, RadiusSearchOnALatticeKeepsEveryTieInIndexOrder) {
  const auto cloud = Lattice();
  NeighbourSearch search;
  search.setInputCloud(cloud);
  pcl::Indices idx;
  std::vector<float> d2;
  const int centre = 3 + 8 * (3 + 7 * 3);
  // 1.01 cm: the point and its 6 face neighbours (the edge ones are at 1.41 cm).
  EXPECT_EQ(search.radiusSearch((*cloud)[static_cast<std::size_t>(centre)], 0.0101, idx, d2), 7);
  EXPECT_EQ(idx, (pcl::Indices{centre, centre - 56, centre - 8, centre - 1, centre + 1, centre + 8, centre + 56}));
}

TEST(NeighbourSearch, SmallAndEmptyCloudsAndSubsets) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  NeighbourSearch search;
  search.setInputCloud(cloud);
  pcl::Indices idx;
  std::vector<float> d2;
  EXPECT_EQ(search.nearestKSearch(pcl::PointXYZ(0, 0, 0), 3, idx, d2), 0);
  EXPECT_EQ(search.radiusSearch(pcl::PointXYZ(0, 0, 0), 1.0, idx, d2), 0);
  cloud->push_back(pcl::PointXYZ(1, 0, 0));
  cloud->push_back(pcl::PointXYZ(0, 0, 0));
  search.setInputCloud(cloud);
  EXPECT_EQ(search.nearestKSearch(pcl::PointXYZ(0.9f, 0, 0), 5, idx, d2), 2);
  EXPECT_EQ(idx, (pcl::Indices{0, 1}));
  auto subset = std::make_shared<pcl::Indices>(pcl::Indices{0});
  EXPECT_THROW_MESSAGE(search.setInputCloud(cloud, subset), std::invalid_argument, testing::HasSubstr("a subset of the cloud"));
}

}  // namespace
}  // namespace agpush::features
