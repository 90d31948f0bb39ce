#include "agpush/sim/segmentation.h"

#include "agpush/features/trajectory.h"
#include "agpush/sim/back_projection.h"
#include "agpush/sim/camera.h"
#include "agpush/sim/depth_noise.h"
#include "agpush/sim/primitive_meshes.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/common/transforms.h>
#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <cmath>
#include <limits>
#include <set>

namespace agpush::sim {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud LoadKinect(const std::string& name) {
  Cloud cloud;
  EXPECT_EQ(pcl::io::loadPCDFile(test::SharedDataPath("kinect/" + name), cloud), 0);
  return cloud;
}

// ---------------------------------------------------------------------------
// Real Kinect / stereo scenes.

// The stock PCL table-top pipeline (the tutorials' recipe, all points, no
// subsampling): SACSegmentation plane with coefficient refinement, points
// more than the band above it, Euclidean clusters. Clusters in C.
std::vector<Cloud> StockPclClusters(const Cloud& cloud_C, const Eigen::Isometry3d& X_WC,
                                    const SegmentationOptions& workspace) {
  auto finite = std::make_shared<Cloud>();
  for (const auto& p : cloud_C)
    if (std::isfinite(p.x) && p.z < 3) finite->push_back(p);
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(0.015);
  sac.setMaxIterations(1000);
  sac.setOptimizeCoefficients(true);
  sac.setInputCloud(finite);
  pcl::ModelCoefficients plane;
  pcl::PointIndices inliers;
  sac.segment(inliers, plane);
  Eigen::Vector4d n(plane.values[0], plane.values[1], plane.values[2], plane.values[3]);
  if (n[3] < 0) n = -n;  // camera side positive
  auto above = std::make_shared<Cloud>();
  for (const auto& p : *finite) {
    const Eigen::Vector3d p_W = X_WC * p.getVector3fMap().cast<double>();
    const bool in_workspace = (p_W.array() >= workspace.workspace_min_W.array()).all() &&
                              (p_W.array() <= workspace.workspace_max_W.array()).all();
    if (in_workspace && n.head<3>().dot(p.getVector3fMap().cast<double>()) + n[3] > 0.015) above->push_back(p);
  }
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ece;
  ece.setClusterTolerance(0.02);
  ece.setMinClusterSize(2000);
  ece.setInputCloud(above);
  std::vector<pcl::PointIndices> found;
  ece.extract(found);
  std::vector<Cloud> clusters;
  for (const auto& c : found) {
    Cloud part;
    for (int i : c.indices) part.push_back((*above)[i]);
    clusters.push_back(part);
  }
  return clusters;
}

Cloud ToCamera(const features::ObjectCloud& object) {
  Cloud out;
  pcl::transformPointCloud(*object.points, out, object.X_WC.inverse().cast<float>().matrix());
  return out;
}

// Share of `points` that appear in `in` (same sensor point, to float rounding).
double ShareFoundIn(const Cloud& points, const Cloud& in) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(std::make_shared<Cloud>(in));
  pcl::Indices index(1);
  std::vector<float> squared(1);
  int found = 0;
  for (const auto& p : points) found += tree.nearestKSearch(p, 1, index, squared) == 1 && squared[0] < 1e-8f;
  return static_cast<double>(found) / static_cast<double>(points.size());
}

TEST(EstimateTableFrame, MilkSceneMatchesTheReferenceFit) {
  const Cloud scene = LoadKinect("milk_cartoon_all_small_clorox.pcd");
  const TableFrameResult frame = EstimateTableFrame(scene, {});
  ASSERT_TRUE(frame.ok) << ToString(frame.reason);
  // The RANSAC fit (1.5 cm band) behind milk_world.pcd, per ../shared/README.md.
  const Eigen::Vector4d reference(0.0019, -0.8213, -0.5705, 0.4645);
  const double angle = std::acos(std::min(1.0, frame.table_plane_C.head<3>().dot(reference.head<3>().normalized())));
  EXPECT_LT(angle * 180 / M_PI, 0.5);
  EXPECT_NEAR(frame.table_plane_C[3], reference[3], 0.002);
  EXPECT_NEAR(frame.camera_height, 0.4645, 0.005);
  EXPECT_NEAR(frame.table_plane_C.head<3>().norm(), 1, 1e-12);
  // The pose agrees with milk_world.pcd's VIEWPOINT.
  const features::ObjectCloud milk_world = features::LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd"));
  EXPECT_LT((frame.X_WC.translation() - milk_world.X_WC.translation()).norm(), 0.005);
  EXPECT_LT(Eigen::AngleAxisd(frame.X_WC.linear().transpose() * milk_world.X_WC.linear()).angle() * 180 / M_PI, 0.5);
  // W as defined: camera on the z axis, optical axis in the y-z plane pointing +y.
  EXPECT_NEAR(frame.X_WC.translation().x(), 0, 1e-9);
  EXPECT_NEAR(frame.X_WC.translation().y(), 0, 1e-9);
  EXPECT_NEAR(frame.X_WC.linear().col(2).x(), 0, 1e-9);
  EXPECT_GT(frame.X_WC.linear().col(2).y(), 0);
  // Table points land on z = 0 of W.
  int on_table = 0, near_zero = 0;
  for (const auto& p : scene) {
    if (!std::isfinite(p.x)) continue;
    const Eigen::Vector3d p_C = p.getVector3fMap().cast<double>();
    if (std::abs(frame.table_plane_C.head<3>().dot(p_C) + frame.table_plane_C[3]) > 0.01) continue;
    ++on_table;
    near_zero += std::abs((frame.X_WC * p_C).z()) <= 0.01 + 1e-9;
  }
  EXPECT_GT(on_table, 150000);
  EXPECT_EQ(near_zero, on_table);
}

