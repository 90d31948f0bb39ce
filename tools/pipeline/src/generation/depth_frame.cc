#include "agpush/pipeline/generation/depth_frame.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/base/png.h"
#include "agpush/sim/back_projection.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

void Positive(double v, const std::string& what, const char* field) {
  if (!(v > 0) || !std::isfinite(v)) {
    throw std::invalid_argument(what + ": " + field + " must be > 0, got " + base::FormatG9(v));
  }
}

// The `data` list of a ROS matrix entry, of exactly n numbers.
std::vector<double> RosData(const YAML::Node& root, const char* key, std::size_t n, const std::string& path) {
  const YAML::Node m = root[key];
  if (!m || !m["data"] || !m["data"].IsSequence()) {
    throw std::invalid_argument(path + ": " + key + ": missing (a {rows, cols, data} matrix)");
  }
  std::vector<double> v;
  for (const auto& x : m["data"]) v.push_back(x.as<double>());
  if (v.size() != n) {
    throw std::invalid_argument(path + ": " + key + ": data holds " + std::to_string(v.size()) + " numbers, expected " +
                                std::to_string(n));
  }
  return v;
}

DepthCamera FromMatrices(const std::vector<double>& K, const std::vector<double>& D, int width, int height,
                         const std::string& path) {
  DepthCamera c;
  c.width = width;
  c.height = height;
  c.fx = K[0];
  c.fy = K[4];
  c.cx = K[2];
  c.cy = K[5];
  if (D.size() != 5 && !D.empty()) {
    throw std::invalid_argument(path + ": distortion_coefficients: " + std::to_string(D.size()) +
                                " coefficients; agpush takes OpenCV's five (k1 k2 p1 p2 k3)");
  }
  for (std::size_t i = 0; i < D.size(); ++i) c.distortion[i] = D[i];
  c.Validate(path);
  if (width <= 0 || height <= 0) throw std::invalid_argument(path + ": image_width and image_height must be > 0");
  return c;
}

DepthCamera ReadOpenCvFile(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(path + ": not an OpenCV calibration file (" + e.msg + ")");
  }
  cv::Mat K, D;
  fs["camera_matrix"] >> K;
  fs["distortion_coefficients"] >> D;
  if (K.empty() || K.total() != 9) throw std::invalid_argument(path + ": camera_matrix: missing or not 3x3");
  int width = 0, height = 0;
  fs["image_width"] >> width;
  fs["image_height"] >> height;
  K.convertTo(K, CV_64F);
  D.convertTo(D, CV_64F);
  return FromMatrices(std::vector<double>(K.begin<double>(), K.end<double>()),
                      D.empty() ? std::vector<double>{} : std::vector<double>(D.begin<double>(), D.end<double>()), width,
                      height, path);
}

}  // namespace

void DepthCamera::Validate(const std::string& what) const {
  Positive(fx, what, "fx");
  Positive(fy, what, "fy");
  for (const double v : {cx, cy}) {
    if (!std::isfinite(v)) throw std::invalid_argument(what + ": cx and cy must be finite");
  }
  for (const double k : distortion) {
    if (!std::isfinite(k)) throw std::invalid_argument(what + ": the distortion coefficients must be finite");
  }
}

bool DepthCamera::distorted() const {
  for (const double k : distortion)
    if (k != 0) return true;
  return false;
}

DepthCamera ReadCameraFile(const std::string& path) {
  const std::string text = base::ReadTextFile(path, "camera file");
  if (text.rfind("%YAML:1.0", 0) == 0 || text.find("!!opencv-matrix") != std::string::npos) return ReadOpenCvFile(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": not a camera_info YAML (" + e.what() + ")");
  }
  if (!root.IsMap() || !root["camera_matrix"]) {
    throw std::invalid_argument(path + ": not a ROS camera_info YAML or an OpenCV calibration file (no camera_matrix)");
  }
  if (root["distortion_model"] && root["distortion_model"].as<std::string>() != "plumb_bob") {
    throw std::invalid_argument(path + ": distortion_model " + root["distortion_model"].as<std::string>() +
                                " is not supported (plumb_bob: OpenCV's k1 k2 p1 p2 k3)");
  }
  try {
    const std::vector<double> K = RosData(root, "camera_matrix", 9, path);
    const std::vector<double> D =
        root["distortion_coefficients"] ? RosData(root, "distortion_coefficients", 5, path) : std::vector<double>{};
    if (!root["image_width"] || !root["image_height"]) throw std::invalid_argument(path + ": image_width and image_height are required");
    return FromMatrices(K, D, root["image_width"].as<int>(), root["image_height"].as<int>(), path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": a field is not a number (" + e.what() + ")");
  }
}

