#include "agpush/sim/table_surface.h"

#include "checks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace agpush::sim {
namespace {

constexpr int kBins = 20;         // histogram bins over [-band, band]
constexpr int kModeWindow = 5;    // bins of the window that finds a cell's mode
constexpr int kRefineRadius = 4;  // bins either side of the mode kept for the refined mean
constexpr long kMaxCells = 4000000;

struct Candidate {
  float s, t, h;
};

// A cell's level from its height histogram (kBins counts and sums): the
// mean of the fullest window of kModeWindow bins, refined once as the mean of
// the bins within kRefineRadius of it. Empty when the window holds fewer
// than min_points.
std::optional<float> CellLevel(const int* count, const float* sum, double band, int min_points) {
  const double bin_width = 2 * band / kBins;
  int best = -1, best_count = 0, window = 0;
  for (int b = 0; b < kBins; ++b) {
    window += count[b];
    if (b >= kModeWindow) window -= count[b - kModeWindow];
    if (b >= kModeWindow - 1 && window > best_count) best_count = window, best = b - kModeWindow + 1;
  }
  if (best_count < min_points) return std::nullopt;
  double s = 0;
  for (int b = best; b < best + kModeWindow; ++b) s += sum[b];
  const double mode = s / best_count;
  const int centre = std::clamp(static_cast<int>((mode + band) / bin_width), 0, kBins - 1);
  long kept = 0;
  s = 0;
  for (int b = std::max(0, centre - kRefineRadius); b <= std::min(kBins - 1, centre + kRefineRadius); ++b) {
    kept += count[b];
    s += sum[b];
  }
  return static_cast<float>(s / static_cast<double>(kept));
}

// Unmeasured cells, ring by ring: the mean of the known 8-neighbours of the
// previous rings. At least one cell must be known.
void FillUnmeasured(long rows, long cols, std::vector<char>& known, std::vector<float>& level) {
  std::size_t unknown = static_cast<std::size_t>(std::count(known.begin(), known.end(), 0));
  std::vector<std::size_t> ring;
  while (unknown > 0) {
    ring.clear();
    for (long r = 0; r < rows; ++r) {
      for (long c = 0; c < cols; ++c) {
        const auto at = static_cast<std::size_t>(r * cols + c);
        if (known[at]) continue;
        double s = 0;
        int k = 0;
        for (long rr = std::max(0L, r - 1); rr <= std::min(rows - 1, r + 1); ++rr) {
          for (long cc = std::max(0L, c - 1); cc <= std::min(cols - 1, c + 1); ++cc) {
            const auto nb = static_cast<std::size_t>(rr * cols + cc);
            if (!known[nb]) continue;
            s += level[nb];
            ++k;
          }
        }
        if (k == 0) continue;
        level[at] = static_cast<float>(s / k);
        ring.push_back(at);
      }
    }
    for (std::size_t at : ring) known[at] = 1;
    unknown -= ring.size();
  }
}

}  // namespace

void TableSurfaceOptions::Validate() const {
  const std::string what = "table surface options";
  detail::Require(std::isfinite(cell_size) && cell_size >= 0.005, what, "cell_size", ">= 0.005", cell_size);
  detail::Require(std::isfinite(band) && band > 0, what, "band", "> 0", band);
  detail::Require(min_cell_points >= 1, what, "min_cell_points", ">= 1", min_cell_points);
  detail::Require(max_fit_points >= 1, what, "max_fit_points", ">= 1", max_fit_points);
}

double TableSurface::Offset(const Eigen::Vector3d& p_W) const {
  const double s = (p_W.dot(e1_W) - first_centre[0]) / cell_size;
  const double t = (p_W.dot(e2_W) - first_centre[1]) / cell_size;
  const double cs = std::clamp(s, 0.0, static_cast<double>(cols - 1));
  const double ct = std::clamp(t, 0.0, static_cast<double>(rows - 1));
  const int c0 = std::min(static_cast<int>(cs), std::max(cols - 2, 0));
  const int r0 = std::min(static_cast<int>(ct), std::max(rows - 2, 0));
  const int c1 = std::min(c0 + 1, cols - 1), r1 = std::min(r0 + 1, rows - 1);
  const double fs = cs - c0, ft = ct - r0;
  auto at = [&](int r, int c) { return static_cast<double>(offset[static_cast<std::size_t>(r * cols + c)]); };
  return (1 - ft) * ((1 - fs) * at(r0, c0) + fs * at(r0, c1)) + ft * ((1 - fs) * at(r1, c0) + fs * at(r1, c1));
}

double TableSurface::Height(const Eigen::Vector3d& p_W) const {
  return plane_W.head<3>().dot(p_W) + plane_W[3] - Offset(p_W);
}

