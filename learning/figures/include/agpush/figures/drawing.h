#pragma once
/// @file
/// The OpenCV drawing primitives behind learning/plots.h, shared with the
/// other PNG figures (pipeline's plans and sample pictures), so that every
/// agpush figure has the same font, text placement and atomic PNG writing.
/// It exposes OpenCV types, so it is a target of its own (agpush::figures,
/// linking OpenCV publicly) that learning and pipeline link privately:
/// learning's public headers stay free of OpenCV.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <string>
#include <vector>

namespace agpush::figures {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
inline const cv::Scalar kBlack(0, 0, 0);
inline const cv::Scalar kWhite(255, 255, 255);
inline const cv::Scalar kGrid(225, 225, 225);
inline const cv::Scalar kAxis(60, 60, 60);

/// OpenCV's BGR scalar of an (R, G, B) triple.
cv::Scalar Bgr(const std::vector<int>& rgb);

/// Throws std::invalid_argument unless `path` ends in ".png".
void CheckPngPath(const std::string& path);

/// Encodes `image` (8-bit BGR) as PNG and writes it with
/// base::WriteFileAtomically; std::runtime_error names the path.
void WritePng(const std::string& path, const cv::Mat& image);

cv::Size TextSize(const std::string& text, double scale, int thickness);

/// Shrinks `scale` until `text` fits in `max_width` pixels (not below 0.3).
double FitScale(const std::string& text, double scale, int thickness, int max_width);

enum class Align { kLeft, kCenter, kRight };

/// Draws text with its vertical middle at `y`; `x` is its left end, middle
/// or right end as `align` says.
void PutText(cv::Mat& image, const std::string& text, int x, int y, double scale, const cv::Scalar& colour,
             int thickness = 1, Align align = Align::kLeft);

}  // namespace agpush::figures
