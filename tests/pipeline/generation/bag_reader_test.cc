#include "agpush/pipeline/generation/bag_reader.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/pipeline/generation/import_real.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/sim/depth_image.h"
#include "support/expect_throws_message.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

const char* kPushes[] = {"centre", "top", "right", "left"};

// One real Kinect frame as a millimetre PNG, its pinhole (fitted by
// import-real to the PCD's points), the four milk pushes, and the PNG
// imported as a depth manifest: what the bags below must reproduce.
struct Frame {
  std::string dir, png, fx, fy, cx, cy;
  std::vector<std::string> csvs;
  std::vector<double> ends;  // each push's last CSV time
};

const Frame& TheFrame() {
  static const Frame frame = [] {
    Frame f;
    f.dir = test::MakeScratchDir();
    const std::string pcd = test::SharedDataPath("kinect/milk_cartoon_all_small_clorox.pcd");
    pcl::PointCloud<pcl::PointXYZ> cloud;
    if (pcl::io::loadPCDFile(pcd, cloud) != 0) throw std::runtime_error("cannot read " + pcd);
    std::vector<std::uint16_t> mm(cloud.size(), 0);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (std::isfinite(cloud[i].z) && cloud[i].z > 0) mm[i] = static_cast<std::uint16_t>(std::lround(cloud[i].z * 1000));
    }
    f.png = f.dir + "/frame.png";
    sim::WriteDepthPngMillimetres(f.png, mm.data(), static_cast<int>(cloud.width), static_cast<int>(cloud.height));
    std::string samples;
    for (const char* p : kPushes) {
      f.csvs.push_back(test::TestDataPath(std::string("real/pushes/milk_") + p + ".csv"));
      samples += "  - {cloud: " + pcd + ", trajectory: " + f.csvs.back() + ", object: milk, label: translate}\n";
      const std::string text = base::ReadTextFile(f.csvs.back(), "csv");
      const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
      f.ends.push_back(std::stod(base::SplitCsvLine(last)[0]));
    }
    base::WriteFileAtomically(f.dir + "/pcd.yaml", "name: pcd\nsamples:\n" + samples);
    ImportOptions o;
    o.out_dir = f.dir + "/pcd";
    ImportReal(f.dir + "/pcd.yaml", o);
    const std::string cameras = base::ReadTextFile(f.dir + "/pcd/cameras.csv", "csv");
    const std::size_t first = cameras.find('\n') + 1;
    const auto k = base::SplitCsvLine(cameras.substr(first, cameras.find('\n', first) - first));
    f.fx = k[3], f.fy = k[4], f.cx = k[5], f.cy = k[6];
    std::string png_samples;
    for (std::size_t i = 0; i < f.csvs.size(); ++i) {
      png_samples += "  - {depth: " + f.png + ", intrinsics: {fx: " + f.fx + ", fy: " + f.fy + ", cx: " + f.cx +
                     ", cy: " + f.cy + "}, trajectory: " + f.csvs[i] + ", object: milk, label: translate}\n";
    }
    base::WriteFileAtomically(f.dir + "/png.yaml", "name: png\nsamples:\n" + png_samples);
    o.out_dir = f.dir + "/png";
    ImportReal(f.dir + "/png.yaml", o);
    return f;
  }();
  return frame;
}

std::string MakeBag(const std::string& name, const std::string& options) {
  const Frame& f = TheFrame();
  const std::string bag = f.dir + "/" + name + ".bag";
  std::string command = "/usr/bin/python3 " + test::SourcePath("tests/data/real/make_bag.py") + " " + bag + " " + f.png +
                        " " + f.fx + " " + f.fy + " " + f.cx + " " + f.cy;
  for (const auto& c : f.csvs) command += " " + c;
  const auto r = test::RunCommand(command + " " + options);
  if (r.exit_code != 0) throw std::runtime_error("make_bag.py: " + r.err);
  return bag;
}

// The windows of the four pushes as make_bag.py stamps them.
std::string BagSamples() {
  const Frame& f = TheFrame();
  std::string out;
  for (std::size_t k = 0; k < f.csvs.size(); ++k) {
    const double start = 2.0 + 10.0 * static_cast<double>(k);
    out += "  - {window: [" + std::to_string(start) + ", " + std::to_string(start + f.ends[k] + 1e-6) +
           "], object: milk, label: translate}\n";
  }
  return out;
}

