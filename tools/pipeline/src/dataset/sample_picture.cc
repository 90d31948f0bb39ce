#include "agpush/pipeline/dataset/sample_picture.h"
#include "agpush/base/check.h"
#include "agpush/base/option_error.h"

#include "agpush/base/files.h"
#include "agpush/figures/drawing.h"
#include "agpush/learning/plots.h"
#include "agpush/pipeline/dataset/poses_csv.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;
using namespace figures;  // NOLINT: the shared drawing primitives

namespace {

constexpr double kArrowLength = 0.08;     // [m]: about a fingertip's approach, clear of the object
constexpr double kGridStep = 0.05;        // [m]
constexpr double kTrajectoryReach = 0.15; // [m]: farther fingertip points do not widen the view
const cv::Scalar kPanelGrey(70, 70, 70);
const cv::Scalar kMissingText(200, 200, 200);
const cv::Scalar kInvalidText(40, 40, 200);  // BGR: red

bool Finite(double v) { return std::isfinite(v); }

bool HasContact(const SampleRow& r) {
  return Finite(r.contact_true_x) && Finite(r.contact_true_y) && Finite(r.contact_true_z);
}

bool HasPush(const SampleRow& r) { return Finite(r.push_dx) && Finite(r.push_dy) && std::hypot(r.push_dx, r.push_dy) > 1e-9; }

SampleContent ReadContent(const Dataset& d, const std::map<std::int64_t, DatasetMeta::Pinhole>& cameras,
                          const SampleRow& row, bool with_depth) {
  SampleContent c;
  c.row = row;
  const std::int64_t i = row.index;
  const SampleSource& source = *d.source;
  if (source.Has(i, SampleFile::kCloud)) {
    c.cloud = source.Cloud(i);
  } else {
    c.missing.push_back("cloud");
  }
  if (source.Has(i, SampleFile::kTrajectory)) c.trajectory = source.Trajectory(i);
  if (c.trajectory.empty()) c.missing.push_back("fingertip trajectory");
  if (source.Has(i, SampleFile::kPoses)) c.poses = source.Poses(i);
  if (c.poses.empty()) c.missing.push_back("object poses");
  if (!HasContact(row)) c.missing.push_back("contact point");
  if (const auto cam = cameras.find(i); cam != cameras.end()) c.camera = cam->second;
  if (with_depth) {
    if (source.Has(i, SampleFile::kDepth)) {
      c.depth = source.Depth(i);
    } else {
      c.missing.push_back("depth image");
    }
    if (!c.camera) c.missing.push_back("camera intrinsics");
  }
  return c;
}

// The rigid motion of the object from its first recorded pose to its last, in W.
Eigen::Isometry3d FinalMotion(const std::vector<sim::PoseSample>& poses) {
  auto pose = [](const sim::PoseSample& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = p.q_WO.normalized().toRotationMatrix();
    X.translation() = p.p_WO;
    return X;
  };
  return pose(poses.back()) * pose(poses.front()).inverse();
}

cv::Point ToCv(const Eigen::Vector2i& p) { return {p.x(), p.y()}; }

cv::Scalar HeightColour(double fraction) { return Bgr(HeightRgb(fraction)); }

// The pixel of table point (x, y) within the panel view.
cv::Point PanelPixel(const TopDownMapping& m, double x, double y) { return ToCv(m.Pixel(x, y)) - cv::Point(m.left, m.top); }

// Grid lines at multiples of kGridStep in W, so that distances can be read off.
void DrawTopDownGrid(cv::Mat& view, const TopDownMapping& m) {
  const double half = m.size / 2.0 * m.metres_per_pixel;
  for (double x = std::ceil((m.centre_x - half) / kGridStep) * kGridStep; x <= m.centre_x + half; x += kGridStep) {
    const int u = m.Pixel(x, 0).x() - m.left;
    cv::line(view, {u, 0}, {u, m.size - 1}, kGrid, 1);
  }
  for (double y = std::ceil((m.centre_y - half) / kGridStep) * kGridStep; y <= m.centre_y + half; y += kGridStep) {
    const int v = m.Pixel(0, y).y() - m.top;
    cv::line(view, {0, v}, {m.size - 1, v}, kGrid, 1);
  }
}

// The cloud moved to the object's final pose, then the cloud as seen,
// coloured by height, over it.
void DrawTopDownCloud(cv::Mat& view, const SampleContent& c, const TopDownMapping& m, int dot) {
  if (!c.cloud) return;
  if (c.poses.size() >= 2) {
    const Eigen::Isometry3d motion = FinalMotion(c.poses);
    for (const auto& p : c.cloud->points->points) {
      const Eigen::Vector3d q = motion * p.getVector3fMap().cast<double>();
      cv::circle(view, PanelPixel(m, q.x(), q.y()), dot - 1, Bgr(FinalPoseRgb()), cv::FILLED);
    }
  }
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : c.cloud->points->points) points.push_back(p.getVector3fMap().cast<double>());
  // Lowest first, so that the top of the object stays visible.
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.z() < b.z(); });
  const double lo = points.front().z(), hi = points.back().z();
  for (const auto& p : points) {
    cv::circle(view, PanelPixel(m, p.x(), p.y()), dot - 1, HeightColour(hi > lo ? (p.z() - lo) / (hi - lo) : 1.0), cv::FILLED);
  }
}

