#include "agpush/pipeline/generation/import_real.h"
#include "agpush/base/option_error.h"
#include "agpush/base/names.h"
#include "agpush/base/hash.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/features/object_cloud.h"
#include "agpush/pipeline/generation/bag_reader.h"
#include "agpush/pipeline/generation/depth_frame.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/features/pcd_file.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/pipeline/generation/seeds.h"
#include "agpush/pipeline/version.h"
#include "agpush/sim/catalogue.h"
#include "agpush/sim/depth_image.h"
#include "agpush/sim/segmentation.h"
#include "agpush/yaml/yaml_reader.h"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;
using yaml::YamlReader;

namespace {

// A frame given in the manifest: fit_table, camera, table, or a transform.
struct FrameSpec {
  enum Kind { kFitTable, kCamera, kTable, kGiven } kind = kFitTable;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
};

FrameSpec ReadCamera(const YamlReader& r, const YAML::Node& n, const std::string& context) {
  FrameSpec f;
  if (n.IsScalar()) {
    if (n.Scalar() != "fit_table") r.Fail(n, context + ": camera must be fit_table or {xyz, quaternion_wxyz}");
    return f;
  }
  r.CheckKeys(n, {"xyz", "quaternion_wxyz"}, context + ": camera");
  f.kind = FrameSpec::kGiven;
  f.X.translation() = r.Vector3(r.Required(n, "xyz", context + ": camera"), context, "camera xyz");
  const YAML::Node q = r.Required(n, "quaternion_wxyz", context + ": camera");
  if (!q.IsSequence() || q.size() != 4) r.Fail(q, context + ": camera: quaternion_wxyz must be 4 numbers");
  const Eigen::Quaterniond quat(r.Number(q[0], context, "w"), r.Number(q[1], context, "x"), r.Number(q[2], context, "y"),
                                r.Number(q[3], context, "z"));
  if (std::abs(quat.norm() - 1) > 1e-3) r.Fail(q, context + ": camera: quaternion_wxyz must have unit length");
  f.X.linear() = quat.normalized().toRotationMatrix();
  return f;
}

FrameSpec ReadTracker(const YamlReader& r, const YAML::Node& n) {
  FrameSpec f;
  if (n.IsScalar()) {
    if (n.Scalar() == "camera") f.kind = FrameSpec::kCamera;
    else if (n.Scalar() == "table") f.kind = FrameSpec::kTable;
    else r.Fail(n, "tracker must be camera, table or {xyz, rpy} (the tracker-to-table transform)");
    return f;
  }
  r.CheckKeys(n, {"xyz", "rpy"}, "tracker");
  f.kind = FrameSpec::kGiven;
  if (n["xyz"]) f.X.translation() = r.Vector3(n["xyz"], "tracker", "xyz");
  if (n["rpy"]) f.X.linear() = sim::QuaternionFromRpy(r.Vector3(n["rpy"], "tracker", "rpy")).toRotationMatrix();
  return f;
}

struct ManifestSample {
  std::string cloud, trajectory, object, pose;
  std::optional<std::pair<double, double>> window;  // a bag push's [start, end] stamps
  std::string depth;          // a 16-bit PNG instead of `cloud`
  double depth_scale = 0.001;
  DepthCamera intrinsics;
  sim::Label label = sim::Label::kUnknown;
  sim::PushCategory push_category = sim::PushCategory::kNone;
  bool segmented = false;
  FrameSpec camera;
};

pcl::PointCloud<pcl::PointXYZ> LoadCameraCloud(const std::string& path) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  features::ReadPcdFile(path, &blob, &origin, &orientation);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  if (cloud.empty()) throw std::runtime_error(path + ": the cloud is empty");
  return cloud;
}

pcl::PointCloud<pcl::PointXYZ> ToTable(const pcl::PointCloud<pcl::PointXYZ>& cloud_C, const Eigen::Isometry3d& X_WC) {
  pcl::PointCloud<pcl::PointXYZ> out = cloud_C;
  const Eigen::Isometry3f X = X_WC.cast<float>();
  for (auto& p : out) {
    if (!std::isfinite(p.x)) continue;
    p.getVector3fMap() = X * p.getVector3fMap();
  }
  out.sensor_origin_ = Eigen::Vector4f(X.translation().x(), X.translation().y(), X.translation().z(), 0);
  out.sensor_orientation_ = Eigen::Quaternionf(X.linear());
  return out;
}

