#include "agpush/sim/depth_noise.h"

#include "agpush/sim/back_projection.h"
#include "agpush/sim/primitive_meshes.h"
#include "agpush/sim/projector_shadows.h"
#include "agpush/sim/segmentation.h"
#include "scene_truth.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

namespace agpush::sim {
namespace {

DepthImage Constant(const CameraIntrinsics& k, float z) {
  DepthImage image = MakeInvalidDepthImage(k.width, k.height);
  std::fill(image.z.begin(), image.z.end(), z);
  return image;
}

struct Stats {
  double mean = 0, sd = 0;
  int count = 0;
};

Stats Measure(const DepthImage& image) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (float z : image.z) {
    if (std::isnan(z)) continue;
    sum += z;
    sum2 += static_cast<double>(z) * z;
    ++n;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(sum2 / n - mean * mean), n};
}

bool BitIdentical(const DepthImage& a, const DepthImage& b) {
  return a.width == b.width && a.height == b.height && a.z.size() == b.z.size() &&
         std::memcmp(a.z.data(), b.z.data(), a.z.size() * sizeof(float)) == 0;
}

double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(NoiseModel, NamesRoundTrip) {
  for (NoiseModel m : {NoiseModel::kNone, NoiseModel::kGaussian, NoiseModel::kKinectV1})
    EXPECT_EQ(NoiseModelFromString(ToString(m)), m);
  EXPECT_EQ(ToString(NoiseModel::kKinectV1), "kinect-v1");
  EXPECT_EQ(NoiseOptions{}.model, NoiseModel::kKinectV1);  // the default
  try {
    NoiseModelFromString("kinect");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "noise model: unknown name 'kinect' (expected none, gaussian or kinect-v1)");
  }
}

TEST(NoiseOptions, BadValuesNameTheField) {
  auto error = [](const NoiseOptions& o) -> std::string {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  NoiseOptions o;
  EXPECT_EQ(error(o), "");
  o.noise_scale = -1;
  EXPECT_EQ(error(o), "noise options: noise_scale must be finite and >= 0, got -1");
  o = {};
  o.baseline = 0;
  EXPECT_EQ(error(o), "noise options: baseline must be > 0, got 0");
  o = {};
  o.edge_dropout_probability = 1.5;
  EXPECT_EQ(error(o), "noise options: edge_dropout_probability must be in [0, 1], got 1.5");
  o = {};
  o.disparity_step_px = 0;
  EXPECT_EQ(error(o), "noise options: disparity_step_px must be > 0, got 0");
  o = {};
  o.matching_noise_per_slope = -0.5;
  EXPECT_EQ(error(o), "noise options: matching_noise_per_slope must be >= 0, got -0.5");
  o = {};
  o.matching_noise_length_px = 0.5;
  EXPECT_EQ(error(o), "noise options: matching_noise_length_px must be in [1, 1000], got 0.5");
  o = {};
  o.distortion_sigma_px = NAN;
  EXPECT_EQ(error(o), "noise options: distortion_sigma_px must be >= 0, got nan");
  o = {};
  o.distortion_length_px = 2000;
  EXPECT_EQ(error(o), "noise options: distortion_length_px must be in [1, 1000], got 2000");
}

TEST(DepthNoise, NoneLeavesTheImageUnchanged) {
  const CameraIntrinsics k;
  DepthImage clean = Constant(k, 1.234f);
  clean.z[17] = NAN;
  NoiseOptions o;
  o.model = NoiseModel::kNone;
  std::mt19937_64 rng(1);
  EXPECT_TRUE(BitIdentical(ApplyDepthNoise(clean, k, o, rng), clean));
}

// σ_z measured on a rendered flat wall facing the camera (z-depth constant).
TEST(DepthNoise, GaussianAxialSigmaFollowsNguyenOnAFlatPlane) {
  const CameraIntrinsics k;
  DepthRendererOptions ro;
  ro.draw_table = false;
  DepthRenderer renderer(k, ro);
  const Eigen::Isometry3d X_WC = LookAtCameraPose(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0, 1, 0.5));
  const TriangleMesh wall = MakeBoxMesh(Eigen::Vector3d(4, 0.1, 4));
  NoiseOptions o;
  o.model = NoiseModel::kGaussian;
  std::mt19937_64 rng(42);
  for (double z : {1.0, 2.0}) {
    Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
    X_WM.translation() = Eigen::Vector3d(0, z + 0.05, 0.5);
    const std::vector<RenderItem> items = {{&wall, X_WM}};
    const DepthImage clean = renderer.Render(items, X_WC);
    ASSERT_EQ(Measure(clean).count, k.width * k.height);
    ASSERT_NEAR(Measure(clean).sd, 0, 1e-6);
    for (double scale : {1.0, 2.0}) {
      o.noise_scale = scale;
      const Stats s = Measure(RenderNoisyDepth(renderer, items, X_WC, o, rng));
      const double sigma = scale * (0.0012 + 0.0019 * (z - 0.4) * (z - 0.4));
      EXPECT_NEAR(s.sd, sigma, 0.2 * sigma) << "z " << z << " scale " << scale;
      EXPECT_NEAR(s.sd, sigma, 0.02 * sigma) << "z " << z << " scale " << scale;  // 307k samples
      EXPECT_NEAR(s.mean, z, 5 * sigma / std::sqrt(s.count));
    }
  }
}

