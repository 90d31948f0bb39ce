#include "agpush/sim/png_encoder.h"
#include "agpush/base/check.h"
#include "agpush/base/enum_names.h"

#include <libdeflate.h>

#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>

namespace agpush::sim {
namespace {

constexpr base::EnumTable<PngFilter, 6> kPngFilterNames = {{{PngFilter::kNone, "none"},
                                                          {PngFilter::kSub, "sub"},
                                                          {PngFilter::kUp, "up"},
                                                          {PngFilter::kAverage, "average"},
                                                          {PngFilter::kPaeth, "paeth"},
                                                          {PngFilter::kPerRow, "per-row"}}};

// Predictors of PNG spec §9.2 on one byte: a = left, b = above, c = above-left.
struct PredictNone {
  unsigned operator()(unsigned, unsigned, unsigned) const { return 0; }
};
struct PredictSub {
  unsigned operator()(unsigned a, unsigned, unsigned) const { return a; }
};
struct PredictUp {
  unsigned operator()(unsigned, unsigned b, unsigned) const { return b; }
};
struct PredictAverage {
  unsigned operator()(unsigned a, unsigned b, unsigned) const { return (a + b) >> 1; }
};
// p = a + b - c, so |p - a| = |b - c|, |p - b| = |a - c|, |p - c| = |a + b - 2c|;
// written as selects without branches so the loop vectorises.
struct PredictPaeth {
  unsigned operator()(unsigned a, unsigned b, unsigned c) const {
    const int ia = static_cast<int>(a), ib = static_cast<int>(b), ic = static_cast<int>(c);
    const int pa = std::abs(ib - ic), pb = std::abs(ia - ic), pc = std::abs(ia + ib - 2 * ic);
    const unsigned b_or_c = pb <= pc ? b : c;
    return pa <= pb && pa <= pc ? a : b_or_c;
  }
};

// One row: the big-endian bytes of `row` minus the predictor, byte by byte
// with bpp = 2, so the left neighbour of a byte is the same byte of the
// previous pixel. Working from the 16-bit samples fuses the byte swap with
// the filter; the first pixel is peeled so the loop has no branch and
// vectorises.
template <typename Predict>
void FilterRow(const std::uint16_t* row, const std::uint16_t* prior, int width, std::uint8_t* out, Predict predict) {
  auto put = [&](int u, unsigned x, unsigned a, unsigned b, unsigned c) {
    out[2 * u] = static_cast<std::uint8_t>((x >> 8) - predict(a >> 8, b >> 8, c >> 8));
    out[2 * u + 1] = static_cast<std::uint8_t>((x & 0xffu) - predict(a & 0xffu, b & 0xffu, c & 0xffu));
  };
  put(0, row[0], 0, prior[0], 0);
  for (int u = 1; u < width; ++u) put(u, row[u], row[u - 1], prior[u], prior[u - 1]);
}

void FilterRowAs(PngFilter filter, const std::uint16_t* row, const std::uint16_t* prior, int width, std::uint8_t* out) {
  switch (filter) {
    case PngFilter::kNone: FilterRow(row, prior, width, out, PredictNone{}); return;
    case PngFilter::kSub: FilterRow(row, prior, width, out, PredictSub{}); return;
    case PngFilter::kUp: FilterRow(row, prior, width, out, PredictUp{}); return;
    case PngFilter::kAverage: FilterRow(row, prior, width, out, PredictAverage{}); return;
    case PngFilter::kPaeth: FilterRow(row, prior, width, out, PredictPaeth{}); return;
    case PngFilter::kPerRow: break;
  }
  AGPUSH_DEMAND(false && "FilterRowAs takes one of the five PNG filter types");
}

// Sum of |filtered byte| as a signed byte: small residuals either side of 0
// both count as small (PNG spec §12.8).
std::uint64_t SignedByteSum(const std::uint8_t* bytes, std::size_t n) {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += static_cast<unsigned>(std::abs(static_cast<int>(static_cast<std::int8_t>(bytes[i]))));
  }
  return sum;
}

void AppendBigEndian32(std::string& out, std::uint32_t value) {
  out.push_back(static_cast<char>(value >> 24));
  out.push_back(static_cast<char>(value >> 16));
  out.push_back(static_cast<char>(value >> 8));
  out.push_back(static_cast<char>(value));
}

// length, type, data, CRC-32 of type and data (PNG spec §5.3).
void AppendChunk(std::string& out, const char type[4], const std::uint8_t* data, std::size_t size) {
  AppendBigEndian32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.append(type, 4);
  if (size > 0) out.append(reinterpret_cast<const char*>(data), size);
  AppendBigEndian32(out, libdeflate_crc32(0, out.data() + type_at, size + 4));
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::string ToString(PngFilter filter) { return base::EnumToString(kPngFilterNames, filter); }

// The table's lookup, in the words its error has always used.
PngFilter PngFilterFromString(const std::string& word) {
  try {
    return base::EnumFromString(kPngFilterNames, word, "PNG filter");
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("PNG filter: unknown name '" + word + "' (expected " +
                                base::JoinAlternatives(base::EnumWords(kPngFilterNames)) + ")");
  }
}

void Gray16PngOptions::Validate() const {
  if (level < 0 || level > 12) {
    throw std::invalid_argument("gray16 PNG options: level must be in [0, 12], got " + std::to_string(level));
  }
  const int f = static_cast<int>(filter);
  if (f < 0 || f > static_cast<int>(PngFilter::kPerRow)) {
    throw std::invalid_argument("gray16 PNG options: filter must be none, sub, up, average, paeth or per-row, got " +
                                std::to_string(f));
  }
}

std::vector<std::uint8_t> FilterGray16Image(const std::uint16_t* pixels, int width, int height, PngFilter filter) {
  AGPUSH_DEMAND(width > 0 && height > 0);
  const std::size_t w = static_cast<std::size_t>(width), row_bytes = 2 * w;
  std::vector<std::uint8_t> out((1 + row_bytes) * static_cast<std::size_t>(height));
  const std::vector<std::uint16_t> zeros(w, 0);  // the row above row 0 (PNG spec §9.2)
  std::vector<std::uint8_t> trial(filter == PngFilter::kPerRow ? row_bytes : 0);
  for (int v = 0; v < height; ++v) {
    const std::uint16_t* row = pixels + static_cast<std::size_t>(v) * w;
    const std::uint16_t* prior = v == 0 ? zeros.data() : row - w;
    std::uint8_t* line = out.data() + static_cast<std::size_t>(v) * (1 + row_bytes);
    PngFilter chosen = filter;
    if (filter == PngFilter::kPerRow) {
      std::uint64_t best = std::numeric_limits<std::uint64_t>::max();
      for (PngFilter f : {PngFilter::kNone, PngFilter::kSub, PngFilter::kUp, PngFilter::kAverage, PngFilter::kPaeth}) {
        FilterRowAs(f, row, prior, width, trial.data());
        const std::uint64_t sum = SignedByteSum(trial.data(), row_bytes);
        if (sum < best) {  // strict: a tie keeps the lower filter type
          best = sum;
          chosen = f;
        }
      }
    }
    line[0] = static_cast<std::uint8_t>(chosen);
    FilterRowAs(chosen, row, prior, width, line + 1);
  }
  return out;
}

std::string AssembleGray16Png(int width, int height, const std::uint8_t* zlib_stream, std::size_t size) {
  constexpr std::uint32_t kMaxDimension = 0x7fffffffu;  // PNG spec §11.2.2
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("gray16 PNG: size must be at least 1x1, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (size > kMaxDimension) {
    throw std::invalid_argument("gray16 PNG: a zlib stream of " + std::to_string(size) +
                                " bytes does not fit one IDAT chunk (at most 2^31 - 1)");
  }
  std::string png;
  png.reserve(8 + 25 + 12 + size + 12);
  png.append("\x89PNG\r\n\x1a\n", 8);
  std::uint8_t ihdr[13];
  for (int i = 0; i < 4; ++i) {
    ihdr[i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(width) >> (24 - 8 * i));
    ihdr[4 + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(height) >> (24 - 8 * i));
  }
  ihdr[8] = 16;  // bit depth
  ihdr[9] = 0;   // colour type: greyscale
  ihdr[10] = 0;  // compression method: deflate
  ihdr[11] = 0;  // filter method: adaptive, five types
  ihdr[12] = 0;  // no interlace
  AppendChunk(png, "IHDR", ihdr, sizeof(ihdr));
  AppendChunk(png, "IDAT", zlib_stream, size);
  AppendChunk(png, "IEND", nullptr, 0);
  return png;
}

std::string EncodeGray16Png(const std::uint16_t* pixels, int width, int height, const Gray16PngOptions& options) {
  options.Validate();
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("gray16 PNG: size must be at least 1x1, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  const std::vector<std::uint8_t> filtered = FilterGray16Image(pixels, width, height, options.filter);
  // A compressor per call: allocating one costs ~16 us, 0.7 % of an encode,
  // and keeps the function free of shared state.
  const std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(
      libdeflate_alloc_compressor(options.level));
  if (!compressor) throw std::bad_alloc();
  std::vector<std::uint8_t> stream(libdeflate_zlib_compress_bound(compressor.get(), filtered.size()));
  const std::size_t size =
      libdeflate_zlib_compress(compressor.get(), filtered.data(), filtered.size(), stream.data(), stream.size());
  AGPUSH_DEMAND(size > 0 && "libdeflate_zlib_compress_bound is an upper bound");
  return AssembleGray16Png(width, height, stream.data(), size);
}

std::string LibdeflateVersion() { return LIBDEFLATE_VERSION_STRING; }

}  // namespace agpush::sim
