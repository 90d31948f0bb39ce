#include "agpush/sim/euclidean_clustering.h"

#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace agpush::sim {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Clusters = std::vector<std::vector<int>>;

// Every pair compared, with the same float test as the implementation
// (squared distance <= squared tolerance), components by union-find, in the
// documented order: by first appearance in `indices`, members in that order.
Clusters BruteForce(const Cloud& cloud, const std::vector<int>& indices, double tolerance) {
  const auto tol2 = static_cast<float>(tolerance * tolerance);
  std::vector<std::size_t> parent(indices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t a = 0; a < indices.size(); ++a) {
    for (std::size_t b = a + 1; b < indices.size(); ++b) {
      const auto& p = cloud[static_cast<std::size_t>(indices[a])];
      const auto& q = cloud[static_cast<std::size_t>(indices[b])];
      const float dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
      if (dx * dx + dy * dy + dz * dz <= tol2) parent[find(a)] = find(b);
    }
  }
  std::vector<int> id(indices.size(), -1);
  Clusters out;
  for (std::size_t n = 0; n < indices.size(); ++n) {
    int& c = id[find(n)];
    if (c < 0) {
      c = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(c)].push_back(indices[n]);
  }
  return out;
}

double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Blobs of random size and density with sparse points between them: many
// clusters, chains that barely link, and points that barely miss.
Cloud RandomScene(std::mt19937_64& rng, int blobs, int points_per_blob, int loose_points) {
  Cloud cloud;
  for (int b = 0; b < blobs; ++b) {
    const Eigen::Vector3d centre(Uniform(rng) - 0.5, Uniform(rng) - 0.5, 0.3 * Uniform(rng));
    const double radius = 0.01 + 0.05 * Uniform(rng);
    for (int i = 0; i < points_per_blob; ++i) {
      const Eigen::Vector3d p =
          centre + radius * Eigen::Vector3d(Uniform(rng) - 0.5, Uniform(rng) - 0.5, Uniform(rng) - 0.5);
      cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    }
  }
  for (int i = 0; i < loose_points; ++i) {
    cloud.push_back(pcl::PointXYZ(static_cast<float>(Uniform(rng) - 0.5), static_cast<float>(Uniform(rng) - 0.5),
                                  static_cast<float>(0.3 * Uniform(rng))));
  }
  return cloud;
}