TEST(DepthNoise, GaussianDeviatesHaveNormalTails) {
  // Ten constant images at 3 m: the share of deviations beyond 1, 2, 3 and
  // 4 σ matches the normal law (3.07M samples).
  CameraIntrinsics k;
  NoiseOptions o;
  o.model = NoiseModel::kGaussian;
  o.lateral_sigma_px = 0;
  const double sigma = 0.0012 + 0.0019 * (3 - 0.4) * (3 - 0.4);
  std::mt19937_64 rng(8);
  std::vector<double> beyond(5, 0);
  double n = 0, skew = 0;
  for (int rep = 0; rep < 10; ++rep) {
    for (float z : ApplyDepthNoise(Constant(k, 3.0f), k, o, rng).z) {
      const double x = (z - 3.0) / sigma;
      for (int m = 1; m <= 4; ++m) beyond[m] += std::abs(x) > m;
      skew += x * x * x;
      ++n;
    }
  }
  for (int m = 1; m <= 4; ++m) {
    const double expected = 2 * (1 - Phi(m));
    EXPECT_NEAR(beyond[m] / n, expected, 5 * std::sqrt(expected / n)) << m << " sigma";
  }
  EXPECT_NEAR(skew / n, 0, 0.01);
}

TEST(DepthNoise, GaussianLateralJitterMovesEdgesBySubPixelSigma) {
  // Vertical stripes 16 px wide alternating between 1 m and 2 m: a pixel next
  // to a stripe boundary takes the other stripe's depth when its sampling
  // offset rounds across, with probability P(δ >= 0.5 px), δ ~ N(0, 0.8²).
  const CameraIntrinsics k;
  DepthImage clean = MakeInvalidDepthImage(k.width, k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) clean.z[v * k.width + u] = (u / 16) % 2 ? 2.0f : 1.0f;
  NoiseOptions o;
  o.model = NoiseModel::kGaussian;
  std::mt19937_64 rng(3);
  const DepthImage noisy = ApplyDepthNoise(clean, k, o, rng);
  int crossed = 0, samples = 0;
  for (int v = 2; v < k.height - 2; ++v) {
    for (int u = 16; u < k.width - 16; ++u) {
      if (u % 16 != 15 && u % 16 != 0) continue;  // pixels beside a boundary
      const bool near_one = std::abs(noisy.at(u, v) - 1.0f) < 0.1f;
      crossed += near_one != (clean.at(u, v) == 1.0f);
      ++samples;
    }
  }
  const double expected = 1 - Phi(0.5 / 0.8);  // 0.266
  EXPECT_NEAR(static_cast<double>(crossed) / samples, expected, 0.01) << samples;
}

