#include "agpush/sim/png_encoder.h"

#include "libpng_reader.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>

namespace agpush::sim {
namespace {

constexpr PngFilter kFiveFilters[] = {PngFilter::kNone, PngFilter::kSub, PngFilter::kUp, PngFilter::kAverage,
                                      PngFilter::kPaeth};
constexpr PngFilter kAllFilters[] = {PngFilter::kNone,  PngFilter::kSub,   PngFilter::kUp,
                                     PngFilter::kAverage, PngFilter::kPaeth, PngFilter::kPerRow};

struct Gray16 {
  int width = 0, height = 0;
  std::vector<std::uint16_t> pixels;
};

// Every kind of content a depth PNG holds: runs of 0 (invalid), smooth
// ramps (a table), steps (object edges), noise, and the extremes 1 and 65535.
Gray16 MixedImage(int width, int height, std::uint64_t seed) {
  Gray16 image{width, height, std::vector<std::uint16_t>(static_cast<std::size_t>(width) * height)};
  std::mt19937_64 rng(seed);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::uint64_t r = rng();
      std::uint16_t value;
      switch ((u / 7 + v / 5) % 5) {
        case 0: value = 0; break;
        case 1: value = static_cast<std::uint16_t>(600 + 3 * v + (r % 3)); break;
        case 2: value = static_cast<std::uint16_t>(r); break;
        case 3: value = r % 2 ? 65535 : 1; break;
        default: value = static_cast<std::uint16_t>(1000 + 255 * u); break;
      }
      image.pixels[static_cast<std::size_t>(v) * width + u] = value;
    }
  }
  return image;
}

std::string Encode(const Gray16& image, int level, PngFilter filter) {
  Gray16PngOptions options;
  options.level = level;
  options.filter = filter;
  return EncodeGray16Png(image.pixels.data(), image.width, image.height, options);
}

// PNG spec §9.2 written out byte by byte on the big-endian rows, as a
// brute-force reference for FilterGray16Image.
int Paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  if (pb <= pc) return b;
  return c;
}

std::vector<std::uint8_t> ReferenceRow(const Gray16& image, int v, PngFilter filter) {
  const int n = 2 * image.width;
  auto raw = [&](int row, int i) -> int {  // byte i of row `row`, 0 outside the image
    if (row < 0 || i < 0) return 0;
    const std::uint16_t s = image.pixels[static_cast<std::size_t>(row) * image.width + i / 2];
    return i % 2 == 0 ? s >> 8 : s & 0xff;
  };
  std::vector<std::uint8_t> out(n);
  for (int i = 0; i < n; ++i) {
    const int x = raw(v, i), a = raw(v, i - 2), b = raw(v - 1, i), c = raw(v - 1, i - 2);
    int predicted = 0;
    switch (filter) {
      case PngFilter::kSub: predicted = a; break;
      case PngFilter::kUp: predicted = b; break;
      case PngFilter::kAverage: predicted = (a + b) / 2; break;
      case PngFilter::kPaeth: predicted = Paeth(a, b, c); break;
      default: break;
    }
    out[i] = static_cast<std::uint8_t>((x - predicted + 256) % 256);
  }
  return out;
}

std::vector<std::uint8_t> ReferenceFiltered(const Gray16& image, PngFilter filter) {
  std::vector<std::uint8_t> out;
  for (int v = 0; v < image.height; ++v) {
    PngFilter chosen = filter;
    if (filter == PngFilter::kPerRow) {
      long best = -1;
      for (PngFilter f : kFiveFilters) {
        long sum = 0;
        for (std::uint8_t byte : ReferenceRow(image, v, f)) sum += byte < 128 ? byte : 256 - byte;
        if (best < 0 || sum < best) {
          best = sum;
          chosen = f;
        }
      }
    }
    out.push_back(static_cast<std::uint8_t>(chosen));
    for (std::uint8_t byte : ReferenceRow(image, v, chosen)) out.push_back(byte);
  }
  return out;
}