std::string ImportBag(const std::string& name, const std::string& bag_keys) {
  const Frame& f = TheFrame();
  base::WriteFileAtomically(f.dir + "/" + name + ".yaml", "name: " + name + "\nbag: {" + bag_keys + "}\nsamples:\n" + BagSamples());
  ImportOptions o;
  o.out_dir = f.dir + "/" + name;
  ImportReal(f.dir + "/" + name + ".yaml", o);
  return o.out_dir;
}

void ExpectSameDatasets(const std::string& a, const std::string& b) {
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file() || e.path().filename() == "dataset.yaml") continue;
    const std::string rel = fs::relative(e.path(), a).string();
    EXPECT_EQ(base::ReadTextFile(e.path().string(), "f"), base::ReadTextFile(b + "/" + rel, "f")) << rel;
    ++files;
  }
  EXPECT_GE(files, 4u * 4 + 2);  // cloud, depth, trajectory, poses per push; samples.csv, cameras.csv
}

TEST(BagImport, APngInABagIsThePngsDatasetWhateverCarriesTheFingertip) {
  ASSERT_TRUE(BagSupportBuilt());
  const std::string depth = "depth: /camera/depth/image_raw, camera_info: /camera/depth/camera_info";
  const std::string point = ImportBag("point", "file: " + MakeBag("point", "") + ", " + depth + ", fingertip: /tracker/fingertip");
  ExpectSameDatasets(TheFrame().dir + "/png", point);
  const std::string pose =
      ImportBag("pose", "file: " + MakeBag("pose", "--fingertip pose") + ", " + depth + ", fingertip: /tracker/fingertip");
  ExpectSameDatasets(point, pose);
  const std::string tf = ImportBag("tf", "file: " + MakeBag("tf", "--fingertip tf") + ", " + depth + ", fingertip_frame: fingertip");
  ExpectSameDatasets(point, tf);
}

