// Depth rendering, back-projection and segmentation per second per core at
// 640×480, for the paper's object sizes (generated meshes) and a YCB mesh.
//
//   build/tests/bench/render_bench [--benchmark_filter=...]
//
// llvmpipe rasterises on the benchmark thread (LP_NUM_THREADS=0), so the
// wall-clock rates are per core. The closing table gives the rate of each
// step and checks the goal (>= 60/s/core render to segmented cloud);
// the ratio table compares agpush's segmentation with PCL's stock pipeline on
// the same full 640×480 cloud, and its point-level clustering with the 1 cm
// voxel-centroid clustering it replaced (kept here as the baseline), on the
// above-table points of the box scene and of PCL's real milk scene.

#include "ratio_reporter.h"

#include "agpush/sim/back_projection.h"
#include "agpush/sim/depth_noise.h"
#include "agpush/sim/depth_renderer.h"
#include "agpush/sim/euclidean_clustering.h"
#include "agpush/sim/primitive_meshes.h"
#include "agpush/sim/projector_shadows.h"
#include "agpush/sim/segmentation.h"

#include <benchmark/benchmark.h>
#include <pcl/common/transforms.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/io/pcd_io.h>
#include <pcl/search/octree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>

namespace agpush::bench {
namespace {

using sim::DepthImage;
using sim::NoiseModel;
using sim::NoiseOptions;

constexpr int kObjects = 4;
const char* kObjectNames[kObjects] = {"book", "box", "cylinder", "mustard"};

struct Scene {
  sim::TriangleMesh mesh;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  sim::PushLine line;
  std::vector<sim::RenderItem> Items() const { return {{&mesh, X_WM}}; }
};

const Scene& GetScene(int which) {
  static std::unique_ptr<Scene> scenes[kObjects];
  if (!scenes[which]) {
    auto s = std::make_unique<Scene>();
    switch (which) {
      case 0: s->mesh = sim::MakeBoxMesh(Eigen::Vector3d(0.24, 0.17, 0.03)); break;  // book
      case 1: s->mesh = sim::MakeBoxMesh(Eigen::Vector3d(0.1, 0.06, 0.2)); break;    // 0.2 m tall box
      case 2: s->mesh = sim::MakeCylinderMesh(0.035, 0.16); break;                     // 7 cm × 16 cm
      default:
        s->mesh = sim::LoadMesh(std::string(AGPUSH_SHARED_DIR) + "/data/ycb/YcbMustardBottle/textured_simple_reoriented.obj");
    }
    s->X_WM.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    s->X_WM.translation() = Eigen::Vector3d(0.02, 0.78, -s->mesh.Min().z());
    s->line = {Eigen::Vector3d(0.02, 0, 0.05), Eigen::Vector3d::UnitY()};
    scenes[which] = std::move(s);
  }
  return *scenes[which];
}

sim::DepthRenderer& Renderer() {
  static sim::DepthRenderer renderer{sim::CameraIntrinsics{}};
  return renderer;
}

const Eigen::Isometry3d& CameraPose() {
  static const Eigen::Isometry3d X_WC = sim::DefaultCameraPose();
  return X_WC;
}

void Render(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    DepthImage d = Renderer().Render(s.Items(), CameraPose());
    benchmark::DoNotOptimize(d.z.data());
  }
}

void RenderBackProject(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const auto cloud = sim::BackProject(Renderer().Render(s.Items(), CameraPose()), Renderer().intrinsics(), CameraPose());
    benchmark::DoNotOptimize(cloud.data());
  }
}

void RenderSegment(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const auto cloud = sim::BackProject(Renderer().Render(s.Items(), CameraPose()), Renderer().intrinsics(), CameraPose());
    const auto r = sim::SegmentObject(cloud, CameraPose(), s.line, {});
    if (!r.ok) state.SkipWithError(ToString(r.reason).c_str());
    benchmark::DoNotOptimize(r.object.points.get());
  }
}

