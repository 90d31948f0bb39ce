#include "agpush/features/neighbour_search.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace agpush::features {
namespace {

struct CloudAdaptor {
  const pcl::PointCloud<pcl::PointXYZ>* cloud = nullptr;
  std::size_t kdtree_get_point_count() const { return cloud->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return (*cloud)[i].data[d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

// L2_Simple_Adaptor sums (a-b)² over x, y, z in float, as FLANN's L2_Simple.
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor, float>,
                                                   CloudAdaptor, 3, std::uint32_t>;

// The bound a subtree or a point must beat to be looked at: a little above
// the exact threshold, so that neither the tree's incrementally rounded box
// distances nor its strict `<` can drop a point the exact test below would
// take. Every candidate is then judged exactly.
float Slack(float d2) { return std::nextafter(d2 * (1.0f + 4 * FLT_EPSILON), std::numeric_limits<float>::infinity()); }

bool Before(float d_a, pcl::index_t i_a, float d_b, pcl::index_t i_b) {
  return d_a < d_b || (d_a == d_b && i_a < i_b);
}

// nanoflann result sets: the k first in (squared distance, index) order, and
// everything inside a radius.
class NearestSet {
 public:
  NearestSet(std::size_t k, pcl::index_t* idx, float* d2) : k_(k), idx_(idx), d2_(d2) {}
  std::size_t size() const { return n_; }
  bool full() const { return n_ == k_; }
  float worstDist() const { return full() ? bound_ : std::numeric_limits<float>::max(); }
  bool addPoint(float d2, std::uint32_t index) {
    const auto i = static_cast<pcl::index_t>(index);
    if (full() && !Before(d2, i, d2_[k_ - 1], idx_[k_ - 1])) return true;
    std::size_t j = std::min(n_, k_ - 1);
    while (j > 0 && Before(d2, i, d2_[j - 1], idx_[j - 1])) {
      d2_[j] = d2_[j - 1];
      idx_[j] = idx_[j - 1];
      --j;
    }
    d2_[j] = d2;
    idx_[j] = i;
    if (n_ < k_) ++n_;
    if (full()) bound_ = Slack(d2_[k_ - 1]);
    return true;
  }

 private:
  std::size_t k_, n_ = 0;
  pcl::index_t* idx_;
  float* d2_;
  float bound_ = std::numeric_limits<float>::max();
};

class RadiusSet {
 public:
  explicit RadiusSet(float r2) : r2_(r2), bound_(Slack(r2)) {}
  bool full() const { return true; }
  float worstDist() const { return bound_; }
  bool addPoint(float d2, std::uint32_t i) {
    if (d2 < r2_) found.emplace_back(d2, i);
    return true;
  }
  std::vector<std::pair<float, std::uint32_t>> found;

 private:
  float r2_, bound_;
};

}  // namespace

// nanoflann builds the tree in its constructor.
struct NeighbourSearch::Tree {
  explicit Tree(const pcl::PointCloud<pcl::PointXYZ>* cloud)
      : adaptor{cloud}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
  CloudAdaptor adaptor;
  KdTree index;
};

NeighbourSearch::NeighbourSearch() : pcl::search::Search<pcl::PointXYZ>("NeighbourSearch", true) {}
NeighbourSearch::~NeighbourSearch() = default;

void NeighbourSearch::setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices) {
  if (indices && indices->size() != cloud->size()) {
    throw std::invalid_argument("NeighbourSearch: a subset of the cloud's points cannot be indexed");
  }
  if (cloud->size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("NeighbourSearch: more than 2^32 points");
  }
  input_ = cloud;
  indices_.reset();
  tree_.reset();
  if (cloud->empty()) return;
  tree_ = std::make_unique<Tree>(cloud.get());
}

int NeighbourSearch::nearestKSearch(const pcl::PointXYZ& point, int k, pcl::Indices& k_indices,
                                    std::vector<float>& k_sqr_distances) const {
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(k, 0)), input_ ? input_->size() : 0);
  k_indices.resize(n);
  k_sqr_distances.resize(n);
  if (n == 0) return 0;
  NearestSet set(n, k_indices.data(), k_sqr_distances.data());
  tree_->index.findNeighbors(set, point.data, nanoflann::SearchParams());
  return static_cast<int>(n);
}

int NeighbourSearch::radiusSearch(const pcl::PointXYZ& point, double radius, pcl::Indices& k_indices,
                                  std::vector<float>& k_sqr_distances, unsigned int max_nn) const {
  k_indices.clear();
  k_sqr_distances.clear();
  if (!input_ || input_->empty()) return 0;
  RadiusSet set(static_cast<float>(radius * radius));
  tree_->index.findNeighbors(set, point.data, nanoflann::SearchParams());
  auto& found = set.found;
  std::sort(found.begin(), found.end());
  if (max_nn > 0 && found.size() > max_nn) found.resize(max_nn);
  for (const auto& [d2, i] : found) {
    k_indices.push_back(static_cast<pcl::index_t>(i));
    k_sqr_distances.push_back(d2);
  }
  return static_cast<int>(found.size());
}

}  // namespace agpush::features