// The frame as a PointCloud2 (its points computed by make_bag.py in double
// and stored as float32, with an extra field): the PNG form's object clouds
// to float rounding.
TEST(BagImport, APointCloud2GivesThePngsObjectClouds) {
  const std::string cloud =
      ImportBag("cloud", "file: " + MakeBag("cloud", "--cloud") + ", cloud: /camera/depth/points, fingertip: /tracker/fingertip");
  const std::string png = TheFrame().dir + "/png";
  for (std::int64_t k = 0; k < 4; ++k) {
    const auto a = features::LoadObjectCloud(DatasetLayout{png}.Cloud(k).string());
    const auto b = features::LoadObjectCloud(DatasetLayout{cloud}.Cloud(k).string());
    ASSERT_EQ(a.points->size(), b.points->size()) << k;
    float worst = 0;
    for (std::size_t i = 0; i < a.points->size(); ++i) {
      worst = std::max(worst, ((*a.points)[i].getVector3fMap() - (*b.points)[i].getVector3fMap()).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 1e-5f) << k;
    // The trajectories too, through table frames fitted to the two clouds.
    const auto ta = features::LoadTrajectoryCsv(DatasetLayout{png}.Trajectory(k).string());
    const auto tb = features::LoadTrajectoryCsv(DatasetLayout{cloud}.Trajectory(k).string());
    ASSERT_EQ(ta.size(), tb.size());
    for (std::size_t i = 0; i < ta.size(); ++i) {
      EXPECT_EQ(ta[i].t, tb[i].t);
      EXPECT_LE((ta[i].p_WF - tb[i].p_WF).norm(), 1e-6);
    }
  }
}

// The same points as an unorganised PointCloud2 (the valid points only, one
// row): no image to keep, but the same object clouds as point sets and the
// same trajectories.
TEST(BagImport, AnUnorganisedPointCloud2GivesTheSameObjectClouds) {
  const std::string organised = TheFrame().dir + "/cloud";
  if (!fs::exists(organised)) {
    ImportBag("cloud", "file: " + MakeBag("cloud", "--cloud") + ", cloud: /camera/depth/points, fingertip: /tracker/fingertip");
  }
  const std::string flat = ImportBag(
      "flat", "file: " + MakeBag("flat", "--cloud --unorganised") + ", cloud: /camera/depth/points, fingertip: /tracker/fingertip");
  EXPECT_FALSE(fs::exists(DatasetLayout{flat}.Depth(0)));
  const auto sorted = [](const features::ObjectCloud& c) {
    std::vector<std::array<float, 3>> v;
    for (const auto& p : *c.points) v.push_back({p.x, p.y, p.z});
    std::sort(v.begin(), v.end());
    return v;
  };
  for (std::int64_t k = 0; k < 4; ++k) {
    const auto a = sorted(features::LoadObjectCloud(DatasetLayout{organised}.Cloud(k).string()));
    const auto b = sorted(features::LoadObjectCloud(DatasetLayout{flat}.Cloud(k).string()));
    EXPECT_EQ(a, b) << k;
    const auto ta = features::LoadTrajectoryCsv(DatasetLayout{organised}.Trajectory(k).string());
    const auto tb = features::LoadTrajectoryCsv(DatasetLayout{flat}.Trajectory(k).string());
    ASSERT_EQ(ta.size(), tb.size());
    for (std::size_t i = 0; i < ta.size(); ++i) EXPECT_LE((ta[i].p_WF - tb[i].p_WF).norm(), 1e-6) << k;
  }
}

// A given transform instead of TF: the PNG dataset's own table-frame
// trajectories as fingertip messages in a frame "table", carried by
// `tracker: table`, give that dataset again.
TEST(BagImport, AGivenTrackerTransformCarriesTheFingertipInsteadOfTf) {
  const Frame& f = TheFrame();
  const std::string png = f.dir + "/png";
  std::string csvs;
  for (std::int64_t k = 0; k < 4; ++k) csvs += " " + DatasetLayout{png}.Trajectory(k).string();
  const std::string bag = f.dir + "/table.bag";
  const auto r = test::RunCommand("/usr/bin/python3 " + test::SourcePath("tests/data/real/make_bag.py") + " " + bag +
                                  " " + f.png + " " + f.fx + " " + f.fy + " " + f.cx + " " + f.cy + csvs +
                                  " --fingertip-frame table");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  base::WriteFileAtomically(f.dir + "/table.yaml",
                            "name: table\ntracker: table\nbag: {file: " + bag +
                                ", depth: /camera/depth/image_raw, camera_info: /camera/depth/camera_info, fingertip: "
                                "/tracker/fingertip}\nsamples:\n" + BagSamples());
  ImportOptions o;
  o.out_dir = f.dir + "/table";
  ImportReal(f.dir + "/table.yaml", o);
  // Every file the same but samples.csv, whose push direction comes from the
  // trajectory's ends: here the 9-digit table-frame values, there the camera
  // frame's carried in double.
  for (std::int64_t k = 0; k < 4; ++k) {
    for (const auto& file : {DatasetLayout{png}.Trajectory(k), DatasetLayout{png}.Cloud(k), DatasetLayout{png}.Depth(k)}) {
      const std::string rel = fs::relative(file, png).string();
      EXPECT_EQ(base::ReadTextFile(file.string(), "f"), base::ReadTextFile(o.out_dir + "/" + rel, "f")) << rel;
    }
  }
  const Dataset a = ReadDataset(png), b = ReadDataset(o.out_dir);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    SampleRow ra = a.rows[k], rb = b.rows[k];
    EXPECT_NEAR(ra.push_dx, rb.push_dx, 1e-6);
    EXPECT_NEAR(ra.push_dy, rb.push_dy, 1e-6);
    EXPECT_NEAR(ra.push_dz, rb.push_dz, 1e-6);
    ra.push_dx = rb.push_dx = ra.push_dy = rb.push_dy = ra.push_dz = rb.push_dz = 0;
    EXPECT_EQ(FormatSampleRow(ra), FormatSampleRow(rb));
  }
}