TEST(DepthNoise, KinectQuantisesDisparityToEighthPixels) {
  const CameraIntrinsics k;
  NoiseOptions o;
  o.noise_scale = 0;  // only the deterministic parts
  const double fb = k.fx * o.baseline;
  // A depth ramp from 0.8 m (top row) to 1.25 m (bottom row).
  DepthImage clean = MakeInvalidDepthImage(k.width, k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) clean.z[v * k.width + u] = static_cast<float>(0.8 + 0.45 * v / (k.height - 1));
  std::mt19937_64 rng(5);
  const DepthImage out = ApplyDepthNoise(clean, k, o, rng);
  std::set<float> levels;
  for (std::size_t i = 0; i < out.z.size(); ++i) {
    ASSERT_FALSE(std::isnan(out.z[i])) << i;
    const double steps = fb / out.z[i] / 0.125;
    ASSERT_NEAR(steps, std::round(steps), 1e-3) << i;  // an exact multiple of 1/8 px
    ASSERT_LE(std::abs(fb / out.z[i] - fb / clean.z[i]), 0.0625 + 1e-4) << i;  // the nearest level
    levels.insert(out.z[i]);
  }
  // Consecutive levels near 1 m are z² · (1/8) / (fx · b) = 2.92 mm apart.
  const std::vector<float> sorted(levels.begin(), levels.end());
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    const double mid = 0.5 * (sorted[i] + sorted[i - 1]);
    const double expected = mid * mid * 0.125 / fb;
    EXPECT_NEAR(sorted[i] - sorted[i - 1], expected, 0.02 * expected) << mid;
    if (std::abs(mid - 1.0) < 0.002) {
      EXPECT_NEAR(sorted[i] - sorted[i - 1], 0.00292, 0.00003);
    }
  }
  EXPECT_EQ(static_cast<int>(sorted.size()), static_cast<int>(std::round(fb / 0.8 / 0.125)) -
                                                static_cast<int>(std::round(fb / 1.25 / 0.125)) + 1);
}

TEST(DepthNoise, KinectDisparityNoiseMatchesItsExactDistribution) {
  // On a flat plane at 1 m facing the camera the output is fb / (8 k) with
  // k = round(8 (d0 + N(0, σ²))); its mean and spread follow from Φ exactly.
  // The plane has no disparity slope, so no matching noise; the distortion
  // pattern is switched off (it is tested on its own below).
  const CameraIntrinsics k;
  NoiseOptions o;
  o.distortion_sigma_px = 0;
  const double fb = k.fx * o.baseline, d0 = fb / 1.0, s = o.disparity_step_px, sigma = o.disparity_sigma_px;
  double mean = 0, mean2 = 0;
  for (int steps = static_cast<int>(d0 / s) - 10; steps <= static_cast<int>(d0 / s) + 10; ++steps) {
    const double p = Phi(((steps + 0.5) * s - d0) / sigma) - Phi(((steps - 0.5) * s - d0) / sigma);
    const double z = fb / (steps * s);
    mean += p * z;
    mean2 += p * z * z;
  }
  const double sd = std::sqrt(mean2 - mean * mean);
  std::mt19937_64 rng(11);
  const Stats measured = Measure(ApplyDepthNoise(Constant(k, 1.0f), k, o, rng));
  EXPECT_EQ(measured.count, k.width * k.height);  // no edges, no shadows: nothing dropped
  EXPECT_NEAR(measured.sd, sd, 0.03 * sd);
  EXPECT_NEAR(measured.mean, mean, 1e-5);
  // The ~1.5–2 mm Nguyen et al. and Khoshelham & Elberink (2012) measured on
  // targets facing a Kinect at 1 m.
  EXPECT_NEAR(sd, 0.0017, 0.0002);
}

