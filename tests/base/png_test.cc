#include "agpush/base/png.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

#include <zlib.h>

namespace agpush::base {
namespace {

// A 16-bit greyscale PNG assembled by hand (signature, IHDR, one IDAT of a
// zlib stream of the filtered rows, IEND), to read without any encoder of ours.
std::string HandMadeGray16Png(const std::vector<std::uint16_t>& pixels, int width, int height) {
  auto be32 = [](std::string* s, std::uint32_t v) {
    for (int k = 3; k >= 0; --k) s->push_back(static_cast<char>(v >> (8 * k)));
  };
  auto chunk = [&](std::string* out, const char* type, const std::string& data) {
    be32(out, static_cast<std::uint32_t>(data.size()));
    const std::string body = std::string(type, 4) + data;
    *out += body;
    be32(out, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size())));
  };
  std::string raw;
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (int x = 0; x < width; ++x) {
      const std::uint16_t v = pixels[static_cast<std::size_t>(y * width + x)];
      raw.push_back(static_cast<char>(v >> 8));
      raw.push_back(static_cast<char>(v & 0xff));
    }
  }
  uLongf size = compressBound(raw.size());
  std::string z(size, '\0');
  compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), raw.size());
  z.resize(size);
  std::string ihdr;
  be32(&ihdr, static_cast<std::uint32_t>(width));
  be32(&ihdr, static_cast<std::uint32_t>(height));
  ihdr += std::string("\x10\x00\x00\x00\x00", 5);  // 16-bit, greyscale, deflate, filter 0, no interlace
  std::string png = "\x89PNG\r\n\x1a\n";
  chunk(&png, "IHDR", ihdr);
  chunk(&png, "IDAT", z);
  chunk(&png, "IEND", "");
  return png;
}

TEST(Png, DecodesSixteenBitGreyExactly) {
  const std::vector<std::uint16_t> pixels = {0, 1, 255, 256, 1000, 65535};
  const PngImage image = DecodePng(HandMadeGray16Png(pixels, 3, 2), "hand.png");
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.bit_depth, 16);
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.samples, pixels);
}

TEST(Png, RgbRoundTripsThroughTheEncoder) {
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < 4 * 3 * 3; ++i) rgb.push_back(static_cast<std::uint8_t>(i * 7));
  const std::string png = EncodeRgb8Png(rgb, 4, 3);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  const PngImage back = DecodePng(png, "rgb.png");
  EXPECT_EQ(back.bit_depth, 8);
  EXPECT_EQ(back.channels, 3);
  ASSERT_EQ(back.samples.size(), rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i) EXPECT_EQ(back.samples[i], rgb[i]) << i;
  EXPECT_EQ(EncodeRgb8Png(rgb, 4, 3), png);  // deterministic
}

TEST(Png, BadInputNamesTheSourceAndTheProblem) {
  EXPECT_THROW_MESSAGE(DecodePng("not a png at all", "x.png"), std::runtime_error,
                       testing::StartsWith("x.png: not a decodable PNG (libpng: "));
  std::string png = HandMadeGray16Png({1, 2, 3, 4}, 2, 2);
  EXPECT_THROW_MESSAGE(DecodePng(png.substr(0, png.size() - 20), "cut.png"), std::runtime_error,
                       testing::StartsWith("cut.png: not a decodable PNG (libpng: "));
  png[20] ^= 0x01;  // inside IHDR: its CRC no longer matches
  EXPECT_THROW_MESSAGE(DecodePng(png, "crc.png"), std::runtime_error, testing::HasSubstr("crc.png: not a decodable PNG"));
  EXPECT_THROW_MESSAGE(EncodeRgb8Png({1, 2, 3}, 2, 1), std::invalid_argument,
                       "EncodeRgb8Png: 3 bytes for 2 x 1 RGB pixels");
  EXPECT_THROW(EncodeRgb8Png({}, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::base