std::vector<int> All(const Cloud& cloud) {
  std::vector<int> all(cloud.size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

EuclideanClusterOptions Tolerance(double t) {
  EuclideanClusterOptions o;
  o.tolerance = t;
  return o;
}

TEST(EuclideanClusters, MatchesBruteForceOnRandomScenes) {
  std::mt19937_64 rng(20261216);
  for (double tolerance : {0.005, 0.02, 0.05}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Cloud cloud = RandomScene(rng, 12, 150, 400);
      std::vector<int> indices = All(cloud);
      if (trial % 2 == 1) std::shuffle(indices.begin(), indices.end(), rng);  // any order of indices
      if (trial == 3) indices.resize(indices.size() / 2);                      // and any subset
      const Clusters expected = BruteForce(cloud, indices, tolerance);
      const Clusters got = EuclideanClusters(cloud, indices, Tolerance(tolerance));
      EXPECT_EQ(got, expected) << "tolerance " << tolerance << ", trial " << trial;
      // Not a degenerate scene: several clusters, some of them large.
      EXPECT_GT(expected.size(), 10u) << tolerance;
      EXPECT_GT(std::max_element(expected.begin(), expected.end(), [](const auto& a, const auto& b) {
                  return a.size() < b.size();
                })->size(),
                50u);
    }
  }
}

// Cube coordinates that fill all 63 key bits (points hundreds of metres
// apart at a 1 mm tolerance) leave no room to sort keys and positions as one
// integer; the pair sort then gives the same clusters as brute force.
TEST(EuclideanClusters, SpansTooWideToPackSortTheSame) {
  std::mt19937_64 rng(5);
  Cloud cloud = RandomScene(rng, 3, 40, 20);
  for (float far : {600.0f, 1200.0f}) {
    cloud.push_back(pcl::PointXYZ(far, far, far));
    cloud.push_back(pcl::PointXYZ(far + 0.0005f, far, far));  // within 1 mm of the last
  }
  std::vector<int> indices = All(cloud);
  std::shuffle(indices.begin(), indices.end(), rng);
  EXPECT_EQ(EuclideanClusters(cloud, indices, Tolerance(0.001)), BruteForce(cloud, indices, 0.001));
}

TEST(EuclideanClusters, LinksWithinTheToleranceAndChains) {
  // x = 0, 0.019, 0.038: neighbours 1.9 cm apart chain into one cluster
  // although the ends are 3.8 cm apart; the point at 0.0595 is 2.15 cm away.
  Cloud cloud;
  for (float x : {0.0f, 0.019f, 0.038f, 0.0595f}) cloud.push_back(pcl::PointXYZ(x, 0.5f, 0.1f));
  EXPECT_EQ(EuclideanClusters(cloud, All(cloud), {}), (Clusters{{0, 1, 2}, {3}}));
  // Across a cube diagonal and two cubes apart on every axis.
  Cloud diagonal;
  diagonal.push_back(pcl::PointXYZ(0, 0, 0));
  diagonal.push_back(pcl::PointXYZ(0.0115f, 0.0115f, 0.0115f));  // 1.99 cm
  diagonal.push_back(pcl::PointXYZ(0.0232f, 0.0232f, 0.0232f));  // 2.03 cm from the last
  EXPECT_EQ(EuclideanClusters(diagonal, All(diagonal), {}), (Clusters{{0, 1}, {2}}));
  EXPECT_TRUE(EuclideanClusters(cloud, {}, {}).empty());
}

// The same partition as PCL's EuclideanClusterExtraction on a real cloud: the
// points of the milk scene more than 5 mm above its table plane (the RANSAC
// fit in ../shared/README.md; camera frame), objects and speckle.
TEST(EuclideanClusters, MatchesPclOnARealScene) {
  auto scene = std::make_shared<Cloud>();
  ASSERT_EQ(pcl::io::loadPCDFile(test::SharedDataPath("kinect/milk_cartoon_all_small_clorox.pcd"), *scene), 0);
  auto near = std::make_shared<Cloud>();
  const Eigen::Vector4d table(0.0019, -0.8213, -0.5705, 0.4645);
  for (const auto& p : *scene)
    if (std::isfinite(p.z) && table.head<3>().dot(p.getVector3fMap().cast<double>()) + table[3] > 0.005) near->push_back(p);
  ASSERT_GT(near->size(), 30000u);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ece;
  ece.setClusterTolerance(0.02);
  ece.setMinClusterSize(1);
  ece.setMaxClusterSize(std::numeric_limits<int>::max());
  ece.setInputCloud(near);
  std::vector<pcl::PointIndices> reference;
  ece.extract(reference);
  Clusters expected;
  for (const auto& c : reference) {
    expected.emplace_back(c.indices.begin(), c.indices.end());
    std::sort(expected.back().begin(), expected.back().end());
  }
  std::sort(expected.begin(), expected.end());
  Clusters got = EuclideanClusters(*near, All(*near), {});
  std::sort(got.begin(), got.end());
  EXPECT_GT(expected.size(), 3u);
  EXPECT_EQ(got, expected);
}

TEST(EuclideanClusters, BadInputIsNamed) {
  auto error = [](const Cloud& cloud, const std::vector<int>& indices, double tolerance) -> std::string {
    try {
      EuclideanClusters(cloud, indices, Tolerance(tolerance));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  Cloud cloud;
  cloud.push_back(pcl::PointXYZ(0, 0, 0));
  cloud.push_back(pcl::PointXYZ(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  cloud.push_back(pcl::PointXYZ(5000, 0, 0));
  EXPECT_EQ(error(cloud, {0}, 0.0005), "euclidean cluster options: tolerance must be >= 0.001, got 0.0005");
  EXPECT_EQ(error(cloud, {0, 3}, 0.02), "euclidean clustering: index 3 is outside the cloud of 3 points");
  EXPECT_EQ(error(cloud, {0, 1}, 0.02), "euclidean clustering: point 1 is not finite");
  EXPECT_EQ(error(cloud, {0, 2}, 0.001),
            "euclidean clustering: the points span 5000 m, more than 2^21 - 8 cubes of tolerance / sqrt(3) = "
            "0.000577344496 m");
  EXPECT_EQ(error(cloud, {0, 2}, 0.02), "");  // 2.5e5 cubes of 1.15 cm fit
}

}  // namespace
}  // namespace agpush::sim
