#include "agpush/sim/depth_image.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "libpng_reader.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <thread>

namespace agpush::sim {
namespace {

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A 64×48 image of whole millimetres (as a Kinect delivers) with invalid pixels.
DepthImage MillimetreImage() {
  DepthImage image = MakeInvalidDepthImage(64, 48);
  std::mt19937_64 rng(7);
  for (std::size_t i = 0; i < image.z.size(); ++i) {
    const std::uint64_t r = rng();
    if (r % 5 == 0) continue;  // stays NaN
    image.z[i] = static_cast<float>((500 + r % 3500) / 1000.0);
  }
  return image;
}

TEST(DepthImage, AtIsRowMajorWithRowZeroFirst) {
  DepthImage image = MakeInvalidDepthImage(3, 2);
  for (std::size_t i = 0; i < 6; ++i) image.z[i] = static_cast<float>(i);
  EXPECT_EQ(image.at(0, 0), 0.f);
  EXPECT_EQ(image.at(2, 0), 2.f);
  EXPECT_EQ(image.at(0, 1), 3.f);
  EXPECT_EQ(image.at(2, 1), 5.f);
  EXPECT_TRUE(std::isnan(MakeInvalidDepthImage(2, 2).at(1, 1)));
}

TEST(DepthPng, StoresMillimetresWithZeroForInvalid) {
  DepthImage image = MakeInvalidDepthImage(4, 2);
  image.z = {1.0f, 1.2344f, 1.2346f, NAN, 0.5f, 4.0f, 65.535f, NAN};
  const std::string path = test::MakeScratchDir() + "/d.png";
  WriteDepthPng(path, image);
  const cv::Mat mm = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mm.type(), CV_16UC1);
  ASSERT_EQ(mm.cols, 4);
  ASSERT_EQ(mm.rows, 2);
  const std::uint16_t expected[8] = {1000, 1234, 1235, 0, 500, 4000, 65535, 0};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(mm.at<std::uint16_t>(i / 4, i % 4), expected[i]) << i;
}

TEST(DepthPng, MillimetrePixelsWriteTheSameFile) {
  DepthImage image = MakeInvalidDepthImage(4, 2);
  image.z = {1.0f, 1.2344f, 1.2346f, NAN, 0.5f, 4.0f, 65.535f, NAN};
  const std::vector<std::uint16_t> mm = DepthMillimetres(image, "frame");
  EXPECT_EQ(mm, (std::vector<std::uint16_t>{1000, 1234, 1235, 0, 500, 4000, 65535, 0}));
  const std::string dir = test::MakeScratchDir();
  WriteDepthPng(dir + "/a.png", image, {3});
  WriteDepthPngMillimetres(dir + "/b.png", mm.data(), 4, 2, {3});
  EXPECT_EQ(ReadBytes(dir + "/a.png"), ReadBytes(dir + "/b.png"));
  image.z[1] = 70.0f;
  try {
    DepthMillimetres(image, "frame");
    ADD_FAILURE() << "70 m was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "frame: depth 70.000000 m at pixel (1, 0) is not representable in a 16-bit millimetre PNG (1..65535 mm)");
  }
}

TEST(DepthPng, RoundTripIsBitExactInMillimetres) {
  const DepthImage image = MillimetreImage();
  const std::string dir = test::MakeScratchDir();
  WriteDepthPng(dir + "/a.png", image);
  const DepthImage back = ReadDepthPng(dir + "/a.png");
  ASSERT_EQ(back.width, image.width);
  ASSERT_EQ(back.height, image.height);
  ASSERT_EQ(back.z.size(), image.z.size());
  // Same bits: whole-millimetre floats come back identical, NaN stays NaN.
  for (std::size_t i = 0; i < image.z.size(); ++i) {
    if (std::isnan(image.z[i])) {
      EXPECT_TRUE(std::isnan(back.z[i])) << i;
    } else {
      EXPECT_EQ(std::memcmp(&image.z[i], &back.z[i], sizeof(float)), 0) << i << ": " << image.z[i] << " vs " << back.z[i];
    }
  }
  // Writing what was read gives the same file byte for byte.
  WriteDepthPng(dir + "/b.png", back);
  EXPECT_EQ(ReadBytes(dir + "/a.png"), ReadBytes(dir + "/b.png"));
}

TEST(DepthPng, InMemoryBytesAreTheFilesBytes) {
  const std::string dir = test::MakeScratchDir();
  const DepthImage image = MillimetreImage();
  WriteDepthPng(dir + "/d.png", image, DepthPngOptions{3});
  const std::string bytes = EncodeDepthPng(image, DepthPngOptions{3}, "d");
  EXPECT_EQ(bytes, ReadBytes(dir + "/d.png"));
  const DepthImage back = DecodeDepthPng(bytes, "p.tar:00000001.depth.png");
  ASSERT_EQ(back.z.size(), image.z.size());
  for (std::size_t i = 0; i < image.z.size(); ++i) {
    if (std::isnan(image.z[i])) EXPECT_TRUE(std::isnan(back.z[i])) << i;
    else EXPECT_EQ(back.z[i], image.z[i]) << i;
  }
  EXPECT_THROW(DecodeDepthPng(bytes.substr(0, 60), "p.tar:00000001.depth.png"), std::runtime_error);
}

TEST(DepthPng, CompressionLevelChangesSizeNotContent) {
  const DepthImage image = MillimetreImage();
  const std::string dir = test::MakeScratchDir();
  DepthPngOptions fast, small;
  fast.compression = 0;
  small.compression = 9;
  WriteDepthPng(dir + "/fast.png", image, fast);
  WriteDepthPng(dir + "/small.png", image, small);
  EXPECT_GT(ReadBytes(dir + "/fast.png").size(), ReadBytes(dir + "/small.png").size());
  const DepthImage a = ReadDepthPng(dir + "/fast.png"), b = ReadDepthPng(dir + "/small.png");
  ASSERT_EQ(a.z.size(), b.z.size());
  for (std::size_t i = 0; i < a.z.size(); ++i) {
    EXPECT_TRUE(a.z[i] == b.z[i] || (std::isnan(a.z[i]) && std::isnan(b.z[i]))) << i;
  }
}

TEST(DepthPng, BadInputNamesTheFile) {
  const std::string dir = test::MakeScratchDir();
  try {
    ReadDepthPng(dir + "/missing.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/missing.png: no such depth PNG file");
  }
  base::WriteFileAtomically(dir + "/text.png", "not a png\n");
  try {
    ReadDepthPng(dir + "/text.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/text.png: not a decodable PNG (libpng: Not a PNG file)");
  }
  cv::imwrite(dir + "/gray8.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(7)));
  try {
    ReadDepthPng(dir + "/gray8.png");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              dir + "/gray8.png: a depth PNG must be 16-bit single-channel (millimetres), got 8-bit with 1 channel(s)");
  }
  DepthImage image = MakeInvalidDepthImage(2, 1);
  image.z[1] = -0.25f;
  try {
    WriteDepthPng(dir + "/neg.png", image);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/neg.png: depth -0.250000 m at pixel (1, 0) is not representable in a 16-bit "
                                           "millimetre PNG (1..65535 mm)");
  }
  EXPECT_FALSE(std::ifstream(dir + "/neg.png").good());  // nothing written
  DepthPngOptions bad;
  bad.compression = 10;
  EXPECT_THROW(WriteDepthPng(dir + "/x.png", MillimetreImage(), bad), std::invalid_argument);
  EXPECT_THROW(WriteDepthPng(dir + "/x.png", DepthImage{}), std::invalid_argument);
  EXPECT_THROW(WriteDepthPng("/nonexistent-dir/x.png", MillimetreImage()), std::runtime_error);
}

