#include "agpush/figures/drawing.h"

#include "agpush/base/files.h"
#include "agpush/base/png.h"

#include <opencv2/imgproc.hpp>

#include <cstring>
#include <stdexcept>

namespace agpush::figures {

cv::Scalar Bgr(const std::vector<int>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

void CheckPngPath(const std::string& path) {
  if (path.size() < 5 || path.compare(path.size() - 4, 4, ".png") != 0) {
    throw std::invalid_argument(path + ": a figure path must end in .png");
  }
}

void WritePng(const std::string& path, const cv::Mat& image) {
  if (image.type() != CV_8UC3) throw std::invalid_argument(path + ": a figure must be an 8-bit BGR image");
  cv::Mat rgb;
  cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  std::vector<std::uint8_t> bytes(rgb.total() * 3);
  for (int y = 0; y < rgb.rows; ++y) std::memcpy(bytes.data() + 3 * y * rgb.cols, rgb.ptr(y), 3 * rgb.cols);
  base::WriteFileAtomically(path, base::EncodeRgb8Png(bytes, rgb.cols, rgb.rows));
}

cv::Size TextSize(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline);
}

double FitScale(const std::string& text, double scale, int thickness, int max_width) {
  while (scale > 0.3 && TextSize(text, scale, thickness).width > max_width) scale *= 0.9;
  return scale;
}

void PutText(cv::Mat& image, const std::string& text, int x, int y, double scale, const cv::Scalar& colour,
             int thickness, Align align) {
  const cv::Size size = TextSize(text, scale, thickness);
  int left = x;
  if (align == Align::kCenter) left = x - size.width / 2;
  if (align == Align::kRight) left = x - size.width;
  cv::putText(image, text, cv::Point(left, y + size.height / 2), kFont, scale, colour, thickness, cv::LINE_AA);
}

}  // namespace agpush::figures