// The depth image an organised camera-frame cloud stands for (z of each pixel).
std::optional<sim::DepthImage> DepthOf(const pcl::PointCloud<pcl::PointXYZ>& cloud_C) {
  if (cloud_C.height <= 1) return std::nullopt;
  sim::DepthImage d;
  d.width = static_cast<int>(cloud_C.width);
  d.height = static_cast<int>(cloud_C.height);
  d.z.resize(cloud_C.size());
  for (std::size_t i = 0; i < cloud_C.size(); ++i) {
    const float z = cloud_C[i].z;
    d.z[i] = std::isfinite(z) && z > 0 ? z : std::numeric_limits<float>::quiet_NaN();
  }
  return d;
}

// The pinhole an organised camera-frame cloud was taken with: least squares
// of u = fx·x/z + cx and v = fy·y/z + cy over its valid pixels.
std::optional<DatasetMeta::Pinhole> FitPinhole(const pcl::PointCloud<pcl::PointXYZ>& cloud_C) {
  if (cloud_C.height <= 1) return std::nullopt;
  Eigen::Matrix2d Au = Eigen::Matrix2d::Zero(), Av = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bu = Eigen::Vector2d::Zero(), bv = Eigen::Vector2d::Zero();
  std::size_t n = 0;
  for (int v = 0; v < static_cast<int>(cloud_C.height); ++v) {
    for (int u = 0; u < static_cast<int>(cloud_C.width); ++u) {
      const auto& p = cloud_C.at(u, v);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !(p.z > 0)) continue;
      const Eigen::Vector2d a(p.x / p.z, 1.0), b(p.y / p.z, 1.0);
      Au += a * a.transpose();
      bu += a * u;
      Av += b * b.transpose();
      bv += b * v;
      ++n;
    }
  }
  if (n < 100) return std::nullopt;
  const Eigen::Vector2d ku = Au.ldlt().solve(bu), kv = Av.ldlt().solve(bv);
  return DatasetMeta::Pinhole{static_cast<int>(cloud_C.width), static_cast<int>(cloud_C.height), ku[0], kv[0], ku[1], kv[1]};
}

void WriteCloud(const fs::path& path, const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  fs::create_directories(path.parent_path());
  features::WriteCloudPcdAtomically(path.string(), cloud);
}

struct Manifest {
  std::string text;  ///< the file, for dataset.yaml and its hash
  FrameSpec tracker;
  std::optional<BagSource> bag;
  std::vector<ManifestSample> samples;
};

sim::Label ReadLabel(const YamlReader& r, const YAML::Node& n, const std::string& c) {
  const std::string label = r.Scalar<std::string>(r.Required(n, "label", c), c, "label");
  const std::vector<std::string> classes = ClassNamesOf(sim::ClassLabels());
  if (std::find(classes.begin(), classes.end(), label) == classes.end()) {
    r.Fail(n["label"], c + ": label must be " + base::JoinAlternatives(classes) + ", got '" + label + "'");
  }
  return sim::LabelFromString(label);
}

sim::PushCategory ReadPushCategory(const YamlReader& r, const YAML::Node& n, const std::string& c) {
  const std::string category = r.Scalar<std::string>(n, c, "push_category");
  // `random` names how a simulated push was drawn, not where a recorded one aimed.
  sim::PushCategory parsed = sim::PushCategory::kNone;
  try {
    parsed = sim::PushCategoryFromString(category);
  } catch (const std::invalid_argument&) {
  }
  if (parsed == sim::PushCategory::kNone || parsed == sim::PushCategory::kRandom) {
    r.Fail(n, c + ": push_category must be " + base::JoinAlternatives(sim::PushCategoryNames()) + ", got '" + category +
                  "'");
  }
  return parsed;
}