TEST(SegmentCameraCloud, MilkSceneFindsTheTableAndTheSeparateObjects) {
  const Cloud scene = LoadKinect("milk_cartoon_all_small_clorox.pcd");
  const CameraCloudOptions options;
  const SegmentationResult r = SegmentCameraCloud(scene, std::nullopt, options);
  ASSERT_TRUE(r.ok) << ToString(r.reason);
  EXPECT_NEAR(r.table_plane_W[2], 1, 1e-4);  // the plane refitted in W is z = 0
  EXPECT_NEAR(r.table_plane_W[3], 0, 0.005);  // refitted on the workspace part of a real table
  // Every object the stock PCL pipeline finds is one of our clusters.
  const std::vector<Cloud> reference = StockPclClusters(scene, r.object.X_WC, options.segmentation);
  ASSERT_GE(reference.size(), 3u);  // the milk carton, the bleach bottle and a third object
  std::set<std::size_t> matched;
  for (const Cloud& ref : reference) {
    std::size_t best = 0;
    double share = 0;
    for (std::size_t c = 0; c < r.clusters.size(); ++c) {
      const double s = ShareFoundIn(ref, ToCamera(r.clusters[c]));
      if (s > share) share = s, best = c;
    }
    EXPECT_GT(share, 0.97) << ref.size() << " points";
    EXPECT_TRUE(matched.insert(best).second) << "two reference objects fell into one cluster";
  }
  // The carton: the cluster holding milk.pcd, the segmented carton of this scene.
  const Cloud milk = LoadKinect("milk.pcd");
  std::size_t carton = r.clusters.size();
  for (std::size_t c = 0; c < r.clusters.size(); ++c)
    if (ShareFoundIn(milk, ToCamera(r.clusters[c])) > 0.98) carton = c;
  ASSERT_LT(carton, r.clusters.size());
  EXPECT_NEAR(static_cast<double>(r.clusters[carton].points->size()), static_cast<double>(milk.size()), 0.02 * milk.size());
  // Every VIEWPOINT is the estimated camera pose.
  for (const auto& c : r.clusters) {
    const Eigen::Isometry3d v = features::ViewpointToPose(c.points->sensor_origin_, c.points->sensor_orientation_);
    EXPECT_LT((v.matrix() - r.object.X_WC.matrix()).norm(), 1e-5);
  }
}

TEST(SegmentCameraCloud, MilkScenePushLineSelectsTheCarton) {
  const Cloud scene = LoadKinect("milk_cartoon_all_small_clorox.pcd");
  const features::Trajectory push = features::LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv"));
  const PushLine line{push.front().p_WF, push.back().p_WF - push.front().p_WF};
  const SegmentationResult r = SegmentCameraCloud(scene, line, {});
  ASSERT_TRUE(r.ok) << ToString(r.reason);
  EXPECT_GT(ShareFoundIn(LoadKinect("milk.pcd"), ToCamera(r.object)), 0.98);
  EXPECT_LT(r.cluster_line_distance.front(), 0.01);
  EXPECT_TRUE(std::is_sorted(r.cluster_line_distance.begin(), r.cluster_line_distance.end()));
  // object_indices are the carton's pixels in the organised scene.
  ASSERT_EQ(r.object_indices.size(), r.object.points->size());
  EXPECT_TRUE(std::is_sorted(r.object_indices.begin(), r.object_indices.end()));
}

TEST(SegmentCameraCloud, MugSceneIsolatesTheMug) {
  const Cloud scene = LoadKinect("table_scene_mug_stereo_textured.pcd");
  const CameraCloudOptions options;
  const SegmentationResult r = SegmentCameraCloud(scene, std::nullopt, options);
  ASSERT_TRUE(r.ok) << ToString(r.reason);
  ASSERT_EQ(r.clusters.size(), 1u);  // nothing else stands on that table
  const std::vector<Cloud> reference = StockPclClusters(scene, r.object.X_WC, options.segmentation);
  ASSERT_EQ(reference.size(), 1u);
  EXPECT_GT(ShareFoundIn(reference[0], ToCamera(r.object)), 0.97);
  // A mug: about 10 cm tall and 8 cm across (13 cm with the handle).
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(*r.object.points, lo, hi);
  EXPECT_NEAR(hi.z(), 0.11, 0.02);
  EXPECT_LT((hi - lo).head<2>().maxCoeff(), 0.16);
  EXPECT_GT((hi - lo).head<2>().minCoeff(), 0.06);
}

// Hand annotations of the milk scene (tests/data/annotations/README.md): one
// axis-aligned box per object in the table frame EstimateTableFrame gives.
struct AnnotatedObject {
  std::string name;
  Eigen::Vector3d lo, hi;
  bool Holds(const pcl::PointXYZ& p) const {
    const Eigen::Array3d a = p.getVector3fMap().cast<double>().array();
    return (a >= lo.array()).all() && (a <= hi.array()).all();
  }
};

std::vector<AnnotatedObject> LoadAnnotations(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "object,x_min,x_max,y_min,y_max,z_min,z_max");
  std::vector<AnnotatedObject> out;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    AnnotatedObject o;
    std::getline(fields, o.name, ',');
    std::string v[6];
    for (auto& f : v) std::getline(fields, f, ',');
    o.lo = Eigen::Vector3d(std::stod(v[0]), std::stod(v[2]), std::stod(v[4]));
    o.hi = Eigen::Vector3d(std::stod(v[1]), std::stod(v[3]), std::stod(v[5]));
    out.push_back(o);
  }
  return out;
}

