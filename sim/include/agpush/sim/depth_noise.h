#pragma once
/// @file
/// Depth-sensor noise models applied to rendered depth images, seeded by the
/// caller.
///
/// - `none`: the rendered depth unchanged.
/// - `gaussian`: lateral jitter (each pixel takes the depth of a pixel drawn
///   around it, σ = lateral_sigma_px) then axial noise
///   σ_z(z) = 0.0012 + 0.0019 (z - 0.4)² m (Nguyen, Izadi & Lovell 2012,
///   "Modeling Kinect sensor noise for improved 3D reconstruction and
///   tracking", 3DIMPVT).
/// - `kinect-v1` (default): a structured-light model of the Kinect v1. The IR
///   projector sits `baseline` to the right of the IR camera (+x_C), as on the
///   sensor bar; disparity d = fx · baseline / z.
///   1. Projector shadows: a pixel whose surface point the projector cannot
///      see is invalid (found from the image itself, row by row:
///      projector_shadows.h).
///   2. Edge dropout: a pixel within edge_window_px of a disparity jump larger
///      than edge_disparity_jump_px, or of an invalid pixel, drops out with
///      probability edge_dropout_probability (the correlation window of the
///      sensor straddles two surfaces there).
///   3. Distortion: a smooth disparity error pattern over the image, σ =
///      distortion_sigma_px, a cubic B-spline through independent normal
///      knots distortion_length_px apart, drawn anew for every image (each
///      image as if from another sensor). Smisek, Jancosek & Pajdla 2011
///      ("3D with Kinect") found that plane-fit residuals of the Kinect v1
///      form a smooth, sensor-fixed pattern over the image; Herrera, Kannala
///      & Heikkilä 2012 ("Joint depth and color camera calibration with
///      distortion correction", TPAMI) model it as a per-pixel disparity
///      distortion D(u, v) times exp(α0 - α1 d). Here it is constant in
///      disparity, so in depth it grows with z²; the milk frame shows no
///      further growth from 0.5 to 1.5 m (its table's disparity residual has
///      σ 0.23, 0.18, 0.17, 0.18, 0.21 px in 20 cm bins), so the exponential
///      is left out.
///   4. Matching noise: a disparity error correlated over a few pixels, like
///      the sensor's block matching (its correlation window spans several
///      pixels), with σ = matching_noise_per_slope · |∇d| where |∇d| is the
///      clean disparity's slope [px per px]: the window straddles a range of
///      disparities on a slanted surface, and the Kinect's noise grows with
///      the angle between the surface normal and the ray (Nguyen et al.).
///      It is zero on a surface facing the camera, where step 5 alone gives
///      the 1.5–2 mm at 1 m measured on such targets (Nguyen et al.;
///      Khoshelham & Elberink 2012, "Accuracy and resolution of Kinect depth
///      data", Sensors).
///   5. Per-pixel disparity noise σ = disparity_sigma_px, then quantisation
///      of the disparity to disparity_step_px (1/8 px on the Kinect), giving
///      the depth steps z² · step / (fx · baseline) of real Kinect data.
///   Depths that leave [near, far] become invalid.
///   The model follows the structure described for BlenSor (Gschwandtner et
///   al. 2011) and render_kinect (Bohg et al. 2014); the code is agpush's own.
///
///   Calibration (tests/sim/depth_noise_test.cc,
///   KinectTableIsAsRoughAsARealKinectFrame): the table of the real frame
///   milk_cartoon_all_small_clorox.pcd against the simulated table at the
///   camera pose fitted to it, both measured the same way (RANSAC table
///   plane of the whole frame, residual σ in 20 cm depth bins). Step 5's
///   1/16 px matches the real table's roughness from pixel to pixel, step 4
///   (0.13 px on that table, whose disparity slope is 0.13 px/px) its
///   roughness over 2–8 px, and step 3 the rest; the plane-fit σ per bin
///   comes out within 25 % of the real one for every seed tried.
///
/// `noise_scale` multiplies every random part: the σ's (of kinect-v1's steps
/// 3 to 5 too) and the dropout probability (clamped to 1). noise_scale = 0
/// keeps only the deterministic parts (shadows, quantisation).
///
/// Determinism: the same clean inputs, options and generator state give a
/// bit-identical image. ApplyDepthNoise takes exactly one draw from the
/// caller's mt19937_64 (it seeds a fast local generator for the pixels), so
/// the caller's stream does not depend on the image content. Normal deviates
/// come from a ziggurat, not std::normal_distribution, so they do not depend
/// on the standard library either.

#include "agpush/base/field_list.h"
#include "agpush/sim/camera.h"
#include "agpush/sim/depth_image.h"
#include "agpush/sim/depth_renderer.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace agpush::sim {

enum class NoiseModel { kNone, kGaussian, kKinectV1 };

/// "none", "gaussian", "kinect-v1".
std::string ToString(NoiseModel model);
/// The inverse of ToString; throws std::invalid_argument naming the word and
/// the accepted ones. (Named after the type rather than a bare FromString so
/// that other enums' parsers in agpush::sim cannot clash with it.)
NoiseModel NoiseModelFromString(const std::string& word);
/// "none", "gaussian", "kinect-v1", in that order.
std::vector<std::string> NoiseModelNames();