// `bag: {file, cloud | depth + camera_info, depth_scale, fingertip |
// fingertip_frame, camera_frame}` (bag_reader.h).
BagSource ReadBag(const YamlReader& r, const YAML::Node& n, const fs::path& dir) {
  if (!n.IsMap()) r.Fail(n, "bag must be a mapping {file, cloud or depth and camera_info, fingertip or fingertip_frame}");
  r.CheckKeys(n, {"file", "cloud", "depth", "camera_info", "depth_scale", "fingertip", "fingertip_frame", "camera_frame"},
              "bag");
  if (!BagSupportBuilt()) {
    r.Fail(n, std::string("bag: this agpush was built without ROS bag support; install ") + BagSupportPackages() +
                  ", then reconfigure and rebuild");
  }
  BagSource b;
  b.file = (dir / r.Scalar<std::string>(r.Required(n, "file", "bag"), "bag", "file")).lexically_normal().string();
  auto topic = [&](const char* key) { return n[key] ? r.Scalar<std::string>(n[key], "bag", key) : std::string(); };
  b.cloud_topic = topic("cloud");
  b.depth_topic = topic("depth");
  b.camera_info_topic = topic("camera_info");
  b.fingertip_topic = topic("fingertip");
  b.fingertip_frame = topic("fingertip_frame");
  b.camera_frame = topic("camera_frame");
  if (b.cloud_topic.empty() == b.depth_topic.empty()) r.Fail(n, "bag: give either cloud (a PointCloud2 topic) or depth (an Image topic)");
  if (!b.depth_topic.empty() && b.camera_info_topic.empty()) r.Fail(n, "bag: a depth topic needs its camera_info topic");
  if (!b.cloud_topic.empty() && (n["camera_info"] || n["depth_scale"])) {
    r.Fail(n, "bag: camera_info and depth_scale belong to a depth topic, not a cloud");
  }
  if (b.fingertip_topic.empty() == b.fingertip_frame.empty()) {
    r.Fail(n, "bag: give either fingertip (a PointStamped or PoseStamped topic) or fingertip_frame (a TF child frame)");
  }
  if (n["depth_scale"]) {
    b.depth_scale = r.Scalar<double>(n["depth_scale"], "bag", "depth_scale");
    if (!(b.depth_scale > 0)) r.Fail(n["depth_scale"], "bag: depth_scale must be > 0 (metres per unit), got " + base::FormatG9(b.depth_scale));
  }
  return b;
}

// `intrinsics: {fx, fy, cx, cy, distortion: [k1, k2, p1, p2, k3]}` or a
// camera_info / OpenCV calibration file (depth_frame.h).
DepthCamera ReadIntrinsics(const YamlReader& r, const YAML::Node& n, const std::string& c, const fs::path& dir) {
  const std::string what = c + ": intrinsics";
  if (n.IsScalar()) {
    const std::string path = (dir / n.Scalar()).lexically_normal().string();
    try {
      return ReadCameraFile(path);
    } catch (const std::invalid_argument& e) {
      r.Fail(n, what + ": " + e.what());
    }
  }
  if (!n.IsMap()) r.Fail(n, what + " must be {fx, fy, cx, cy[, distortion]} or a camera_info / OpenCV YAML file");
  r.CheckKeys(n, {"fx", "fy", "cx", "cy", "distortion"}, "intrinsics");
  DepthCamera k;
  k.fx = r.Scalar<double>(r.Required(n, "fx", what), what, "fx");
  k.fy = r.Scalar<double>(r.Required(n, "fy", what), what, "fy");
  k.cx = r.Scalar<double>(r.Required(n, "cx", what), what, "cx");
  k.cy = r.Scalar<double>(r.Required(n, "cy", what), what, "cy");
  if (const YAML::Node d = n["distortion"]) {
    if (!d.IsSequence() || d.size() != 5) r.Fail(d, what + ": distortion must be OpenCV's five coefficients [k1, k2, p1, p2, k3]");
    for (std::size_t i = 0; i < 5; ++i) k.distortion[i] = r.Scalar<double>(d[i], what, "distortion");
  }
  try {
    k.Validate(what);
  } catch (const std::invalid_argument& e) {
    r.Fail(n, e.what());
  }
  return k;
}

// What every form of a push gives: label, object, pose, category, segmented, camera.
void ReadPushKeys(const YamlReader& r, const YAML::Node& n, const std::string& c, const FrameSpec& default_camera,
                  ManifestSample* s) {
  s->label = ReadLabel(r, n, c);
  s->object = r.Scalar<std::string>(r.Required(n, "object", c), c, "object");
  if (n["pose"]) s->pose = r.Scalar<std::string>(n["pose"], c, "pose");
  if (n["push_category"]) s->push_category = ReadPushCategory(r, n["push_category"], c);
  if (n["segmented"]) s->segmented = r.Scalar<bool>(n["segmented"], c, "segmented");
  s->camera = n["camera"] ? ReadCamera(r, n["camera"], c) : default_camera;
}

