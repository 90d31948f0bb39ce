#include "agpush/pipeline/generation/import_real.h"

#include "agpush/pipeline/generation/bag_reader.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/base/csv.h"
#include "agpush/features/object_cloud.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/evaluation/feature_table.h"
#include "agpush/sim/depth_image.h"

#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& manifest) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/m.yaml", manifest);
  ImportOptions o;
  o.out_dir = dir + "/out";
  try {
    ImportReal(dir + "/m.yaml", o);
  } catch (const std::exception& e) {
    return std::string(e.what()).substr(dir.size() + 1);
  }
  return "";
}

// The committed fixture is what importing the manifest gives, byte for byte.
TEST(ImportReal, RebuildsTheCommittedFixture) {
  const std::string out = test::MakeScratchDir() + "/real";
  ImportOptions o;
  o.out_dir = out;
  const ImportSummary s = ImportReal(test::TestDataPath("real/manifest.yaml"), o);
  EXPECT_EQ(s.samples, 12);
  EXPECT_EQ(s.valid, 12);
  const std::string fixture = test::TestDataPath("real/dataset");
  for (const auto& e : fs::recursive_directory_iterator(fixture)) {
    if (!e.is_regular_file() || e.path().filename() == "dataset.yaml") continue;
    const std::string rel = fs::relative(e.path(), fixture).string();
    ASSERT_TRUE(fs::exists(out + "/" + rel)) << rel;
    EXPECT_EQ(base::ReadTextFile(out + "/" + rel, "f"), base::ReadTextFile(e.path().string(), "f")) << rel;
  }
  const DatasetMeta meta = ReadDatasetMeta(out + "/dataset.yaml");
  EXPECT_EQ(meta.source, "imported");
  EXPECT_EQ(meta.count, 12);
  const auto rows = ReadSamplesCsv(out + "/samples.csv");
  EXPECT_EQ(rows[0].object, "milk");
  EXPECT_EQ(rows[0].points, 13648);  // the carton of milk.pcd (13 704 points) less 56 within 5 mm of the table
  EXPECT_EQ(rows[4].object, "clorox");
  EXPECT_EQ(rows[4].points, 13446);  // the bottle (12 464 points) with its handle (978), which floats 2.15 cm from it
  EXPECT_EQ(rows[8].object, "mug");
  EXPECT_NEAR(rows[0].push_dy, 1.0, 1e-5);  // the camera-frame push carried into the table frame
}

TEST(ImportReal, BadBagManifestsNameLineAndKey) {
  const std::string head = "name: t\n";
  const std::string samples = "samples:\n  - {window: [2, 3], object: o, label: topple}\n";
  if (!BagSupportBuilt()) {
    EXPECT_EQ(ErrorOf(head + "bag: {file: b.bag, cloud: /points, fingertip: /tip}\n" + samples),
              std::string("m.yaml:2: bag: this agpush was built without ROS bag support; install ") +
                  BagSupportPackages() + ", then reconfigure and rebuild");
    return;
  }
  EXPECT_EQ(ErrorOf(head + "bag: {file: b.bag, fingertip: /tip}\n" + samples),
            "m.yaml:2: bag: give either cloud (a PointCloud2 topic) or depth (an Image topic)");
  EXPECT_EQ(ErrorOf(head + "bag: {file: b.bag, depth: /d, fingertip: /tip}\n" + samples),
            "m.yaml:2: bag: a depth topic needs its camera_info topic");
  EXPECT_EQ(ErrorOf(head + "bag: {file: b.bag, cloud: /points}\n" + samples),
            "m.yaml:2: bag: give either fingertip (a PointStamped or PoseStamped topic) or fingertip_frame (a TF child "
            "frame)");
  EXPECT_EQ(ErrorOf(head + "bag: {file: b.bag, cloud: /points, fingertip_frame: tip}\ntracker: table\n" + samples),
            "m.yaml:3: tracker does not apply to a TF fingertip_frame: TF carries it into the camera frame");
  EXPECT_EQ(ErrorOf(head + "bag: {file: b.bag, cloud: /points, fingertip: /tip}\nsamples:\n  - {window: [3, 2], object: o, "
                    "label: topple}\n"),
            "m.yaml:4: samples[0]: window must start before it ends");
  EXPECT_EQ(ErrorOf(head + "bag: {file: b.bag, cloud: /points, fingertip: /tip}\n" + samples),
            "b.bag: no such bag file");
}