// The object's path, the fingertip's path, the push arrow and the contact.
void DrawTopDownPush(cv::Mat& view, const SampleContent& c, const TopDownMapping& m, bool small) {
  if (c.poses.size() >= 2) {
    std::vector<cv::Point> path;
    for (const auto& p : c.poses) path.push_back(PanelPixel(m, p.p_WO.x(), p.p_WO.y()));
    cv::polylines(view, path, false, Bgr(FinalPoseRgb()), small ? 1 : 2, cv::LINE_AA);
  }
  if (c.trajectory.size() >= 2) {
    std::vector<cv::Point> path;
    for (const auto& s : c.trajectory) path.push_back(PanelPixel(m, s.p_WF.x(), s.p_WF.y()));
    cv::polylines(view, path, false, Bgr(TrajectoryRgb()), 1, cv::LINE_AA);
  }
  const SampleRow& r = c.row;
  if (HasPush(r) && (HasContact(r) || !c.trajectory.empty())) {
    const Eigen::Vector2d d = Eigen::Vector2d(r.push_dx, r.push_dy).normalized();
    // The arrow ends at the contact; without one (real data) it starts where the fingertip did.
    const Eigen::Vector2d tip = HasContact(r) ? Eigen::Vector2d(r.contact_true_x, r.contact_true_y)
                                              : Eigen::Vector2d(c.trajectory.front().p_WF.head<2>()) + kArrowLength * d;
    const Eigen::Vector2d tail = tip - kArrowLength * d;
    cv::arrowedLine(view, PanelPixel(m, tail.x(), tail.y()), PanelPixel(m, tip.x(), tip.y()), Bgr(PushArrowRgb()),
                    small ? 1 : 2, cv::LINE_8, 0, 0.25);
  }
  if (HasContact(r)) {
    cv::circle(view, PanelPixel(m, r.contact_true_x, r.contact_true_y), small ? 3 : 5, Bgr(ContactRgb()), cv::FILLED);
  }
}

void DrawTopDown(cv::Mat& image, const SampleContent& c, const TopDownMapping& m, bool small) {
  const cv::Rect panel(m.left, m.top, m.size, m.size);
  image(panel).setTo(kWhite);
  cv::Mat view = image(panel);
  DrawTopDownGrid(view, m);
  DrawTopDownCloud(view, c, m, small ? 1 : 2);
  DrawTopDownPush(view, c, m, small);
  if (!small) {
    PutText(view, "top-down, x right, y up; grid 5 cm", 6, m.size - 12, 0.45, kAxis);
  }
  cv::rectangle(image, panel, kAxis, 1);
}