// A bag manifest's push: its time window instead of cloud and trajectory.
ManifestSample ReadBagSample(const YamlReader& r, const YAML::Node& n, const std::string& c, const FrameSpec& default_camera) {
  r.CheckKeys(n, {"window", "segmented", "label", "object", "pose", "push_category", "camera"}, c);
  ManifestSample s;
  const YAML::Node w = r.Required(n, "window", c);
  if (!w.IsSequence() || w.size() != 2) r.Fail(w, c + ": window must be [start, end], header stamps in seconds");
  s.window = std::make_pair(r.Scalar<double>(w[0], c, "window"), r.Scalar<double>(w[1], c, "window"));
  if (!(s.window->first < s.window->second)) r.Fail(w, c + ": window must start before it ends");
  ReadPushKeys(r, n, c, default_camera, &s);
  return s;
}

ManifestSample ReadManifestSample(const YamlReader& r, const YAML::Node& n, const std::string& c, const fs::path& dir,
                                  const FrameSpec& default_camera) {
  r.CheckKeys(n, {"cloud", "depth", "depth_scale", "intrinsics", "segmented", "trajectory", "label", "object", "pose",
                  "push_category", "camera"},
              c);
  ManifestSample s;
  if (n["cloud"].IsDefined() == n["depth"].IsDefined()) r.Fail(n, c + ": give either cloud (a PCD) or depth (a 16-bit PNG)");
  if (n["cloud"]) {
    s.cloud = (dir / r.Scalar<std::string>(n["cloud"], c, "cloud")).lexically_normal().string();
    for (const char* key : {"depth_scale", "intrinsics"}) {
      if (n[key]) r.Fail(n[key], c + ": " + key + " belongs to a depth image, not a cloud");
    }
  } else {
    s.depth = (dir / r.Scalar<std::string>(n["depth"], c, "depth")).lexically_normal().string();
    if (n["depth_scale"]) {
      s.depth_scale = r.Scalar<double>(n["depth_scale"], c, "depth_scale");
      if (!(s.depth_scale > 0)) r.Fail(n["depth_scale"], c + ": depth_scale must be > 0 (metres per unit), got " + base::FormatG9(s.depth_scale));
    }
    s.intrinsics = ReadIntrinsics(r, r.Required(n, "intrinsics", c), c, dir);
  }
  s.trajectory = (dir / r.Scalar<std::string>(r.Required(n, "trajectory", c), c, "trajectory")).lexically_normal().string();
  ReadPushKeys(r, n, c, default_camera, &s);
  if (s.segmented && s.camera.kind == FrameSpec::kFitTable) {
    r.Fail(n, c + ": a segmented cloud shows no table to fit: give the camera pose");
  }
  return s;
}

Manifest ReadManifest(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such manifest file");
  Manifest m;
  m.text = base::ReadTextFile(path, "manifest");
  const YAML::Node root = yaml::ParseYaml(m.text, path);
  const YamlReader r(path);
  r.CheckKeys(root, {"name", "description", "camera", "tracker", "bag", "samples"}, "the manifest");
  const std::string name = r.Scalar<std::string>(r.Required(root, "name", "the manifest"), "the manifest", "name");
  if (!base::IsPlainName(name)) r.Fail(root["name"], "name must match [A-Za-z0-9_-]+, got '" + name + "'");
  const fs::path dir = fs::absolute(path).parent_path();
  const FrameSpec default_camera = root["camera"] ? ReadCamera(r, root["camera"], "the manifest") : FrameSpec{};
  m.tracker = root["tracker"] ? ReadTracker(r, root["tracker"]) : FrameSpec{FrameSpec::kCamera, {}};
  if (root["bag"]) {
    m.bag = ReadBag(r, root["bag"], dir);
    // A given tracker frame carries the fingertip messages as they are;
    // without one, TF carries them into the camera frame.
    if (root["tracker"]) {
      if (!m.bag->fingertip_frame.empty()) {
        r.Fail(root["tracker"], "tracker does not apply to a TF fingertip_frame: TF carries it into the camera frame");
      }
      m.bag->carry_with_tf = false;
    }
  }
  const YAML::Node list = r.Required(root, "samples", "the manifest");
  if (!list.IsSequence() || list.size() == 0) r.Fail(list, "samples must be a non-empty list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string c = "samples[" + std::to_string(i) + "]";
    m.samples.push_back(m.bag ? ReadBagSample(r, list[i], c, default_camera)
                              : ReadManifestSample(r, list[i], c, dir, default_camera));
  }
  return m;
}