TEST(ImportReal, BadManifestsNameLineAndKey) {
  const std::string head = "name: t\nsamples:\n";
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: spin}\n"),
            "m.yaml:3: samples[0]: label must be topple, translate, rotate_left, rotate_right or roll, got 'spin'");
  // `random` is how simulated pushes are drawn, not a category of a recorded one.
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple, push_category: random}\n"),
            "m.yaml:3: samples[0]: push_category must be top, bottom, left, right or centre, got 'random'");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple, colour: red}\n"),
            "m.yaml:3: unknown key 'colour' in samples[0] (allowed: cloud, depth, depth_scale, intrinsics, segmented, "
            "trajectory, label, object, pose, push_category, camera)");
  EXPECT_EQ(ErrorOf(head + "  - {depth: d.png, trajectory: t.csv, object: o, label: topple, intrinsics: {fx: 0, fy: 5, cx: 1, cy: 1}}\n"),
            "m.yaml:3: samples[0]: intrinsics: fx must be > 0, got 0");
  EXPECT_EQ(ErrorOf(head + "  - {depth: d.png, trajectory: t.csv, object: o, label: topple, intrinsics: {fx: 5, fy: -5, cx: 1, cy: 1}}\n"),
            "m.yaml:3: samples[0]: intrinsics: fy must be > 0, got -5");
  EXPECT_EQ(ErrorOf(head + "  - {depth: d.png, trajectory: t.csv, object: o, label: topple}\n"),
            "m.yaml:3: samples[0]: missing key 'intrinsics'");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, depth: d.png, trajectory: t.csv, object: o, label: topple}\n"),
            "m.yaml:3: samples[0]: give either cloud (a PCD) or depth (a 16-bit PNG)");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, depth_scale: 0.001, trajectory: t.csv, object: o, label: topple}\n"),
            "m.yaml:3: samples[0]: depth_scale belongs to a depth image, not a cloud");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple, segmented: true}\n"),
            "m.yaml:3: samples[0]: a segmented cloud shows no table to fit: give the camera pose");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, label: topple}\n"), "m.yaml:3: samples[0]: missing key 'object'");
  EXPECT_EQ(ErrorOf("name: t\ntracker: hand\nsamples: []\n"),
            "m.yaml:2: tracker must be camera, table or {xyz, rpy} (the tracker-to-table transform)");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple}\n"), "c.pcd: no such PCD file");
}

}  // namespace
}  // namespace agpush::pipeline

namespace agpush::pipeline {
namespace {

struct Imported {
  Dataset dataset;
  FeatureTable table;
};

Imported ImportManifest(const std::string& dir, const std::string& name, const std::string& text) {
  base::WriteFileAtomically(dir + "/" + name + ".yaml", text);
  ImportOptions o;
  o.out_dir = dir + "/" + name;
  ImportReal(dir + "/" + name + ".yaml", o);
  Imported i{ReadDataset(o.out_dir), {}};
  i.table = BuildFeatureTable(i.dataset, {features::ParseDescriptorName("agsf"), features::ParseDescriptorName("agvfh")}, {});
  return i;
}

// For every point of a, the distance to the nearest of b.
std::vector<double> NearestDistances(const pcl::PointCloud<pcl::PointXYZ>& a, const pcl::PointCloud<pcl::PointXYZ>& b) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(b.makeShared());
  std::vector<double> out;
  std::vector<int> k(1);
  std::vector<float> d2(1);
  for (const auto& p : a) {
    tree.nearestKSearch(p, 1, k, d2);
    out.push_back(std::sqrt(d2[0]));
  }
  return out;
}

// One real Kinect frame three ways: the organised PCD, its z as a 16-bit
// millimetre PNG with the pinhole import-real fitted to the PCD's points
// (cameras.csv), inline, and the same pinhole as a ROS camera_info file.
TEST(ImportReal, ADepthPngOfAFrameGivesTheCloudOfItsPcd) {
  const std::string dir = test::MakeScratchDir();
  const std::string pcd = test::SharedDataPath("kinect/milk_cartoon_all_small_clorox.pcd");
  const std::string pushes = test::TestDataPath("real/pushes");
  std::string samples;
  for (const char* p : {"centre", "top", "right", "left"}) {
    samples += std::string("  - {SOURCE, trajectory: ") + pushes + "/milk_" + p + ".csv, object: milk, label: translate}\n";
  }
  auto manifest = [&](const std::string& source) {
    std::string text = "name: frame\ncamera: fit_table\ntracker: camera\nsamples:\n" + samples;
    for (auto at = text.find("SOURCE"); at != std::string::npos; at = text.find("SOURCE")) text.replace(at, 6, source);
    return text;
  };
  const Imported from_pcd = ImportManifest(dir, "pcd", manifest("cloud: " + pcd));

  // The frame's z in millimetres, and the pinhole fitted to its points.
  pcl::PointCloud<pcl::PointXYZ> frame;
  ASSERT_EQ(pcl::io::loadPCDFile(pcd, frame), 0);
  std::vector<std::uint16_t> mm(frame.size(), 0);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (std::isfinite(frame[i].z) && frame[i].z > 0) mm[i] = static_cast<std::uint16_t>(std::lround(frame[i].z * 1000));
  }
  sim::WriteDepthPngMillimetres(dir + "/frame.png", mm.data(), static_cast<int>(frame.width), static_cast<int>(frame.height));
  const std::string cameras_csv = base::ReadTextFile(dir + "/pcd/cameras.csv", "csv");
  const std::size_t first = cameras_csv.find('\n') + 1;
  const auto cameras = base::SplitCsvLine(cameras_csv.substr(first, cameras_csv.find('\n', first) - first));
  ASSERT_EQ(cameras.size(), 7u);
  const std::string fx = cameras[3], fy = cameras[4], cx = cameras[5], cy = cameras[6];
  const Imported from_png = ImportManifest(
      dir, "png", manifest("depth: " + dir + "/frame.png, depth_scale: 0.001, intrinsics: {fx: " + fx + ", fy: " + fy +
                           ", cx: " + cx + ", cy: " + cy + "}"));
  base::WriteFileAtomically(dir + "/camera_info.yaml",
                            "image_width: 640\nimage_height: 480\ndistortion_model: plumb_bob\n"
                            "camera_matrix: {rows: 3, cols: 3, data: [" + fx + ", 0, " + cx + ", 0, " + fy + ", " + cy +
                                ", 0, 0, 1]}\ndistortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n");
  ImportManifest(dir, "info", manifest("depth: " + dir + "/frame.png, intrinsics: camera_info.yaml"));
  // The two depth forms: the same files, every one but dataset.yaml.
  for (const auto& e : fs::recursive_directory_iterator(dir + "/png")) {
    if (!e.is_regular_file() || e.path().filename() == "dataset.yaml") continue;
    const std::string rel = fs::relative(e.path(), dir + "/png").string();
    EXPECT_EQ(base::ReadTextFile(e.path().string(), "f"), base::ReadTextFile(dir + "/info/" + rel, "f")) << rel;
  }