std::uint32_t BigEndian32(const std::string& s, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

struct Chunk {
  std::string type, data;
  bool crc_ok = false;
};

// Splits a PNG file into its chunks, checking each CRC with zlib's crc32
// (not libdeflate's, which wrote them).
std::vector<Chunk> Chunks(const std::string& png) {
  std::vector<Chunk> chunks;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = BigEndian32(png, at);
    if (at + 12 + length > png.size()) break;
    Chunk c{png.substr(at + 4, 4), png.substr(at + 8, length), false};
    const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(png.data() + at + 4), length + 4);
    c.crc_ok = crc == BigEndian32(png, at + 8 + length);
    chunks.push_back(std::move(c));
    at += 12 + length;
  }
  EXPECT_EQ(at, png.size()) << "bytes after the last whole chunk";
  return chunks;
}

std::string WriteScratch(const std::string& name, const std::string& bytes) {
  const std::string path = test::MakeScratchDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(PngFilter, NamesRoundTrip) {
  for (PngFilter f : kAllFilters) EXPECT_EQ(PngFilterFromString(ToString(f)), f);
  EXPECT_EQ(ToString(PngFilter::kPerRow), "per-row");
  try {
    PngFilterFromString("adaptive");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "PNG filter: unknown name 'adaptive' (expected none, sub, up, average, paeth or per-row)");
  }
}

TEST(FilterGray16Image, HandComputedUpAndSub) {
  const Gray16 image{3, 2, {0x0102, 0x0304, 0xffff, 0x0101, 0x0000, 0x0305}};
  const std::vector<std::uint8_t> up = {2, 0x01, 0x02, 0x03, 0x04, 0xff, 0xff,   // row 0: the row above is 0
                                        2, 0x00, 0xff, 0xfd, 0xfc, 0x04, 0x06};  // 01-01 01-02 00-03 00-04 03-ff 05-ff
  EXPECT_EQ(FilterGray16Image(image.pixels.data(), 3, 2, PngFilter::kUp), up);
  const std::vector<std::uint8_t> sub = {1, 0x01, 0x02, 0x02, 0x02, 0xfc, 0xfb,   // 03-01 04-02 ff-03 ff-04
                                         1, 0x01, 0x01, 0xff, 0xff, 0x03, 0x05};  // 00-01 00-01 03-00 05-00
  EXPECT_EQ(FilterGray16Image(image.pixels.data(), 3, 2, PngFilter::kSub), sub);
}

TEST(FilterGray16Image, MatchesTheSpecByteByByte) {
  for (int width : {1, 2, 3, 17, 64}) {
    const Gray16 image = MixedImage(width, 9, 11);
    for (PngFilter f : kAllFilters) {
      EXPECT_EQ(FilterGray16Image(image.pixels.data(), width, image.height, f), ReferenceFiltered(image, f))
          << "width " << width << " filter " << ToString(f);
    }
  }
}

TEST(FilterGray16Image, PerRowPicksEachFilterWhereItWins) {
  // Row 0 is constant along the row (sub leaves zeros), row 1 repeats row 0
  // (up leaves zeros); the heuristic must see both.
  const Gray16 image{4, 2, {0x1234, 0x1234, 0x1234, 0x1234, 0x1234, 0x1234, 0x1234, 0x1234}};
  const auto filtered = FilterGray16Image(image.pixels.data(), 4, 2, PngFilter::kPerRow);
  EXPECT_EQ(filtered[0], static_cast<std::uint8_t>(PngFilter::kSub));
  EXPECT_EQ(filtered[9], static_cast<std::uint8_t>(PngFilter::kUp));
}