namespace {

// Per cell (r, c) as Offset picks its bilinear patch (nodes r..r+1,
// c..c+1), the bounds of `offset` over nodes r-1..r+2, c-1..c+2: the patch
// grown by one node each way, so that a cell index computed in float, off
// by at most one from Offset's, still finds bounds that hold its patch.
struct PatchBounds {
  std::vector<float> lo, hi;
};

PatchBounds GrownPatchBounds(const TableSurface& s) {
  const int rows = s.rows, cols = s.cols;
  auto at = [cols](int r, int c) { return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c); };
  PatchBounds across{std::vector<float>(s.offset.size()), std::vector<float>(s.offset.size())};
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      float lo = s.offset[at(r, c)], hi = lo;
      for (int k = std::max(0, c - 1); k <= std::min(cols - 1, c + 2); ++k) {
        lo = std::min(lo, s.offset[at(r, k)]);
        hi = std::max(hi, s.offset[at(r, k)]);
      }
      across.lo[at(r, c)] = lo;
      across.hi[at(r, c)] = hi;
    }
  }
  PatchBounds out = across;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      for (int k = std::max(0, r - 1); k <= std::min(rows - 1, r + 2); ++k) {
        out.lo[at(r, c)] = std::min(out.lo[at(r, c)], across.lo[at(k, c)]);
        out.hi[at(r, c)] = std::max(out.hi[at(r, c)], across.hi[at(k, c)]);
      }
    }
  }
  return out;
}

}  // namespace

namespace {

// PointsAboveSurface's fast test, in float: it settles a point only when the
// margin covers float's rounding: |h_float - h| <= 6 · 2^-24 · (|x| + |y| +
// |z| + |d|) for a unit normal, and the margin takes 1e-6 times that sum, ~3
// times more. The cell it finds is within one of Offset's for any point
// within 10^4 m, and the grown bounds allow for that.
struct FastTest {
  float n0, n1, n2, n3, abs_d;
  float fixed_margin;  // the thresholds' own rounding to float
  Eigen::Vector3f e1, e2;
  float s0, t0, inverse_cell, max_c0, max_r0;
  float floor_f, ceiling_f, min_height_f;
  int cols;
};

// The fast test's constants; the band's floor and ceiling as the exact test
// computes them.
FastTest MakeFastTest(const TableSurface& surface, const Eigen::Vector4d& plane_W, double min_height) {
  const double surely_below = min_height + surface.min_offset;
  const double surely_above = min_height + surface.max_offset;
  FastTest f;
  f.n0 = static_cast<float>(plane_W[0]), f.n1 = static_cast<float>(plane_W[1]);
  f.n2 = static_cast<float>(plane_W[2]), f.n3 = static_cast<float>(plane_W[3]);
  f.abs_d = std::abs(f.n3);
  f.fixed_margin =
      static_cast<float>(1e-9 + 1e-7 * (std::abs(surely_below) + std::abs(surely_above) + std::abs(min_height)));
  f.e1 = surface.e1_W.cast<float>();
  f.e2 = surface.e2_W.cast<float>();
  f.s0 = static_cast<float>(surface.first_centre[0]), f.t0 = static_cast<float>(surface.first_centre[1]);
  f.inverse_cell = static_cast<float>(1 / surface.cell_size);
  f.max_c0 = static_cast<float>(std::max(surface.cols - 2, 0));
  f.max_r0 = static_cast<float>(std::max(surface.rows - 2, 0));
  f.floor_f = static_cast<float>(surely_below), f.ceiling_f = static_cast<float>(surely_above);
  f.min_height_f = static_cast<float>(min_height);
  f.cols = surface.cols;
  return f;
}

// One block of points, small enough for L1. Members of one struct, so that
// the compiler knows the arrays do not overlap and vectorises the passes.
constexpr int kBlock = 256;
struct Block {
  alignas(16) float x[kBlock], y[kBlock], z[kBlock], h[kBlock], margin[kBlock];
  alignas(16) int cell[kBlock];
  alignas(16) std::uint8_t verdict[kBlock];  // 0 below, 1 above, 2 doubtful
};

// The fast test's verdicts on the block's first m points: a pass the compiler
// vectorises (height, margin, cell), then a branch-free verdict (under Kinect
// noise table points fall on either side at random). `f` by value: a local
// copy that no store to the block can alias, so its fields stay in registers.
inline void JudgeBlock(const FastTest f, const PatchBounds& bounds, int m, Block& b) {
  for (int k = 0; k < m; ++k) {
    b.h[k] = f.n0 * b.x[k] + f.n1 * b.y[k] + f.n2 * b.z[k] + f.n3;
    b.margin[k] = 1e-6f * (std::abs(b.x[k]) + std::abs(b.y[k]) + std::abs(b.z[k]) + f.abs_d) + f.fixed_margin;
    const float s = std::min(std::max((f.e1.x() * b.x[k] + f.e1.y() * b.y[k] + f.e1.z() * b.z[k] - f.s0) * f.inverse_cell, 0.0f), f.max_c0);
    const float t = std::min(std::max((f.e2.x() * b.x[k] + f.e2.y() * b.y[k] + f.e2.z() * b.z[k] - f.t0) * f.inverse_cell, 0.0f), f.max_r0);
    b.cell[k] = static_cast<int>(t) * f.cols + static_cast<int>(s);
  }
  for (int k = 0; k < m; ++k) {
    const float room = b.h[k] - f.min_height_f;  // above iff the offset under the point <= room
    const float lo = bounds.lo[static_cast<std::size_t>(b.cell[k])], hi = bounds.hi[static_cast<std::size_t>(b.cell[k])];
    const int clears_band = static_cast<int>(b.h[k] >= f.ceiling_f + b.margin[k]);
    const int clears_patch = static_cast<int>(b.h[k] >= f.floor_f + b.margin[k]) & static_cast<int>(room >= hi + b.margin[k]);
    const int in = clears_band | clears_patch;
    const int out = static_cast<int>(b.h[k] < f.floor_f - b.margin[k]) | static_cast<int>(room < lo - b.margin[k]);
    b.verdict[k] = static_cast<std::uint8_t>(in | (((in | out) ^ 1) << 1));
  }
}

}  // namespace