// The fingertip carried into the table frame, written with the (empty) poses
// file; returns the trajectory in W.
features::Trajectory WriteTrajectory(features::Trajectory trajectory, const FrameSpec& tracker,
                                     const Eigen::Isometry3d& X_WC, const DatasetLayout& layout, std::int64_t index) {
  const Eigen::Isometry3d X_WT = tracker.kind == FrameSpec::kCamera ? X_WC
                                 : tracker.kind == FrameSpec::kTable ? Eigen::Isometry3d::Identity()
                                                                     : tracker.X;
  for (auto& sample : trajectory) sample.p_WF = X_WT * sample.p_WF;
  fs::create_directories(layout.Trajectory(index).parent_path());
  base::WriteFileAtomically(layout.Trajectory(index).string(), features::FormatTrajectoryCsv(trajectory));
  fs::create_directories(layout.Poses(index).parent_path());
  base::WriteFileAtomically(layout.Poses(index).string(), "t,x,y,z,qw,qx,qy,qz\n");
  return trajectory;
}

// The object's cloud in W: the given one when it is segmented already, else
// the segmentation's pick along the push line.
sim::SegmentationResult ObjectOf(const ManifestSample& s, const pcl::PointCloud<pcl::PointXYZ>& cloud_W,
                                 const Eigen::Isometry3d& X_WC, const sim::PushLine& line) {
  if (!s.segmented) return sim::SegmentObject(cloud_W, X_WC, line, {});
  pcl::PointCloud<pcl::PointXYZ> dense;
  for (const auto& p : cloud_W)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) dense.push_back(p);
  sim::SegmentationResult given;
  given.ok = true;
  given.reason = sim::InvalidReason::kNone;
  given.object = features::MakeObjectCloud(dense, X_WC);
  return given;
}

std::string CamerasCsvLine(std::int64_t index, const DatasetMeta::Pinhole& pinhole) {
  char line[160];
  std::snprintf(line, sizeof(line), "%s,%d,%d,%s,%s,%s,%s\n", SampleId(index).c_str(), pinhole.width, pinhole.height,
                base::FormatG9(pinhole.fx).c_str(), base::FormatG9(pinhole.fy).c_str(), base::FormatG9(pinhole.cx).c_str(),
                base::FormatG9(pinhole.cy).c_str());
  return line;
}

// Writes the object's cloud, depth image and camera row of a sample whose
// camera pose is known; returns the invalid reason (kNone when it has a cloud).
sim::InvalidReason WriteObject(const ManifestSample& s, const pcl::PointCloud<pcl::PointXYZ>& cloud_C,
                               const std::optional<DatasetMeta::Pinhole>& given_pinhole,
                               const Eigen::Isometry3d& X_WC, const sim::PushLine& line, const ImportOptions& options,
                               const DatasetLayout& layout, SampleRow* row, std::string* cameras) {
  const sim::SegmentationResult object = ObjectOf(s, ToTable(cloud_C, X_WC), X_WC, line);
  if (object.ok) {
    WriteCloud(layout.Cloud(row->index), *object.object.points);
    row->points = static_cast<std::int64_t>(object.object.points->size());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : *object.object.points) mean += p.getVector3fMap().cast<double>();
    mean /= static_cast<double>(object.object.points->size());
    row->start_x = mean.x();
    row->start_y = mean.y();
  }
  if (const auto pinhole = given_pinhole ? given_pinhole : FitPinhole(cloud_C)) {
    *cameras += CamerasCsvLine(row->index, *pinhole);
  }
  if (options.write_depth) {
    if (const auto depth = DepthOf(cloud_C)) {
      fs::create_directories(layout.Depth(row->index).parent_path());
      sim::WriteDepthPng(layout.Depth(row->index).string(), *depth);
    }
  }
  return object.ok ? sim::InvalidReason::kNone : object.reason;
}

