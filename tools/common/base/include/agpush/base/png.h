#pragma once
/// @file
/// PNG reading and 8-bit RGB writing through libpng: what agpush reads (depth
/// PNGs, whoever wrote them) and how its figures are written. Depth PNGs are
/// written by sim/png_encoder.h instead, for speed.
///
/// Why here and not OpenCV's imgcodecs: imgcodecs pulls in GDAL and about 140
/// shared libraries, which took most of a short run's 0.6 s start-up.

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::base {

/// A decoded PNG: samples row-major from the top row, `channels` per pixel,
/// 8-bit samples widened to 16 bits; palette images expanded to RGB(A).
struct PngImage {
  int width = 0, height = 0;
  int bit_depth = 0;  ///< of the file: 1, 2, 4, 8 or 16 (below 8 unpacked to 8)
  int channels = 0;   ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  std::vector<std::uint16_t> samples;
};

/// Throws std::runtime_error "SOURCE: not a decodable PNG (libpng: ...)" for
/// anything libpng refuses (not a PNG, a bad CRC, truncated data), and for
/// images larger than 2^14 pixels on a side.
PngImage DecodePng(const std::string& bytes, const std::string& source);

/// A PNG file (8-bit RGB, no interlace, zlib level 6) of width × height
/// pixels given as R, G, B bytes row-major from the top row. Throws
/// std::invalid_argument for a size outside 1..2^14 or a short buffer.
std::string EncodeRgb8Png(const std::vector<std::uint8_t>& rgb, int width, int height);

}  // namespace agpush::base