std::vector<int> PointsAboveSurface(const TableSurface& surface, const Eigen::Vector4d& plane_W,
                                    const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                                    double min_height) {
  if (surface.offset.size() != static_cast<std::size_t>(surface.rows) * static_cast<std::size_t>(surface.cols)) {
    throw std::invalid_argument("table surface: " + std::to_string(surface.offset.size()) + " offsets for " +
                                std::to_string(surface.rows) + " x " + std::to_string(surface.cols) + " cells");
  }
  // The exact test, in double as the callers always wrote it: below the
  // band's floor, out; at or above its ceiling, in; between, the offset
  // under the point decides.
  const double surely_below = min_height + surface.min_offset;
  const double surely_above = min_height + surface.max_offset;
  auto exact = [&](int i) {
    const pcl::PointXYZ& p = cloud[static_cast<std::size_t>(i)];
    const double h = plane_W[0] * p.x + plane_W[1] * p.y + plane_W[2] * p.z + plane_W[3];
    if (h < surely_below) return false;
    return h >= surely_above || h - surface.Offset(p.getVector3fMap().cast<double>()) >= min_height;
  };
  const FastTest fast = MakeFastTest(surface, plane_W, min_height);
  const PatchBounds bounds = GrownPatchBounds(surface);

  // By blocks: a gather, the fast verdicts, then the rare doubtful points.
  Block b;
  std::vector<int> above;
  above.reserve(indices.size() / 16);
  for (std::size_t start = 0; start < indices.size(); start += kBlock) {
    const int m = static_cast<int>(std::min<std::size_t>(kBlock, indices.size() - start));
    const int* block = indices.data() + start;
    for (int k = 0; k < m; ++k) {
      const pcl::PointXYZ& p = cloud[static_cast<std::size_t>(block[k])];
      b.x[k] = p.x;
      b.y[k] = p.y;
      b.z[k] = p.z;
    }
    JudgeBlock(fast, bounds, m, b);
    for (int k = 0; k < m; ++k) {
      if (b.verdict[k] == 1 || (b.verdict[k] == 2 && exact(block[k]))) above.push_back(block[k]);
    }
  }
  return above;
}