void KinectRenderSegment(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const NoiseOptions noise;  // kinect-v1
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    const DepthImage d = sim::RenderNoisyDepth(Renderer(), s.Items(), CameraPose(), noise, rng);
    const auto r = sim::SegmentObject(sim::BackProject(d, Renderer().intrinsics(), CameraPose()), CameraPose(), s.line, {});
    if (!r.ok) state.SkipWithError(ToString(r.reason).c_str());
    benchmark::DoNotOptimize(r.object.points.get());
  }
}

// kinect-v1's render + noise, the step whose cost part B of the noise work
// cut: RenderNoisyDepth (one render; shadows from the image, row by row)
// against the way it was done before, a second render from the projector
// (RenderedProjectorShadowMask) feeding the same noise.
void KinectRenderNoise(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const NoiseOptions noise;
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    const DepthImage d = sim::RenderNoisyDepth(Renderer(), s.Items(), CameraPose(), noise, rng);
    benchmark::DoNotOptimize(d.z.data());
  }
}

// range(1) = 1: also without the correlated parts, i.e. kinect-v1 as it was
// before both changes (the pixels are bit-identical to that code).
void KinectRenderNoiseTwoRenders(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  NoiseOptions noise;
  if (state.range(1) == 1) noise.matching_noise_per_slope = noise.distortion_sigma_px = 0;
  const sim::CameraIntrinsics projector = sim::ProjectorIntrinsics(Renderer().intrinsics(), noise);
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    const DepthImage clean = Renderer().Render(s.Items(), CameraPose());
    const DepthImage lit = Renderer().Render(s.Items(), sim::ProjectorPose(CameraPose(), noise), projector);
    const auto shadowed = sim::RenderedProjectorShadowMask(clean, lit, Renderer().intrinsics(), noise);
    const DepthImage d = sim::ApplyDepthNoise(clean, shadowed, Renderer().intrinsics(), noise, rng);
    benchmark::DoNotOptimize(d.z.data());
  }
}

// The parts on their own, on the box scene: the noise models (3 = kinect-v1
// without its correlated parts, the model before its calibration), and the
// two ways to find the shadows.
void NoiseOnly(benchmark::State& state) {
  const Scene& s = GetScene(1);
  NoiseOptions noise;
  noise.model = static_cast<NoiseModel>(std::min<std::int64_t>(state.range(0), 2));
  if (state.range(0) == 3) noise.matching_noise_per_slope = noise.distortion_sigma_px = 0;
  const DepthImage clean = Renderer().Render(s.Items(), CameraPose());
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    DepthImage d = sim::ApplyDepthNoise(clean, Renderer().intrinsics(), noise, rng);
    benchmark::DoNotOptimize(d.z.data());
  }
  state.SetLabel(sim::ToString(noise.model) + (state.range(0) == 3 ? " uncalibrated" : ""));
}

void ShadowsRowSweep(benchmark::State& state) {
  const DepthImage clean = Renderer().Render(GetScene(1).Items(), CameraPose());
  for (auto _ : state) {
    const auto shadowed = sim::ProjectorShadowMask(clean, Renderer().intrinsics(), NoiseOptions{});
    benchmark::DoNotOptimize(shadowed.data());
  }
}

void ShadowsProjectorRender(benchmark::State& state) {
  const NoiseOptions noise;
  const sim::CameraIntrinsics projector = sim::ProjectorIntrinsics(Renderer().intrinsics(), noise);
  const DepthImage clean = Renderer().Render(GetScene(1).Items(), CameraPose());
  for (auto _ : state) {
    const DepthImage lit = Renderer().Render(GetScene(1).Items(), sim::ProjectorPose(CameraPose(), noise), projector);
    const auto shadowed = sim::RenderedProjectorShadowMask(clean, lit, Renderer().intrinsics(), noise);
    benchmark::DoNotOptimize(shadowed.data());
  }
}

const pcl::PointCloud<pcl::PointXYZ>& BoxCloud() {
  static const auto cloud = sim::BackProject(Renderer().Render(GetScene(1).Items(), CameraPose()),
                                             Renderer().intrinsics(), CameraPose());
  return cloud;
}

