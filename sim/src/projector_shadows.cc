#include "agpush/sim/projector_shadows.h"

#include "projector_shadows_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace agpush::sim {
namespace {

void CheckSize(const DepthImage& image, int width, int height, const char* what) {
  if (image.width != width || image.height != height ||
      image.z.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument(std::string("projector shadows: the ") + what + " is " + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + " (" + std::to_string(image.z.size()) +
                                " values), expected " + std::to_string(width) + "x" + std::to_string(height));
  }
}

// The projector's row as a 1-D z-buffer of disparities at its pixel centres
// (columns q = u - d + offset, offset an integer, so that the centres fall on
// the integers exactly as in a rendered projector view); 0 = nothing seen.
// Only the columns [first, last] are kept (the rest cannot matter).
class ProjectorRow {
 public:
  ProjectorRow(std::vector<float>* buffer, int first, int last) : d_(*buffer), first_(first), last_(last) {
    std::fill(d_.begin() + first, d_.begin() + last + 1, 0.0f);
  }

  // The straight piece from (q0, d0) to (q1, d1), q in projector columns:
  // disparity is affine along a plane in both views, so interpolating it
  // linearly between the two columns is exact for planar surfaces.
  void Segment(float q0, float d0, float q1, float d1) {
    if (q0 > q1) {
      std::swap(q0, q1);
      std::swap(d0, d1);
    }
    int first = static_cast<int>(q0);  // q > 0: truncation is floor
    first += static_cast<float>(first) < q0;  // ceil
    const int last = std::min(static_cast<int>(q1), last_);
    first = std::max(first, first_);
    if (first > last) return;
    const float slope = q1 > q0 ? (d1 - d0) / (q1 - q0) : 0.0f;
    for (int k = first; k <= last; ++k) {
      const float d = d0 + slope * (static_cast<float>(k) - q0);
      float& cell = d_[static_cast<std::size_t>(k)];
      if (d > cell) cell = d;
    }
  }

  // Whether the projector sees, at both pixel centres around column q, a
  // surface nearer than z = fb / d by more than the tolerance: with n the
  // farther of the two, fb / d > fb / n + tolerance, multiplied out.
  bool Shadowed(float q, float d, float fb, float tolerance) const {
    const auto k = static_cast<std::size_t>(q);  // within [first, last - 1] for the pixels asked about
    const float n = std::min(d_[k], d_[k + 1]);
    return n > 0 && fb * (n - d) > tolerance * d * n;
  }

 private:
  std::vector<float>& d_;
  int first_, last_;
};


}  // namespace

