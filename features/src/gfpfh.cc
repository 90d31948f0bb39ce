#include "agpush/features/gfpfh.h"

#include <pcl/octree/octree_search.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <stdexcept>

namespace agpush::features {

void GfpfhOptions::Validate() const {
  if (!(octree_leaf > 0))
    throw std::invalid_argument("gfpfh options: octree_leaf must be > 0, got " + std::to_string(octree_leaf));
  if (!(edge_curvature > 0 && edge_curvature <= 1.0 / 3.0))
    throw std::invalid_argument("gfpfh options: edge_curvature must be in (0, 1/3], got " + std::to_string(edge_curvature));
}

std::vector<std::uint32_t> GfpfhSurfaceClasses(const DescriptorInput& input, const GfpfhOptions& options) {
  options.Validate();
  const float cos30 = static_cast<float>(std::cos(M_PI / 6));
  std::vector<std::uint32_t> classes(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    const auto& n = (*input.normals)[i];
    std::uint32_t c;
    if (n.curvature >= options.edge_curvature) c = 5;
    else if (n.normal_z >= cos30) c = 1;
    else if (n.normal_z >= 0.5f) c = 2;
    else if (n.normal_z > -0.5f) c = 3;
    else c = 4;
    classes[i] = c;
  }
  return classes;
}

namespace {

// PCL's octree with the key arithmetic GFPFHEstimation relies on made
// callable: the same keys, centres and leaves as PCL's own walk.
class LeafOctree : public pcl::octree::OctreePointCloudSearch<pcl::PointXYZ> {
 public:
  using OctreePointCloudSearch::OctreePointCloudSearch;
  using OctreePointCloudSearch::findLeaf;
  using OctreePointCloudSearch::genLeafNodeCenterFromOctreeKey;
  using OctreePointCloudSearch::genOctreeKeyforPoint;
};

constexpr int kLabels = kGfpfhClasses + 1;              // 0 = empty
constexpr int kTransitions = kLabels * (kLabels + 1) / 2;  // unordered pairs of labels
using LineHistogram = std::array<int, kTransitions>;

std::uint64_t Pack(const pcl::octree::OctreeKey& k) {
  return (static_cast<std::uint64_t>(k.x) << 42) | (static_cast<std::uint64_t>(k.y) << 21) | k.z;
}

// The label PCL gives the voxel it reaches at key `k`: the dominant class of
// the leaf holding that voxel's centre (its first maximum), or 0 when empty.
class VoxelLabels {
 public:
  VoxelLabels(const LeafOctree& octree, const std::vector<std::uint32_t>& classes) : octree_(octree), classes_(classes) {}
  std::uint32_t At(const pcl::octree::OctreeKey& k) {
    const auto [it, fresh] = cache_.try_emplace(Pack(k), 0u);
    if (!fresh) return it->second;
    pcl::PointXYZ centre;
    octree_.genLeafNodeCenterFromOctreeKey(k, centre);
    pcl::octree::OctreeKey at;
    octree_.genOctreeKeyforPoint(centre, at);
    if (const auto* leaf = octree_.findLeaf(at)) {
      std::array<std::uint32_t, kLabels> counts{};
      indices_.clear();
      leaf->getPointIndices(indices_);
      for (const auto j : indices_) ++counts[classes_[static_cast<std::size_t>(j)]];
      it->second = static_cast<std::uint32_t>(std::max_element(counts.begin(), counts.end()) - counts.begin());
    }
    return it->second;
  }