void SegmentOnly(benchmark::State& state) {
  for (auto _ : state) {
    const auto r = sim::SegmentObject(BoxCloud(), CameraPose(), GetScene(1).line, {});
    benchmark::DoNotOptimize(r.object.points.get());
  }
}

// The kinect-v1 cloud of the box scene (noise seed 1).
const pcl::PointCloud<pcl::PointXYZ>& KinectBoxCloud() {
  static const auto cloud = [] {
    std::mt19937_64 rng(1);
    const DepthImage d = sim::RenderNoisyDepth(Renderer(), GetScene(1).Items(), CameraPose(), NoiseOptions{}, rng);
    return sim::BackProject(d, Renderer().intrinsics(), CameraPose());
  }();
  return cloud;
}

void SegmentKinectOnly(benchmark::State& state) {
  for (auto _ : state) {
    const auto r = sim::SegmentObject(KinectBoxCloud(), CameraPose(), GetScene(1).line, {});
    if (!r.ok) state.SkipWithError(ToString(r.reason).c_str());
    benchmark::DoNotOptimize(r.object.points.get());
  }
}

// The above-the-table test of the kinect-v1 box scene: Arg(0) tests every
// workspace point against TableSurface::Offset (what segmentation did
// before), Arg(1) is PointsAboveSurface, which must return the same points.
void AboveTable(benchmark::State& state) {
  const auto& cloud = KinectBoxCloud();
  const sim::SegmentationOptions options;
  const sim::TableClusters found = sim::SegmentClusters(cloud, options);
  std::vector<int> workspace;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Array3d p = cloud[i].getArray3fMap().cast<double>();
    if (p.isFinite().all() && (p >= options.workspace_min_W.array()).all() && (p <= options.workspace_max_W.array()).all())
      workspace.push_back(static_cast<int>(i));
  }
  const sim::TableSurface& table = found.table_surface;
  const Eigen::Vector4d n = found.table_plane_W;
  auto per_point = [&] {
    std::vector<int> above;
    for (int i : workspace) {
      const auto& p = cloud[static_cast<std::size_t>(i)];
      const double h = n[0] * p.x + n[1] * p.y + n[2] * p.z + n[3];
      if (h - table.Offset(p.getVector3fMap().cast<double>()) >= options.object_min_height) above.push_back(i);
    }
    return above;
  };
  if (per_point() != sim::PointsAboveSurface(table, n, cloud, workspace, options.object_min_height))
    state.SkipWithError("PointsAboveSurface differs from the per-point test");
  for (auto _ : state) {
    const std::vector<int> above =
        state.range(0) == 0 ? per_point() : sim::PointsAboveSurface(table, n, cloud, workspace, options.object_min_height);
    benchmark::DoNotOptimize(above.data());
  }
}

// PCL's real 640×480 Kinect scene with a milk carton and two bottles, carried
// into its fitted table frame.
struct RealScene {
  pcl::PointCloud<pcl::PointXYZ> cloud_W;
  Eigen::Isometry3d X_WC;
  sim::PushLine line;  // the optical axis, as SegmentCameraCloud uses without a push
};

const RealScene& MilkScene() {
  static const RealScene scene = [] {
    pcl::PointCloud<pcl::PointXYZ> cloud_C;
    pcl::io::loadPCDFile(std::string(AGPUSH_SHARED_DIR) + "/data/kinect/milk_cartoon_all_small_clorox.pcd", cloud_C);
    const sim::TableFrameResult frame = sim::EstimateTableFrame(cloud_C, {});
    RealScene s;
    pcl::transformPointCloud(cloud_C, s.cloud_W, frame.X_WC.cast<float>().matrix());
    s.X_WC = frame.X_WC;
    s.line = {frame.X_WC.translation(), frame.X_WC.linear().col(2)};
    return s;
  }();
  return scene;
}

void SegmentRealOnly(benchmark::State& state) {
  const RealScene& s = MilkScene();
  for (auto _ : state) {
    const auto r = sim::SegmentObject(s.cloud_W, s.X_WC, s.line, {});
    if (!r.ok) state.SkipWithError(ToString(r.reason).c_str());
    benchmark::DoNotOptimize(r.object.points.get());
  }
}