// The disparity error fb / z_out - fb / z_clean of every valid pixel [px],
// NaN elsewhere.
std::vector<double> DisparityError(const DepthImage& out, const DepthImage& clean, double fb) {
  std::vector<double> e(out.z.size(), NAN);
  for (std::size_t i = 0; i < e.size(); ++i)
    if (!std::isnan(out.z[i]) && !std::isnan(clean.z[i])) e[i] = fb / out.z[i] - fb / clean.z[i];
  return e;
}

// Correlation of e with e shifted by `lag` columns, over the valid pairs.
double Correlation(const std::vector<double>& e, int width, int lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, n = 0;
  for (std::size_t i = 0; i + static_cast<std::size_t>(lag) < e.size(); ++i) {
    if (static_cast<int>(i % width) + lag >= width) continue;
    const double a = e[i], b = e[i + lag];
    if (std::isnan(a) || std::isnan(b)) continue;
    sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b, ++n;
  }
  const double cov = sab / n - sa / n * sb / n;
  return cov / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
}

// Only the part under test, measured on a quantisation step too fine to matter.
NoiseOptions OnlyCorrelatedNoise() {
  NoiseOptions o;
  o.disparity_sigma_px = 0;
  o.edge_dropout_probability = 0;
  o.disparity_step_px = 1.0 / 4096;
  return o;
}

TEST(DepthNoise, KinectDistortionIsASmoothPatternOfTheGivenSigma) {
  // A wall at 1 m facing the camera: no slope, hence no matching noise; what
  // is left is the distortion pattern, a cubic B-spline through independent
  // normal knots 48 px apart. Its σ holds at every pixel, it is smooth from
  // pixel to pixel, its correlation at one knot spacing is that of the
  // spline, B₇(1) / B₇(0) = (397/1680) / (151/315) = 0.49, and it vanishes
  // beyond the spline's support of four spacings.
  const CameraIntrinsics k;
  NoiseOptions o = OnlyCorrelatedNoise();
  o.matching_noise_per_slope = 5;  // must not matter on a wall facing the camera
  const double fb = k.fx * o.baseline, sigma = o.distortion_sigma_px;
  const DepthImage clean = Constant(k, 1.0f);
  std::mt19937_64 rng(21);
  double sum2 = 0, step2 = 0, n = 0, at_spacing = 0, beyond = 0;
  const int images = 20;
  for (int image = 0; image < images; ++image) {
    const std::vector<double> e = DisparityError(ApplyDepthNoise(clean, k, o, rng), clean, fb);
    for (std::size_t i = 0; i < e.size(); ++i) {
      ASSERT_FALSE(std::isnan(e[i]));
      sum2 += e[i] * e[i];
      if (i % k.width + 1 < static_cast<std::size_t>(k.width)) step2 += (e[i + 1] - e[i]) * (e[i + 1] - e[i]);
      ++n;
    }
    at_spacing += Correlation(e, k.width, 48) / images;
    beyond += Correlation(e, k.width, 4 * 48 + 8) / images;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma, 0.05 * sigma);  // ~2600 knots drawn
  EXPECT_LT(std::sqrt(step2 / n), 0.05 * sigma);
  EXPECT_NEAR(at_spacing, 0.49, 0.06);
  EXPECT_NEAR(beyond, 0, 0.06);
  // noise_scale scales it.
  o.noise_scale = 0.5;
  std::mt19937_64 same(21);
  const std::vector<double> half = DisparityError(ApplyDepthNoise(clean, k, o, same), clean, fb);
  o.noise_scale = 1;
  std::mt19937_64 again(21);
  const std::vector<double> full = DisparityError(ApplyDepthNoise(clean, k, o, again), clean, fb);
  for (std::size_t i = 0; i < half.size(); i += 997) EXPECT_NEAR(half[i], 0.5 * full[i], 2.0 / 4096) << i;
}