TEST(BagReader, A32BitMetreImageIsTheSameCloudAsItsMillimetres) {
  BagSource s;
  s.depth_topic = "/camera/depth/image_raw";
  s.camera_info_topic = "/camera/depth/camera_info";
  s.fingertip_topic = "/tracker/fingertip";
  s.file = MakeBag("mm16", "");
  const BagPush a = BagReader(s).Read(2, 3, "mm");
  s.file = MakeBag("m32", "--encoding 32FC1");
  const BagPush b = BagReader(s).Read(2, 3, "m");
  ASSERT_EQ(a.frame.cloud_C.size(), b.frame.cloud_C.size());
  ASSERT_EQ(a.frame.cloud_C.width, 640u);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < a.frame.cloud_C.size(); ++i) {
    const auto& p = a.frame.cloud_C[i];
    const auto& q = b.frame.cloud_C[i];
    if (std::isnan(p.z)) {
      EXPECT_TRUE(std::isnan(q.z)) << i;
      continue;
    }
    ++valid;
    ASSERT_EQ(p.x, q.x) << i;
    ASSERT_EQ(p.y, q.y) << i;
    ASSERT_EQ(p.z, q.z) << i;
  }
  EXPECT_GT(valid, 100000u);
  // The fingertip at its own stamps, t from the window's start.
  ASSERT_GE(a.trajectory_C.size(), 2u);
  EXPECT_NEAR(a.trajectory_C[1].t, 0.016667, 1e-9);
  EXPECT_DOUBLE_EQ(a.trajectory_C[0].p_WF.x(), -0.063855);
}

TEST(BagReader, BadBagsAndWindowsNameTheFileTopicOrFrame) {
  const Frame& f = TheFrame();
  BagSource s;
  s.depth_topic = "/camera/depth/image_raw";
  s.camera_info_topic = "/camera/depth/camera_info";
  s.fingertip_topic = "/tracker/fingertip";
  s.file = f.dir + "/pcd.yaml";
  EXPECT_THROW_MESSAGE(BagReader{s}, std::runtime_error, HasSubstr(f.dir + "/pcd.yaml: not a ROS bag"));
  s.file = f.dir + "/none.bag";
  EXPECT_THROW_MESSAGE(BagReader{s}, std::runtime_error, f.dir + "/none.bag: no such bag file");
  s.file = MakeBag("bad", "");
  s.camera_info_topic = "/camera/rgb/camera_info";
  EXPECT_THROW_MESSAGE(BagReader{s}, std::invalid_argument,
                       HasSubstr(s.file + ": no topic /camera/rgb/camera_info (topics: /camera/depth/camera_info "
                                          "(sensor_msgs/CameraInfo), /camera/depth/image_raw (sensor_msgs/Image), "
                                          "/tracker/fingertip (geometry_msgs/PointStamped))"));
  s.camera_info_topic = "/camera/depth/camera_info";
  const BagReader reader(s);
  EXPECT_THROW_MESSAGE(reader.Read(0.5, 0.9, "samples[0]"), std::invalid_argument,
                       "samples[0]: no frame on /camera/depth/image_raw stamped before the window's start 0.5");
  EXPECT_THROW_MESSAGE(reader.Read(6, 7, "samples[1]"), std::invalid_argument,
                       "samples[1]: no fingertip message on /tracker/fingertip inside the window [6, 7]");
  BagSource tf = s;
  tf.fingertip_topic.clear();
  tf.fingertip_frame = "hand";
  tf.file = MakeBag("tf-bad", "--fingertip tf");
  EXPECT_THROW_MESSAGE(BagReader{tf}, std::invalid_argument, tf.file + ": TF frame hand never appears on /tf or /tf_static");
  s.file = MakeBag("mono8", "--encoding 8UC1");
  EXPECT_THROW_MESSAGE(BagReader(s).Read(2, 3, "samples[2]"), std::invalid_argument,
                       "samples[2]: /camera/depth/image_raw: depth Image encoding 8UC1 is not supported (16UC1 in "
                       "depth_scale units, 32FC1 in metres)");
  s.file = MakeBag("compressed", "--compressed");
  EXPECT_THROW_MESSAGE(BagReader{s}, std::invalid_argument,
                       HasSubstr("/camera/depth/image_raw holds sensor_msgs/CompressedImage (compressed or "
                                 "compressedDepth)"));
}

}  // namespace
}  // namespace agpush::pipeline
