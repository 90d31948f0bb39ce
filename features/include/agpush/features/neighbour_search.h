#pragma once
/// @file
/// Exact neighbour search over one cloud, single-threaded, as a PCL search
/// method (so PCL's estimators and agpush's own code share one index).
///
/// Neighbours come in (squared distance, index) order: a tie is broken by the
/// lower point index, so the answer is unique and does not depend on the
/// tree's shape. Squared distances are PCL's and FLANN's float sum
/// ((dx·dx + dy·dy) + dz·dz), so without ties the neighbours and distances
/// equal pcl::search::KdTree's. The tree is nanoflann's, which runs in the
/// calling thread: FLANN, under pcl::search::KdTree, enters an OpenMP region
/// for every query, and on a core the worker pool already keeps busy that
/// cost more than the search itself.

#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <memory>
#include <vector>

namespace agpush::features {

class NeighbourSearch : public pcl::search::Search<pcl::PointXYZ> {
 public:
  using Ptr = std::shared_ptr<NeighbourSearch>;
  using pcl::search::Search<pcl::PointXYZ>::nearestKSearch;
  using pcl::search::Search<pcl::PointXYZ>::radiusSearch;

  NeighbourSearch();
  ~NeighbourSearch() override;

  /// Indexes `cloud` (every point; a subset of indices is refused). The cloud
  /// must stay alive and unchanged while the index is used.
  void setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices = {}) override;

  /// The min(k, size) nearest points to `point`, nearest first.
  int nearestKSearch(const pcl::PointXYZ& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override;

  /// Every point closer than `radius` (squared distance below the float of
  /// radius², as FLANN tests it), nearest first; at most max_nn if it is not 0.
  int radiusSearch(const pcl::PointXYZ& point, double radius, pcl::Indices& k_indices,
                   std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace agpush::features