TEST(DepthNoise, KinectMatchingNoiseGrowsWithTheDisparitySlope) {
  // Saw-tooth planes whose disparity rises by g px per column over 160
  // columns, then falls back: the matching noise has σ =
  // matching_noise_per_slope · g everywhere, none at g = 0. The falls are
  // edges, not slopes: the pixels beside them take the slope of their own
  // side.
  const CameraIntrinsics k;
  NoiseOptions o = OnlyCorrelatedNoise();
  o.distortion_sigma_px = 0;
  const double fb = k.fx * o.baseline;
  std::mt19937_64 rng(4);
  for (double g : {0.0, 0.05, 0.1, 0.3}) {
    DepthImage clean = MakeInvalidDepthImage(k.width, k.height);
    for (int v = 0; v < k.height; ++v)
      for (int u = 0; u < k.width; ++u)
        clean.z[v * k.width + u] = static_cast<float>(fb / (20 + g * (u % 160)));
    double sum2 = 0, n = 0;
    for (int image = 0; image < 4; ++image) {
      for (double e : DisparityError(ApplyDepthNoise(clean, k, o, rng), clean, fb)) {
        ASSERT_FALSE(std::isnan(e));
        sum2 += e * e;
        ++n;
      }
    }
    const double expected = o.matching_noise_per_slope * g;
    EXPECT_NEAR(std::sqrt(sum2 / n), expected, 0.05 * expected + 2e-4) << g;  // 4 × 19 000 knots
  }
}

TEST(DepthNoise, KinectDropsOutABandAroundDepthEdges) {
  const CameraIntrinsics k;
  DepthImage clean = MakeInvalidDepthImage(k.width, k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) clean.z[v * k.width + u] = u < 320 ? 1.0f : 2.0f;
  NoiseOptions o;
  o.disparity_sigma_px = 0;
  o.edge_dropout_probability = 1;
  std::mt19937_64 rng(9);
  const DepthImage all = ApplyDepthNoise(clean, k, o, rng);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const bool in_band = u >= 317 && u <= 322;  // 319|320 is the edge, 2 px either side
      ASSERT_EQ(std::isnan(all.at(u, v)), in_band) << u << "," << v;
    }
  }
  o.edge_dropout_probability = 0.5;
  const DepthImage half = ApplyDepthNoise(clean, k, o, rng);
  int dropped = 0, band = 0, outside = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      if (u >= 317 && u <= 322) {
        ++band;
        dropped += std::isnan(half.at(u, v));
      } else {
        outside += std::isnan(half.at(u, v));
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / band, 0.5, 0.04);
  EXPECT_EQ(outside, 0);
  // noise_scale multiplies the probability too.
  o.noise_scale = 0;
  EXPECT_EQ(Measure(ApplyDepthNoise(clean, k, o, rng)).count, k.width * k.height);
}