TEST(SegmentCameraCloud, MilkSceneGivesEachAnnotatedObjectOneCluster) {
  const Cloud scene = LoadKinect("milk_cartoon_all_small_clorox.pcd");
  const std::vector<AnnotatedObject> objects =
      LoadAnnotations(test::TestDataPath("annotations/milk_cartoon_all_small_clorox.csv"));
  ASSERT_EQ(objects.size(), 3u);
  const SegmentationResult r = SegmentCameraCloud(scene, std::nullopt, {});
  ASSERT_TRUE(r.ok) << ToString(r.reason);
  // Every cluster lies in one box, all of its points.
  std::vector<int> cluster_of_object(objects.size(), -1);
  for (std::size_t c = 0; c < r.clusters.size(); ++c) {
    int home = -1;
    for (std::size_t o = 0; o < objects.size(); ++o) {
      const auto inside = std::count_if(r.clusters[c].points->begin(), r.clusters[c].points->end(),
                                        [&](const pcl::PointXYZ& p) { return objects[o].Holds(p); });
      if (inside == 0) continue;
      EXPECT_EQ(home, -1) << "cluster " << c << " spans " << objects[static_cast<std::size_t>(std::max(home, 0))].name
                          << " and " << objects[o].name;
      EXPECT_EQ(static_cast<std::size_t>(inside), r.clusters[c].points->size()) << "cluster " << c << " in " << objects[o].name;
      home = static_cast<int>(o);
    }
    ASSERT_GE(home, 0) << "cluster " << c << " is in no box";
    EXPECT_EQ(cluster_of_object[static_cast<std::size_t>(home)], -1) << objects[static_cast<std::size_t>(home)].name << " is two clusters";
    cluster_of_object[static_cast<std::size_t>(home)] = static_cast<int>(c);
  }
  // Every box holds one cluster, with nearly all its above-table points
  // (above the table surface SegmentClusters measures against).
  Cloud scene_W;
  pcl::transformPointCloud(scene, scene_W, r.object.X_WC.cast<float>().matrix());
  const TableSurface table = SegmentClusters(scene_W, {}).table_surface;
  ASSERT_LT((table.plane_W - r.table_plane_W).norm(), 1e-12);
  for (std::size_t o = 0; o < objects.size(); ++o) {
    ASSERT_GE(cluster_of_object[o], 0) << objects[o].name << " has no cluster";
    std::size_t above = 0;
    for (const auto& p : scene_W)
      above += std::isfinite(p.x) && objects[o].Holds(p) && table.Height(p.getVector3fMap().cast<double>()) >= 0.005;
    const double kept = static_cast<double>(r.clusters[static_cast<std::size_t>(cluster_of_object[o])].points->size()) /
                        static_cast<double>(above);
    std::printf("%-10s %6zu above-table points in the box, %.2f%% in its cluster\n", objects[o].name.c_str(), above, 100 * kept);
    EXPECT_GT(kept, 0.99) << objects[o].name;
  }
}

// The organised scene and its finite points as an unorganised cloud give the
// same clusters (as pixel sets): exactly when the points keep their order (so
// RANSAC sees the same subsample), to a few points near the table when they
// are reversed (another subsample, a plane a fraction of a millimetre away).
TEST(SegmentClusters, UnorganisedCloudsGiveTheSameClusters) {
  const Cloud scene = LoadKinect("milk_cartoon_all_small_clorox.pcd");
  const TableFrameResult frame = EstimateTableFrame(scene, {});
  ASSERT_TRUE(frame.ok);
  Cloud organised;
  pcl::transformPointCloud(scene, organised, frame.X_WC.cast<float>().matrix());
  std::vector<int> pixel;
  for (std::size_t i = 0; i < organised.size(); ++i)
    if (std::isfinite(organised[i].x)) pixel.push_back(static_cast<int>(i));
  auto unorganised = [&](const std::vector<int>& order) {
    Cloud out;
    for (int i : order) out.push_back(organised[static_cast<std::size_t>(i)]);
    return out;
  };
  // Clusters as sorted pixel sets, in pixel order.
  auto pixels = [](const TableClusters& t, const std::vector<int>& order) {
    std::vector<std::vector<int>> out;
    for (const auto& c : t.clusters) {
      std::vector<int> p;
      for (int i : c) p.push_back(order.empty() ? i : order[static_cast<std::size_t>(i)]);
      std::sort(p.begin(), p.end());
      out.push_back(p);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const TableClusters a = SegmentClusters(organised, {});
  ASSERT_TRUE(a.ok);
  ASSERT_EQ(a.clusters.size(), 3u);
  const auto expected = pixels(a, {});

  const TableClusters same_order = SegmentClusters(unorganised(pixel), {});
  ASSERT_TRUE(same_order.ok);
  EXPECT_EQ(same_order.table_plane_W, a.table_plane_W);
  EXPECT_EQ(pixels(same_order, pixel), expected);

  std::vector<int> reversed(pixel.rbegin(), pixel.rend());
  const TableClusters b = SegmentClusters(unorganised(reversed), {});
  ASSERT_TRUE(b.ok);
  EXPECT_LT((b.table_plane_W - a.table_plane_W).norm(), 1e-3);
  const auto got = pixels(b, reversed);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t c = 0; c < got.size(); ++c) {
    std::vector<int> common;
    std::set_intersection(got[c].begin(), got[c].end(), expected[c].begin(), expected[c].end(), std::back_inserter(common));
    EXPECT_GT(static_cast<double>(common.size()), 0.995 * static_cast<double>(std::max(got[c].size(), expected[c].size())));
  }
}

// ---------------------------------------------------------------------------
// Rendered scenes, measured against pixel labels from separate renders.

enum Label : char { kNothing = 0, kObject = 1, kTable = 2 };

struct RenderedScene {
  CameraIntrinsics k;
  Eigen::Isometry3d X_WC = DefaultCameraPose();
  std::vector<TriangleMesh> meshes;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<RenderItem> Items() const {
    std::vector<RenderItem> items;
    for (std::size_t i = 0; i < meshes.size(); ++i) items.push_back({&meshes[i], poses[i]});
    return items;
  }
};

// Object pixels are those where the objects alone give the scene's depth.
std::vector<Label> LabelPixels(const RenderedScene& s) {
  DepthRenderer scene_renderer(s.k);
  DepthRendererOptions alone;
  alone.draw_table = false;
  DepthRenderer object_renderer(s.k, alone);
  const DepthImage full = scene_renderer.Render(s.Items(), s.X_WC);
  const DepthImage objects = object_renderer.Render(s.Items(), s.X_WC);
  std::vector<Label> labels(full.z.size(), kNothing);
  for (std::size_t i = 0; i < full.z.size(); ++i) {
    if (std::isnan(full.z[i])) continue;
    labels[i] = !std::isnan(objects.z[i]) && objects.z[i] == full.z[i] ? kObject : kTable;
  }
  return labels;
}

// Places a mesh on the table (its lowest point at z = 0) at (x, y) turned by yaw.
Eigen::Isometry3d OnTable(const TriangleMesh& mesh, double x, double y, double yaw_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, -mesh.Min().z());
  return X;
}