namespace {

void CheckSize(int width, int height, const DepthCamera& camera, const std::string& what) {
  if ((camera.width && camera.width != width) || (camera.height && camera.height != height)) {
    throw std::invalid_argument(what + ": the image is " + std::to_string(width) + "x" + std::to_string(height) +
                                ", its intrinsics are for " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height));
  }
}

// Nearest-neighbour undistortion of a CV_16UC1 or CV_32FC1 image (no
// depths blended across edges), then z per pixel by `z_of`.
template <typename T, typename ZOf>
DepthFrame Frame(cv::Mat raw, const DepthCamera& camera, ZOf z_of) {
  cv::Mat pixels = raw;
  if (camera.distorted()) {
    const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
    cv::Mat map1, map2;
    cv::initUndistortRectifyMap(K, cv::Mat(camera.distortion, false), cv::noArray(), K, raw.size(), CV_32FC1, map1,
                                map2);
    cv::remap(raw, pixels, map1, map2, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  }
  sim::DepthImage depth;
  depth.width = raw.cols;
  depth.height = raw.rows;
  depth.z.resize(static_cast<std::size_t>(raw.cols) * static_cast<std::size_t>(raw.rows));
  for (int v = 0; v < raw.rows; ++v) {
    for (int u = 0; u < raw.cols; ++u) depth.z[static_cast<std::size_t>(v) * raw.cols + u] = z_of(pixels.at<T>(v, u));
  }
  sim::CameraIntrinsics intrinsics;
  intrinsics.width = raw.cols;
  intrinsics.height = raw.rows;
  intrinsics.fx = camera.fx;
  intrinsics.fy = camera.fy;
  intrinsics.cx = camera.cx;
  intrinsics.cy = camera.cy;
  DepthFrame frame;
  frame.cloud_C = sim::BackProject(depth, intrinsics, Eigen::Isometry3d::Identity());
  frame.pinhole = {raw.cols, raw.rows, camera.fx, camera.fy, camera.cx, camera.cy};
  return frame;
}

constexpr float kNoDepth = std::numeric_limits<float>::quiet_NaN();

}  // namespace

DepthFrame DepthFrameFromUnits(const std::vector<std::uint16_t>& units, int width, int height, double depth_scale,
                               const DepthCamera& camera, const std::string& what) {
  Positive(depth_scale, what, "depth_scale");
  camera.Validate(what);
  CheckSize(width, height, camera, what);
  cv::Mat raw(height, width, CV_16UC1, const_cast<std::uint16_t*>(units.data()));
  return Frame<std::uint16_t>(raw, camera, [&](std::uint16_t d) {
    return d == 0 ? kNoDepth : static_cast<float>(d * depth_scale);
  });
}

DepthFrame DepthFrameFromMetres(const std::vector<float>& metres, int width, int height, const DepthCamera& camera,
                                const std::string& what) {
  camera.Validate(what);
  CheckSize(width, height, camera, what);
  cv::Mat raw(height, width, CV_32FC1, const_cast<float*>(metres.data()));
  return Frame<float>(raw, camera, [](float z) { return std::isfinite(z) && z > 0 ? z : kNoDepth; });
}

DepthFrame LoadDepthFrame(const std::string& png, double depth_scale, const DepthCamera& camera) {
  Positive(depth_scale, png, "depth_scale");
  camera.Validate(png);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(png, ec)) throw std::runtime_error(png + ": no such depth image");
  const base::PngImage image = base::DecodePng(base::ReadTextFile(png, "depth image"), png);
  if (image.bit_depth != 16 || image.channels != 1) {
    throw std::invalid_argument(png + ": a depth image must be 16-bit single-channel, got " +
                                std::to_string(image.bit_depth) + "-bit with " + std::to_string(image.channels) +
                                " channel(s)");
  }
  return DepthFrameFromUnits(image.samples, image.width, image.height, depth_scale, camera, png);
}

}  // namespace agpush::pipeline