// The millimetres WriteDepthPng stores for `image` (round to nearest, NaN -> 0).
std::vector<std::uint16_t> ExpectedMillimetres(const DepthImage& image) {
  std::vector<std::uint16_t> mm;
  for (float z : image.z) mm.push_back(std::isnan(z) ? 0 : static_cast<std::uint16_t>(std::lround(z * 1000.0)));
  return mm;
}

TEST(DepthPng, EncoderNameNamesLibdeflateAndTheFilter) {
  EXPECT_EQ(DepthPngEncoderName(), "agpush-libdeflate-1.14/none");
}

// The file is a standard PNG: libpng itself, PIL and pngcheck read it, and
// every pixel comes back as written.
TEST(DepthPng, LibpngPilAndPngcheckReadTheFile) {
  const DepthImage image = MillimetreImage();
  const std::string path = test::MakeScratchDir() + "/d.png";
  WriteDepthPng(path, image);
  const std::vector<std::uint16_t> expected = ExpectedMillimetres(image);
  const test::LibpngImage decoded = test::DecodeWithLibpng(ReadBytes(path));
  ASSERT_TRUE(decoded.ok) << decoded.error;
  EXPECT_TRUE(decoded.warnings.empty());
  EXPECT_EQ(decoded.width, 64u);
  EXPECT_EQ(decoded.height, 48u);
  EXPECT_EQ(decoded.bit_depth, 16);
  EXPECT_EQ(decoded.color_type, PNG_COLOR_TYPE_GRAY);
  EXPECT_EQ(decoded.pixels, expected);
  const test::PilImage pil = test::ReadWithPil(path);
  ASSERT_EQ(pil.exit_code, 0) << pil.err;
  EXPECT_EQ(pil.pixels, std::vector<long>(expected.begin(), expected.end()));
  const test::CommandResult check = test::RunPngcheck(path);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("64 x 48 image, 16-bit grayscale, non-interlaced"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("No errors detected"), std::string::npos) << check.out;
}