TEST(DepthNoise, KinectProjectorShadowsFollowTheGeometry) {
  const CameraIntrinsics k;
  const Eigen::Isometry3d X_WC = DefaultCameraPose();
  test_truth::Box box{Eigen::Vector3d(0.1, 0.1, 0.2), Eigen::Isometry3d::Identity()};
  box.X_WB.translation() = Eigen::Vector3d(0, 0.75, 0.1);
  const TriangleMesh mesh = MakeBoxMesh(box.size);
  DepthRenderer renderer(k);
  NoiseOptions o;
  o.noise_scale = 0;  // shadows and quantisation only
  std::mt19937_64 rng(1);
  const DepthImage out = RenderNoisyDepth(renderer, {{&mesh, box.X_WB}}, X_WC, o, rng);
  const Eigen::Vector3d p_WP = ProjectorPose(X_WC, o).translation();
  EXPECT_TRUE(p_WP.isApprox(X_WC.translation() + 0.075 * X_WC.linear().col(0)));
  // Truth: a visible surface point is shadowed when the segment from the
  // projector to it passes through the box first.
  std::vector<int> shadow(k.width * k.height, -1);  // -1 nothing seen, 0 lit, 1 shadowed
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const auto hit = test_truth::CastPixel(k, X_WC, {box}, renderer.options().table, u, v);
      if (hit.hit == test_truth::Hit::kNone) continue;
      const Eigen::Vector3d p_W = X_WC.translation() + hit.z * test_truth::PixelRay_W(k, X_WC, u, v);
      const auto t = test_truth::HitBox(box, p_WP, p_W - p_WP);
      shadow[v * k.width + u] = t && *t < 1 - 1e-6 ? 1 : 0;
    }
  }
  int shadowed = 0, mismatched = 0;
  double shadow_u = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 1; u + 1 < k.width; ++u) {
      const int s = shadow[v * k.width + u];
      if (s < 0) continue;
      shadowed += s;
      shadow_u += s ? u : 0;
      // Pixels next to a shadow boundary may go either way.
      if (shadow[v * k.width + u - 1] != s || shadow[v * k.width + u + 1] != s) continue;
      mismatched += std::isnan(out.at(u, v)) != (s == 1);
    }
  }
  EXPECT_GT(shadowed, 400);
  EXPECT_EQ(mismatched, 0);
  // The projector is to the camera's right, so the shadow falls to the left of the box.
  const Eigen::Vector3d c_C = X_WC.inverse() * box.X_WB.translation();
  EXPECT_LT(shadow_u / shadowed, k.fx * c_C.x() / c_C.z() + k.cx);
}

TEST(DepthNoise, ASeedReproducesTheNoiseBitForBit) {
  const CameraIntrinsics k;
  const Eigen::Isometry3d X_WC = DefaultCameraPose();
  const TriangleMesh mesh = MakeCylinderMesh(0.035, 0.16);
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.translation() = Eigen::Vector3d(0.05, 0.8, 0.08);
  const std::vector<RenderItem> items = {{&mesh, X_WM}};
  DepthRenderer renderer(k);
  for (NoiseModel model : {NoiseModel::kGaussian, NoiseModel::kKinectV1}) {
    NoiseOptions o;
    o.model = model;
    std::mt19937_64 a(1234), b(1234), c(1235);
    const DepthImage first = RenderNoisyDepth(renderer, items, X_WC, o, a);
    const DepthImage again = RenderNoisyDepth(renderer, items, X_WC, o, b);
    const DepthImage other = RenderNoisyDepth(renderer, items, X_WC, o, c);
    EXPECT_TRUE(BitIdentical(first, again)) << ToString(model);
    EXPECT_FALSE(BitIdentical(first, other)) << ToString(model);
    // The caller's engine advances by exactly one draw per image.
    std::mt19937_64 reference(1234);
    reference.discard(1);
    EXPECT_EQ(a(), reference()) << ToString(model);
    // RenderNoisyDepth is one render plus ApplyDepthNoise, and kinect-v1's
    // shadows are ProjectorShadowMask's.
    const DepthImage clean = renderer.Render(items, X_WC);
    std::mt19937_64 d(1234), e(1234);
    EXPECT_TRUE(BitIdentical(ApplyDepthNoise(clean, k, o, d), first)) << ToString(model);
    EXPECT_TRUE(BitIdentical(ApplyDepthNoise(clean, ProjectorShadowMask(clean, k, o), k, o, e), first)) << ToString(model);
  }
}

// ---------------------------------------------------------------------------
// Calibration against a real Kinect v1 frame.

// The noise measure of one 20 cm bin of camera-frame z.
struct ResidualBin {
  double z_min = 0;    // [m]; the bin is [z_min, z_min + 0.2)
  int points = 0;      // table points in the bin
  double sd = 0;       // standard deviation of their plane residual [mm]
  double local_sd = 0; // of the residual minus its mean over the 9×9 pixels around [mm]
};