// Grey depth, near light; the cloud (magenta) projected into it.
void DrawDepth(cv::Mat& image, const SampleContent& c, int width, int height) {
  const cv::Rect panel(0, kTitleHeight, width, height);
  image(panel).setTo(kPanelGrey);
  cv::Mat view = image(panel);
  const int image_w = c.depth ? c.depth->width : (c.camera ? c.camera->width : 0);
  const int image_h = c.depth ? c.depth->height : (c.camera ? c.camera->height : 0);
  const double scale = image_h > 0 ? static_cast<double>(height) / image_h : 1.0;
  if (c.depth) {
    float lo = INFINITY, hi = -INFINITY;
    for (float z : c.depth->z) {
      if (std::isfinite(z)) lo = std::min(lo, z), hi = std::max(hi, z);
    }
    cv::Mat grey(c.depth->height, c.depth->width, CV_8UC3, kBlack);
    for (int v = 0; v < c.depth->height; ++v) {
      for (int u = 0; u < c.depth->width; ++u) {
        const float z = c.depth->at(u, v);
        if (!std::isfinite(z)) continue;
        const double f = hi > lo ? (z - lo) / (hi - lo) : 0.0;
        const auto g = static_cast<uchar>(std::lround(230 - 180 * f));
        grey.at<cv::Vec3b>(v, u) = {g, g, g};
      }
    }
    cv::resize(grey, view, view.size(), 0, 0, cv::INTER_NEAREST);
  }
  if (c.cloud && c.camera && image_w > 0) {
    const cv::Vec3b colour(OverlayRgb()[2], OverlayRgb()[1], OverlayRgb()[0]);
    for (const auto& p : c.cloud->points->points) {
      const auto uv = ProjectToImage(p.getVector3fMap().cast<double>(), c.cloud->X_WC, *c.camera);
      if (!uv) continue;
      // Pixel centres map to pixel centres: (u + 0.5) * scale - 0.5.
      const long pu = std::lround((uv->x() + 0.5) * scale - 0.5), pv = std::lround((uv->y() + 0.5) * scale - 0.5);
      if (pu >= 0 && pv >= 0 && pu < width && pv < height) view.at<cv::Vec3b>(pv, pu) = colour;
    }
  }
  std::string caption = c.depth ? "depth image, cloud in magenta" : "no depth image";
  if (!c.camera) caption += c.depth ? " (no camera: no overlay)" : "";
  else if (!c.depth) caption += ": the cloud through the recorded camera";
  PutText(view, caption, 6, height - 12, 0.45, c.depth ? cv::Scalar(255, 255, 255) : kMissingText);
  cv::rectangle(image, panel, kAxis, 1);
}

std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

Picture ToPicture(const cv::Mat& bgr) {
  Picture p;
  p.width = bgr.cols;
  p.height = bgr.rows;
  p.rgb.resize(static_cast<std::size_t>(p.width) * p.height * 3);
  for (int v = 0; v < p.height; ++v) {
    for (int u = 0; u < p.width; ++u) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(v, u);
      const std::size_t k = (static_cast<std::size_t>(v) * p.width + u) * 3;
      p.rgb[k] = c[2], p.rgb[k + 1] = c[1], p.rgb[k + 2] = c[0];
    }
  }
  return p;
}

void CheckPanel(const std::string& field, int size) {
  if (size < 64) throw std::invalid_argument(field + " must be >= 64, got " + std::to_string(size));
}

void CheckWidth(const std::string& field, double width) {
  if (!(width > 0) || !std::isfinite(width)) {
    throw std::invalid_argument(field + " must be > 0, got " + std::to_string(width));
  }
}

}  // namespace

void SamplePictureOptions::Validate() const {
  CheckPanel("SamplePictureOptions::panel_size", panel_size);
  CheckWidth("SamplePictureOptions::top_down_width_m", top_down_width_m);
}

void SheetOptions::Validate() const {
  if (per_label < 1 || per_label > kMaxPerLabel) {
    throw base::OptionError({"SheetOptions", "per_label"},
                            "must be in [1, " + std::to_string(kMaxPerLabel) + "], got " + std::to_string(per_label));
  }
  CheckPanel("SheetOptions::panel_size", panel_size);
  CheckWidth("SheetOptions::top_down_width_m", top_down_width_m);
}

std::vector<int> Picture::at(int u, int v) const {
  AGPUSH_DEMAND(u >= 0 && v >= 0 && u < width && v < height);
  const std::size_t k = (static_cast<std::size_t>(v) * width + u) * 3;
  return {rgb[k], rgb[k + 1], rgb[k + 2]};
}

Eigen::Vector2i TopDownMapping::Pixel(double x, double y) const {
  return {left + size / 2 + static_cast<int>(std::lround((x - centre_x) / metres_per_pixel)),
          top + size / 2 - static_cast<int>(std::lround((y - centre_y) / metres_per_pixel))};
}

std::vector<int> ContactRgb() { return {220, 20, 60}; }
std::vector<int> PushArrowRgb() { return {255, 140, 0}; }
std::vector<int> OverlayRgb() { return {255, 0, 255}; }
std::vector<int> FinalPoseRgb() { return {44, 160, 44}; }
std::vector<int> TrajectoryRgb() { return {110, 110, 110}; }

// The ColorBrewer "Blues" ramp of plots.h's heatmap, without its near-white end.
std::vector<int> HeightRgb(double fraction) { return learning::HeatmapRgb(0.3 + 0.7 * std::clamp(fraction, 0.0, 1.0)); }

