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

#include <cstdint>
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
  /// The libdeflate level, 0–9, of agpush's own PNG encoder (png_encoder.h;
  /// libdeflate's scale, not zlib's, and the same number): 0 stores the rows
  /// uncompressed, 1 is the fastest that compresses. The pixels are the same
  /// at every level. CPU time and size on a 640×480 kinect-v1 frame
  /// (tests/bench/png_bench.cc, box scene): 0 0.13 ms and 615 kB, 1 2.3 ms
  /// and 85 kB, 2 3.9 ms and 84 kB, 3 4.3 ms and 81 kB, 6 11.7 ms and 79 kB,
  /// 9 49 ms and 79 kB (OpenCV's zlib level 1, used before: 8.4 ms, 113 kB).
  int compression = 1;
  void Validate() const;  ///< throws std::invalid_argument naming the field
};

/// Writes the image as a 16-bit greyscale PNG in millimetres (round to
/// nearest, NaN → 0) with agpush's own encoder (png_encoder.h), atomically
/// (temporary file + rename). The bytes depend only on the image, the level
/// and DepthPngEncoderName(). Throws std::invalid_argument naming the file
/// and pixel when a valid depth is <= 0.5 mm or above 65.535 m (not
/// representable), and std::runtime_error naming the file when it cannot be
/// written.
void WriteDepthPng(const std::string& path, const DepthImage& image, const DepthPngOptions& options = {});

/// The pixels WriteDepthPng stores: millimetres rounded to nearest, 0 for
/// NaN. Throws std::invalid_argument as WriteDepthPng does, `what` naming the
/// image.
std::vector<std::uint16_t> DepthMillimetres(const DepthImage& image, const std::string& what);

/// WriteDepthPng's file from its pixels (width * height millimetres, row
/// major): the same bytes for DepthMillimetres' pixels.
void WriteDepthPngMillimetres(const std::string& path, const std::uint16_t* mm, int width, int height,
                              const DepthPngOptions& options = {});

/// The bytes WriteDepthPng and WriteDepthPngMillimetres write, in memory
/// (a tar pack's members); `what` names the image in errors.
std::string EncodeDepthPng(const DepthImage& image, const DepthPngOptions& options, const std::string& what);
std::string EncodeDepthPngMillimetres(const std::uint16_t* mm, int width, int height, const DepthPngOptions& options,
                                      const std::string& what);

/// What, besides DepthPngOptions::compression, decides the bytes of
/// WriteDepthPng's files: the encoder, its deflate library's version and the
/// PNG filter, e.g. "agpush-libdeflate-1.14/none". A dataset records it with
/// the level so that a resume or merge can refuse files made differently.
std::string DepthPngEncoderName();

/// Reads a 16-bit single-channel PNG in millimetres (0 → NaN, otherwise
/// mm / 1000 rounded to float). Throws std::runtime_error naming the file when
/// it is missing or not a decodable PNG (base::DecodePng), std::invalid_argument naming it
/// when it is not 16-bit single-channel.
DepthImage ReadDepthPng(const std::string& path);

/// ReadDepthPng of a PNG in memory (a tar member); `source` names it in
/// errors, e.g. "DIR/packs/00000.tar:00000012.depth.png".
DepthImage DecodeDepthPng(const std::string& bytes, const std::string& source);

}  // namespace agpush::sim