TEST(DepthPng, EdgeImagesRoundTrip) {
  std::vector<DepthImage> images = {MakeInvalidDepthImage(640, 480), MakeInvalidDepthImage(1, 1)};
  DepthImage one = MakeInvalidDepthImage(1, 1);
  one.z[0] = 65.535f;  // the largest storable depth, 65535 mm
  images.push_back(one);
  one.z[0] = 0.001f;  // the smallest, 1 mm
  images.push_back(one);
  for (int width : {3, 5, 641}) {
    DepthImage odd = MakeInvalidDepthImage(width, 3);
    for (std::size_t i = 0; i < odd.z.size(); ++i) {
      if (i % 4 != 0) odd.z[i] = static_cast<float>((i % 7 == 0 ? 65535 : 500 + 13 * i % 3000) / 1000.0);
    }
    images.push_back(odd);
  }
  const std::string dir = test::MakeScratchDir();
  for (const DepthImage& image : images) {
    SCOPED_TRACE(std::to_string(image.width) + "x" + std::to_string(image.height));
    WriteDepthPng(dir + "/e.png", image);
    const test::LibpngImage decoded = test::DecodeWithLibpng(ReadBytes(dir + "/e.png"));
    ASSERT_TRUE(decoded.ok) << decoded.error;
    EXPECT_EQ(decoded.width, static_cast<png_uint_32>(image.width));
    EXPECT_EQ(decoded.pixels, ExpectedMillimetres(image));
    const cv::Mat mm = cv::imread(dir + "/e.png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(mm.type(), CV_16UC1);
    EXPECT_EQ(std::vector<std::uint16_t>(mm.ptr<std::uint16_t>(), mm.ptr<std::uint16_t>() + mm.total()),
              ExpectedMillimetres(image));
    const DepthImage back = ReadDepthPng(dir + "/e.png");
    ASSERT_EQ(back.z.size(), image.z.size());
    for (std::size_t i = 0; i < image.z.size(); ++i) {
      EXPECT_TRUE(std::isnan(image.z[i]) ? std::isnan(back.z[i]) : back.z[i] == image.z[i]) << i;
    }
  }
  EXPECT_EQ(ReadBytes(dir + "/e.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(DepthPng, UnrepresentableDepthsNameTheFileAndPixel) {
  const std::string dir = test::MakeScratchDir();
  const std::pair<float, std::string> cases[] = {
      {0.0004f, "0.000400"},  // 0.4 mm rounds to 0, which means invalid
      {65.536f, "65.536003"},  // 65536 mm, one past the largest
      {70.f, "70.000000"},
      {INFINITY, "inf"},
  };
  for (const auto& [z, printed] : cases) {
    DepthImage image = MakeInvalidDepthImage(3, 2);
    image.z[0] = 1.f;
    image.z[5] = z;
    try {
      WriteDepthPng(dir + "/bad.png", image);
      FAIL() << z;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), dir + "/bad.png: depth " + printed +
                                           " m at pixel (2, 1) is not representable in a 16-bit millimetre PNG "
                                           "(1..65535 mm)");
    }
    EXPECT_FALSE(std::ifstream(dir + "/bad.png").good());
  }
}

// Same image and level: the same file bytes, also from two threads writing
// at once.
TEST(DepthPng, SameBytesAcrossRepeatsAndThreads) {
  const DepthImage image = MillimetreImage();
  const std::string dir = test::MakeScratchDir();
  WriteDepthPng(dir + "/ref.png", image);
  const std::string reference = ReadBytes(dir + "/ref.png");
  std::thread a([&] {
    for (int i = 0; i < 5; ++i) WriteDepthPng(dir + "/a" + std::to_string(i) + ".png", image);
  });
  std::thread b([&] {
    for (int i = 0; i < 5; ++i) WriteDepthPng(dir + "/b" + std::to_string(i) + ".png", image);
  });
  a.join();
  b.join();
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(ReadBytes(dir + "/a" + std::to_string(i) + ".png"), reference) << i;
    EXPECT_EQ(ReadBytes(dir + "/b" + std::to_string(i) + ".png"), reference) << i;
  }
}

}  // namespace
}  // namespace agpush::sim