// The input of the clustering step: the workspace points at least 5 mm above
// z = 0 of W (the box scene's table; the milk scene's fitted one to 2.4 mm).
const std::vector<int>& AboveTable(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  static std::map<const void*, std::vector<int>> cache;
  std::vector<int>& above = cache[&cloud];
  if (above.empty()) {
    const sim::SegmentationOptions o;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3d p = cloud[i].getVector3fMap().cast<double>();
      if (p.allFinite() && (p.array() >= o.workspace_min_W.array()).all() &&
          (p.array() <= o.workspace_max_W.array()).all() && p.z() >= o.object_min_height)
        above.push_back(static_cast<int>(i));
    }
  }
  return above;
}

const pcl::PointCloud<pcl::PointXYZ>& ClusterInput(int which) {
  return which == 0 ? BoxCloud() : which == 1 ? KinectBoxCloud() : MilkScene().cloud_W;
}

void ClusterPoints(benchmark::State& state) {
  const auto& cloud = ClusterInput(static_cast<int>(state.range(0)));
  const std::vector<int>& above = AboveTable(cloud);
  std::size_t clusters = 0;
  for (auto _ : state) {
    const auto c = sim::EuclideanClusters(cloud, above, {});
    clusters = c.size();
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["points"] = static_cast<double>(above.size());
  state.counters["clusters"] = static_cast<double>(clusters);
}

// The baseline: the clustering SegmentObject used before point-level
// clusters. PCL's Euclidean clustering (2 cm, octree search) of the
// centroids of a 1 cm voxel grid, each point following its voxel.
void ClusterVoxelCentroids(benchmark::State& state) {
  const auto& cloud = ClusterInput(static_cast<int>(state.range(0)));
  const std::vector<int>& above = AboveTable(cloud);
  const double leaf = 0.01, tolerance = 0.02;
  std::size_t clusters = 0;
  for (auto _ : state) {
    constexpr std::int64_t kOffset = 1 << 20;
    std::vector<std::pair<std::int64_t, int>> keyed(above.size());
    for (std::size_t n = 0; n < above.size(); ++n) {
      const auto& p = cloud[static_cast<std::size_t>(above[n])];
      const auto i = static_cast<std::int64_t>(std::floor(p.x / leaf)) + kOffset;
      const auto j = static_cast<std::int64_t>(std::floor(p.y / leaf)) + kOffset;
      const auto k = static_cast<std::int64_t>(std::floor(p.z / leaf)) + kOffset;
      keyed[n] = {(i << 42) | (j << 21) | k, static_cast<int>(n)};
    }
    std::sort(keyed.begin(), keyed.end());
    auto centroids = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::vector<int> voxel_of_point(above.size());
    for (std::size_t start = 0; start < keyed.size();) {
      std::size_t end = start;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (; end < keyed.size() && keyed[end].first == keyed[start].first; ++end) {
        sum += cloud[static_cast<std::size_t>(above[static_cast<std::size_t>(keyed[end].second)])].getVector3fMap().cast<double>();
        voxel_of_point[static_cast<std::size_t>(keyed[end].second)] = static_cast<int>(centroids->size());
      }
      const Eigen::Vector3f c = (sum / static_cast<double>(end - start)).cast<float>();
      centroids->push_back(pcl::PointXYZ(c.x(), c.y(), c.z()));
      start = end;
    }
    const auto tree = std::make_shared<pcl::search::Octree<pcl::PointXYZ>>(tolerance);
    tree->setInputCloud(centroids);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
    extraction.setClusterTolerance(tolerance);
    extraction.setMinClusterSize(1);
    extraction.setMaxClusterSize(std::numeric_limits<int>::max());
    extraction.setSearchMethod(tree);
    extraction.setInputCloud(centroids);
    std::vector<pcl::PointIndices> centroid_clusters;
    extraction.extract(centroid_clusters);
    std::vector<int> cluster_of_centroid(centroids->size());
    for (std::size_t c = 0; c < centroid_clusters.size(); ++c)
      for (int i : centroid_clusters[c].indices) cluster_of_centroid[static_cast<std::size_t>(i)] = static_cast<int>(c);
    std::vector<std::vector<int>> members(centroid_clusters.size());
    for (std::size_t n = 0; n < above.size(); ++n)
      members[static_cast<std::size_t>(cluster_of_centroid[static_cast<std::size_t>(voxel_of_point[n])])].push_back(above[n]);
    clusters = members.size();
    benchmark::DoNotOptimize(members.data());
  }
  state.counters["points"] = static_cast<double>(above.size());
  state.counters["clusters"] = static_cast<double>(clusters);
}

// PCL's stock table-top recipe on the same full cloud: SACSegmentation
// (RANSAC + refinement) on every point, then Euclidean clustering of all
// points off the plane.
void StockPclSegment(benchmark::State& state) {
  auto finite = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : BoxCloud())
    if (std::isfinite(p.x)) finite->push_back(p);
  for (auto _ : state) {
    pcl::SACSegmentation<pcl::PointXYZ> sac;
    sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setDistanceThreshold(0.01);
    sac.setOptimizeCoefficients(true);
    sac.setInputCloud(finite);
    pcl::ModelCoefficients plane;
    auto inliers = std::make_shared<pcl::PointIndices>();
    sac.segment(*inliers, plane);
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(finite);
    extract.setIndices(inliers);
    extract.setNegative(true);
    auto rest = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    extract.filter(*rest);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ece;
    ece.setClusterTolerance(0.02);
    ece.setMinClusterSize(500);
    ece.setInputCloud(rest);
    std::vector<pcl::PointIndices> clusters;
    ece.extract(clusters);
    benchmark::DoNotOptimize(clusters.data());
  }
}