namespace detail {

ProjectorShadowFinder::ProjectorShadowFinder(const std::vector<float>& disparity, const CameraIntrinsics& camera,
                                             const NoiseOptions& options)
    : width_(camera.width),
      fb_(static_cast<float>(camera.fx * options.baseline)),
      largest_(static_cast<float>(camera.fx * options.baseline / camera.near)),
      tolerance_(static_cast<float>(options.shadow_tolerance)),
      jump_(static_cast<float>(options.edge_disparity_jump_px)) {
  // Columns u - d + offset stay >= 1.5 for every u >= -0.5 (the half-pixel
  // ends) and every disparity the camera measures, and below width + offset.
  offset_ = static_cast<int>(std::ceil(largest_)) + 2;
  buffer_.resize(static_cast<std::size_t>(width_ + offset_ + 2));
  FindLeftSilhouettes(disparity, camera.height);
}

// Whether valid pixels u and u + 1 of row d lie on one surface: their
// disparities differ by at most edge_disparity_jump_px, or by a step that
// continues the one before or after to within half that (a face seen at a
// grazing angle changes its disparity by more than a pixel per pixel, but
// evenly).
bool ProjectorShadowFinder::OneSurface(const float* d, int u) const {
  const float step = d[u + 1] - d[u];
  if (std::abs(step) <= jump_) return true;
  const float half = 0.5f * jump_;
  if (u > 0 && Valid(d[u - 1]) && std::abs(step - (d[u] - d[u - 1])) <= half) return true;
  return u + 2 < width_ && Valid(d[u + 2]) && std::abs(step - (d[u + 2] - d[u + 1])) <= half;
}

// The left silhouettes of near surfaces (table on the left of pixel u + 1,
// the nearer surface from u + 1 on) are what casts shadows: the projector
// sits to the right. Their sub-pixel column matters, because a shadow band
// can be two pixels wide. A row alone only says that the edge lies between
// the centres u and u + 1; along the edge, though, the column of the jump
// steps by one pixel where the true edge crosses a pixel centre, so the
// edge passes through (row between the steps, column of the centre it
// crossed). Joining those crossing points, as morphological antialiasing
// (Reshetov 2009, "Morphological antialiasing") reconstructs edges from
// their staircase, gives the edge on every row between them; beyond the
// first and last crossing the edge is extended along the nearest ones, and
// an edge with no step at all stays half-way.
void ProjectorShadowFinder::FindLeftSilhouettes(const std::vector<float>& disparity, int height) {
  row_start_.assign(static_cast<std::size_t>(height) + 1, 0);
  std::vector<int> chain_of;  // per jump: its chain
  std::vector<std::vector<int>> chains;
  std::size_t previous_begin = 0;
  for (int v = 0; v < height; ++v) {
    const float* d = disparity.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(width_);
    const std::size_t begin = jumps_.size();
    row_start_[static_cast<std::size_t>(v)] = static_cast<int>(begin);
    for (int u = 0; u + 1 < width_; ++u) {
      if (!(d[u + 1] - d[u] > jump_) || !Valid(d[u]) || !Valid(d[u + 1]) || OneSurface(d, u)) continue;
      // Continue the chain of the nearest jump one row up, at most a pixel
      // away and not yet continued.
      int chain = -1;
      for (std::size_t j = previous_begin; j < begin; ++j) {
        const int c = chain_of[j];
        if (std::abs(jumps_[j].u - u) <= 1 && chains[static_cast<std::size_t>(c)].back() == static_cast<int>(j) &&
            (chain < 0 || std::abs(jumps_[j].u - u) < std::abs(jumps_[chains[static_cast<std::size_t>(chain)].back()].u - u)))
          chain = c;
      }
      if (chain < 0) {
        chain = static_cast<int>(chains.size());
        chains.emplace_back();
      }
      chains[static_cast<std::size_t>(chain)].push_back(static_cast<int>(jumps_.size()));
      chain_of.push_back(chain);
      jumps_.push_back({v, u, static_cast<float>(u) + 0.5f});
    }
    previous_begin = begin;
  }
  row_start_[static_cast<std::size_t>(height)] = static_cast<int>(jumps_.size());

  for (const std::vector<int>& chain : chains) RefineChain(chain);
}

// One chain: between two crossings where the edge moves the same way, it
// runs straight from one to the other; between crossings where it turns
// back (a corner, or the widest point of a curved outline) nothing better
// than half-way is known. Before the first and after the last crossing it
// continues along the two nearest ones, or, after a lone crossing, by a
// pixel per longest run of equal columns seen.
void ProjectorShadowFinder::RefineChain(const std::vector<int>& chain) {
  struct Crossing {
    float v, x;
    int direction;  // +1: the edge moves right going down
  };
  std::vector<Crossing> crossings;
  int run = 1, longest = 1;
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const Jump& a = jumps_[static_cast<std::size_t>(chain[i - 1])];
    const Jump& b = jumps_[static_cast<std::size_t>(chain[i])];
    if (b.u == a.u) {
      longest = std::max(longest, ++run);
      continue;
    }
    crossings.push_back({static_cast<float>(a.v) + 0.5f, static_cast<float>(std::max(a.u, b.u)), b.u > a.u ? 1 : -1});
    run = 1;
  }
  if (crossings.empty()) return;  // a vertical edge: nothing says where in the pixel it lies
  auto line = [](const Crossing& p, const Crossing& q, float v) { return p.x + (q.x - p.x) * (v - p.v) / (q.v - p.v); };
  for (int j : chain) {
    Jump& jump = jumps_[static_cast<std::size_t>(j)];
    const float v = static_cast<float>(jump.v), u = static_cast<float>(jump.u);
    std::size_t next = 0;  // the first crossing below row v
    while (next < crossings.size() && crossings[next].v < v) ++next;
    float edge = u + 0.5f;
    if (next > 0 && next < crossings.size()) {
      const Crossing &p = crossings[next - 1], &q = crossings[next];
      if (p.direction == q.direction) edge = line(p, q, v);
    } else {
      // Beyond the crossings: the two nearest if they agree, else the lone
      // crossing with a pixel per longest run.
      const bool above = next == 0;
      const Crossing& p = above ? crossings[0] : crossings.back();
      const Crossing* q = nullptr;
      if (crossings.size() >= 2) q = above ? &crossings[1] : &crossings[crossings.size() - 2];
      if (q && q->direction == p.direction) {
        edge = line(p, *q, v);
      } else {
        edge = p.x + static_cast<float>(p.direction) * (v - p.v) / static_cast<float>(longest);
      }
    }
    // The row itself says the edge lies between its two pixel centres.
    jump.edge = std::clamp(edge, u + 0.02f, u + 0.98f);
  }
}

