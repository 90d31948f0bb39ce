#include "agpush/sim/depth_noise.h"

#include "agpush/base/enum_names.h"
#include "agpush/base/random.h"

#include "checks.h"
#include "projector_shadows_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

namespace agpush::sim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

void Require(bool ok, const char* field, const char* rule, double value) {
  detail::Require(ok, "noise options", field, rule, value);
}

// The ziggurat for standard normal deviates (Marsaglia & Tsang 2000, "The
// Ziggurat Method for Generating Random Variables"; layer test as in Doornik
// 2005): 128 layers of equal area v under exp(-x²/2), the base one holding
// the tail beyond r. Written from the papers' description.
struct Ziggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;          // right edge of the base layer's rectangle
  static constexpr double kV = 9.91256303526217e-3;     // area of each layer
  double x[kLayers + 1];  // x[0] = v / f(r) > x[1] = r > ... > x[128] = 0
  double f[kLayers + 1];  // f[i] = exp(-x[i]² / 2); f[0] = f(r) for the base layer
  double ratio[kLayers];  // x[i + 1] / x[i]: below it a point lies under the curve

  Ziggurat() {
    x[0] = kV / std::exp(-0.5 * kR * kR);
    x[1] = kR;
    for (int i = 1; i < kLayers - 1; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(kV / x[i] + std::exp(-0.5 * x[i] * x[i])));
    x[kLayers] = 0;
    for (int i = 0; i <= kLayers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
    f[0] = f[1];
    for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

const Ziggurat& ZigguratTables() {
  static const Ziggurat tables;
  return tables;
}

// The per-pixel deviates. One call to the caller's mt19937_64 seeds a local
// xoshiro256+ generator (state filled by splitmix64), so that (a) the
// caller's stream advances by one draw per image whatever the image holds,
// and (b) the hundreds of thousands of draws per image cost ~1 ns each.
// Both generators are base/random.h's. Normals come from the ziggurat above,
// not std::normal_distribution, so a seed gives the same image with any
// standard library.
class Deviates {
 public:
  explicit Deviates(std::mt19937_64& rng) : bits_(rng()), zig_(ZigguratTables()) {}

  double Uniform() { return bits_.Uniform(); }  // [0, 1)

  double Normal() {
    for (;;) {
      // One draw: its top 53 bits place the point across the layer, bits 4–10
      // pick the layer (xoshiro256+'s lowest bits are its weak ones).
      const std::uint64_t bits = bits_.Next();
      const double u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;  // [-1, 1)
      const int layer = static_cast<int>((bits >> 4) & (Ziggurat::kLayers - 1));
      if (std::abs(u) < zig_.ratio[layer]) return u * zig_.x[layer];
      if (layer == 0) return Tail(u < 0);
      const double x = u * zig_.x[layer];
      const double y = zig_.f[layer] + Uniform() * (zig_.f[layer + 1] - zig_.f[layer]);
      if (y < std::exp(-0.5 * x * x)) return x;
    }
  }

 private:
  double Tail(bool negative) {  // beyond r, by Marsaglia's exponential rejection
    double x, y;
    do {
      x = -std::log(1.0 - Uniform()) / Ziggurat::kR;
      y = -std::log(1.0 - Uniform());
    } while (2.0 * y < x * x);
    return negative ? -(Ziggurat::kR + x) : Ziggurat::kR + x;
  }

  base::Xoshiro256Plus bits_;
  const Ziggurat& zig_;
};

// Nearest integer of x (halves away from zero), without a libm call.
inline long long RoundToInt(double x) { return static_cast<long long>(x < 0 ? x - 0.5 : x + 0.5); }

std::size_t Index(int u, int v, int width) {
  return static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u);
}

void ClampToRange(DepthImage* image, const CameraIntrinsics& camera) {
  const float near = static_cast<float>(camera.near), far = static_cast<float>(camera.far);
  for (float& z : image->z) {
    if (!(z >= near && z <= far)) z = kNaN;
  }
}

DepthImage Gaussian(const DepthImage& clean, const CameraIntrinsics& camera, const NoiseOptions& o, Deviates& rand) {
  DepthImage out = clean;
  const double lateral = o.lateral_sigma_px * o.noise_scale;
  if (lateral > 0) {
    for (int v = 0; v < clean.height; ++v) {
      for (int u = 0; u < clean.width; ++u) {
        const double du = rand.Normal() * lateral, dv = rand.Normal() * lateral;
        const int su = static_cast<int>(std::clamp<long long>(RoundToInt(u + du), 0, clean.width - 1));
        const int sv = static_cast<int>(std::clamp<long long>(RoundToInt(v + dv), 0, clean.height - 1));
        out.z[Index(u, v, clean.width)] = clean.z[Index(su, sv, clean.width)];
      }
    }
  }
  if (o.noise_scale > 0) {
    for (float& z : out.z) {
      if (std::isnan(z)) continue;
      const double dz = z - o.axial_sigma_z0;
      const double sigma = (o.axial_sigma_base + o.axial_sigma_quadratic * dz * dz) * o.noise_scale;
      z = static_cast<float>(z + rand.Normal() * sigma);
    }
  }
  ClampToRange(&out, camera);
  return out;
}

// Marks every pixel within `radius` (Chebyshev distance) of a marked pixel:
// a square dilation done as two passes, both along rows so that memory is
// read in order and the compiler vectorises them: along each row, the OR of
// the row shifted by -radius ... radius; down the image, a running count of
// the marked rows in the window.
void Dilate(int width, int height, int radius, std::vector<std::uint8_t>* mask) {
  if (radius <= 0) return;
  std::vector<std::uint8_t> rows(*mask);
  for (int v = 0; v < height; ++v) {
    const std::uint8_t* in = mask->data() + Index(0, v, width);
    std::uint8_t* out = rows.data() + Index(0, v, width);
    for (int d = 1; d <= std::min(radius, width - 1); ++d) {
      for (int u = d; u < width; ++u) out[u] |= in[u - d];
      for (int u = 0; u + d < width; ++u) out[u] |= in[u + d];
    }
  }
  std::vector<int> count(static_cast<std::size_t>(width), 0);
  auto add_row = [&](int v, int sign) {
    if (v < 0 || v >= height) return;
    const std::uint8_t* row = rows.data() + Index(0, v, width);
    for (int u = 0; u < width; ++u) count[static_cast<std::size_t>(u)] += sign * row[u];
  };
  for (int v = 0; v < radius; ++v) add_row(v, +1);
  for (int v = 0; v < height; ++v) {
    add_row(v + radius, +1);
    add_row(v - radius - 1, -1);
    std::uint8_t* out = mask->data() + Index(0, v, width);
    for (int u = 0; u < width; ++u) out[u] = count[static_cast<std::size_t>(u)] > 0 ? 1 : 0;
  }
}

// 1 across a disparity edge: a jump larger than `jump`, or a valid pixel
// beside an invalid (NaN) one. Without branches: the NaN-ness of each side
// and a NaN difference (which fails the comparison) need no tests.
inline std::uint8_t IsDisparityEdge(float x, float y, float jump) {
  const int one_invalid = static_cast<int>(x != x) ^ static_cast<int>(y != y);
  const int jumped = static_cast<int>(std::abs(x - y) > jump);  // false when either is NaN
  return static_cast<std::uint8_t>(one_invalid | jumped);
}

// Marks both pixels of every 4-neighbour pair across a disparity edge, in
// passes the compiler vectorises.
void MarkDisparityEdges(const float* disparity, int w, int h, float jump, std::uint8_t* band) {
  std::vector<std::uint8_t> across(static_cast<std::size_t>(w), 0);  // across[u]: edge between u and u + 1
  for (int v = 0; v < h; ++v) {
    const float* a = disparity + Index(0, v, w);
    std::uint8_t* m = band + Index(0, v, w);
    for (int u = 0; u + 1 < w; ++u) {
      across[static_cast<std::size_t>(u)] = IsDisparityEdge(a[u], a[u + 1], jump);
    }
    m[0] |= across[0];
    for (int u = 1; u + 1 < w; ++u)
      m[u] |= across[static_cast<std::size_t>(u)] | across[static_cast<std::size_t>(u - 1)];
    if (w > 1) m[w - 1] |= across[static_cast<std::size_t>(w - 2)];
    if (v + 1 == h) continue;
    const float* b = a + w;
    std::uint8_t* mb = m + w;
    for (int u = 0; u < w; ++u) {
      const std::uint8_t e = IsDisparityEdge(a[u], b[u], jump);
      m[u] |= e;
      mb[u] |= e;
    }
  }
}

// The gradient magnitude of the clean disparity [px per px] along row v,
// from the neighbours on the same surface: a step larger than `jump` is an
// edge, not a slope. Central differences where both neighbours qualify,
// one-sided where one does, 0 where none does (and at invalid pixels).
// `above` and `below` are rows v - 1 and v + 1 (null outside the image).
void DisparitySlopeRow(const float* above, const float* row, const float* below, int w, float jump, float* slope) {
  // A NaN neighbour fails its |step| <= jump, so it needs no test of its own;
  // written with selects only, so that the compiler vectorises the row.
  auto derivative = [jump](float before, float at, float after) {
    const float forward = after - at, backward = at - before;
    const bool a = std::abs(forward) <= jump, b = std::abs(backward) <= jump;
    return a ? (b ? 0.5f * (after - before) : forward) : (b ? backward : 0.0f);
  };
  std::vector<float> nan_row;
  if (!above || !below) nan_row.assign(static_cast<std::size_t>(w), kNaN);
  const float* up = above ? above : nan_row.data();
  const float* down = below ? below : nan_row.data();
  auto at = [&](int u, float left, float right) {
    const float d = row[u];
    const float du = derivative(left, d, right), dv = derivative(up[u], d, down[u]);
    const float magnitude = std::sqrt(du * du + dv * dv);
    slope[u] = d != d ? 0.0f : magnitude;
  };
  if (w == 1) {
    at(0, kNaN, kNaN);
    return;
  }
  at(0, kNaN, row[1]);
  for (int u = 1; u + 1 < w; ++u) at(u, row[u - 1], row[u + 1]);
  at(w - 1, row[w - 2], kNaN);
}

// The weights of the uniform cubic B-spline at fraction t in [0, 1) between
// knots i and i + 1, for knots i - 1 ... i + 2.
void CubicBSplineWeights(double t, double weights[4]) {
  const double t2 = t * t, t3 = t2 * t;
  weights[0] = (1 - t) * (1 - t) * (1 - t) / 6;
  weights[1] = (3 * t3 - 6 * t2 + 4) / 6;
  weights[2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
  weights[3] = t3 / 6;
}

// Where each pixel of one image axis falls among the knots of a grid
// `spacing` px apart, shifted by `offset` px: its first knot and its four
// weights, divided by the root of their sum of squares so that a field of
// independent unit-variance knots has unit variance at every pixel, not only
// on average (the plain spline's variance dips by 8 % between knots).
struct KnotSpan {
  int first = 0;
  float weight[4] = {0, 0, 0, 0};
};

std::vector<KnotSpan> KnotSpans(int pixels, double spacing, double offset) {
  std::vector<KnotSpan> spans(static_cast<std::size_t>(pixels));
  for (int p = 0; p < pixels; ++p) {
    const double x = (p + offset) / spacing;
    const int i = static_cast<int>(x);  // x >= 0
    double w[4];
    CubicBSplineWeights(x - i, w);
    const double norm = 1.0 / std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
    KnotSpan& span = spans[static_cast<std::size_t>(p)];
    span.first = i;  // knot i - 1, stored at index i (knot -1 is index 0)
    for (int k = 0; k < 4; ++k) span.weight[k] = static_cast<float>(w[k] * norm);
  }
  return spans;
}

// sigma · F(u, v), F a smooth random field of unit variance: independent
// standard normals on a square grid of knots `spacing` px apart, at a random
// offset, interpolated by the uniform cubic B-spline. Its correlation falls
// to a half at a lag of about one spacing and to zero at four. The knots are
// drawn at construction; the image is then produced row by row (rows in
// increasing order), interpolating each knot row across the image once and
// keeping the four the current row needs, so that no image-sized buffer is
// allocated (at 640×480 fresh buffers cost more in page faults than the
// arithmetic).
class SmoothRandomField {
 public:
  SmoothRandomField(int w, int h, double spacing, double sigma, Deviates& rand) : w_(w) {
    const double offset_u = rand.Uniform() * spacing, offset_v = rand.Uniform() * spacing;
    across_ = KnotSpans(w, spacing, offset_u);
    down_ = KnotSpans(h, spacing, offset_v);
    knots_u_ = across_.back().first + 4;
    const int knots_v = down_.back().first + 4;
    knots_.resize(static_cast<std::size_t>(knots_u_) * static_cast<std::size_t>(knots_v));
    for (float& k : knots_) k = static_cast<float>(rand.Normal() * sigma);
    cache_.resize(4 * static_cast<std::size_t>(w));
  }

  // Adds the field's row v, times gain[u] when gain is not null, to out[u].
  void AddRow(int v, const float* gain, float* out) {
    const KnotSpan& s = down_[static_cast<std::size_t>(v)];
    const float* r[4];
    for (int k = 0; k < 4; ++k) r[k] = KnotRow(s.first + k);
    auto at = [&](int u) {
      return s.weight[0] * r[0][u] + s.weight[1] * r[1][u] + s.weight[2] * r[2][u] + s.weight[3] * r[3][u];
    };
    if (gain) {
      for (int u = 0; u < w_; ++u) out[u] += at(u) * gain[u];
    } else {
      for (int u = 0; u < w_; ++u) out[u] += at(u);
    }
  }

 private:
  // Knot row j interpolated across the image: row[u] = Σ_k weight_k(u)
  // knots[j][first(u) + k], kept in slot j mod 4 (rows only move forward).
  const float* KnotRow(int j) {
    float* row = cache_.data() + static_cast<std::size_t>(j % 4) * static_cast<std::size_t>(w_);
    if (cached_[j % 4] != j) {
      const float* knot_row = knots_.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(knots_u_);
      for (int u = 0; u < w_; ++u) {
        const KnotSpan& s = across_[static_cast<std::size_t>(u)];
        const float* k = knot_row + s.first;
        row[u] = s.weight[0] * k[0] + s.weight[1] * k[1] + s.weight[2] * k[2] + s.weight[3] * k[3];
      }
      cached_[j % 4] = j;
    }
    return row;
  }

  int w_;
  int knots_u_ = 0;
  std::vector<KnotSpan> across_, down_;
  std::vector<float> knots_;
  std::vector<float> cache_;
  int cached_[4] = {-1, -1, -1, -1};
};

// Step 2's band: the pixels within edge_window_px of a disparity edge.
std::vector<std::uint8_t> EdgeBand(const std::vector<float>& disparity, int w, int h, const NoiseOptions& o) {
  std::vector<std::uint8_t> band(disparity.size(), 0);
  MarkDisparityEdges(disparity.data(), w, h, static_cast<float>(o.edge_disparity_jump_px), band.data());
  Dilate(w, h, o.edge_window_px, &band);
  return band;
}

// Steps 3 and 4, the spatially correlated disparity errors, one row at a
// time: the distortion pattern and the matching noise growing with the
// clean disparity's slope. The knots are drawn at construction, distortion
// first.
class CorrelatedErrors {
 public:
  CorrelatedErrors(int w, int h, const NoiseOptions& o, Deviates& rand)
      : w_(w), h_(h), jump_(static_cast<float>(o.edge_disparity_jump_px)) {
    const double distortion_sigma = o.distortion_sigma_px * o.noise_scale;
    const double matching_sigma = o.matching_noise_per_slope * o.noise_scale;
    if (distortion_sigma > 0) distortion_.emplace(w, h, o.distortion_length_px, distortion_sigma, rand);
    if (matching_sigma > 0) matching_.emplace(w, h, o.matching_noise_length_px, matching_sigma, rand);
    if (distortion_ || matching_) error_.resize(static_cast<std::size_t>(w));
    if (matching_) {
      slope_.resize(static_cast<std::size_t>(w));
      above_.resize(static_cast<std::size_t>(w));
      here_.resize(static_cast<std::size_t>(w));
    }
  }

  // The errors of row v (w values), or null when there are none. `row` is
  // the clean disparity of row v, followed in memory by the clean row v + 1;
  // rows are asked for in increasing order.
  const float* Row(int v, const float* row) {
    if (!distortion_ && !matching_) return nullptr;
    std::fill(error_.begin(), error_.end(), 0.0f);
    if (distortion_) distortion_->AddRow(v, nullptr, error_.data());
    if (matching_) {
      // The slope needs the clean rows v - 1 to v + 1: row v - 1 was
      // overwritten already, so it is kept from the previous round.
      std::copy(row, row + w_, here_.begin());
      DisparitySlopeRow(v > 0 ? above_.data() : nullptr, here_.data(), v + 1 < h_ ? row + w_ : nullptr, w_, jump_,
                        slope_.data());
      matching_->AddRow(v, slope_.data(), error_.data());
      std::swap(above_, here_);
    }
    return error_.data();
  }

 private:
  int w_, h_;
  float jump_;
  std::optional<SmoothRandomField> distortion_, matching_;
  std::vector<float> error_, slope_, above_, here_;  // one row each
};

// Steps 2 and 5 and the quantisation, pixel by pixel: dropout in the edge
// band, the per-pixel noise, the sensor's sub-pixel step, back to z-depth
// and clipped to [near, far].
class PixelNoise {
 public:
  PixelNoise(const CameraIntrinsics& camera, const NoiseOptions& o, int w)
      : dropout_(std::min(1.0, o.edge_dropout_probability * o.noise_scale)),
        sigma_(o.disparity_sigma_px * o.noise_scale),
        fb_(camera.fx * o.baseline),
        step_(o.disparity_step_px),
        inverse_step_(1.0 / step_),
        near_(static_cast<float>(camera.near)),
        far_(static_cast<float>(camera.far)),
        w_(w) {
    // The depth of every quantisation level a measurable disparity can
    // reach, so that the pixel loop needs no division.
    levels_ = static_cast<long long>(std::ceil(fb_ / camera.near * inverse_step_)) + 64;
    depth_of_level_.resize(static_cast<std::size_t>(levels_));
    for (long long k = 1; k < levels_; ++k)
      depth_of_level_[static_cast<std::size_t>(k)] = static_cast<float>(fb_ / (static_cast<double>(k) * step_));
  }

  double dropout() const { return dropout_; }

  // One row of disparities in place; `band` and `error` may be null (no
  // dropout band, no correlated errors).
  void ApplyToRow(float* row, const std::uint8_t* band, const float* error, Deviates& rand) const {
    // Locals, so that the stores into `row` need not reload them.
    const double p = dropout_, sigma = sigma_, inverse_step = inverse_step_;
    const float near = near_, far = far_;
    for (int u = 0; u < w_; ++u) {
      float& value = row[u];
      if (std::isnan(value)) continue;
      if (band && band[u] && rand.Uniform() < p) {
        value = kNaN;
        continue;
      }
      double d = value;
      if (error) d += error[u];
      if (sigma > 0) d += rand.Normal() * sigma;
      const long long k = RoundToInt(d * inverse_step);
      const float z = k > 0 ? LevelDepth(k) : kNaN;
      value = z >= near && z <= far ? z : kNaN;
    }
  }

 private:
  float LevelDepth(long long k) const {
    return k < levels_ ? depth_of_level_[static_cast<std::size_t>(k)]
                       : static_cast<float>(fb_ / (static_cast<double>(k) * step_));
  }

  double dropout_, sigma_, fb_, step_, inverse_step_;
  float near_, far_;
  int w_;
  long long levels_ = 0;
  std::vector<float> depth_of_level_;
};

// Steps 2 to 5 of kinect-v1 on the disparity image: random dropout in a
// band around disparity edges, then the disparity plus its errors (step 3's
// distortion pattern, step 4's matching noise growing with the clean
// disparity's slope, step 5's per-pixel noise) quantised to the sensor's
// sub-pixel step, back to z-depth and clipped to [near, far]. Row by row, so
// that the correlated parts need no image-sized buffers.
void DropOutAndQuantise(const CameraIntrinsics& camera, const NoiseOptions& o, Deviates& rand, DepthImage* image) {
  const int w = image->width, h = image->height;
  std::vector<float>& disparity = image->z;
  // Knots first, in a fixed order, so that the pixel draws below come from
  // the same place in the generator's stream whatever the image holds.
  CorrelatedErrors errors(w, h, o, rand);
  const PixelNoise pixels(camera, o, w);
  std::vector<std::uint8_t> band;
  if (pixels.dropout() > 0) band = EdgeBand(disparity, w, h, o);
  for (int v = 0; v < h; ++v) {
    float* row = disparity.data() + Index(0, v, w);
    const float* error = errors.Row(v, row);
    pixels.ApplyToRow(row, band.empty() ? nullptr : band.data() + Index(0, v, w), error, rand);
  }
}

void CheckSize(const DepthImage& image, const CameraIntrinsics& k, const char* what) {
  if (image.width != k.width || image.height != k.height ||
      image.z.size() != static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height)) {
    throw std::invalid_argument(std::string("depth noise: the ") + what + " is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " (" + std::to_string(image.z.size()) +
                                " values), expected " + std::to_string(k.width) + "x" + std::to_string(k.height));
  }
}

constexpr base::EnumTable<NoiseModel, 3> kNoiseModelNames = {
    {{NoiseModel::kNone, "none"}, {NoiseModel::kGaussian, "gaussian"}, {NoiseModel::kKinectV1, "kinect-v1"}}};

}  // namespace

std::string ToString(NoiseModel model) { return base::EnumToString(kNoiseModelNames, model); }

// The table's lookup, in the words scenario files' errors have always used
// (tests/pipeline/generation/scenario_test.cc pins them).
NoiseModel NoiseModelFromString(const std::string& word) {
  try {
    return base::EnumFromString(kNoiseModelNames, word, "noise model");
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("noise model: unknown name '" + word + "' (expected " +
                                base::JoinAlternatives(NoiseModelNames()) + ")");
  }
}

std::vector<std::string> NoiseModelNames() { return base::EnumWords(kNoiseModelNames); }

void NoiseOptions::Validate() const {
  Require(model == NoiseModel::kNone || model == NoiseModel::kGaussian || model == NoiseModel::kKinectV1, "model",
          base::JoinAlternatives(NoiseModelNames()).c_str(), static_cast<int>(model));
  Require(std::isfinite(noise_scale) && noise_scale >= 0, "noise_scale", "finite and >= 0", noise_scale);
  Require(std::isfinite(axial_sigma_base) && axial_sigma_base >= 0, "axial_sigma_base", ">= 0", axial_sigma_base);
  Require(std::isfinite(axial_sigma_quadratic) && axial_sigma_quadratic >= 0, "axial_sigma_quadratic", ">= 0",
          axial_sigma_quadratic);
  Require(std::isfinite(axial_sigma_z0), "axial_sigma_z0", "finite", axial_sigma_z0);
  Require(std::isfinite(lateral_sigma_px) && lateral_sigma_px >= 0, "lateral_sigma_px", ">= 0", lateral_sigma_px);
  Require(std::isfinite(baseline) && baseline > 0, "baseline", "> 0", baseline);
  Require(std::isfinite(disparity_step_px) && disparity_step_px > 0, "disparity_step_px", "> 0", disparity_step_px);
  Require(std::isfinite(disparity_sigma_px) && disparity_sigma_px >= 0, "disparity_sigma_px", ">= 0",
          disparity_sigma_px);
  Require(std::isfinite(matching_noise_per_slope) && matching_noise_per_slope >= 0, "matching_noise_per_slope", ">= 0",
          matching_noise_per_slope);
  Require(matching_noise_length_px >= 1 && matching_noise_length_px <= 1000, "matching_noise_length_px", "in [1, 1000]",
          matching_noise_length_px);
  Require(std::isfinite(distortion_sigma_px) && distortion_sigma_px >= 0, "distortion_sigma_px", ">= 0",
          distortion_sigma_px);
  Require(distortion_length_px >= 1 && distortion_length_px <= 1000, "distortion_length_px", "in [1, 1000]",
          distortion_length_px);
  Require(std::isfinite(shadow_tolerance) && shadow_tolerance >= 0, "shadow_tolerance", ">= 0", shadow_tolerance);
  Require(std::isfinite(edge_disparity_jump_px) && edge_disparity_jump_px > 0, "edge_disparity_jump_px", "> 0",
          edge_disparity_jump_px);
  Require(edge_window_px >= 0 && edge_window_px <= 50, "edge_window_px", "in [0, 50]", edge_window_px);
  Require(edge_dropout_probability >= 0 && edge_dropout_probability <= 1, "edge_dropout_probability", "in [0, 1]",
          edge_dropout_probability);
}

DepthImage ApplyDepthNoise(const DepthImage& clean, const std::vector<std::uint8_t>& shadowed,
                           const CameraIntrinsics& camera, const NoiseOptions& options, std::mt19937_64& rng) {
  options.Validate();
  camera.Validate();
  CheckSize(clean, camera, "clean depth image");
  Deviates rand(rng);
  switch (options.model) {
    case NoiseModel::kNone:
      return clean;
    case NoiseModel::kGaussian:
      return Gaussian(clean, camera, options, rand);
    case NoiseModel::kKinectV1: {
      // Step 1, then the rest on the disparity image.
      const double fb = camera.fx * options.baseline;
      DepthImage out = clean;
      for (float& value : out.z) value = static_cast<float>(fb / value);  // NaN stays NaN
      if (shadowed.empty()) {
        detail::ProjectorShadowFinder finder(out.z, camera, options);
        std::vector<std::uint8_t> row_shadowed(static_cast<std::size_t>(out.width));
        for (int v = 0; v < out.height; ++v) {
          float* row = out.z.data() + Index(0, v, out.width);
          finder.Row(v, row, row_shadowed.data());
          for (int u = 0; u < out.width; ++u)
            if (row_shadowed[static_cast<std::size_t>(u)]) row[u] = kNaN;
        }
      } else {
        if (shadowed.size() != out.z.size()) {
          throw std::invalid_argument("depth noise: the shadow mask has " + std::to_string(shadowed.size()) +
                                      " values, expected " + std::to_string(out.z.size()));
        }
        for (std::size_t i = 0; i < out.z.size(); ++i)
          if (shadowed[i]) out.z[i] = kNaN;
      }
      DropOutAndQuantise(camera, options, rand, &out);
      return out;
    }
  }
  throw std::invalid_argument("depth noise: unknown model");
}

DepthImage ApplyDepthNoise(const DepthImage& clean, const CameraIntrinsics& camera, const NoiseOptions& options,
                           std::mt19937_64& rng) {
  return ApplyDepthNoise(clean, {}, camera, options, rng);
}

DepthImage RenderNoisyDepth(DepthRenderer& renderer, const std::vector<RenderItem>& items,
                            const Eigen::Isometry3d& X_WC, const NoiseOptions& options, std::mt19937_64& rng) {
  options.Validate();
  return ApplyDepthNoise(renderer.Render(items, X_WC), renderer.intrinsics(), options, rng);
}

}  // namespace agpush::sim