struct Quality {
  double recovered = 0, leaked = 0;
  std::size_t points = 0;
};

// With lateral jitter (the gaussian model) a pixel beside the silhouette may
// carry the depth of the surface next to it, so its clean label no longer
// says where its point lies; `ambiguous_band` pixels next to the other label
// are then left out of both counts.
Quality Evaluate(const SegmentationResult& r, const std::vector<Label>& labels, const DepthImage& seen, int ambiguous_band) {
  const int w = seen.width, h = seen.height;
  auto counted = [&](std::size_t i) {
    if (ambiguous_band == 0) return true;
    const int u = static_cast<int>(i % static_cast<std::size_t>(w)), v = static_cast<int>(i / static_cast<std::size_t>(w));
    for (int dv = -ambiguous_band; dv <= ambiguous_band; ++dv) {
      for (int du = -ambiguous_band; du <= ambiguous_band; ++du) {
        const int x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const Label other = labels[static_cast<std::size_t>(y * w + x)];
        if (other != kNothing && other != labels[i]) return false;
      }
    }
    return true;
  };
  std::size_t visible_object = 0, recovered = 0, leaked = 0, kept = 0;
  for (std::size_t i = 0; i < labels.size(); ++i)
    visible_object += labels[i] == kObject && !std::isnan(seen.z[i]) && counted(i);
  for (int index : r.object_indices) {
    const auto i = static_cast<std::size_t>(index);
    if (!counted(i)) continue;
    ++kept;
    recovered += labels[i] == kObject;
    leaked += labels[i] == kTable;
  }
  return {static_cast<double>(recovered) / static_cast<double>(visible_object),
          static_cast<double>(leaked) / static_cast<double>(kept), r.object_indices.size()};
}

struct Case {
  const char* name;
  std::function<TriangleMesh()> mesh;
  double x, y, yaw_deg;
};

std::vector<Case> PaperObjects() {
  return {
      {"book", [] { return MakeBoxMesh(Eigen::Vector3d(0.24, 0.17, 0.03)); }, 0.02, 0.7, 15},
      {"tall_box", [] { return MakeBoxMesh(Eigen::Vector3d(0.1, 0.06, 0.2)); }, -0.05, 0.8, -30},
      {"cylinder", [] { return MakeCylinderMesh(0.035, 0.16); }, 0.1, 0.75, 0},
      {"mustard",
       [] { return LoadMesh(test::SharedDataPath("ycb/YcbMustardBottle/textured_simple_reoriented.obj")); }, 0,
       0.85, 60},
  };
}

TEST(SegmentObject, RenderedScenesRecoverTheObjectWithoutTheTable) {
  for (const Case& c : PaperObjects()) {
    RenderedScene s;
    s.meshes = {c.mesh()};
    s.poses = {OnTable(s.meshes[0], c.x, c.y, c.yaw_deg)};
    const std::vector<Label> labels = LabelPixels(s);
    DepthRenderer renderer(s.k);
    const PushLine line{Eigen::Vector3d(c.x, 0, 0.05), Eigen::Vector3d::UnitY()};
    for (NoiseModel model : {NoiseModel::kNone, NoiseModel::kGaussian, NoiseModel::kKinectV1}) {
      NoiseOptions noise;
      noise.model = model;
      std::mt19937_64 rng(99);
      const DepthImage depth = RenderNoisyDepth(renderer, s.Items(), s.X_WC, noise, rng);
      const SegmentationResult r = SegmentObject(BackProject(depth, s.k, s.X_WC), s.X_WC, line, {});
      ASSERT_TRUE(r.ok) << c.name << " " << ToString(model) << ": " << ToString(r.reason);
      const Quality q = Evaluate(r, labels, depth, model == NoiseModel::kGaussian ? 1 : 0);
      EXPECT_GE(q.recovered, 0.95) << c.name << " " << ToString(model);
      EXPECT_LE(q.leaked, 0.02) << c.name << " " << ToString(model);
      EXPECT_NEAR(r.table_plane_W[2], 1, 1e-4) << c.name << " " << ToString(model);
      // kinect-v1's distortion pattern lifts or sinks the fitted table as a
      // real Kinect's does: by -2.3 to +2.2 mm over 40 scenes of these objects.
      EXPECT_NEAR(r.table_plane_W[3], 0, model == NoiseModel::kKinectV1 ? 3e-3 : 1e-3) << c.name << " " << ToString(model);
      std::printf("%-9s %-10s points %6zu recovered %.4f leaked %.4f clusters %zu\n", c.name, ToString(model).c_str(),
                  q.points, q.recovered, q.leaked, r.clusters.size());
    }
  }
}

TEST(SegmentObject, ThePushLineChoosesAmongObjects) {
  RenderedScene s;
  s.meshes = {MakeBoxMesh(Eigen::Vector3d(0.1, 0.1, 0.2)), MakeCylinderMesh(0.035, 0.16)};
  s.poses = {OnTable(s.meshes[0], -0.18, 0.8, 10), OnTable(s.meshes[1], 0.15, 0.75, 0)};
  DepthRenderer renderer(s.k);
  const Cloud cloud = BackProject(renderer.Render(s.Items(), s.X_WC), s.k, s.X_WC);
  for (int target : {0, 1}) {
    const double x = s.poses[target].translation().x();
    const SegmentationResult r = SegmentObject(cloud, s.X_WC, {Eigen::Vector3d(x, 0, 0.08), Eigen::Vector3d::UnitY()}, {});
    ASSERT_TRUE(r.ok) << ToString(r.reason);
    ASSERT_EQ(r.clusters.size(), 2u);
    Eigen::Vector4d centroid;
    pcl::compute3DCentroid(*r.object.points, centroid);
    EXPECT_NEAR(centroid.x(), x, 0.03) << target;
    EXPECT_LT(r.cluster_line_distance[0], 0.005);
    EXPECT_GT(r.cluster_line_distance[1], 0.15);
  }
}