// Where the projector sees the end of the near surface whose pixels run
// from n in direction `inward` away from its edge at column `edge`: the
// point (projector column without the offset, disparity). The surface is
// fitted through its first three pixels as d(s) = A + B √s + C s, s the
// distance from the edge [px]: C alone is a plane, B the way a curved
// surface recedes at its outline (a cylinder's depth changes as √s there,
// so that a cup's rim is ~0.4 px of disparity farther at its outline than
// at its first pixel's centre). The projector, beside the camera, sees such
// a surface end a little inside the camera's outline, where the surface's
// projector column is least (greatest for a right outline). With fewer
// pixels on the surface, a plane through two, or a constant.
ProjectorShadowFinder::EdgePoint ProjectorShadowFinder::NearSurfaceAtEdge(const float* d, int n, int inward,
                                                                          float edge) const {
  const float s1 = std::abs(static_cast<float>(n) - edge);
  auto on_surface = [&](int i, int previous) {
    return i >= 0 && i < width_ && Valid(d[i]) && OneSurface(d, std::min(i, previous));
  };
  const int n2 = n + inward, n3 = n + 2 * inward;
  EdgePoint at_edge{edge - d[n], d[n]};
  if (!on_surface(n2, n)) return at_edge;
  if (!on_surface(n3, n2)) {
    const float c = d[n2] - d[n];  // per pixel inwards
    at_edge.d = d[n] - c * s1;
    at_edge.q = edge - at_edge.d;
    return at_edge;
  }
  const float r1 = std::sqrt(s1), r2 = std::sqrt(s1 + 1), r3 = std::sqrt(s1 + 2);
  const float b = ((d[n2] - d[n]) - (d[n3] - d[n2])) / ((r2 - r1) - (r3 - r2));
  const float c = (d[n2] - d[n]) - b * (r2 - r1);
  const float a = d[n] - b * r1 - c * s1;
  if (!(std::abs(a - d[n]) <= jump_)) return at_edge;  // not a surface this model describes
  // The point at distance s lies at camera column edge + inward · s and
  // projector column edge + inward · s - d(s); what counts is how far the
  // surface reaches towards its edge's side in the projector (least column
  // for a left outline, greatest for a right one). d/ds of inward s - b √s
  // - c s vanishes at √s = b / (2 (inward - c)).
  const float in = static_cast<float>(inward);
  auto q = [&](float s) { return edge + in * s - (a + b * std::sqrt(s) + c * s); };
  EdgePoint best{q(0), a};
  const float denominator = 2 * (in - c);
  if (denominator != 0) {
    const float root = b / denominator;
    if (root > 0 && root * root < s1) {
      const float s = root * root;
      const float qs = q(s);
      if (inward > 0 ? qs < best.q : qs > best.q) best = {qs, a + b * root + c * s};
    }
  }
  return best;
}

