#include "agpush/base/png.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

namespace agpush::base {
namespace {

constexpr png_uint_32 kMaxSide = 1u << 14;

// libpng reports errors by longjmp; the message is kept for the exception,
// thrown only after libpng's structures are freed.
struct Session {
  std::string error;
  const std::string* in = nullptr;
  std::size_t at = 0;
  std::string* out = nullptr;
};

void OnError(png_structp png, png_const_charp message) {
  static_cast<Session*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}  // e.g. unknown ancillary chunks: not our concern

void Read(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<Session*>(png_get_io_ptr(png));
  if (s->at + n > s->in->size()) png_error(png, "truncated file");
  std::memcpy(out, s->in->data() + s->at, n);
  s->at += n;
}

void Write(png_structp png, png_bytep data, png_size_t n) {
  static_cast<Session*>(png_get_io_ptr(png))->out->append(reinterpret_cast<const char*>(data), n);
}

void Flush(png_structp) {}

}  // namespace

PngImage DecodePng(const std::string& bytes, const std::string& source) {
  Session s;
  s.in = &bytes;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::bad_alloc();
  }
  PngImage image;
  std::vector<png_bytep> rows;
  std::vector<std::uint8_t> raw;
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_set_read_fn(png, &s, Read);
    png_read_info(png, info);
    const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    if (w > kMaxSide || h > kMaxSide) png_error(png, "image larger than 16384 pixels on a side");
    image.bit_depth = png_get_bit_depth(png, info);
    png_set_expand(png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    image.width = static_cast<int>(w);
    image.height = static_cast<int>(h);
    image.channels = png_get_channels(png, info);
    const std::size_t row_bytes = png_get_rowbytes(png, info);
    raw.resize(row_bytes * h);
    for (png_uint_32 y = 0; y < h; ++y) rows.push_back(raw.data() + y * row_bytes);
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!s.error.empty()) throw std::runtime_error(source + ": not a decodable PNG (libpng: " + s.error + ")");
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                        static_cast<std::size_t>(image.channels);
  image.samples.resize(n);
  if (image.bit_depth == 16) {  // PNG samples are big-endian
    for (std::size_t i = 0; i < n; ++i) image.samples[i] = static_cast<std::uint16_t>(raw[2 * i] << 8 | raw[2 * i + 1]);
  } else {
    for (std::size_t i = 0; i < n; ++i) image.samples[i] = raw[i];
  }
  return image;
}

std::string EncodeRgb8Png(const std::vector<std::uint8_t>& rgb, int width, int height) {
  if (width < 1 || height < 1 || static_cast<png_uint_32>(width) > kMaxSide ||
      static_cast<png_uint_32>(height) > kMaxSide) {
    throw std::invalid_argument("EncodeRgb8Png: size must be 1..16384 on a side, got " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(width);
  if (rgb.size() < row_bytes * static_cast<std::size_t>(height))
    throw std::invalid_argument("EncodeRgb8Png: " + std::to_string(rgb.size()) + " bytes for " +
                                std::to_string(width) + " x " + std::to_string(height) + " RGB pixels");
  std::string out;
  Session s;
  s.out = &out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::bad_alloc();
  }
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_set_write_fn(png, &s, Write, Flush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 6);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y) {
      png_write_row(png, const_cast<png_bytep>(rgb.data() + row_bytes * static_cast<std::size_t>(y)));
    }
    png_write_end(png, nullptr);
  }
  png_destroy_write_struct(&png, &info);
  if (!s.error.empty()) throw std::runtime_error("EncodeRgb8Png: libpng: " + s.error);
  return out;
}

}  // namespace agpush::base