  // PCD against PNG: millimetre rounding moves a point by at most 0.5 mm
  // along its ray (so by about 0.5 mm), and may move a few across the table
  // threshold of the segmentation.
  ASSERT_EQ(from_pcd.dataset.rows.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto a = features::LoadObjectCloud(DatasetLayout{dir + "/pcd"}.Cloud(static_cast<std::int64_t>(k)).string());
    const auto b = features::LoadObjectCloud(DatasetLayout{dir + "/png"}.Cloud(static_cast<std::int64_t>(k)).string());
    const double na = static_cast<double>(a.points->size()), nb = static_cast<double>(b.points->size());
    EXPECT_LE(std::abs(na - nb), 0.02 * na) << k;
    std::vector<double> d = NearestDistances(*a.points, *b.points);
    const std::vector<double> back = NearestDistances(*b.points, *a.points);
    d.insert(d.end(), back.begin(), back.end());
    double sum = 0, worst = 0;
    for (const double x : d) sum += x, worst = std::max(worst, x);
    EXPECT_LE(sum / static_cast<double>(d.size()), 0.001) << k;
    EXPECT_LE(worst, 0.003) << k;
    // samples.csv: the same row but for what depends on the cloud.
    // Those are points, start_x and start_y (the object's cloud) and push_dx,
    // push_dy, push_dz (the fingertip carried through the table frame
    // fitted to the cloud).
    auto ra = from_pcd.dataset.rows[k], rb = from_png.dataset.rows[k];
    EXPECT_EQ(ra.status, rb.status);
    EXPECT_EQ(ra.label, rb.label);
    EXPECT_NEAR(ra.start_x, rb.start_x, 0.001);
    EXPECT_NEAR(ra.start_y, rb.start_y, 0.001);
    EXPECT_NEAR(ra.push_dx, rb.push_dx, 1e-4);
    EXPECT_NEAR(ra.push_dy, rb.push_dy, 1e-4);
    EXPECT_NEAR(ra.push_dz, rb.push_dz, 1e-4);
    ra.points = rb.points = 0;
    ra.start_x = rb.start_x = ra.start_y = rb.start_y = 0;
    ra.push_dx = rb.push_dx = ra.push_dy = rb.push_dy = ra.push_dz = rb.push_dz = 0;
    EXPECT_EQ(FormatSampleRow(ra), FormatSampleRow(rb)) << k;
  }
  // Descriptors: histograms over the object's points (and point pairs), so
  // the at most 2 % of points the rounding moves across a bin edge or the
  // table threshold move at most 2 % of their mass: L1 distance <= 0.02 of
  // the PCD's L1 norm. (Measured: agsf 0.007 %, agvfh 0.6 %.)
  ASSERT_EQ(from_pcd.table.samples.size(), from_png.table.samples.size());
  for (std::size_t d = 0; d < 2; ++d) {
    for (Eigen::Index r = 0; r < from_pcd.table.descriptors[d].X.rows(); ++r) {
      const Eigen::VectorXf a = from_pcd.table.descriptors[d].X.row(r), b = from_png.table.descriptors[d].X.row(r);
      EXPECT_LE((a - b).lpNorm<1>(), 0.02f * a.lpNorm<1>()) << from_pcd.table.descriptors[d].spec.name << " row " << r;
      EXPECT_GT((a - b).lpNorm<1>(), 0.0f);  // the forms differ by rounding: this is not the same file twice
    }
  }
}

}  // namespace
}  // namespace agpush::pipeline