SampleContent ReadSampleContent(const Dataset& dataset, const DatasetMeta& meta, std::int64_t id, bool with_depth) {
  const auto it = std::find_if(dataset.rows.begin(), dataset.rows.end(), [&](const SampleRow& r) { return r.index == id; });
  if (it == dataset.rows.end()) {
    std::string range = dataset.rows.empty() ? "it has no samples"
                                             : "its ids run from " + std::to_string(dataset.rows.front().index) +
                                                   " to " + std::to_string(dataset.rows.back().index);
    throw std::invalid_argument(dataset.layout.root.string() + ": no sample with id " + std::to_string(id) + " (" +
                                range + ")");
  }
  return ReadContent(dataset, ReadSampleCameras(dataset, meta), *it, with_depth);
}

std::optional<Eigen::Vector2d> ProjectToImage(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X_WC,
                                              const DatasetMeta::Pinhole& camera) {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  if (!(p_C.z() > 0)) return std::nullopt;
  return Eigen::Vector2d(camera.fx * p_C.x() / p_C.z() + camera.cx, camera.fy * p_C.y() / p_C.z() + camera.cy);
}

TopDownMapping TopDownMappingFor(const SampleContent& c, int left, int top, int size, double width_m) {
  TopDownMapping m;
  m.left = left, m.top = top, m.size = size;
  const SampleRow& r = c.row;
  if (c.cloud) {
    double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
    for (const auto& p : c.cloud->points->points) {
      x_lo = std::min<double>(x_lo, p.x), x_hi = std::max<double>(x_hi, p.x);
      y_lo = std::min<double>(y_lo, p.y), y_hi = std::max<double>(y_hi, p.y);
    }
    m.centre_x = (x_lo + x_hi) / 2, m.centre_y = (y_lo + y_hi) / 2;
  } else if (HasContact(r)) {
    m.centre_x = r.contact_true_x, m.centre_y = r.contact_true_y;
  } else if (Finite(r.start_x) && Finite(r.start_y)) {
    m.centre_x = r.start_x, m.centre_y = r.start_y;
  }
  double reach = 0;  // the largest |x - centre| or |y - centre| to show
  auto include = [&](double x, double y) {
    reach = std::max({reach, std::abs(x - m.centre_x), std::abs(y - m.centre_y)});
  };
  if (c.cloud) {
    for (const auto& p : c.cloud->points->points) include(p.x, p.y);
  }
  // A toppled object's cloud at its final pose lies beyond its path of centres.
  if (c.cloud && c.poses.size() >= 2) {
    const Eigen::Isometry3d motion = FinalMotion(c.poses);
    for (const auto& p : c.cloud->points->points) {
      const Eigen::Vector3d q = motion * p.getVector3fMap().cast<double>();
      include(q.x(), q.y());
    }
  }
  for (const auto& p : c.poses) include(p.p_WO.x(), p.p_WO.y());
  for (const auto& s : c.trajectory) {
    if (std::hypot(s.p_WF.x() - m.centre_x, s.p_WF.y() - m.centre_y) <= kTrajectoryReach) include(s.p_WF.x(), s.p_WF.y());
  }
  m.metres_per_pixel = std::max(width_m, 2.2 * reach) / size;
  return m;
}

int DepthPanelWidth(const SampleContent& c, const SamplePictureOptions& o) {
  const int w = c.depth ? c.depth->width : (c.camera ? c.camera->width : 0);
  const int h = c.depth ? c.depth->height : (c.camera ? c.camera->height : 0);
  if (w <= 0 || h <= 0) return o.panel_size * 4 / 3;
  return static_cast<int>(std::lround(static_cast<double>(w) * o.panel_size / h));
}

TopDownMapping SamplePictureTopDown(const SampleContent& c, const SamplePictureOptions& o) {
  return TopDownMappingFor(c, DepthPanelWidth(c, o), kTitleHeight, o.panel_size, o.top_down_width_m);
}

std::string SampleTitle(const SampleRow& r) {
  std::string t = SampleId(r.index) + "  " + r.object + (r.pose.empty() ? "" : " " + r.pose);
  if (r.push_category != sim::PushCategory::kNone) t += "  push " + sim::ToString(r.push_category);
  t += r.valid() ? "  label " + sim::ToString(r.label) : "  invalid: " + sim::ToString(r.reason);
  return t;
}

std::string SampleSubtitle(const SampleContent& c) {
  std::string line;
  if (!c.row.valid()) line = "invalid sample (" + sim::ToString(c.row.reason) + ")";
  if (!c.missing.empty()) line += (line.empty() ? "" : "; ") + std::string("not in the dataset: ") + Join(c.missing);
  return line;
}