// A row in three passes. (1) What each pixel adds to the projector's row
// (the piece to its right neighbour, or across a depth jump the near
// surface's end and the hidden side, or half a pixel where nothing continues
// it) and the columns that reaches. (2) Which pixels could be in shadow at
// all: a pixel's two projector cells must be reached by pieces other than
// those of its own surface around it, from two pixels to its right on (or a
// jump next to it), or from pixels to its left reaching past it. Where the
// projector sees the row in the camera's order, which is nearly everywhere,
// no pixel qualifies and the row is done. (3) The z-buffer over the columns
// of the pixels that qualify, and their test. (A pixel that only its own
// neighbours could shadow, at the bottom of a crease sharper than the
// tolerance, is taken to be lit.) Each pass is a loop over the row in a
// function of its own; the calls cost nothing next to the loops.
void ProjectorShadowFinder::Row(int v, const float* d, std::uint8_t* shadowed) {
  std::fill(shadowed, shadowed + width_, std::uint8_t{0});
  Pixels pixels{0, 0};
  if (!PixelsToPass(d, &pixels)) return;
  BuildPieces(v, d, pixels);
  const Columns columns = MarkCandidates(d, pixels, shadowed);
  if (columns.last < 0) return;  // nothing to test: all zeros already
  TestCandidates(d, pixels, columns, shadowed);
}

// First the common case, cheaply: where, between its first and last valid
// pixel, a row has no gap and its projector columns rise by more than 0.75 px
// from pixel to pixel (its disparity rises by less than 0.25 px), no pixel
// qualifies in Row's pass (2): false. Else only the pixels within the row's
// disparity range plus 3 px of the pairs that break this need the passes: a
// shadow reaches that far left of its occluder, and the part of the occluder
// that casts it that far right.
bool ProjectorShadowFinder::PixelsToPass(const float* d, Pixels* pixels) const {
  const int w = width_;
  int u0 = 0, u1 = w - 1;
  while (u0 < w && !Valid(d[u0])) ++u0;
  while (u1 > u0 && !Valid(d[u1])) --u1;
  int first_break = -1, last_break = -1;
  float d_min = std::numeric_limits<float>::infinity(), d_max = 0;
  for (int u = u0; u < u1; ++u) {
    if (!(d[u + 1] - d[u] < 0.25f)) {  // also a gap: NaN
      if (first_break < 0) first_break = u;
      last_break = u;
    }
  }
  if (first_break < 0) return false;
  for (int u = u0; u <= u1; ++u)
    if (Valid(d[u])) d_min = std::min(d_min, d[u]), d_max = std::max(d_max, d[u]);
  const int range = static_cast<int>(std::ceil(d_max - d_min)) + 3;
  pixels->begin = std::max(u0, first_break - range);
  pixels->end = std::min(u1 + 1, last_break + range + 1);  // one past the last pixel to look at
  return true;
}

// Pass (1): pieces_[u] for the pixels to pass.
void ProjectorShadowFinder::BuildPieces(int v, const float* d, Pixels pixels) {
  const int w = width_;
  const float offset = static_cast<float>(offset_);
  constexpr float kNone = std::numeric_limits<float>::infinity();
  pieces_.resize(static_cast<std::size_t>(w));
  const Jump* jump = jumps_.data() + row_start_[static_cast<std::size_t>(v)];
  const Jump* jumps_end = jumps_.data() + row_start_[static_cast<std::size_t>(v) + 1];
  for (int u = pixels.begin; u < pixels.end; ++u) {
    Piece& p = pieces_[static_cast<std::size_t>(u)];
    p.kind = Piece::kNothing;
    if (!Valid(d[u])) {
      p.lo = kNone, p.hi = -kNone;
      continue;
    }
    p.q = static_cast<float>(u) - d[u] + offset;
    p.open_left = !(u > 0 && Valid(d[u - 1]));
    p.lo = p.open_left ? p.q - 0.5f : p.q;
    p.hi = p.q;
    if (!(u + 1 < w && Valid(d[u + 1]))) {
      p.kind = Piece::kEnd;
      p.hi = p.q + 0.5f;
      continue;
    }
    const float q_next = static_cast<float>(u + 1) - d[u + 1] + offset;
    p.lo = std::min(p.lo, q_next), p.hi = std::max(p.hi, q_next);
    if (OneSurface(d, u)) {
      p.kind = Piece::kSurface;
      continue;
    }
    // A depth jump: the near surface reaches to the edge, half-way between
    // the pixels or where FindLeftSilhouettes put it, and the side the
    // camera cannot see is taken to run straight from there to the far pixel.
    float edge = static_cast<float>(u) + 0.5f;
    while (jump != jumps_end && jump->u < u) ++jump;
    if (jump != jumps_end && jump->u == u) edge = jump->edge;
    const bool near_left = d[u] > d[u + 1];
    const EdgePoint e = NearSurfaceAtEdge(d, near_left ? u : u + 1, near_left ? -1 : 1, edge);
    p.kind = Piece::kJump;
    p.edge_q = e.q + offset, p.edge_d = e.d;
    p.lo = std::min(p.lo, p.edge_q), p.hi = std::max(p.hi, p.edge_q);
  }
}

