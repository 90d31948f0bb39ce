#include "agpush/sim/euclidean_clustering.h"

#include "agpush/base/numbers.h"
#include "checks.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace agpush::sim {
namespace {

// Cube keys pack three 21-bit cube coordinates. Coordinates start at
// kMargin so that adding an offset in [-2, 2] to the packed key never
// borrows from or carries into the next field.
constexpr int kBits = 21;
constexpr std::int64_t kMargin = 2;
constexpr std::int64_t kMaxCubes = (std::int64_t{1} << kBits) - 2 * kMargin - 4;

// Float rounding slack. The cube side is shrunk by it so that two points of
// one cube stay within the tolerance as float arithmetic computes it; box
// tests that only prune are loosened by it and the one that joins without
// looking at points is tightened by it, so neither changes which points link.
constexpr double kSlack = 1e-5;

struct Cube {
  std::int64_t key;
  int begin, end;  // points [begin, end) of the sorted arrays
  float lo[3], hi[3];
};

int Find(std::vector<int>& parent, int a) {
  while (parent[static_cast<std::size_t>(a)] != a) {
    const int up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    parent[static_cast<std::size_t>(a)] = up;  // path halving
    a = up;
  }
  return a;
}

// The points of the cubes in key order, laid out contiguously for the
// point-pair scans along gaps.
struct Sorted {
  std::vector<float> x, y, z;
};

class Linker {
 public:
  Linker(const std::vector<Cube>& cubes, const Sorted& points, double tolerance)
      : cubes_(cubes),
        points_(points),
        tol2_(static_cast<float>(tolerance * tolerance)),
        prune2_(static_cast<float>(tolerance * tolerance * (1 + kSlack))),
        whole2_(static_cast<float>(tolerance * tolerance * (1 - kSlack))),
        parent_(cubes.size()) {
    for (std::size_t c = 0; c < parent_.size(); ++c) parent_[c] = static_cast<int>(c);
  }

  void TryLink(int a, int b) {
    const int ra = Find(parent_, a), rb = Find(parent_, b);
    if (ra == rb) return;
    const Cube& A = cubes_[static_cast<std::size_t>(a)];
    const Cube& B = cubes_[static_cast<std::size_t>(b)];
    float near2 = 0, far2 = 0;
    for (int k = 0; k < 3; ++k) {
      const float gap = std::max({0.0f, B.lo[k] - A.hi[k], A.lo[k] - B.hi[k]});
      const float span = std::max(A.hi[k], B.hi[k]) - std::min(A.lo[k], B.lo[k]);
      near2 += gap * gap;
      far2 += span * span;
    }
    if (near2 > prune2_) return;
    if (far2 <= whole2_ || AnyPairLinks(A, B)) Unite(ra, rb);
  }

  int Root(int c) { return Find(parent_, c); }

 private:
  float BoxDistance2(const Cube& box, std::size_t i) const {
    const float p[3] = {points_.x[i], points_.y[i], points_.z[i]};
    float d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const float gap = std::max({0.0f, box.lo[k] - p[k], p[k] - box.hi[k]});
      d2 += gap * gap;
    }
    return d2;
  }

  bool AnyPairLinks(const Cube& A, const Cube& B) {
    near_b_.clear();
    for (int j = B.begin; j < B.end; ++j)
      if (BoxDistance2(A, static_cast<std::size_t>(j)) <= prune2_) near_b_.push_back(static_cast<std::size_t>(j));
    if (near_b_.empty()) return false;
    for (int i = A.begin; i < A.end; ++i) {
      const auto si = static_cast<std::size_t>(i);
      if (BoxDistance2(B, si) > prune2_) continue;
      const float x = points_.x[si], y = points_.y[si], z = points_.z[si];
      for (std::size_t j : near_b_) {
        const float dx = x - points_.x[j], dy = y - points_.y[j], dz = z - points_.z[j];
        if (dx * dx + dy * dy + dz * dz <= tol2_) return true;
      }
    }
    return false;
  }

  void Unite(int ra, int rb) {
    // The smaller root wins, so the forest does not depend on sweep order.
    if (ra < rb) parent_[static_cast<std::size_t>(rb)] = ra;
    else parent_[static_cast<std::size_t>(ra)] = rb;
  }

  const std::vector<Cube>& cubes_;
  const Sorted& points_;
  const float tol2_, prune2_, whole2_;
  std::vector<int> parent_;
  std::vector<std::size_t> near_b_;  // scratch
};