// One manifest sample into the dataset: its files and its samples.csv row.
SampleRow ImportSample(const ManifestSample& s, std::int64_t index, const FrameSpec& tracker_in, const BagReader* bag,
                       const ImportOptions& options, const DatasetLayout& layout, std::string* cameras) {
  DepthFrame frame;
  std::optional<DatasetMeta::Pinhole> pinhole;
  features::Trajectory trajectory_T;
  FrameSpec tracker = tracker_in;
  if (s.window) {
    BagPush push = bag->Read(s.window->first, s.window->second, "samples[" + std::to_string(index) + "]");
    frame = std::move(push.frame);
    if (push.has_pinhole) pinhole = frame.pinhole;
    trajectory_T = std::move(push.trajectory_C);
    if (bag->source().carry_with_tf) tracker = FrameSpec{FrameSpec::kCamera, {}};
  } else {
    if (s.depth.empty()) {
      frame.cloud_C = LoadCameraCloud(s.cloud);
    } else {
      frame = LoadDepthFrame(s.depth, s.depth_scale, s.intrinsics);
      pinhole = frame.pinhole;
    }
    trajectory_T = features::LoadTrajectoryCsv(s.trajectory);
  }
  const pcl::PointCloud<pcl::PointXYZ>& cloud_C = frame.cloud_C;
  SampleRow row;
  row.index = index;
  row.object = s.object;
  row.pose = s.pose;
  row.push_category = s.push_category;
  Eigen::Isometry3d X_WC = s.camera.X;
  sim::InvalidReason reason = sim::InvalidReason::kNone;
  if (s.camera.kind == FrameSpec::kFitTable) {
    const sim::TableFrameResult frame = sim::EstimateTableFrame(cloud_C, {});
    if (frame.ok) X_WC = frame.X_WC;
    else reason = frame.reason;
  }
  const features::Trajectory trajectory = WriteTrajectory(std::move(trajectory_T), tracker, X_WC, layout, index);
  const Eigen::Vector3d net = trajectory.back().p_WF - trajectory.front().p_WF;
  sim::PushLine line;
  line.point_W = trajectory.front().p_WF;
  if (net.norm() > 0) {
    row.push_dx = net.normalized().x();
    row.push_dy = net.normalized().y();
    row.push_dz = net.normalized().z();
    line.direction_W = net.normalized();
  }
  if (reason == sim::InvalidReason::kNone) reason = WriteObject(s, cloud_C, pinhole, X_WC, line, options, layout, &row, cameras);
  if (reason == sim::InvalidReason::kNone) {
    row.status = sim::SampleStatus::kValid;
    row.label = s.label;
  } else {
    row.reason = reason;
  }
  return row;
}

void WriteImportMeta(const std::string& manifest_path, const Manifest& m, const ImportOptions& options,
                     const ImportSummary& summary, const DatasetLayout& layout) {
  DatasetMeta meta;
  meta.agpush_version = AgpushVersion();
  meta.git_describe = AgpushGitDescribe();
  meta.created = UtcTimestamp();
  meta.scenario_file = fs::absolute(manifest_path).lexically_normal().string();
  meta.scenario_hash = base::ContentHash(m.text);
  meta.seed = 0;
  meta.count = summary.samples;
  meta.depth = options.write_depth;
  if (options.write_depth) {
    meta.depth_png_encoder = sim::DepthPngEncoderName();
    meta.depth_png_level = sim::DepthPngOptions{}.compression;
  }
  meta.source = "imported";
  meta.scenario_yaml = m.text;
  WriteDatasetMeta(layout.DatasetYaml().string(), meta);
}

}  // namespace

void ImportOptions::Validate() const {
  if (out_dir.empty()) throw base::OptionError::Missing({"ImportOptions", "out_dir"}, "import-real");
}

ImportSummary ImportReal(const std::string& manifest_path, const ImportOptions& options) {
  options.Validate();
  const Manifest manifest = ReadManifest(manifest_path);
  // Opened before the output folder exists: a bad bag leaves nothing behind.
  const std::unique_ptr<BagReader> bag = manifest.bag ? std::make_unique<BagReader>(*manifest.bag) : nullptr;
  std::error_code ec;
  if (fs::exists(options.out_dir, ec) && !fs::is_empty(options.out_dir, ec)) {
    throw std::runtime_error(options.out_dir + ": exists and is not empty");
  }
  fs::create_directories(options.out_dir, ec);
  if (ec) throw std::runtime_error(options.out_dir + ": cannot create: " + ec.message());
  const DatasetLayout layout{options.out_dir};
  ImportSummary summary;
  std::string csv = SamplesCsvHeader() + "\n";
  std::string cameras = std::string(kCamerasCsvHeader) + "\n";
  for (std::size_t i = 0; i < manifest.samples.size(); ++i) {
    const SampleRow row = ImportSample(manifest.samples[i], static_cast<std::int64_t>(i), manifest.tracker, bag.get(),
                                       options, layout, &cameras);
    summary.valid += row.valid() ? 1 : 0;
    csv += FormatSampleRow(row) + "\n";
    ++summary.samples;
  }
  base::WriteFileAtomically(layout.SamplesCsv().string(), csv);
  base::WriteFileAtomically((layout.root / "cameras.csv").string(), cameras);
  WriteImportMeta(manifest_path, manifest, options, summary, layout);
  return summary;
}

}  // namespace agpush::pipeline
