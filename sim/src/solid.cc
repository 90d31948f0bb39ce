#include "agpush/sim/solid.h"

#include "agpush/base/numbers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace agpush::sim {

bool IsClosedSurface(const TriangleMesh& mesh) {
  const TriangleMesh welded = WeldVertices(mesh);
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : welded.triangles) {
    for (const auto& e : {std::make_pair(t[0], t[1]), std::make_pair(t[1], t[2]), std::make_pair(t[2], t[0])}) ++edges[e];
  }
  if (edges.empty()) return false;
  for (const auto& [e, n] : edges) {
    const auto reverse = edges.find({e.second, e.first});
    if (n != 1 || reverse == edges.end() || reverse->second != 1) return false;
  }
  return true;
}

void UnionOptions::Validate() const {
  if (cells_on_longest_side < 4 || cells_on_longest_side > 1000) {
    throw std::invalid_argument("union options: cells_on_longest_side must be in [4, 1000], got " +
                                std::to_string(cells_on_longest_side));
  }
}

namespace {

// A convex hull as its face planes n·x <= d.
struct Planes {
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  Eigen::Vector3d lo, hi;

  bool Contains(const Eigen::Vector3d& p) const {
    for (std::size_t k = 0; k < normals.size(); ++k) {
      if (normals[k].dot(p) > offsets[k]) return false;
    }
    return true;
  }
};

Planes PlanesOf(const TriangleMesh& hull) {
  Planes p;
  p.lo = hull.Min();
  p.hi = hull.Max();
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    const Eigen::Vector3d n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    if (n.norm() == 0) continue;
    p.normals.push_back(n.normalized());
    p.offsets.push_back(p.normals.back().dot(a));
  }
  return p;
}

// The voxel grid over the union's bounding box. Cells fit the box exactly,
// so an axis-aligned box is measured without error and a grid step is never
// larger than the longest side's.
struct Grid {
  Eigen::Vector3d lo, hi, extent, cell;
  Eigen::Vector3i n;
  std::size_t Index(int i, int j, int k) const { return (static_cast<std::size_t>(k) * n.y() + j) * n.x() + i; }
  std::size_t Size() const { return static_cast<std::size_t>(n.x()) * n.y() * n.z(); }
};

Grid GridAround(const std::vector<Planes>& pieces, const UnionOptions& options) {
  Grid g;
  g.lo = Eigen::Vector3d::Constant(INFINITY);
  g.hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const Planes& p : pieces) {
    g.lo = g.lo.cwiseMin(p.lo);
    g.hi = g.hi.cwiseMax(p.hi);
  }
  g.extent = g.hi - g.lo;
  const double longest = g.extent.maxCoeff();
  for (int a = 0; a < 3; ++a) {
    g.n[a] = std::max(1, static_cast<int>(std::ceil(options.cells_on_longest_side * g.extent[a] / longest)));
  }
  g.cell = g.extent.cwiseQuotient(g.n.cast<double>());
  return g;
}

// 1 for the cells whose centre lies in at least one piece.
std::vector<char> InsideCells(const Grid& g, const std::vector<Planes>& pieces) {
  std::vector<char> inside(g.Size(), 0);
  for (const Planes& p : pieces) {
    // Only the cells of this piece's own box can hold its points.
    Eigen::Vector3i from, to;
    for (int a = 0; a < 3; ++a) {
      from[a] = std::clamp(static_cast<int>(std::floor((p.lo[a] - g.lo[a]) / g.cell[a] - 0.5)), 0, g.n[a] - 1);
      to[a] = std::clamp(static_cast<int>(std::ceil((p.hi[a] - g.lo[a]) / g.cell[a] - 0.5)), 0, g.n[a] - 1);
    }
    for (int k = from.z(); k <= to.z(); ++k) {
      for (int j = from.y(); j <= to.y(); ++j) {
        for (int i = from.x(); i <= to.x(); ++i) {
          char& in = inside[g.Index(i, j, k)];
          if (in) continue;
          const Eigen::Vector3d c = g.lo + g.cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
          in = p.Contains(c) ? 1 : 0;
        }
      }
    }
  }
  return inside;
}

// The count, sum and sum of outer products of the inside cells' centres,
// about the grid's middle: about the frame's origin, millions of terms of an
// object far from it would cancel digits.
struct Moments {
  std::int64_t count = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

Moments CellMoments(const Grid& g, const std::vector<char>& inside) {
  Moments m;
  for (int k = 0; k < g.n.z(); ++k) {
    for (int j = 0; j < g.n.y(); ++j) {
      for (int i = 0; i < g.n.x(); ++i) {
        if (!inside[g.Index(i, j, k)]) continue;
        const Eigen::Vector3d c = g.cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)) - 0.5 * g.extent;
        ++m.count;
        m.first += c;
        m.second += c * c.transpose();
      }
    }
  }
  return m;
}

}  // namespace

MassProperties UnionMassProperties(const std::vector<TriangleMesh>& hulls, double mass, const std::string& what,
                                   const UnionOptions& options) {
  options.Validate();
  if (!(mass > 0 && std::isfinite(mass))) throw std::invalid_argument(what + ": mass must be > 0, got " + base::FormatG9(mass));
  if (hulls.empty()) throw std::invalid_argument(what + ": no collision piece");
  std::vector<Planes> pieces;
  for (const auto& h : hulls) pieces.push_back(PlanesOf(h));
  const Grid g = GridAround(pieces, options);
  const Moments moments = CellMoments(g, InsideCells(g, pieces));
  const std::int64_t count = moments.count;
  if (count == 0) {
    throw std::invalid_argument(what + ": the collision pieces hold no voxel centre of a " + std::to_string(g.n.x()) +
                                "x" + std::to_string(g.n.y()) + "x" + std::to_string(g.n.z()) +
                                " grid; they enclose no volume");
  }
  const Eigen::Vector3d middle = 0.5 * (g.lo + g.hi);
  const double cell_volume = g.cell.prod();
  MassProperties out;
  out.volume = static_cast<double>(count) * cell_volume;
  const Eigen::Vector3d mean = moments.first / static_cast<double>(count);
  out.center_of_mass = middle + mean;
  const double m = mass / static_cast<double>(count);
  // ∫ x xᵀ about the centre of mass: the voxel centres' spread plus each
  // cell's own (a box of sides s has ∫ x_a² = s_a²/12 per unit mass).
  Eigen::Matrix3d about_com = m * (moments.second - static_cast<double>(count) * mean * mean.transpose());
  about_com.diagonal() += mass / 12.0 * g.cell.cwiseProduct(g.cell);
  out.inertia = about_com.trace() * Eigen::Matrix3d::Identity() - about_com;
  return out;
}

}  // namespace agpush::sim
