#include "agpush/sim/depth_image.h"
#include "agpush/base/check.h"

#include "agpush/base/files.h"
#include "agpush/base/png.h"
#include "agpush/sim/png_encoder.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace agpush::sim {
namespace {

// The PNG filter of every depth PNG. On kinect-v1 and real Kinect frames
// (tests/bench/png_bench.cc) no filter gives the smallest files at every
// level and the fastest encode: quantised depth repeats whole 16-bit values
// along rows and from row to row, which deflate matches as they are, while
// the byte-wise filters (bpp = 2) break those repeats at every step.
constexpr PngFilter kDepthPngFilter = PngFilter::kNone;

// z [m] to millimetres rounded to nearest, 0 for NaN and for depths outside
// 1..65535 mm; returns whether there were any of the latter (NaN fails both
// comparisons, so it stores 0 without counting). Branch-free so that it
// vectorises: a branch per NaN cost up to ~1.4 ms per 640x480 image, half
// the encode.
bool ToMillimetres(const float* z, std::size_t n, std::uint16_t* mm) {
  unsigned unrepresentable = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double millimetres = static_cast<double>(z[i]) * 1000.0 + 0.5;  // rounded by the truncation below
    const bool in_range = millimetres >= 1.0 && millimetres < 65536.0;
    // A named temporary, not the ternary inside the cast: GCC 12 vectorises
    // only this form.
    const double stored = in_range ? millimetres : 0.0;
    mm[i] = static_cast<std::uint16_t>(static_cast<std::int32_t>(stored));
    unrepresentable |= static_cast<unsigned>(!in_range) & static_cast<unsigned>(z[i] == z[i]);
  }
  return unrepresentable != 0;
}

}  // namespace

float DepthImage::at(int u, int v) const {
  AGPUSH_DEMAND(u >= 0 && u < width && v >= 0 && v < height);
  return z[static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u)];
}

DepthImage MakeInvalidDepthImage(int width, int height) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("depth image: size must be >= 0, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  DepthImage image;
  image.width = width;
  image.height = height;
  image.z.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                 std::numeric_limits<float>::quiet_NaN());
  return image;
}

void DepthPngOptions::Validate() const {
  if (compression < 0 || compression > 9) {
    throw std::invalid_argument("depth PNG options: compression must be in [0, 9], got " + std::to_string(compression));
  }
}

std::vector<std::uint16_t> DepthMillimetres(const DepthImage& image, const std::string& what) {
  if (image.width <= 0 || image.height <= 0 ||
      image.z.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw std::invalid_argument(what + ": depth image is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " with " + std::to_string(image.z.size()) +
                                " values; it must be non-empty and hold width * height values");
  }
  std::vector<std::uint16_t> mm(image.z.size());
  const bool unrepresentable = ToMillimetres(image.z.data(), image.z.size(), mm.data());
  // Only when some pixel is bad: name the first one.
  for (std::size_t i = 0; unrepresentable && i < image.z.size(); ++i) {
    const float z = image.z[i];
    if (std::isnan(z) || mm[i] != 0) continue;
    const std::size_t u = i % static_cast<std::size_t>(image.width), v = i / static_cast<std::size_t>(image.width);
    throw std::invalid_argument(what + ": depth " + std::to_string(z) + " m at pixel (" + std::to_string(u) + ", " +
                                std::to_string(v) + ") is not representable in a 16-bit millimetre PNG (1..65535 mm)");
  }
  return mm;
}

std::string EncodeDepthPngMillimetres(const std::uint16_t* mm, int width, int height, const DepthPngOptions& options,
                                      const std::string& what) {
  options.Validate();
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument(what + ": depth image is " + std::to_string(width) + "x" + std::to_string(height) +
                                "; it must be non-empty");
  }
  Gray16PngOptions encoder;
  encoder.level = options.compression;
  encoder.filter = kDepthPngFilter;
  return EncodeGray16Png(mm, width, height, encoder);
}

std::string EncodeDepthPng(const DepthImage& image, const DepthPngOptions& options, const std::string& what) {
  options.Validate();
  const std::vector<std::uint16_t> mm = DepthMillimetres(image, what);
  return EncodeDepthPngMillimetres(mm.data(), image.width, image.height, options, what);
}

void WriteDepthPngMillimetres(const std::string& path, const std::uint16_t* mm, int width, int height,
                              const DepthPngOptions& options) {
  base::WriteFileAtomically(path, EncodeDepthPngMillimetres(mm, width, height, options, path));
}

void WriteDepthPng(const std::string& path, const DepthImage& image, const DepthPngOptions& options) {
  base::WriteFileAtomically(path, EncodeDepthPng(image, options, path));
}

std::string DepthPngEncoderName() {
  return "agpush-libdeflate-" + LibdeflateVersion() + "/" + ToString(kDepthPngFilter);
}

DepthImage DecodeDepthPng(const std::string& bytes, const std::string& source) {
  const base::PngImage mm = base::DecodePng(bytes, source);
  if (mm.bit_depth != 16 || mm.channels != 1) {
    throw std::invalid_argument(source + ": a depth PNG must be 16-bit single-channel (millimetres), got " +
                                std::to_string(mm.bit_depth) + "-bit with " + std::to_string(mm.channels) +
                                " channel(s)");
  }
  DepthImage image = MakeInvalidDepthImage(mm.width, mm.height);
  for (std::size_t i = 0; i < mm.samples.size(); ++i) {
    if (mm.samples[i] != 0) image.z[i] = static_cast<float>(mm.samples[i] / 1000.0);
  }
  return image;
}

DepthImage ReadDepthPng(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such depth PNG file");
  return DecodeDepthPng(base::ReadTextFile(path, "the depth PNG"), path);
}

}  // namespace agpush::sim