TEST(SegmentObject, SameInputSameOutput) {
  RenderedScene s;
  s.meshes = {MakeCylinderMesh(0.035, 0.16)};
  s.poses = {OnTable(s.meshes[0], 0, 0.8, 0)};
  DepthRenderer renderer(s.k);
  NoiseOptions noise;
  std::mt19937_64 rng(5);
  const Cloud cloud = BackProject(RenderNoisyDepth(renderer, s.Items(), s.X_WC, noise, rng), s.k, s.X_WC);
  const PushLine line{Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::UnitY()};
  const SegmentationResult a = SegmentObject(cloud, s.X_WC, line, {});
  const SegmentationResult b = SegmentObject(cloud, s.X_WC, line, {});
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.object_indices, b.object_indices);
  EXPECT_EQ(a.table_plane_W, b.table_plane_W);
  // The object cloud is the input's points at those indices, with the VIEWPOINT.
  ASSERT_EQ(a.object.points->size(), a.object_indices.size());
  for (std::size_t i = 0; i < a.object_indices.size(); ++i) {
    EXPECT_EQ((*a.object.points)[i].getVector3fMap(), cloud[static_cast<std::size_t>(a.object_indices[i])].getVector3fMap());
  }
  EXPECT_TRUE(a.object.X_WC.isApprox(s.X_WC));
  // output_leaf thins the clouds but keeps the full-resolution indices.
  SegmentationOptions thin;
  thin.output_leaf = 0.01;
  const SegmentationResult c = SegmentObject(cloud, s.X_WC, line, thin);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(c.object_indices, a.object_indices);
  EXPECT_LT(c.object.points->size(), a.object.points->size() / 4);
  EXPECT_GT(c.object.points->size(), 20u);
}

// ---------------------------------------------------------------------------
// Two objects side by side along x_W, a few centimetres apart.

// A gap scene: two objects side by side along x_W, the first one's +x side
// `gap` from the second one's -x side. `boxes` gives an 8 × 6 × 12 cm box
// and a 6 × 8 × 15 cm box, faces parallel; otherwise the second object is a
// 7 cm × 16 cm cylinder. The gap's middle is at x = 0.05 (slightly off the
// optical axis, so the second object's inner side is in view) and `distance`
// from the camera, which is 0.6 m above the table on the z axis of W and
// looks at it.
RenderedScene GapScene(double gap, double distance, bool boxes) {
  RenderedScene s;
  const double x = 0.05, height = 0.6, z_mid = 0.06;
  const double y = std::sqrt(distance * distance - (height - z_mid) * (height - z_mid));
  s.X_WC = LookAtCameraPose(Eigen::Vector3d(0, 0, height), Eigen::Vector3d(x, y, z_mid));
  s.meshes = {MakeBoxMesh(Eigen::Vector3d(0.08, 0.06, 0.12)),
              boxes ? MakeBoxMesh(Eigen::Vector3d(0.06, 0.08, 0.15)) : MakeCylinderMesh(0.035, 0.16)};
  const double half_width = boxes ? 0.03 : 0.035;
  s.poses = {OnTable(s.meshes[0], x - gap / 2 - 0.04, y, 0), OnTable(s.meshes[1], x + gap / 2 + half_width, y, 0)};
  return s;
}

// Pixel labels from renders of each object alone: object i where object i
// alone gives the scene's depth, -1 elsewhere (table, nothing).
std::vector<int> LabelObjects(const RenderedScene& s) {
  DepthRenderer scene_renderer(s.k);
  DepthRendererOptions alone;
  alone.draw_table = false;
  DepthRenderer object_renderer(s.k, alone);
  const DepthImage full = scene_renderer.Render(s.Items(), s.X_WC);
  std::vector<int> labels(full.z.size(), -1);
  for (std::size_t o = 0; o < s.meshes.size(); ++o) {
    const DepthImage only = object_renderer.Render({{&s.meshes[o], s.poses[o]}}, s.X_WC);
    for (std::size_t i = 0; i < full.z.size(); ++i)
      if (!std::isnan(full.z[i]) && only.z[i] == full.z[i]) labels[i] = static_cast<int>(o);
  }
  return labels;
}

struct ObjectQuality {
  bool own_cluster = false;  // its best cluster is no other object's best cluster
  double kept = 0;           // share of its above-table points in its best cluster
  double from_other = 0;     // share of that cluster's points labelled as another object
  double from_table = 0;     // share of that cluster's points labelled table
};

