#pragma once
/// @file
/// Depth images and their 16-bit PNG files.
///
/// A DepthImage holds METRIC Z-DEPTH in metres: the coordinate along the
/// camera's optical axis (z of the point in the camera frame C), not the range
/// (Euclidean distance to the camera centre). NaN marks an invalid pixel (no
/// surface, out of range, projector shadow, dropout). Storage is row-major,
/// row 0 at the top; see camera.h for the pixel convention.
///
/// PNG files follow real Kinect datasets: one 16-bit unsigned channel holding
/// millimetres, 0 for an invalid pixel.

#include <string>
#include <vector>

namespace agpush::sim {

struct DepthImage {
  int width = 0, height = 0;
  std::vector<float> z;  ///< width * height z-depths [m], NaN = invalid, index v * width + u

  /// The z-depth at column u, row v (asserts that the pixel is inside).
  float at(int u, int v) const;
};

/// A width × height image with every pixel invalid (NaN).
DepthImage MakeInvalidDepthImage(int width, int height);

struct DepthPngOptions {
  /// zlib level 0–9. On a 640×480 kinect-v1 image (render_bench): level 0
  /// 6 ms and 616 kB, 1 10 ms and 113 kB, 3 (OpenCV's default) 17 ms and
  /// 106 kB, 6 40 ms and 92 kB.
  int compression = 1;
  void Validate() const;  ///< throws std::invalid_argument naming the field
};

/// Writes the image as a 16-bit PNG in millimetres (round to nearest, NaN → 0),
/// atomically (temporary file + rename). Throws std::invalid_argument naming
/// the file and pixel when a valid depth is <= 0.5 mm or above 65.535 m (not
/// representable), and std::runtime_error naming the file when it cannot be
/// written.
void WriteDepthPng(const std::string& path, const DepthImage& image, const DepthPngOptions& options = {});

/// Reads a 16-bit single-channel PNG in millimetres (0 → NaN, otherwise
/// mm / 1000 rounded to float). Throws std::runtime_error naming the file when
/// it is missing or not a decodable image, std::invalid_argument naming it
/// when it is not 16-bit single-channel.
DepthImage ReadDepthPng(const std::string& path);

}  // namespace agpush::sim