TEST(AssembleGray16Png, WritesSignatureIhdrIdatIend) {
  const Gray16 image = MixedImage(641, 3, 5);
  const std::string png = Encode(image, 1, PngFilter::kUp);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::vector<Chunk> chunks = Chunks(png);
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[0].type, "IHDR");
  EXPECT_EQ(chunks[0].data, std::string("\0\0\x02\x81\0\0\0\x03\x10\0\0\0\0", 13));  // 641 x 3, 16-bit, grey
  EXPECT_EQ(chunks[1].type, "IDAT");
  EXPECT_EQ(chunks[2].type, "IEND");
  for (const Chunk& c : chunks) EXPECT_TRUE(c.crc_ok) << c.type;
  EXPECT_EQ(png.substr(png.size() - 12), std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12));  // the spec's IEND
  // The IDAT is one zlib stream (zlib checks its header and Adler-32) of the
  // filtered rows.
  const auto expected = FilterGray16Image(image.pixels.data(), image.width, image.height, PngFilter::kUp);
  std::vector<std::uint8_t> inflated(expected.size() + 1);
  uLongf size = inflated.size();
  const auto* idat = reinterpret_cast<const Bytef*>(chunks[1].data.data());
  ASSERT_EQ(uncompress(inflated.data(), &size, idat, chunks[1].data.size()), Z_OK);
  inflated.resize(size);
  EXPECT_EQ(inflated, expected);
}

TEST(AssembleGray16Png, RejectsEmptySizes) {
  const std::uint8_t stream[1] = {0};
  try {
    AssembleGray16Png(0, 5, stream, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "gray16 PNG: size must be at least 1x1, got 0x5");
  }
  EXPECT_THROW(EncodeGray16Png(nullptr, 4, 0), std::invalid_argument);
}

TEST(Gray16PngOptions, ValidateNamesTheField) {
  for (int level : {0, 6, 12}) {
    Gray16PngOptions o;
    o.level = level;
    EXPECT_NO_THROW(o.Validate());
  }
  for (int level : {-1, 13}) {
    Gray16PngOptions o;
    o.level = level;
    try {
      o.Validate();
      FAIL();
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "gray16 PNG options: level must be in [0, 12], got " + std::to_string(level));
    }
  }
  Gray16PngOptions bad_filter;
  bad_filter.filter = static_cast<PngFilter>(6);
  EXPECT_THROW(bad_filter.Validate(), std::invalid_argument);
}

// Every filter at the extreme and usual levels, read back by libpng itself,
// by OpenCV and by PIL, bit for bit; pngcheck accepts every file.
TEST(EncodeGray16Png, LibpngOpenCvPilAndPngcheckReadEveryFilterAndLevel) {
  const Gray16 image = MixedImage(37, 23, 3);
  for (PngFilter filter : kAllFilters) {
    for (int level : {0, 1, 2, 6, 9, 12}) {
      SCOPED_TRACE("filter " + ToString(filter) + " level " + std::to_string(level));
      const std::string png = Encode(image, level, filter);
      const test::LibpngImage decoded = test::DecodeWithLibpng(png);
      ASSERT_TRUE(decoded.ok) << decoded.error;
      EXPECT_TRUE(decoded.warnings.empty()) << decoded.warnings.front();
      EXPECT_EQ(decoded.width, 37u);
      EXPECT_EQ(decoded.height, 23u);
      EXPECT_EQ(decoded.bit_depth, 16);
      EXPECT_EQ(decoded.color_type, PNG_COLOR_TYPE_GRAY);
      EXPECT_EQ(decoded.interlace, PNG_INTERLACE_NONE);
      EXPECT_EQ(decoded.pixels, image.pixels);

      const cv::Mat mm = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8U, const_cast<char*>(png.data())),
                                      cv::IMREAD_UNCHANGED);
      ASSERT_EQ(mm.type(), CV_16UC1);
      ASSERT_TRUE(mm.isContinuous());
      EXPECT_EQ(std::vector<std::uint16_t>(mm.ptr<std::uint16_t>(), mm.ptr<std::uint16_t>() + mm.total()),
                image.pixels);

      if (level == 1 || level == 12) {  // a Python start per file; two levels suffice
        const std::string path = WriteScratch("f.png", png);
        const test::PilImage pil = test::ReadWithPil(path);
        ASSERT_EQ(pil.exit_code, 0) << pil.err;
        EXPECT_TRUE(pil.mode == "I" || pil.mode == "I;16") << pil.mode;
        EXPECT_EQ(pil.width, 37);
        EXPECT_EQ(pil.height, 23);
        EXPECT_EQ(pil.pixels, std::vector<long>(image.pixels.begin(), image.pixels.end()));
        const test::CommandResult check = test::RunPngcheck(path);
        EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
        EXPECT_NE(check.out.find("No errors detected"), std::string::npos) << check.out;
        EXPECT_NE(check.out.find("37 x 23 image, 16-bit grayscale, non-interlaced"), std::string::npos) << check.out;
      }
    }
  }
}