Picture DrawSamplePicture(const SampleContent& c, const SamplePictureOptions& o) {
  o.Validate();
  const int depth_width = DepthPanelWidth(c, o);
  const TopDownMapping m = SamplePictureTopDown(c, o);
  cv::Mat image(kTitleHeight + o.panel_size, depth_width + o.panel_size, CV_8UC3, kWhite);
  const std::string title = SampleTitle(c.row);
  PutText(image, title, 10, 18, FitScale(title, 0.7, 2, image.cols - 20), kBlack, 2);
  const std::string second = SampleSubtitle(c);
  if (!second.empty()) {
    PutText(image, second, 10, 46, FitScale(second, 0.5, 1, image.cols - 20), c.row.valid() ? kAxis : kInvalidText);
  }
  DrawDepth(image, c, depth_width, o.panel_size);
  DrawTopDown(image, c, m, false);
  return ToPicture(image);
}

std::vector<std::vector<std::int64_t>> SheetIds(const Dataset& d, int per_label) {
  std::vector<std::vector<std::int64_t>> ids(d.classes.size());
  for (std::size_t k : d.valid) {
    const int c = d.ClassIndex(d.rows[k].label);
    if (c < 0) continue;
    auto& row = ids[static_cast<std::size_t>(c)];
    if (static_cast<int>(row.size()) < per_label) row.push_back(d.rows[k].index);
  }
  return ids;
}

std::vector<std::vector<SampleContent>> ReadSheetContent(const Dataset& d, const DatasetMeta& meta, int per_label) {
  const auto cameras = ReadSampleCameras(d, meta);
  std::vector<std::vector<SampleContent>> contents;
  for (const auto& ids : SheetIds(d, per_label)) {
    contents.emplace_back();
    for (std::int64_t id : ids) {
      const auto row = std::find_if(d.rows.begin(), d.rows.end(), [&](const SampleRow& r) { return r.index == id; });
      contents.back().push_back(ReadContent(d, cameras, *row, false));
    }
  }
  return contents;
}

std::string SheetCaption(const SampleRow& row) { return std::to_string(row.index) + " " + row.object + " " + row.pose; }

Picture DrawLabelSheet(const Dataset& d, const DatasetMeta& meta, const SheetOptions& o) {
  o.Validate();
  constexpr int kLabelColumn = 150, kCaption = 22, kTitle = 44;
  const auto contents = ReadSheetContent(d, meta, o.per_label);
  const int rows = std::max<int>(1, static_cast<int>(contents.size()));
  const int cell_h = o.panel_size + kCaption;
  cv::Mat image(kTitle + rows * cell_h + 6, kLabelColumn + o.per_label * (o.panel_size + 6) + 6, CV_8UC3, kWhite);
  const std::string title = d.layout.root.filename().string() + ": the first " + std::to_string(o.per_label) +
                            " valid samples of each label (top-down, x right, y up)";
  PutText(image, title, 10, 20, FitScale(title, 0.6, 2, image.cols - 20), kBlack, 2);
  if (contents.empty()) PutText(image, "no valid samples", 10, kTitle + cell_h / 2, 0.6, kInvalidText);
  for (std::size_t i = 0; i < contents.size(); ++i) {
    const int top = kTitle + static_cast<int>(i) * cell_h;
    const std::string name = sim::ToString(d.classes[i]);
    PutText(image, name, 10, top + o.panel_size / 2, FitScale(name, 0.6, 1, kLabelColumn - 20), kBlack, 1);
    for (std::size_t j = 0; j < contents[i].size(); ++j) {
      const SampleContent& c = contents[i][j];
      const int left = kLabelColumn + static_cast<int>(j) * (o.panel_size + 6);
      DrawTopDown(image, c, TopDownMappingFor(c, left, top, o.panel_size, o.top_down_width_m), true);
      const std::string caption = SheetCaption(c.row);
      PutText(image, caption, left + 2, top + o.panel_size + kCaption / 2, FitScale(caption, 0.4, 1, o.panel_size - 4),
              kAxis);
    }
  }
  return ToPicture(image);
}

void WritePicturePng(const std::string& path, const Picture& p) {
  CheckPngPath(path);
  cv::Mat bgr(p.height, p.width, CV_8UC3);
  for (int v = 0; v < p.height; ++v) {
    for (int u = 0; u < p.width; ++u) {
      const std::size_t k = (static_cast<std::size_t>(v) * p.width + u) * 3;
      bgr.at<cv::Vec3b>(v, u) = {p.rgb[k + 2], p.rgb[k + 1], p.rgb[k]};
    }
  }
  WritePng(path, bgr);
}

}  // namespace agpush::pipeline