// Pass (2): shadowed[u] = 1 for the pixels to test, and the projector
// columns their test reads.
ProjectorShadowFinder::Columns ProjectorShadowFinder::MarkCandidates(const float* d, Pixels pixels,
                                                                     std::uint8_t* shadowed) {
  constexpr float kNone = std::numeric_limits<float>::infinity();
  const int begin = pixels.begin, end = pixels.end;
  // reach_[u]: the least column reached by the pieces of pixels u and on.
  reach_.resize(static_cast<std::size_t>(width_) + 2);
  reach_[static_cast<std::size_t>(end)] = reach_[static_cast<std::size_t>(end) + 1] = kNone;
  for (int u = end - 1; u >= begin; --u)
    reach_[static_cast<std::size_t>(u)] = std::min(pieces_[static_cast<std::size_t>(u)].lo, reach_[static_cast<std::size_t>(u) + 1]);
  Columns columns{std::numeric_limits<int>::max(), -1};
  float left_reach = -kNone;  // the greatest column reached by the pieces of pixels < u - 1
  for (int u = begin; u < end; ++u) {
    const Piece& p = pieces_[static_cast<std::size_t>(u)];
    if (u >= begin + 2) left_reach = std::max(left_reach, pieces_[static_cast<std::size_t>(u) - 2].hi);
    bool candidate = false;
    if (p.lo != kNone) {
      float right = reach_[static_cast<std::size_t>(u) + 2];
      if (u + 2 < end && pieces_[static_cast<std::size_t>(u) + 1].kind == Piece::kJump && d[u + 2] > d[u + 1])
        right = std::min(right, pieces_[static_cast<std::size_t>(u) + 1].lo);  // a left outline next to it
      candidate = right <= p.q + 1 || left_reach > p.q;
    }
    shadowed[u] = candidate ? 1 : 0;  // for now: whether to test it
    if (candidate) {
      const int k = static_cast<int>(p.q);
      columns.first = std::min(columns.first, k), columns.last = std::max(columns.last, k + 1);
    }
  }
  return columns;
}

// Pass (3): the projector's z-buffer over `columns`, drawn from the pieces
// that reach them, and the test of the pixels marked in pass (2).
void ProjectorShadowFinder::TestCandidates(const float* d, Pixels pixels, Columns columns,
                                           std::uint8_t* shadowed) {
  const float offset = static_cast<float>(offset_);
  const int first = columns.first, last = columns.last;
  ProjectorRow row(&buffer_, first, last);
  for (int u = pixels.begin; u < pixels.end; ++u) {
    const Piece& p = pieces_[static_cast<std::size_t>(u)];
    if (p.hi < static_cast<float>(first) || p.lo > static_cast<float>(last)) continue;  // also skips invalid pixels
    if (p.open_left) row.Segment(p.q - 0.5f, d[u], p.q, d[u]);
    switch (p.kind) {
      case Piece::kEnd:
        row.Segment(p.q, d[u], p.q + 0.5f, d[u]);
        break;
      case Piece::kSurface:
        row.Segment(p.q, d[u], static_cast<float>(u + 1) - d[u + 1] + offset, d[u + 1]);
        break;
      case Piece::kJump: {
        const bool near_left = d[u] > d[u + 1];
        const int n = near_left ? u : u + 1, f = near_left ? u + 1 : u;
        row.Segment(static_cast<float>(n) - d[n] + offset, d[n], p.edge_q, p.edge_d);
        row.Segment(p.edge_q, p.edge_d, static_cast<float>(f) - d[f] + offset, d[f]);
        break;
      }
      case Piece::kNothing:
        break;
    }
  }
  for (int u = pixels.begin; u < pixels.end; ++u)
    if (shadowed[u]) shadowed[u] = row.Shadowed(pieces_[static_cast<std::size_t>(u)].q, d[u], fb_, tolerance_) ? 1 : 0;
}

}  // namespace detail