// The one measurement applied to the real and the simulated frame alike:
// RANSAC's table plane of the whole organised camera-frame cloud, fitted by
// EstimateTableFrame (the fit agpush uses for real clouds), then the signed
// distance to it of every point within 1 cm (SegmentObject's inlier band),
// in 20 cm bins of z from 0.5 to 1.5 m. `sd` is what a plane fit sees; the
// local part leaves out the low-frequency error and is the roughness that
// normals and curvature see.
std::vector<ResidualBin> TablePlaneResidualByDepth(const pcl::PointCloud<pcl::PointXYZ>& cloud_C) {
  const TableFrameResult frame = EstimateTableFrame(cloud_C, {});
  EXPECT_TRUE(frame.ok) << ToString(frame.reason);
  const Eigen::Vector4d plane = frame.table_plane_C;
  const int w = static_cast<int>(cloud_C.width), h = static_cast<int>(cloud_C.height);
  EXPECT_EQ(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), cloud_C.size());
  std::vector<double> residual(cloud_C.size(), NAN);
  for (std::size_t i = 0; i < cloud_C.size(); ++i) {
    const auto& p = cloud_C[i];
    if (!std::isfinite(p.z)) continue;
    const double r = plane.head<3>().dot(p.getVector3fMap().cast<double>()) + plane[3];
    if (std::abs(r) <= 0.01) residual[i] = r;
  }
  constexpr int kBins = 5, kHalf = 4;
  std::vector<ResidualBin> bins(kBins);
  std::vector<double> sum(kBins, 0), sum2(kBins, 0), local_sum(kBins, 0), local_sum2(kBins, 0), local_n(kBins, 0);
  for (int b = 0; b < kBins; ++b) bins[b].z_min = 0.5 + 0.2 * b;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (std::isnan(residual[i])) continue;
      const int b = static_cast<int>(std::floor((cloud_C[i].z - 0.5) / 0.2));
      if (b < 0 || b >= kBins) continue;
      ++bins[b].points;
      sum[b] += residual[i];
      sum2[b] += residual[i] * residual[i];
      if (u < kHalf || v < kHalf || u + kHalf >= w || v + kHalf >= h) continue;
      double window = 0;
      int n = 0;
      for (int dv = -kHalf; dv <= kHalf; ++dv) {
        for (int du = -kHalf; du <= kHalf; ++du) {
          const double r = residual[static_cast<std::size_t>(v + dv) * w + u + du];
          if (!std::isnan(r)) window += r, ++n;
        }
      }
      if (n < 65) continue;  // 80 % of the window on the table
      const double x = residual[i] - window / n;
      local_sum[b] += x;
      local_sum2[b] += x * x;
      ++local_n[b];
    }
  }
  for (int b = 0; b < kBins; ++b) {
    const double n = bins[b].points, mean = n > 0 ? sum[b] / n : 0;
    bins[b].sd = n > 1 ? 1e3 * std::sqrt(std::max(0.0, sum2[b] / n - mean * mean)) : NAN;
    const double lm = local_n[b] > 0 ? local_sum[b] / local_n[b] : 0;
    bins[b].local_sd = local_n[b] > 1 ? 1e3 * std::sqrt(std::max(0.0, local_sum2[b] / local_n[b] - lm * lm)) : NAN;
  }
  return bins;
}

pcl::PointCloud<pcl::PointXYZ> MilkScene() {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_EQ(pcl::io::loadPCDFile(test::SharedDataPath("kinect/milk_cartoon_all_small_clorox.pcd"), cloud), 0);
  return cloud;
}

