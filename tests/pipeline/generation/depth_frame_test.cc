#include "agpush/pipeline/generation/depth_frame.h"

#include "agpush/base/files.h"
#include "agpush/base/png.h"
#include "agpush/sim/depth_image.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agpush::pipeline {
namespace {

using testing::HasSubstr;

DepthCamera Pinhole(int w, int h) {
  DepthCamera c;
  c.fx = c.fy = 500;
  c.cx = (w - 1) / 2.0;
  c.cy = (h - 1) / 2.0;
  return c;
}

TEST(LoadDepthFrame, BackProjectsEachPixelWithTheScaleAndThePinhole) {
  const std::string dir = test::MakeScratchDir();
  const int w = 8, h = 6;
  std::vector<std::uint16_t> units(w * h, 0);
  units[2 * w + 5] = 4000;  // (u, v) = (5, 2) at 4000 units
  units[0] = 1;
  sim::WriteDepthPngMillimetres(dir + "/d.png", units.data(), w, h);
  // TUM's 5000 units per metre.
  const DepthFrame f = LoadDepthFrame(dir + "/d.png", 0.0002, Pinhole(w, h));
  ASSERT_EQ(f.cloud_C.width, 8u);
  ASSERT_EQ(f.cloud_C.height, 6u);
  const auto& p = f.cloud_C.at(5, 2);
  EXPECT_FLOAT_EQ(p.z, 0.8f);
  EXPECT_FLOAT_EQ(p.x, static_cast<float>((5 - 3.5) * 0.8 / 500));
  EXPECT_FLOAT_EQ(p.y, static_cast<float>((2 - 2.5) * 0.8 / 500));
  EXPECT_TRUE(std::isnan(f.cloud_C.at(1, 1).z));  // 0 = no depth
  EXPECT_FLOAT_EQ(f.cloud_C.at(0, 0).z, 0.0002f);
  EXPECT_EQ(f.pinhole.width, 8);
  EXPECT_EQ(f.pinhole.fx, 500);
}

// Nearest-neighbour undistortion: pixel (u, v) of the result is the raw
// pixel nearest where the plumb_bob model sends it, computed here by hand.
TEST(LoadDepthFrame, UndistortsByNearestNeighbourWithOpenCvsModel) {
  const std::string dir = test::MakeScratchDir();
  const int w = 64, h = 48;
  std::vector<std::uint16_t> units(w * h);
  for (int i = 0; i < w * h; ++i) units[i] = static_cast<std::uint16_t>(1000 + i);  // every pixel its own value
  sim::WriteDepthPngMillimetres(dir + "/d.png", units.data(), w, h);
  DepthCamera c = Pinhole(w, h);
  c.fx = c.fy = 60;
  c.distortion = {0.1, -0.05, 0.002, -0.001, 0.01};
  const DepthFrame f = LoadDepthFrame(dir + "/d.png", 0.001, c);
  int checked = 0;
  for (const auto& [u, v] : std::vector<std::pair<int, int>>{{3, 4}, {60, 40}, {32, 24}, {10, 40}}) {
    const double x = (u - c.cx) / c.fx, y = (v - c.cy) / c.fy, r2 = x * x + y * y;
    const auto& k = c.distortion;
    const double radial = 1 + k[0] * r2 + k[1] * r2 * r2 + k[4] * r2 * r2 * r2;
    const double xd = x * radial + 2 * k[2] * x * y + k[3] * (r2 + 2 * x * x);
    const double yd = y * radial + k[2] * (r2 + 2 * y * y) + 2 * k[3] * x * y;
    const double us = c.fx * xd + c.cx, vs = c.fy * yd + c.cy;
    const int ur = static_cast<int>(std::lround(us)), vr = static_cast<int>(std::lround(vs));
    if (std::abs(us - std::floor(us) - 0.5) < 0.01 || std::abs(vs - std::floor(vs) - 0.5) < 0.01) continue;  // a tie
    ASSERT_TRUE(ur >= 0 && ur < w && vr >= 0 && vr < h);
    EXPECT_FLOAT_EQ(f.cloud_C.at(u, v).z, static_cast<float>(units[vr * w + ur] * 0.001)) << u << "," << v;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(LoadDepthFrame, RefusesWhatIsNotA16BitImageOfTheCamerasSize) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/rgb.png", base::EncodeRgb8Png(std::vector<std::uint8_t>(8 * 6 * 3, 7), 8, 6));
  EXPECT_THROW_MESSAGE(LoadDepthFrame(dir + "/rgb.png", 0.001, Pinhole(8, 6)), std::invalid_argument,
                       dir + "/rgb.png: a depth image must be 16-bit single-channel, got 8-bit with 3 channel(s)");
  std::vector<std::uint16_t> units(8 * 6, 500);
  sim::WriteDepthPngMillimetres(dir + "/d.png", units.data(), 8, 6);
  DepthCamera c = Pinhole(8, 6);
  c.width = 640;
  c.height = 480;
  EXPECT_THROW_MESSAGE(LoadDepthFrame(dir + "/d.png", 0.001, c), std::invalid_argument,
                       dir + "/d.png: the image is 8x6, its intrinsics are for 640x480");
  c = Pinhole(8, 6);
  c.fy = -2;
  EXPECT_THROW_MESSAGE(LoadDepthFrame(dir + "/d.png", 0.001, c), std::invalid_argument, dir + "/d.png: fy must be > 0, got -2");
  EXPECT_THROW_MESSAGE(LoadDepthFrame(dir + "/d.png", 0, Pinhole(8, 6)), std::invalid_argument,
                       dir + "/d.png: depth_scale must be > 0, got 0");
  EXPECT_THROW_MESSAGE(LoadDepthFrame(dir + "/none.png", 0.001, Pinhole(8, 6)), std::runtime_error,
                       dir + "/none.png: no such depth image");
}

TEST(ReadCameraFile, RosCameraInfoAndOpenCvCalibrationGiveTheSameCamera) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/ros.yaml",
                            "image_width: 640\nimage_height: 480\ncamera_name: depth\n"
                            "camera_matrix: {rows: 3, cols: 3, data: [570.3, 0, 319.5, 0, 571.1, 239.5, 0, 0, 1]}\n"
                            "distortion_model: plumb_bob\n"
                            "distortion_coefficients: {rows: 1, cols: 5, data: [0.1, -0.2, 0.001, 0.002, 0.03]}\n");
  base::WriteFileAtomically(dir + "/cv.yaml",
                            "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                            "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                            "   data: [ 570.3, 0., 319.5, 0., 571.1, 239.5, 0., 0., 1. ]\n"
                            "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
                            "   data: [ 0.1, -0.2, 0.001, 0.002, 0.03 ]\n");
  for (const char* f : {"/ros.yaml", "/cv.yaml"}) {
    const DepthCamera c = ReadCameraFile(dir + f);
    EXPECT_EQ(c.width, 640) << f;
    EXPECT_EQ(c.height, 480) << f;
    EXPECT_EQ(c.fx, 570.3) << f;
    EXPECT_EQ(c.fy, 571.1) << f;
    EXPECT_EQ(c.cx, 319.5) << f;
    EXPECT_EQ(c.cy, 239.5) << f;
    EXPECT_EQ(c.distortion, (std::array<double, 5>{0.1, -0.2, 0.001, 0.002, 0.03})) << f;
  }
  base::WriteFileAtomically(dir + "/fisheye.yaml",
                            "image_width: 640\nimage_height: 480\ndistortion_model: equidistant\n"
                            "camera_matrix: {rows: 3, cols: 3, data: [570.3, 0, 319.5, 0, 571.1, 239.5, 0, 0, 1]}\n");
  EXPECT_THROW_MESSAGE(ReadCameraFile(dir + "/fisheye.yaml"), std::invalid_argument,
                       HasSubstr("distortion_model equidistant is not supported"));
  base::WriteFileAtomically(dir + "/zero.yaml",
                            "image_width: 640\nimage_height: 480\n"
                            "camera_matrix: {rows: 3, cols: 3, data: [0, 0, 319.5, 0, 571.1, 239.5, 0, 0, 1]}\n");
  EXPECT_THROW_MESSAGE(ReadCameraFile(dir + "/zero.yaml"), std::invalid_argument, dir + "/zero.yaml: fx must be > 0, got 0");
  base::WriteFileAtomically(dir + "/short.yaml", "image_width: 640\ncamera_matrix: {data: [1, 2, 3]}\n");
  EXPECT_THROW_MESSAGE(ReadCameraFile(dir + "/short.yaml"), std::invalid_argument,
                       dir + "/short.yaml: camera_matrix: data holds 3 numbers, expected 9");
}

}  // namespace
}  // namespace agpush::pipeline