Eigen::Isometry3d ProjectorPose(const Eigen::Isometry3d& X_WC, const NoiseOptions& options) {
  Eigen::Isometry3d X_WP = X_WC;
  X_WP.translation() += X_WC.linear().col(0) * options.baseline;
  return X_WP;
}

std::vector<std::uint8_t> ProjectorShadowMask(const DepthImage& clean, const CameraIntrinsics& camera,
                                              const NoiseOptions& options) {
  options.Validate();
  camera.Validate();
  CheckSize(clean, camera.width, camera.height, "depth image");
  const double fb = camera.fx * options.baseline;
  std::vector<float> disparity(clean.z.size());
  for (std::size_t i = 0; i < disparity.size(); ++i) disparity[i] = static_cast<float>(fb / clean.z[i]);  // NaN stays NaN
  std::vector<std::uint8_t> shadowed(clean.z.size());
  detail::ProjectorShadowFinder finder(disparity, camera, options);
  for (int v = 0; v < camera.height; ++v) {
    const std::size_t first = static_cast<std::size_t>(v) * static_cast<std::size_t>(camera.width);
    finder.Row(v, disparity.data() + first, shadowed.data() + first);
  }
  return shadowed;
}

CameraIntrinsics ProjectorIntrinsics(const CameraIntrinsics& camera, const NoiseOptions& options) {
  camera.Validate();
  // Seen from the projector (to the camera's right), a point appears
  // fx · baseline / z pixels further left: widen the image on that side only.
  const int margin = static_cast<int>(std::ceil(camera.fx * options.baseline / camera.near)) + 2;
  CameraIntrinsics p = camera;
  p.width = camera.width + margin;
  p.cx = camera.cx + margin;
  p.near = std::min(0.01, 0.5 * camera.near);
  p.far = camera.far + options.shadow_tolerance + 0.01;
  return p;
}

std::vector<std::uint8_t> RenderedProjectorShadowMask(const DepthImage& clean, const DepthImage& projector_depth,
                                                      const CameraIntrinsics& camera, const NoiseOptions& options) {
  options.Validate();
  camera.Validate();
  CheckSize(clean, camera.width, camera.height, "depth image");
  const CameraIntrinsics pk = ProjectorIntrinsics(camera, options);
  CheckSize(projector_depth, pk.width, pk.height, "projector depth image");
  const double fb = camera.fx * options.baseline;
  const auto tolerance = static_cast<float>(options.shadow_tolerance);
  std::vector<std::uint8_t> shadowed(clean.z.size(), 0);
  for (int v = 0; v < clean.height; ++v) {
    // Same orientation, offset along x: a point keeps its z and its row; only
    // its column moves, by the disparity.
    const long long row = std::llround(pk.fy * (v - camera.cy) / camera.fy + pk.cy);
    const float* z_row = clean.z.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(clean.width);
    std::uint8_t* out = shadowed.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(clean.width);
    for (int u = 0; u < clean.width; ++u) {
      const float z = z_row[u];
      if (std::isnan(z)) continue;
      if (row < 0 || row >= pk.height) {
        out[u] = 1;  // outside the projector's view
        continue;
      }
      const float* lit = projector_depth.z.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(pk.width);
      const double up = pk.fx / camera.fx * (u - camera.cx) + pk.cx - fb / z;
      if (!(up >= 0 && up < pk.width - 1)) {
        out[u] = 1;
        continue;
      }
      const auto u0 = static_cast<std::size_t>(up);
      // The farther of the two projector pixels around the point decides, so
      // that a surface sampled between two pixels is never shadowed by itself.
      const float a = lit[u0], b = lit[u0 + 1];
      if (std::isnan(a) || std::isnan(b)) continue;  // nothing in front there
      out[u] = z > std::max(a, b) + tolerance ? 1 : 0;
    }
  }
  return shadowed;
}

}  // namespace agpush::sim