 private:
  const LeafOctree& octree_;
  const std::vector<std::uint32_t>& classes_;
  std::unordered_map<std::uint64_t, std::uint32_t> cache_;
  pcl::Indices indices_;
};

// The class transitions along the segment from `origin` to `end`, walked as
// OctreePointCloud::getApproxIntersectedVoxelCentersBySegment does with
// precision 0.5: steps of half a leaf, each new key once, then the end's key.
LineHistogram WalkLine(const LeafOctree& octree, VoxelLabels& labels, const Eigen::Vector3f& origin,
                       const Eigen::Vector3f& end) {
  Eigen::Vector3f direction = end - origin;
  const float norm = direction.norm();
  direction.normalize();
  const float step_size = static_cast<float>(octree.getResolution()) * 0.5f;
  const auto nsteps = std::max<std::size_t>(1, static_cast<std::size_t>(norm / step_size));
  std::array<std::array<int, kLabels>, kLabels> transitions{};
  pcl::octree::OctreeKey prev;
  bool have_prev = false;
  std::uint32_t prev_label = 0;
  auto visit = [&](const pcl::octree::OctreeKey& key) {
    const std::uint32_t label = labels.At(key);
    if (have_prev) ++transitions[std::min(prev_label, label)][std::max(prev_label, label)];
    prev = key;
    prev_label = label;
    have_prev = true;
  };
  for (std::size_t i = 0; i < nsteps; ++i) {
    const Eigen::Vector3f p = origin + (direction * step_size * static_cast<float>(i));
    pcl::octree::OctreeKey key;
    octree.genOctreeKeyforPoint(pcl::PointXYZ(p.x(), p.y(), p.z()), key);
    if (have_prev && key == prev) continue;
    visit(key);
  }
  pcl::octree::OctreeKey end_key;
  octree.genOctreeKeyforPoint(pcl::PointXYZ(end.x(), end.y(), end.z()), end_key);
  // PCL compares with the last key even when no step was taken (nsteps >= 1).
  if (!(end_key == prev)) visit(end_key);
  LineHistogram flat{};
  std::size_t f = 0;
  for (int m = 0; m < kLabels; ++m)
    for (int n = m; n < kLabels; ++n) flat[f++] = transitions[static_cast<std::size_t>(m)][static_cast<std::size_t>(n)];
  return flat;
}

}  // namespace

Eigen::VectorXf ComputeGfpfh(const DescriptorInput& input, const GfpfhOptions& options) {
  // pcl::GFPFHEstimation's algorithm, with each voxel's label found once
  // instead of once per line through it, and no per-line allocations; the
  // float arithmetic and its order are PCL's, so the values are equal.
  const std::vector<std::uint32_t> classes = GfpfhSurfaceClasses(input, options);
  LeafOctree octree(options.octree_leaf);
  octree.setInputCloud(input.cloud.points);
  octree.addPointsFromInputCloud();
  if (octree.getLeafCount() < 2) {
    throw std::invalid_argument("gfpfh: the cloud occupies " + std::to_string(octree.getLeafCount()) +
                                " octree leaf of " + std::to_string(options.octree_leaf) +
                                " m; at least 2 are needed for a line histogram");
  }
  pcl::octree::OctreePointCloudSearch<pcl::PointXYZ>::AlignedPointTVector occupied;
  octree.getOccupiedVoxelCenters(occupied);
  VoxelLabels labels(octree, classes);
  std::vector<LineHistogram> lines;
  lines.reserve(occupied.size() * (occupied.size() - 1) / 2);
  for (std::size_t i = 0; i < occupied.size(); ++i) {
    for (std::size_t j = i + 1; j < occupied.size(); ++j) {
      lines.push_back(WalkLine(octree, labels, occupied[i].getVector3fMap(), occupied[j].getVector3fMap()));
    }
  }
  std::array<float, kTransitions> mean{};
  for (const auto& line : lines)
    for (int t = 0; t < kTransitions; ++t) mean[static_cast<std::size_t>(t)] += static_cast<float>(line[static_cast<std::size_t>(t)]);
  for (float& m : mean) m /= static_cast<float>(lines.size());
  std::vector<float> distances(lines.size());
  for (std::size_t l = 0; l < lines.size(); ++l) {
    float intersection = 0.f;
    for (int t = 0; t < kTransitions; ++t) {
      intersection += std::min(static_cast<float>(lines[l][static_cast<std::size_t>(t)]), mean[static_cast<std::size_t>(t)]);
    }
    distances[l] = intersection / static_cast<float>(kTransitions);
  }
  const auto [lo, hi] = std::minmax_element(distances.begin(), distances.end());
  const float min_value = *lo, range = *hi - *lo;
  if (!(range > 0)) {
    // PCL divides by the zero range here (and indexes its histogram with the
    // NaN's integer conversion); there is no histogram to give.
    throw std::invalid_argument("gfpfh: all " + std::to_string(lines.size()) +
                                " line histograms are equally far from their mean; the distance histogram is undefined");
  }
  Eigen::VectorXf hist = Eigen::VectorXf::Zero(kGfpfhDims);
  for (const float d : distances) {
    const float raw_bin = static_cast<float>(kGfpfhDims) * (d - min_value) / range;
    hist[std::min(kGfpfhDims - 1, static_cast<int>(std::floor(raw_bin)))] += 1;
  }
  return hist;
}

std::vector<std::string> GfpfhFeatureNames(const std::string& prefix) {
  std::vector<std::string> names;
  for (int b = 0; b < kGfpfhDims; ++b) names.push_back(prefix + ".b" + std::to_string(b));
  return names;
}

}  // namespace agpush::features