// Sorts `keyed` by (key, position). When the cube coordinates and the
// position fit in 64 bits together (a table-top scene needs ~40), as one
// integer each: the same order, at a fraction of the cost of comparing pairs.
void SortKeyed(const std::vector<Eigen::Array3i>& cube_at, std::vector<std::pair<std::int64_t, int>>* keyed) {
  auto bits_for = [](std::uint64_t n) {
    int b = 0;
    while (b < 64 && (n >> b) != 0) ++b;
    return b;
  };
  Eigen::Array3i top = Eigen::Array3i::Zero();
  for (const Eigen::Array3i& c : cube_at) top = top.max(c);
  const int bi = bits_for(static_cast<std::uint64_t>(top[0])), bj = bits_for(static_cast<std::uint64_t>(top[1])),
            bk = bits_for(static_cast<std::uint64_t>(top[2])), bn = bits_for(keyed->size());
  if (bi + bj + bk + bn > 64) {
    std::sort(keyed->begin(), keyed->end());
    return;
  }
  std::vector<std::uint64_t> packed(keyed->size());
  for (std::size_t n = 0; n < packed.size(); ++n) {
    const Eigen::Array3i& c = cube_at[n];
    packed[n] = (((static_cast<std::uint64_t>(c[0]) << bj | static_cast<std::uint64_t>(c[1])) << bk |
                  static_cast<std::uint64_t>(c[2]))
                 << bn) |
                n;
  }
  std::sort(packed.begin(), packed.end());
  const std::vector<std::pair<std::int64_t, int>> unsorted = *keyed;
  const std::uint64_t position_mask = bn == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bn) - 1;
  for (std::size_t s = 0; s < packed.size(); ++s) (*keyed)[s] = unsorted[packed[s] & position_mask];
}

}  // namespace

void EuclideanClusterOptions::Validate() const {
  detail::Require(std::isfinite(tolerance) && tolerance >= 0.001, "euclidean cluster options", "tolerance", ">= 0.001",
                  tolerance);
}