struct NoiseOptions {
  NoiseModel model = NoiseModel::kKinectV1;
  double noise_scale = 1.0;  ///< multiplies every random part, >= 0

  // gaussian: σ_z(z) = axial_sigma_base + axial_sigma_quadratic (z - axial_sigma_z0)² [m]
  double axial_sigma_base = 0.0012;       ///< [m], >= 0
  double axial_sigma_quadratic = 0.0019;  ///< [1/m], >= 0
  double axial_sigma_z0 = 0.4;            ///< [m]
  double lateral_sigma_px = 0.8;          ///< lateral jitter σ [px], >= 0 (Nguyen et al.: ~0.8 px)

  // kinect-v1
  double baseline = 0.075;               ///< IR camera to projector along +x_C [m], > 0
  double disparity_step_px = 0.125;      ///< disparity quantisation [px], > 0 (Kinect v1: 1/8 px)
  /// Step 5: per-pixel disparity noise σ [px], >= 0; with the quantisation,
  /// 1/16 px gives σ_z ≈ 1.7 mm at 1 m with the default camera, the size
  /// Nguyen et al. measured.
  double disparity_sigma_px = 0.0625;
  /// Step 4: σ of the matching noise per unit of disparity slope [px per
  /// px/px], >= 0. 1 gives 0.13 px on the milk scene's table (slope 0.13
  /// px/px) and 0.10 px on the paper camera's table (0.6 m high: 0.10 px/px).
  double matching_noise_per_slope = 1.0;
  double matching_noise_length_px = 4;   ///< knot spacing of the matching noise [px], in [1, 1000]
  /// Step 3: σ of the distortion pattern [px], >= 0; 0.12 px is 2.8 mm of
  /// depth at 1 m.
  double distortion_sigma_px = 0.12;
  double distortion_length_px = 48;      ///< knot spacing of the distortion pattern [px], in [1, 1000]
  double shadow_tolerance = 0.01;        ///< a surface this much behind the projector's view is still lit [m], >= 0
  double edge_disparity_jump_px = 1.0;   ///< disparity step between neighbours that makes an edge [px], > 0
  int edge_window_px = 2;                ///< half-width of the dropout band around edges [px], >= 0
  double edge_dropout_probability = 0.5; ///< in [0, 1]

  /// The field list (base/field_list.h): the scenario's `noise:` keys, named as
  /// the members are except `scale`.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(model));
    a->Visit(base::MakeNameValue("scale", &noise_scale));  // the scenario key
    a->Visit(AGPUSH_NVP(axial_sigma_base));
    a->Visit(AGPUSH_NVP(axial_sigma_quadratic));
    a->Visit(AGPUSH_NVP(axial_sigma_z0));
    a->Visit(AGPUSH_NVP(lateral_sigma_px));
    a->Visit(AGPUSH_NVP(baseline));
    a->Visit(AGPUSH_NVP(disparity_step_px));
    a->Visit(AGPUSH_NVP(disparity_sigma_px));
    a->Visit(AGPUSH_NVP(matching_noise_per_slope));
    a->Visit(AGPUSH_NVP(matching_noise_length_px));
    a->Visit(AGPUSH_NVP(distortion_sigma_px));
    a->Visit(AGPUSH_NVP(distortion_length_px));
    a->Visit(AGPUSH_NVP(shadow_tolerance));
    a->Visit(AGPUSH_NVP(edge_disparity_jump_px));
    a->Visit(AGPUSH_NVP(edge_window_px));
    a->Visit(AGPUSH_NVP(edge_dropout_probability));
  }

  void Validate() const;  ///< throws std::invalid_argument naming the bad field
};

/// Applies options.model to a clean depth image rendered with `camera`
/// (kinect-v1 finds its projector shadows in the image itself, with
/// ProjectorShadowMask of projector_shadows.h). Throws std::invalid_argument
/// for bad options or an image of another size.
DepthImage ApplyDepthNoise(const DepthImage& clean, const CameraIntrinsics& camera, const NoiseOptions& options,
                           std::mt19937_64& rng);

/// The same with kinect-v1's projector shadows given instead of found:
/// `shadowed` has one byte per pixel, 1 = in shadow (empty: find them as
/// above). For comparing shadow methods (RenderedProjectorShadowMask); the
/// other models ignore it. Throws std::invalid_argument for a mask of
/// another size.
DepthImage ApplyDepthNoise(const DepthImage& clean, const std::vector<std::uint8_t>& shadowed,
                           const CameraIntrinsics& camera, const NoiseOptions& options, std::mt19937_64& rng);

/// Renders the scene with the renderer's intrinsics and applies the noise
/// model: one render, also for kinect-v1.
DepthImage RenderNoisyDepth(DepthRenderer& renderer, const std::vector<RenderItem>& items,
                            const Eigen::Isometry3d& X_WC, const NoiseOptions& options, std::mt19937_64& rng);

}  // namespace agpush::sim