// Writing the kinect-v1 image of the box scene (what a generator stores).
void WritePng(benchmark::State& state) {
  std::mt19937_64 rng(1);
  const DepthImage d = sim::RenderNoisyDepth(Renderer(), GetScene(1).Items(), CameraPose(), NoiseOptions{}, rng);
  sim::DepthPngOptions options;
  options.compression = static_cast<int>(state.range(0));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("agpush_render_bench_" + std::to_string(::getpid()) + ".png")).string();
  for (auto _ : state) sim::WriteDepthPng(path, d, options);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}

BENCHMARK(Render)->DenseRange(0, kObjects - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RenderBackProject)->DenseRange(0, kObjects - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RenderSegment)->DenseRange(0, kObjects - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(KinectRenderSegment)->DenseRange(0, kObjects - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(KinectRenderNoise)->DenseRange(0, kObjects - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(KinectRenderNoiseTwoRenders)
    ->ArgsProduct({benchmark::CreateDenseRange(0, kObjects - 1, 1), {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(NoiseOnly)->DenseRange(1, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ShadowsRowSweep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ShadowsProjectorRender)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(SegmentOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(SegmentKinectOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(AboveTable)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(SegmentRealOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ClusterPoints)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ClusterVoxelCentroids)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(StockPclSegment)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(WritePng)->Arg(0)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->UseRealTime();

// Prints, after the runs, one row per object with the rate of every step.
class RateTable : public RatioReporter {
 public:
  using RatioReporter::RatioReporter;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (!r.error_occurred && r.iterations > 0) seconds_[r.benchmark_name()] = r.real_accumulated_time / r.iterations;
    }
    RatioReporter::ReportRuns(runs);
  }
  void PrintRates() const {
    const char* steps[] = {"Render", "RenderBackProject", "RenderSegment", "KinectRenderSegment"};
    std::printf("\n%-10s %20s %20s %20s %22s\n", "per core", "render", "+ back-projection", "+ segmentation",
                "kinect-v1 full step");
    for (int o = 0; o < kObjects; ++o) {
      std::printf("%-10s", kObjectNames[o]);
      for (const char* step : steps) {
        const auto it = seconds_.find(std::string(step) + "/" + std::to_string(o) + "/real_time");
        if (it == seconds_.end()) {
          std::printf(" %20s", "-");
          continue;
        }
        char cell[64];
        std::snprintf(cell, sizeof(cell), "%.2f ms %6.0f/s", it->second * 1e3, 1.0 / it->second);
        std::printf(" %20s", cell);
      }
      std::printf("\n");
    }
    std::printf("goal: >= 60/s/core for render + back-projection + segmentation\n");
    for (const char* step : {"RenderSegment", "KinectRenderSegment"}) {
      for (int o = 0; o < kObjects; ++o) {
        const auto it = seconds_.find(std::string(step) + "/" + std::to_string(o) + "/real_time");
        if (it == seconds_.end()) continue;
        const double rate = 1.0 / it->second;
        std::printf("  %-20s %-9s %6.0f/s %s\n", step, kObjectNames[o], rate, rate >= 60 ? "met" : "MISSED");
      }
    }
  }

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace
}  // namespace agpush::bench

int main(int argc, char** argv) {
  // Before any context exists: llvmpipe then rasterises on the calling thread.
  agpush::sim::ConfigureRasterizerThreads(0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  agpush::bench::RateTable reporter({
      {"agpush SegmentObject / PCL stock pipeline (box scene)", "SegmentOnly/real_time", "StockPclSegment/real_time", 0},
      {"point-level / voxel-centroid clustering (box)", "ClusterPoints/0/real_time", "ClusterVoxelCentroids/0/real_time", 1.2},
      {"point-level / voxel-centroid clustering (kinect-v1 box)", "ClusterPoints/1/real_time",
       "ClusterVoxelCentroids/1/real_time", 1.2},
      {"point-level / voxel-centroid clustering (real milk scene)", "ClusterPoints/2/real_time",
       "ClusterVoxelCentroids/2/real_time", 1.2},
      {"kinect-v1 full step / noise-free full step (box)", "KinectRenderSegment/1/real_time", "RenderSegment/1/real_time", 0},
      {"kinect-v1 render + noise, row sweep / two renders (book)", "KinectRenderNoise/0/real_time",
       "KinectRenderNoiseTwoRenders/0/0/real_time", 0},
      {"kinect-v1 render + noise, now / before the noise branch (book)", "KinectRenderNoise/0/real_time",
       "KinectRenderNoiseTwoRenders/0/1/real_time", 0},
      {"kinect-v1 render + noise, row sweep / two renders (box)", "KinectRenderNoise/1/real_time",
       "KinectRenderNoiseTwoRenders/1/0/real_time", 0},
      {"kinect-v1 render + noise, now / before the noise branch (box)", "KinectRenderNoise/1/real_time",
       "KinectRenderNoiseTwoRenders/1/1/real_time", 0},
      {"kinect-v1 render + noise, row sweep / two renders (cylinder)", "KinectRenderNoise/2/real_time",
       "KinectRenderNoiseTwoRenders/2/0/real_time", 0},
      {"kinect-v1 render + noise, now / before the noise branch (cylinder)", "KinectRenderNoise/2/real_time",
       "KinectRenderNoiseTwoRenders/2/1/real_time", 0},
      {"kinect-v1 render + noise, row sweep / two renders (mustard)", "KinectRenderNoise/3/real_time",
       "KinectRenderNoiseTwoRenders/3/0/real_time", 0},
      {"kinect-v1 render + noise, now / before the noise branch (mustard)", "KinectRenderNoise/3/real_time",
       "KinectRenderNoiseTwoRenders/3/1/real_time", 0},
      {"shadows: row sweep / projector render + test (box)", "ShadowsRowSweep/real_time",
       "ShadowsProjectorRender/real_time", 0},
      {"kinect-v1 noise: calibrated / uncalibrated (box)", "NoiseOnly/2/real_time", "NoiseOnly/3/real_time", 0},
      {"above-the-table test: PointsAboveSurface / per-point Offset (kinect-v1 box)", "AboveTable/1/real_time",
       "AboveTable/0/real_time", 0},
      {"PNG write level 1 (default) / level 3", "WritePng/1/real_time", "WritePng/3/real_time", 0},
  });
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  reporter.PrintRates();
  benchmark::Shutdown();
  return 0;
}