namespace {

// The bounding box of the indexed points, which must be in the cloud and
// finite.
void CheckedBounds(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices, Eigen::Array3d* lo,
                   Eigen::Array3d* hi) {
  *lo = Eigen::Array3d::Constant(std::numeric_limits<double>::infinity());
  *hi = -*lo;
  for (int i : indices) {
    if (i < 0 || static_cast<std::size_t>(i) >= cloud.size()) {
      throw std::invalid_argument("euclidean clustering: index " + std::to_string(i) + " is outside the cloud of " +
                                  std::to_string(cloud.size()) + " points");
    }
    const Eigen::Array3d p = cloud[static_cast<std::size_t>(i)].getArray3fMap().cast<double>();
    if (!p.isFinite().all()) {
      throw std::invalid_argument("euclidean clustering: point " + std::to_string(i) + " is not finite");
    }
    *lo = lo->min(p);
    *hi = hi->max(p);
  }
}

// Each point's cube key and its position in `indices`, sorted by key; ties
// keep the order of `indices`.
std::vector<std::pair<std::int64_t, int>> SortedCubeKeys(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                         const std::vector<int>& indices, const Eigen::Array3d& lo,
                                                         double side) {
  std::vector<std::pair<std::int64_t, int>> keyed(indices.size());
  std::vector<Eigen::Array3i> cube_at(indices.size());
  for (std::size_t n = 0; n < indices.size(); ++n) {
    const Eigen::Array3d p = cloud[static_cast<std::size_t>(indices[n])].getArray3fMap().cast<double>();
    cube_at[n] = ((p - lo) / side).floor().cast<int>();
    const auto i = static_cast<std::int64_t>(cube_at[n][0]) + kMargin, j = static_cast<std::int64_t>(cube_at[n][1]) + kMargin,
               k = static_cast<std::int64_t>(cube_at[n][2]) + kMargin;
    keyed[n] = {(i << (2 * kBits)) | (j << kBits) | k, static_cast<int>(n)};
  }
  SortKeyed(cube_at, &keyed);
  return keyed;
}

// The occupied cubes in key order, their points laid out in that order, and
// each point's cube (by position in `indices`).
struct CubeLayout {
  Sorted points;
  std::vector<Cube> cubes;
  std::vector<int> cube_of;
};

CubeLayout LayOutCubes(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                       const std::vector<std::pair<std::int64_t, int>>& keyed) {
  CubeLayout layout;
  Sorted& points = layout.points;
  std::vector<Cube>& cubes = layout.cubes;
  points.x.resize(keyed.size());
  points.y.resize(keyed.size());
  points.z.resize(keyed.size());
  layout.cube_of.resize(indices.size());
  for (std::size_t s = 0; s < keyed.size(); ++s) {
    const pcl::PointXYZ& p = cloud[static_cast<std::size_t>(indices[static_cast<std::size_t>(keyed[s].second)])];
    points.x[s] = p.x;
    points.y[s] = p.y;
    points.z[s] = p.z;
    if (cubes.empty() || cubes.back().key != keyed[s].first) {
      cubes.push_back({keyed[s].first, static_cast<int>(s), static_cast<int>(s), {p.x, p.y, p.z}, {p.x, p.y, p.z}});
    }
    Cube& c = cubes.back();
    c.end = static_cast<int>(s) + 1;
    const float q[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) {
      c.lo[a] = std::min(c.lo[a], q[a]);
      c.hi[a] = std::max(c.hi[a], q[a]);
    }
    layout.cube_of[static_cast<std::size_t>(keyed[s].second)] = static_cast<int>(cubes.size()) - 1;
  }
  return layout;
}

// The forward half of each cube's 5×5×5 neighbourhood, one sweep per
// (di, dj): the cubes (i + di, j + dj, k + dk) for dk in [dk_lo, 2] have
// consecutive keys, and their start moves forward with the cube.
void LinkNeighbours(const std::vector<Cube>& cubes, Linker* linker) {
  const auto n_cubes = static_cast<int>(cubes.size());
  for (int di = 0; di <= 2; ++di) {
    for (int dj = di == 0 ? 0 : -2; dj <= 2; ++dj) {
      const std::int64_t dk_lo = di == 0 && dj == 0 ? 1 : -2;
      const std::int64_t shift = di * (std::int64_t{1} << (2 * kBits)) + dj * (std::int64_t{1} << kBits);
      int q = 0;
      for (int c = 0; c < n_cubes; ++c) {
        const std::int64_t first = cubes[static_cast<std::size_t>(c)].key + shift + dk_lo;
        const std::int64_t last = cubes[static_cast<std::size_t>(c)].key + shift + 2;
        while (q < n_cubes && cubes[static_cast<std::size_t>(q)].key < first) ++q;
        for (int r = q; r < n_cubes && cubes[static_cast<std::size_t>(r)].key <= last; ++r) linker->TryLink(c, r);
      }
    }
  }
}

// The components as lists of indices, in order of first appearance in
// `indices`.
std::vector<std::vector<int>> Components(const std::vector<int>& indices, const CubeLayout& layout, Linker* linker) {
  std::vector<int> cluster_of_root(layout.cubes.size(), -1);
  std::vector<std::vector<int>> clusters;
  for (std::size_t n = 0; n < indices.size(); ++n) {
    const int root = linker->Root(layout.cube_of[n]);
    int& id = cluster_of_root[static_cast<std::size_t>(root)];
    if (id < 0) {
      id = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[static_cast<std::size_t>(id)].push_back(indices[n]);
  }
  return clusters;
}

}  // namespace

std::vector<std::vector<int>> EuclideanClusters(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                const std::vector<int>& indices, const EuclideanClusterOptions& options) {
  options.Validate();
  if (indices.empty()) return {};
  Eigen::Array3d lo, hi;
  CheckedBounds(cloud, indices, &lo, &hi);
  const double side = options.tolerance / std::sqrt(3.0) * (1 - kSlack);
  const double cubes_per_axis = ((hi - lo) / side).maxCoeff();
  if (!(cubes_per_axis < static_cast<double>(kMaxCubes))) {
    throw std::invalid_argument("euclidean clustering: the points span " + base::FormatG9((hi - lo).maxCoeff()) +
                                " m, more than 2^21 - 8 cubes of tolerance / sqrt(3) = " + base::FormatG9(side) +
                                " m");
  }
  const CubeLayout layout = LayOutCubes(cloud, indices, SortedCubeKeys(cloud, indices, lo, side));
  Linker linker(layout.cubes, layout.points, options.tolerance);
  LinkNeighbours(layout.cubes, &linker);
  return Components(indices, layout, &linker);
}

}  // namespace agpush::sim
