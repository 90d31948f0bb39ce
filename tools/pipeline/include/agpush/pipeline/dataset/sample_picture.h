#pragma once
/// @file
/// `agpush show`: one sample of a dataset as a picture, and a sheet of
/// samples per label, so that a person can check what the simulation (or the
/// import) did and whether the labels are right.
///
/// A sample picture is a title band over two panels of equal height:
///   - left, the depth image (grey, near = light, invalid = black) with the
///     segmented cloud projected back into it through the recorded camera
///     (the PCD VIEWPOINT X_WC and the pinhole of dataset.yaml or
///     cameras.csv): exact, since the cloud was back-projected from it;
///   - right, a top-down view of the table plane (x to the right, y up): the
///     cloud shaded by height, the fingertip trajectory, the object's path
///     and its pre-push cloud moved to the final pose (from poses/), the push
///     arrow ending at the contact point, and the contact point.
/// What a dataset does not have (depth images of `--no-depth` data, poses
/// and contacts of real data, a cloud of an invalid sample) is left out and
/// listed in the title band; it is never an error.

#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/sim/depth_image.h"
#include "agpush/sim/push_simulation.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// Everything a picture of one sample draws, read from its files.
struct SampleContent {
  SampleRow row;
  std::optional<features::ObjectCloud> cloud;     ///< absent when the sample has no cloud file
  features::Trajectory trajectory;                ///< empty when absent
  std::vector<sim::PoseSample> poses;             ///< empty when absent or header-only (real data)
  std::optional<sim::DepthImage> depth;           ///< absent for --no-depth data
  std::optional<DatasetMeta::Pinhole> camera;     ///< of the depth image
  /// What could not be drawn, in words ("depth image", "poses", ...).
  std::vector<std::string> missing;
};

/// Reads sample `id` of `dataset`, its depth image too unless `with_depth`
/// is false (the 3-D view draws none). Throws std::invalid_argument naming
/// the id when the dataset has no such row; malformed files throw as their
/// readers do.
SampleContent ReadSampleContent(const Dataset& dataset, const DatasetMeta& meta, std::int64_t id,
                                bool with_depth = true);

struct SamplePictureOptions {
  int panel_size = 480;             ///< height of both panels and width of the top-down one [px], >= 64
  double top_down_width_m = 0.40;   ///< table width the top-down panel spans [m], > 0; grows to fit the path
  void Validate() const;            ///< throws std::invalid_argument naming the bad field
};

/// A sheet row wider than this many cells is no longer a glance (README,
/// "Bounded counts"); it also bounds the image's width.
constexpr int kMaxPerLabel = 200;

struct SheetOptions {
  int per_label = 8;                ///< samples per label (row), 1..kMaxPerLabel
  int panel_size = 160;             ///< each top-down cell [px], >= 64
  double top_down_width_m = 0.40;   ///< as SamplePictureOptions::top_down_width_m, the same in every cell
  void Validate() const;            ///< throws std::invalid_argument naming the bad field
};

/// An 8-bit RGB image, row-major, 3 bytes per pixel.
struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  /// (R, G, B) at column u, row v (asserts that the pixel is inside).
  std::vector<int> at(int u, int v) const;
};

/// Where a top-down panel puts the table point (x, y): pixel
/// u = left + size / 2 + (x - centre_x) / metres_per_pixel,
/// v = top + size / 2 - (y - centre_y) / metres_per_pixel, rounded to nearest.
struct TopDownMapping {
  int left = 0, top = 0, size = 0;        ///< the panel [px]
  double centre_x = 0, centre_y = 0;      ///< the table point at the panel centre [m]
  double metres_per_pixel = 0;
  Eigen::Vector2i Pixel(double x, double y) const;
};

/// The mapping of a top-down panel at (left, top): centred on the middle of
/// the cloud's x-y bounding box (else the contact, else the start position),
/// spanning `width_m`, or more when the cloud, the cloud at its final pose,
/// the object's path and the
/// trajectory's points within 0.15 m of the centre need it (plus 10 %).
TopDownMapping TopDownMappingFor(const SampleContent& content, int left, int top, int size, double width_m);

/// The depth-image pixel (u, v) of a point p_W seen by a camera at X_WC
/// (camera.h's convention); nullopt behind the camera.
std::optional<Eigen::Vector2d> ProjectToImage(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X_WC,
                                              const DatasetMeta::Pinhole& camera);

/// Where DrawSamplePicture puts its panels: the title band is kTitleHeight
/// rows; the depth panel starts at column 0 and is as wide as the depth
/// image scaled to panel_size rows (panel_size * 4 / 3 when there is none);
/// the top-down panel follows it.
constexpr int kTitleHeight = 64;
int DepthPanelWidth(const SampleContent& content, const SamplePictureOptions& options);
TopDownMapping SamplePictureTopDown(const SampleContent& content, const SamplePictureOptions& options);

/// The colours (R, G, B) of the drawing, for tests and legends.
std::vector<int> ContactRgb();      ///< filled disc of radius 5 px at the contact point
std::vector<int> PushArrowRgb();    ///< the arrow: 0.08 m long, ending at the contact
std::vector<int> OverlayRgb();      ///< cloud points in the depth panel
std::vector<int> FinalPoseRgb();    ///< the cloud at the final pose, and the path of the centre of mass
std::vector<int> TrajectoryRgb();   ///< the fingertip trajectory

/// Colour (R, G, B) of a cloud point `fraction` (0..1) of the way from the
/// cloud's lowest point to its highest: light blue to navy.
std::vector<int> HeightRgb(double fraction);

/// The title: "00000003  marshmallow_box upright  push top  label topple"
/// ("invalid: no_contact" in place of the label for an invalid sample).
std::string SampleTitle(const SampleRow& row);

/// The line under the title: "invalid sample (no_contact)" and/or "not in
/// the dataset: depth image, object poses"; "" when neither applies.
std::string SampleSubtitle(const SampleContent& content);

Picture DrawSamplePicture(const SampleContent& content, const SamplePictureOptions& options = {});

/// The ids a sheet shows: for each of dataset.classes in order, the first
/// `per_label` valid ids with that label, in id order.
std::vector<std::vector<std::int64_t>> SheetIds(const Dataset& dataset, int per_label);

/// A sheet cell's caption: "3 marshmallow_box upright".
std::string SheetCaption(const SampleRow& row);

/// The samples of SheetIds(dataset, per_label), row by row, without depth
/// images (a sheet draws none).
std::vector<std::vector<SampleContent>> ReadSheetContent(const Dataset& dataset, const DatasetMeta& meta,
                                                         int per_label);

/// One row per class of the dataset (label name on the left) of small
/// top-down cells captioned with id, object and pose.
Picture DrawLabelSheet(const Dataset& dataset, const DatasetMeta& meta, const SheetOptions& options = {});

/// Writes the picture as PNG atomically. Throws std::invalid_argument when
/// `path` does not end in .png, std::runtime_error naming it when it cannot
/// be written.
void WritePicturePng(const std::string& path, const Picture& picture);

}  // namespace agpush::pipeline