// Each object's best cluster is the one holding most of its above-table
// points (the points SegmentClusters could cluster: valid, in the workspace,
// at least object_min_height above the fitted plane).
std::vector<ObjectQuality> EvaluateObjects(const Cloud& cloud, const TableClusters& found, const std::vector<int>& labels,
                                           int objects, const SegmentationOptions& options) {
  std::vector<std::size_t> above(static_cast<std::size_t>(objects), 0);
  const Eigen::Vector4d n = found.table_plane_W;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    if (labels[i] < 0 || !std::isfinite(p.x)) continue;
    const Eigen::Array3d a = p.getVector3fMap().cast<double>().array();
    if ((a < options.workspace_min_W.array()).any() || (a > options.workspace_max_W.array()).any()) continue;
    if (n.head<3>().dot(a.matrix()) + n[3] >= options.object_min_height) ++above[static_cast<std::size_t>(labels[i])];
  }
  std::vector<ObjectQuality> out(static_cast<std::size_t>(objects));
  std::vector<std::size_t> best(static_cast<std::size_t>(objects), found.clusters.size());
  for (int o = 0; o < objects; ++o) {
    std::size_t most = 0;
    for (std::size_t c = 0; c < found.clusters.size(); ++c) {
      std::size_t mine = 0, other = 0, table = 0;
      for (int i : found.clusters[c]) {
        const int l = labels[static_cast<std::size_t>(i)];
        mine += l == o;
        other += l >= 0 && l != o;
        table += l < 0;
      }
      if (mine <= most) continue;
      most = mine;
      best[static_cast<std::size_t>(o)] = c;
      ObjectQuality& q = out[static_cast<std::size_t>(o)];
      q.kept = static_cast<double>(mine) / static_cast<double>(above[static_cast<std::size_t>(o)]);
      q.from_other = static_cast<double>(other) / static_cast<double>(found.clusters[c].size());
      q.from_table = static_cast<double>(table) / static_cast<double>(found.clusters[c].size());
    }
  }
  for (int o = 0; o < objects; ++o) {
    out[static_cast<std::size_t>(o)].own_cluster =
        best[static_cast<std::size_t>(o)] < found.clusters.size() &&
        std::count(best.begin(), best.end(), best[static_cast<std::size_t>(o)]) == 1;
  }
  return out;
}

// PCL's EuclideanClusterExtraction, with the same tolerance and minimum
// size, on the points SegmentClusters calls above the table (the workspace
// points at least object_min_height above `table`, its plane plus local
// correction), then the same flat-patch filter. Returns the cluster
// centroids. The table model is ours on both sides on purpose: this compares
// the clustering, not two RANSAC planes (against PCL's plane alone, table
// points lifted by kinect-v1's low-frequency error would add clusters).
std::vector<Eigen::Vector3d> PclClusterCentroids(const Cloud& cloud_W, const SegmentationOptions& options,
                                                 const TableSurface& table) {
  auto above = std::make_shared<Cloud>();
  for (const auto& p : cloud_W) {
    if (!std::isfinite(p.x)) continue;
    const Eigen::Array3d a = p.getVector3fMap().cast<double>().array();
    if ((a < options.workspace_min_W.array()).any() || (a > options.workspace_max_W.array()).any()) continue;
    if (table.Height(a.matrix()) >= options.object_min_height) above->push_back(p);
  }
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ece;
  ece.setClusterTolerance(0.02);  // PCL's table-top recipe, the reference the issue names
  ece.setMinClusterSize(options.min_cluster_points);
  ece.setMaxClusterSize(static_cast<int>(options.max_cluster_points));
  ece.setInputCloud(above);
  std::vector<pcl::PointIndices> found;
  ece.extract(found);
  std::vector<Eigen::Vector3d> centroids;
  for (const auto& c : found) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double highest = -1;
    for (int i : c.indices) {
      const Eigen::Vector3d p = (*above)[static_cast<std::size_t>(i)].getVector3fMap().cast<double>();
      sum += p;
      highest = std::max(highest, table.Height(p));
    }
    if (highest >= options.min_cluster_height) centroids.push_back(sum / static_cast<double>(c.indices.size()));
  }
  return centroids;
}

Eigen::Vector3d Centroid(const Cloud& cloud, const std::vector<int>& indices) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i : indices) sum += cloud[static_cast<std::size_t>(i)].getVector3fMap().cast<double>();
  return sum / static_cast<double>(indices.size());
}