namespace {

// In-plane axes: x_W and y_W projected onto the plane, as near to them as the
// tilt allows, so that the grid's rows run across the view. Sets plane_W
// (normalised), e1_W and e2_W.
void SetPlaneAxes(const Eigen::Vector4d& plane_W, TableSurface* surface) {
  const Eigen::Vector3d n = plane_W.head<3>().normalized();
  surface->plane_W << n, plane_W[3] / plane_W.head<3>().norm();
  const Eigen::Vector3d x_W = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e1 = x_W - x_W.dot(n) * n;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - n.y() * n;
  e1.normalize();
  surface->e1_W = e1;
  surface->e2_W = n.cross(e1);
}

// The points of an even subsample within the band, in plane coordinates,
// and their bounds in (s, t).
struct Candidates {
  std::vector<Candidate> points;
  Eigen::Array2d lo = Eigen::Array2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
};

Candidates BandCandidates(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                          const TableSurface& surface, const TableSurfaceOptions& options) {
  const std::size_t stride =
      std::max<std::size_t>(1, (indices.size() + static_cast<std::size_t>(options.max_fit_points) - 1) /
                                   static_cast<std::size_t>(options.max_fit_points));
  Candidates out;
  out.points.reserve(indices.size() / stride + 1);
  const Eigen::Vector3f nf = surface.plane_W.head<3>().cast<float>(), e1f = surface.e1_W.cast<float>(),
                        e2f = surface.e2_W.cast<float>();
  const auto df = static_cast<float>(surface.plane_W[3]), band = static_cast<float>(options.band);
  for (std::size_t k = 0; k < indices.size(); k += stride) {
    const int i = indices[k];
    if (i < 0 || static_cast<std::size_t>(i) >= cloud.size()) {
      throw std::invalid_argument("table surface: index " + std::to_string(i) + " is outside the cloud of " +
                                  std::to_string(cloud.size()) + " points");
    }
    const Eigen::Vector3f p = cloud[static_cast<std::size_t>(i)].getVector3fMap();
    const float h = nf.dot(p) + df;
    if (!(std::abs(h) <= band)) continue;
    const Candidate c{e1f.dot(p), e2f.dot(p), h};
    out.points.push_back(c);
    out.lo = out.lo.min(Eigen::Array2d(c.s, c.t));
    out.hi = out.hi.max(Eigen::Array2d(c.s, c.t));
  }
  return out;
}

// Sizes the grid of cells to cover the candidates' bounds.
void SetGrid(const Candidates& candidates, double cell, TableSurface* surface) {
  const Eigen::Array2d &lo = candidates.lo, &hi = candidates.hi;
  const long cols = static_cast<long>(std::floor((hi[0] - lo[0]) / cell)) + 1;
  const long rows = static_cast<long>(std::floor((hi[1] - lo[1]) / cell)) + 1;
  if (cols * rows > kMaxCells) {
    throw std::invalid_argument("table surface: the table spans " + std::to_string(cols) + " x " +
                                std::to_string(rows) + " cells of " + base::FormatG9(cell) +
                                " m, more than 4e6; use larger cells");
  }
  surface->cell_size = cell;
  surface->cols = static_cast<int>(cols);
  surface->rows = static_cast<int>(rows);
  surface->first_centre = lo.matrix() + Eigen::Vector2d::Constant(cell / 2);
}

// Each cell's level from the histogram of its candidates' heights; `known`
// marks the cells that have one.
void MeasureCells(const Candidates& candidates, const TableSurface& surface, const TableSurfaceOptions& options,
                  std::vector<float>* level, std::vector<char>* known) {
  const long cols = surface.cols, rows = surface.rows;
  const double cell = surface.cell_size;
  const auto n_cells = static_cast<std::size_t>(cols * rows);
  std::vector<int> count(n_cells * kBins, 0);
  std::vector<float> sum(n_cells * kBins, 0.0f);
  const double bin_width = 2 * options.band / kBins;
  for (const Candidate& c : candidates.points) {
    const long col = std::min(cols - 1, static_cast<long>((c.s - candidates.lo[0]) / cell));
    const long row = std::min(rows - 1, static_cast<long>((c.t - candidates.lo[1]) / cell));
    const int bin = std::clamp(static_cast<int>((c.h + options.band) / bin_width), 0, kBins - 1);
    const std::size_t at = static_cast<std::size_t>(row * cols + col) * kBins + static_cast<std::size_t>(bin);
    ++count[at];
    sum[at] += c.h;
  }
  level->assign(n_cells, 0.0f);
  known->assign(n_cells, 0);
  for (std::size_t at = 0; at < n_cells; ++at) {
    if (const auto l = CellLevel(&count[at * kBins], &sum[at * kBins], options.band, options.min_cell_points)) {
      (*level)[at] = *l;
      (*known)[at] = 1;
    }
  }
}

}  // namespace

TableSurface FitTableSurface(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                             const Eigen::Vector4d& plane_W, const TableSurfaceOptions& options) {
  options.Validate();
  TableSurface surface;
  SetPlaneAxes(plane_W, &surface);
  const Candidates candidates = BandCandidates(cloud, indices, surface, options);
  if (candidates.points.empty()) return surface;
  SetGrid(candidates, options.cell_size, &surface);

  // Each cell's level, then the unmeasured ones from their neighbours.
  std::vector<float> level;
  std::vector<char> known;
  MeasureCells(candidates, surface, options, &level, &known);
  if (std::find(known.begin(), known.end(), 1) == known.end()) {
    surface.offset.assign(level.size(), 0.0f);
    return surface;
  }
  FillUnmeasured(surface.rows, surface.cols, known, level);
  surface.offset = std::move(level);
  const auto [mn, mx] = std::minmax_element(surface.offset.begin(), surface.offset.end());
  surface.min_offset = *mn;
  surface.max_offset = *mx;
  return surface;
}

}  // namespace agpush::sim