TEST(EncodeGray16Png, EdgeSizesAndValuesDecodeExactly) {
  std::vector<Gray16> images = {
      {1, 1, {0}},
      {1, 1, {65535}},
      {1, 1, {1}},
      {2, 1, {65535, 0}},
      {1, 5, {0, 65535, 0, 65535, 1}},
      {640, 480, std::vector<std::uint16_t>(640 * 480, 0)},      // all invalid
      {641, 3, std::vector<std::uint16_t>(641 * 3, 65535)},     // all at the maximum
  };
  for (int width : {3, 5, 639, 641}) images.push_back(MixedImage(width, 4, static_cast<std::uint64_t>(width)));
  for (const Gray16& image : images) {
    for (PngFilter filter : kAllFilters) {
      SCOPED_TRACE(std::to_string(image.width) + "x" + std::to_string(image.height) + " " + ToString(filter));
      const test::LibpngImage decoded = test::DecodeWithLibpng(Encode(image, 1, filter));
      ASSERT_TRUE(decoded.ok) << decoded.error;
      EXPECT_TRUE(decoded.warnings.empty());
      EXPECT_EQ(decoded.width, static_cast<png_uint_32>(image.width));
      EXPECT_EQ(decoded.height, static_cast<png_uint_32>(image.height));
      EXPECT_EQ(decoded.pixels, image.pixels);
    }
  }
  // All invalid compresses to next to nothing: 307 200 zero pixels.
  EXPECT_LT(Encode(images[5], 1, PngFilter::kUp).size(), 2000u);
}

TEST(EncodeGray16Png, LevelZeroStoresAndHigherLevelsShrink) {
  const Gray16 image = MixedImage(160, 120, 9);
  // Level 0 stores: the 38 520 filtered bytes in one stored block (5-byte
  // header), the zlib header and Adler-32 (6), and the container (signature
  // 8, IHDR 25, IDAT's length, type and CRC 12, IEND 12).
  const std::size_t raw = (1 + 2 * 160) * 120;
  EXPECT_EQ(Encode(image, 0, PngFilter::kNone).size(), raw + 5 + 6 + 8 + 25 + 12 + 12);
  EXPECT_LT(Encode(image, 1, PngFilter::kNone).size(), raw);
  EXPECT_LT(Encode(image, 12, PngFilter::kNone).size(), Encode(image, 1, PngFilter::kNone).size());
}

// Same pixels, level and filter (none, as WriteDepthPng uses): the same
// bytes, every time and on two threads at once. The pinned size and hash
// also catch a change across processes, and a libdeflate that compresses
// differently (DepthPngEncoderName carries its version for that reason).
TEST(EncodeGray16Png, DeterministicAcrossRepeatsAndThreads) {
  const Gray16 image = MixedImage(640, 480, 1);
  const std::string first = Encode(image, 1, PngFilter::kNone);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(Encode(image, 1, PngFilter::kNone), first);
  std::string a[4], b[4];
  std::thread ta([&] {
    for (std::string& s : a) s = Encode(image, 1, PngFilter::kNone);
  });
  std::thread tb([&] {
    for (std::string& s : b) s = Encode(image, 1, PngFilter::kNone);
  });
  ta.join();
  tb.join();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a[i], first) << i;
    EXPECT_EQ(b[i], first) << i;
  }
  std::uint64_t fnv = 14695981039346656037ull;  // FNV-1a 64
  for (char c : first) fnv = (fnv ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  EXPECT_EQ(LibdeflateVersion(), "1.14");
  EXPECT_EQ(first.size(), 234471u) << "pinned size (libdeflate " << LibdeflateVersion() << ")";
  EXPECT_EQ(fnv, 7301473652410522977ull) << "pinned FNV-1a (libdeflate " << LibdeflateVersion() << ")";
}

}  // namespace
}  // namespace agpush::sim