// The largest distance from one of ours to the nearest PCL centroid.
double WorstCentroidDistance(const std::vector<Eigen::Vector3d>& ours, const std::vector<Eigen::Vector3d>& pcl) {
  double worst = 0;
  for (const Eigen::Vector3d& c : ours) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& r : pcl) nearest = std::min(nearest, (c - r).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

// Must separate (issue 15): from 2.5 cm at every distance, and from 2 cm at
// 0.7 and 1.0 m, where kinect-v1's noise on the facing edges stays under the
// 2 mm between the gap and the 1.8 cm cluster tolerance.
bool MustSeparate(double gap, double distance) {
  return gap >= 0.025 - 1e-9 || (gap >= 0.02 - 1e-9 && distance <= 1.0 + 1e-9);
}

TEST(SegmentClusters, NeighbouringObjectsComeOutSeparately) {
  const SegmentationOptions options;
  int scene = 0;
  std::printf("pair     gap[cm] dist[m] separated  kept A   kept B  other A  other B  table A  table B  clusters  pcl  "
              "pcl_centroid[mm]\n");
  for (bool boxes : {true, false}) {
    for (double distance : {0.7, 1.0, 1.3}) {
      for (double gap : {0.015, 0.02, 0.025, 0.03, 0.04}) {
        const RenderedScene s = GapScene(gap, distance, boxes);
        const std::vector<int> labels = LabelObjects(s);
        DepthRenderer renderer(s.k);
        std::mt19937_64 rng(1000 + scene++);
        const DepthImage depth = RenderNoisyDepth(renderer, s.Items(), s.X_WC, NoiseOptions{}, rng);
        const Cloud cloud = BackProject(depth, s.k, s.X_WC);
        const TableClusters found = SegmentClusters(cloud, options);
        ASSERT_TRUE(found.ok) << ToString(found.reason);
        const std::vector<ObjectQuality> q = EvaluateObjects(cloud, found, labels, 2, options);
        std::vector<Eigen::Vector3d> ours;
        for (const auto& c : found.clusters) ours.push_back(Centroid(cloud, c));
        const std::vector<Eigen::Vector3d> pcl = PclClusterCentroids(cloud, options, found.table_surface);
        const bool separated = q[0].own_cluster && q[1].own_cluster;
        std::printf("%-8s %7.1f %7.1f %9s %7.2f%% %7.2f%% %7.2f%% %7.2f%% %7.2f%% %7.2f%% %9zu %4zu %8.2f\n",
                    boxes ? "box-box" : "box-cyl", gap * 100, distance, separated ? "yes" : "no", 100 * q[0].kept,
                    100 * q[1].kept, 100 * q[0].from_other, 100 * q[1].from_other, 100 * q[0].from_table,
                    100 * q[1].from_table, found.clusters.size(), pcl.size(), 1e3 * WorstCentroidDistance(ours, pcl));
        const std::string where = std::string(boxes ? "two boxes" : "box and cylinder") + ", gap " +
                                  std::to_string(gap) + " m at " + std::to_string(distance) + " m";
        if (MustSeparate(gap, distance)) {
          EXPECT_TRUE(separated) << where;
          for (int o = 0; o < 2; ++o) {
            EXPECT_GE(q[static_cast<std::size_t>(o)].kept, 0.95) << where << ", object " << o;
            EXPECT_LE(q[static_cast<std::size_t>(o)].from_other, 0.01) << where << ", object " << o;
          }
        }
        if (gap >= 0.025 - 1e-9) {
          EXPECT_EQ(found.clusters.size(), pcl.size()) << where;
          EXPECT_LT(WorstCentroidDistance(ours, pcl), 0.01) << where;
        }
      }
    }
  }
}

// A push line 5 mm beside the front box and through the box behind it: both
// are within line_tie_distance, so the front one (nearer the camera, the one
// the fingertip reaches first) is the object; without the tie band the box
// behind, nearer the line, would be.
TEST(SegmentObject, ATieGoesToTheClusterNearerTheCamera) {
  RenderedScene s;
  s.meshes = {MakeBoxMesh(Eigen::Vector3d(0.1, 0.06, 0.1)), MakeBoxMesh(Eigen::Vector3d(0.15, 0.06, 0.2))};
  s.poses = {OnTable(s.meshes[0], 0, 0.65, 0), OnTable(s.meshes[1], 0.025, 0.85, 0)};
  DepthRenderer renderer(s.k);
  const Cloud cloud = BackProject(renderer.Render(s.Items(), s.X_WC), s.k, s.X_WC);
  const PushLine line{Eigen::Vector3d(0.055, 0, 0.05), Eigen::Vector3d::UnitY()};
  auto centre_y = [](const features::ObjectCloud& c) {
    Eigen::Vector4d centroid;
    pcl::compute3DCentroid(*c.points, centroid);
    return centroid.y();
  };
  const SegmentationResult tied = SegmentObject(cloud, s.X_WC, line, {});
  ASSERT_TRUE(tied.ok) << ToString(tied.reason);
  ASSERT_EQ(tied.clusters.size(), 2u);
  EXPECT_NEAR(tied.cluster_line_distance[0], 0.005, 0.002);  // the front box
  EXPECT_LT(tied.cluster_line_distance[1], 0.002);           // the box behind
  EXPECT_LT(tied.cluster_camera_distance[0], tied.cluster_camera_distance[1]);
  EXPECT_LT(centre_y(tied.object), 0.7);
  EXPECT_EQ(tied.object_indices, tied.cluster_indices[0]);
  SegmentationOptions strict;
  strict.line_tie_distance = 0.001;
  const SegmentationResult nearest = SegmentObject(cloud, s.X_WC, line, strict);
  ASSERT_TRUE(nearest.ok) << ToString(nearest.reason);
  EXPECT_GT(centre_y(nearest.object), 0.8);
  EXPECT_EQ(nearest.cluster_indices[0], tied.cluster_indices[1]);
}

// A plate hovering 3 cm over a box (a part whose connection the camera does
// not see) joins the box; the top of a tall box whose lower part hides
// behind a low box in front does not stand on the table either, but lies
// outside the low box's footprint and stays apart.
TEST(SegmentClusters, FloatingPartsJoinTheClusterTheyAreOver) {
  RenderedScene s;
  s.meshes = {MakeBoxMesh(Eigen::Vector3d(0.1, 0.08, 0.1)), MakeBoxMesh(Eigen::Vector3d(0.08, 0.06, 0.01))};
  s.poses = {OnTable(s.meshes[0], 0, 0.75, 0), OnTable(s.meshes[1], 0, 0.75, 0)};
  s.poses[1].translation().z() = 0.135;  // 3 cm over the box's top
  DepthRenderer renderer(s.k);
  const Cloud hover = BackProject(renderer.Render(s.Items(), s.X_WC), s.k, s.X_WC);
  const std::vector<int> labels = LabelObjects(s);
  SegmentationOptions apart;
  apart.join_floating_parts = false;
  const TableClusters joined = SegmentClusters(hover, {});
  const TableClusters split = SegmentClusters(hover, apart);
  ASSERT_TRUE(joined.ok && split.ok);
  EXPECT_EQ(split.clusters.size(), 2u);
  ASSERT_EQ(joined.clusters.size(), 1u);
  std::vector<int> plate_and_box;
  for (const auto& c : split.clusters) plate_and_box.insert(plate_and_box.end(), c.begin(), c.end());
  std::sort(plate_and_box.begin(), plate_and_box.end());
  EXPECT_EQ(joined.clusters[0], plate_and_box);
  const auto plate_points = std::count_if(joined.clusters[0].begin(), joined.clusters[0].end(),
                                          [&](int i) { return labels[static_cast<std::size_t>(i)] == 1; });
  EXPECT_GT(plate_points, 500);

  RenderedScene hidden;
  hidden.meshes = {MakeBoxMesh(Eigen::Vector3d(0.2, 0.05, 0.12)), MakeBoxMesh(Eigen::Vector3d(0.08, 0.06, 0.3))};
  hidden.poses = {OnTable(hidden.meshes[0], 0, 0.6, 0), OnTable(hidden.meshes[1], 0, 0.68, 0)};
  const Cloud behind = BackProject(renderer.Render(hidden.Items(), hidden.X_WC), hidden.k, hidden.X_WC);
  const TableClusters found = SegmentClusters(behind, {});
  ASSERT_TRUE(found.ok);
  ASSERT_EQ(found.clusters.size(), 2u);
  double lowest_of_tall = 1;
  for (const auto& c : found.clusters) {
    Eigen::Array3d lo = Eigen::Array3d::Constant(1), hi = -lo;
    for (int i : c) {
      lo = lo.min(behind[static_cast<std::size_t>(i)].getArray3fMap().cast<double>());
      hi = hi.max(behind[static_cast<std::size_t>(i)].getArray3fMap().cast<double>());
    }
    if (hi.z() > 0.2) lowest_of_tall = lo.z();
  }
  EXPECT_GT(lowest_of_tall, 0.05);  // it floats: its lower part is hidden
}

// ---------------------------------------------------------------------------
// Expected failures and bad input.

TEST(OpticalAxisLine, RunsFromTheCameraThroughTheTablePointItLooksAt) {
  const PushLine axis = OpticalAxisLine(DefaultCameraPose(0.6, 0.75));
  EXPECT_NEAR((axis.point_W - Eigen::Vector3d(0, 0, 0.6)).norm(), 0, 1e-12);
  // Towards (0, 0.75, 0): (0, 0.75, -0.6) / 0.96047.
  const Eigen::Vector3d expected = Eigen::Vector3d(0, 0.75, -0.6) / std::sqrt(0.75 * 0.75 + 0.6 * 0.6);
  EXPECT_NEAR((axis.direction_W - expected).norm(), 0, 1e-12);
}

TEST(SegmentObject, NoObjectInView) {
  RenderedScene s;
  DepthRenderer renderer(s.k);
  const Cloud table_only = BackProject(renderer.Render({}, s.X_WC), s.k, s.X_WC);
  const SegmentationResult r = SegmentObject(table_only, s.X_WC, {}, {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(ToString(r.reason), "no_object_in_view");
  EXPECT_NEAR(r.table_plane_W[2], 1, 1e-6);  // the table was found
  EXPECT_NEAR(r.table_plane_W[3], 0, 1e-6);
  EXPECT_TRUE(r.clusters.empty());
  // An object outside the workspace is not in view either.
  RenderedScene far = s;
  far.meshes = {MakeBoxMesh(Eigen::Vector3d(0.1, 0.1, 0.2))};
  far.poses = {OnTable(far.meshes[0], 0.62, 0.8, 0)};  // beyond |x| <= 0.5
  const Cloud aside = BackProject(renderer.Render(far.Items(), far.X_WC), far.k, far.X_WC);
  EXPECT_EQ(ToString(SegmentObject(aside, s.X_WC, {}, {}).reason), "no_object_in_view");
}

TEST(SegmentObject, NoTablePlane) {
  // Random points filling the workspace volume: no plane holds 10 % of them.
  std::mt19937_64 rng(17);
  Cloud volume;
  for (int i = 0; i < 20000; ++i) {
    const double a = (rng() >> 11) * 0x1.0p-53, b = (rng() >> 11) * 0x1.0p-53, c = (rng() >> 11) * 0x1.0p-53;
    volume.push_back(pcl::PointXYZ(static_cast<float>(a - 0.5), static_cast<float>(0.3 + 1.2 * b),
                                   static_cast<float>(-0.05 + 0.55 * c)));
  }
  EXPECT_EQ(ToString(SegmentObject(volume, DefaultCameraPose(), {}, {}).reason), "no_table_plane");
  // A wall facing the camera and nothing else: a plane, but not a table.
  RenderedScene s;
  s.X_WC = LookAtCameraPose(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, 1, 0.3));
  s.meshes = {MakeBoxMesh(Eigen::Vector3d(3, 0.1, 3))};
  s.poses = {Eigen::Isometry3d(Eigen::Translation3d(0, 1.05, 0.25))};
  DepthRendererOptions no_table;
  no_table.draw_table = false;
  DepthRenderer renderer(s.k, no_table);
  const Cloud wall = BackProject(renderer.Render(s.Items(), s.X_WC), s.k, s.X_WC);
  EXPECT_EQ(ToString(SegmentObject(wall, s.X_WC, {}, {}).reason), "no_table_plane");
  // The same wall seen as a camera-frame cloud.
  Cloud wall_C;
  pcl::transformPointCloud(wall, wall_C, s.X_WC.inverse().cast<float>().matrix());
  EXPECT_EQ(ToString(EstimateTableFrame(wall_C, {}).reason), "no_table_plane");
  EXPECT_EQ(ToString(SegmentCameraCloud(wall_C, std::nullopt, {}).reason), "no_table_plane");
  // And nothing at all.
  EXPECT_EQ(ToString(SegmentObject(Cloud(), DefaultCameraPose(), {}, {}).reason), "empty_workspace");
  EXPECT_EQ(ToString(EstimateTableFrame(Cloud(), {}).reason), "no_table_plane");
}

TEST(SegmentationOptions, BadValuesNameTheField) {
  auto error = [](const SegmentationOptions& o) -> std::string {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  SegmentationOptions o;
  EXPECT_EQ(error(o), "");
  o.cluster_tolerance = 0.0005;
  EXPECT_EQ(error(o), "segmentation options: cluster_tolerance must be >= 0.001, got 0.0005");
  o = {};
  o.line_tie_distance = -0.01;
  EXPECT_EQ(error(o), "segmentation options: line_tie_distance must be >= 0, got -0.01");
  o = {};
  o.workspace_max_W.z() = -1;
  EXPECT_EQ(error(o), "segmentation options: workspace_min_W must be below workspace_max_W on every axis, axis 2 has "
                      "-0.05 and -1");
  o = {};
  o.plane_distance_threshold = 0;
  EXPECT_EQ(error(o), "segmentation options: plane_distance_threshold must be > 0, got 0");
  o = {};
  o.min_table_fraction = 0;
  EXPECT_EQ(error(o), "segmentation options: min_table_fraction must be in (0, 1], got 0");
  TableFrameOptions t;
  t.max_depth = 0.1;
  EXPECT_THROW(t.Validate(), std::invalid_argument);
  EXPECT_THROW(EstimateTableFrame(Cloud(), t), std::invalid_argument);
  EXPECT_THROW(SegmentObject(Cloud(), DefaultCameraPose(), {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace agpush::sim