// The simulated table of the milk scene: the table alone, rendered at the
// camera pose fitted to the real frame, through kinect-v1, back-projected in
// the camera frame.
std::vector<ResidualBin> SimulatedMilkTable(const NoiseOptions& noise, std::uint64_t seed) {
  static const Eigen::Isometry3d X_WC = EstimateTableFrame(MilkScene(), {}).X_WC;
  const CameraIntrinsics k;
  static DepthRenderer renderer(k);
  std::mt19937_64 rng(seed);
  const DepthImage depth = RenderNoisyDepth(renderer, {}, X_WC, noise, rng);
  return TablePlaneResidualByDepth(BackProject(depth, k, Eigen::Isometry3d::Identity()));
}

TEST(DepthNoise, KinectTableIsAsRoughAsARealKinectFrame) {
  const std::vector<ResidualBin> real = TablePlaneResidualByDepth(MilkScene());
  // The pose the simulation renders from is the README's milk camera: the
  // optical axis of DefaultCameraPose(0.4645, 0.669) to within 0.25° (the
  // real camera also has a roll of 0.33° about it, which the render keeps).
  const Eigen::Isometry3d X_WC = EstimateTableFrame(MilkScene(), {}).X_WC;
  const Eigen::Isometry3d readme = DefaultCameraPose(0.4645, 0.669);
  EXPECT_LT(std::acos(std::min(1.0, X_WC.linear().col(2).dot(readme.linear().col(2)))) * 180 / M_PI, 0.25);
  EXPECT_NEAR(std::asin(X_WC.linear().col(0).z()) * 180 / M_PI, 0.33, 0.02);
  EXPECT_NEAR(X_WC.translation().z(), 0.4645, 0.002);

  NoiseOptions before;  // the model without its correlated parts
  before.matching_noise_per_slope = 0;
  before.distortion_sigma_px = 0;
  const std::vector<ResidualBin> clean = SimulatedMilkTable(before, 1);
  std::printf("bin [m]   points real/sim   sd real  sim-before  sim (seeds 1..4) [mm]   local sd real  sim [mm]\n");
  int compared = 0, too_clean_before = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::vector<ResidualBin> sim = SimulatedMilkTable(NoiseOptions{}, seed);
    for (std::size_t b = 0; b < real.size(); ++b) {
      if (real[b].points < 2000 || sim[b].points < 2000) continue;
      ++compared;
      EXPECT_NEAR(sim[b].sd, real[b].sd, 0.3 * real[b].sd) << "bin " << real[b].z_min << " seed " << seed;
      EXPECT_NEAR(sim[b].local_sd, real[b].local_sd, 0.3 * real[b].local_sd) << "bin " << real[b].z_min << " seed " << seed;
      if (seed == 1) too_clean_before += clean[b].sd < 0.7 * real[b].sd;
      std::printf("%.1f-%.1f  %6d/%6d   %5.2f    %5.2f       %5.2f (seed %d)            %5.2f      %5.2f\n", real[b].z_min,
                  real[b].z_min + 0.2, real[b].points, sim[b].points, real[b].sd, clean[b].sd, sim[b].sd,
                  static_cast<int>(seed), real[b].local_sd, sim[b].local_sd);
    }
  }
  EXPECT_EQ(compared, 4 * 5);  // every bin of every seed has the points
  EXPECT_EQ(too_clean_before, 5);  // and the test tells the old model apart
}

TEST(DepthNoise, MismatchedImagesAreErrors) {
  const CameraIntrinsics k;
  NoiseOptions o;
  std::mt19937_64 rng(1);
  try {
    ApplyDepthNoise(MakeInvalidDepthImage(10, 10), k, o, rng);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "depth noise: the clean depth image is 10x10 (100 values), expected 640x480");
  }
  try {
    ApplyDepthNoise(Constant(k, 1.0f), std::vector<std::uint8_t>(5, 0), k, o, rng);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "depth noise: the shadow mask has 5 values, expected 307200");
  }
  o.baseline = -1;
  EXPECT_THROW(ApplyDepthNoise(Constant(k, 1.0f), k, o, rng), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::sim
