// Descriptor cost on the real Kinect milk carton (13 704 points) and on a
// 5 000-point subsample of it, next to PCL's own estimators in the same run.
// With AGPUSH_BENCH_CLOUDS=DIR[:DIR...] (e.g. a dataset's clouds/ folder),
// the neighbour search and the normals are also timed on the first 20 PCDs
// of each folder (sets 2, 3, ...), per cloud.
//
//   build/tests/bench/features_bench [--benchmark_filter=...]
//
// The closing table gives the goals as ratios.

#include "ratio_reporter.h"

#include "agpush/features/agosf.h"
#include "agpush/features/neighbour_search.h"
#include "agpush/features/registry.h"

#include <benchmark/benchmark.h>
#include <pcl/features/grsd.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/pfh.h>
#include <pcl/features/vfh.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

namespace agpush::bench {
namespace {

using features::DescriptorInput;

struct Scene {
  features::ObjectCloud cloud;
  features::Trajectory trajectory;
  DescriptorInput input;
};

// Every k-th point of the carton, k chosen so that about n remain.
features::ObjectCloud Subsample(const features::ObjectCloud& cloud, std::size_t n) {
  pcl::PointCloud<pcl::PointXYZ> out;
  const double step = static_cast<double>(cloud.points->size()) / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back((*cloud.points)[static_cast<std::size_t>(static_cast<double>(i) * step)]);
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  return features::MakeObjectCloud(out, cloud.X_WC);
}

const Scene& GetScene(int which) {
  static const Scene* scenes[2] = {nullptr, nullptr};
  if (!scenes[which]) {
    auto* s = new Scene;
    const std::string dir = std::string(AGPUSH_SHARED_DIR) + "/data/kinect/";
    s->cloud = features::LoadObjectCloud(dir + "milk_world.pcd");
    if (which == 1) s->cloud = Subsample(s->cloud, 5000);
    s->trajectory = features::LoadTrajectoryCsv(dir + "milk_push.csv");
    s->input = features::PrepareDescriptorInput(s->cloud, s->trajectory, std::nullopt, {}, {});
    scenes[which] = s;
  }
  return *scenes[which];
}

const char* kSceneNames[2] = {"milk", "5k"};

// Cloud sets: 0 the carton, 1 its 5 k subsample, then AGPUSH_BENCH_CLOUDS's folders.
std::vector<std::string> CloudFolders() {
  std::vector<std::string> dirs;
  const char* env = std::getenv("AGPUSH_BENCH_CLOUDS");
  std::stringstream ss(env ? env : "");
  for (std::string d; std::getline(ss, d, ':');) {
    if (!d.empty()) dirs.push_back(d);
  }
  return dirs;
}

const std::vector<features::ObjectCloud>& CloudSet(int which) {
  static std::map<int, std::vector<features::ObjectCloud>> sets;
  auto& set = sets[which];
  if (set.empty()) {
    if (which < 2) {
      set.push_back(GetScene(which).cloud);
    } else {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::recursive_directory_iterator(CloudFolders().at(static_cast<std::size_t>(which - 2)))) {
        if (e.path().extension() == ".pcd") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      for (std::size_t i = 0; i < files.size() && set.size() < 20; ++i) set.push_back(features::LoadObjectCloud(files[i]));
    }
  }
  return set;
}

// Every point's 9 nearest, as the normals need them (build + one query per
// point): PCL's KdTreeFLANN against NeighbourSearch.
void KnnPclKdTree(benchmark::State& state) {
  const auto& set = CloudSet(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const auto& c : set) {
      pcl::search::KdTree<pcl::PointXYZ> tree;
      tree.setInputCloud(c.points);
      pcl::Indices nn;
      std::vector<float> d2;
      for (std::size_t i = 0; i < c.points->size(); ++i) tree.nearestKSearch(static_cast<int>(i), 9, nn, d2);
      benchmark::DoNotOptimize(nn.data());
    }
  }
  state.counters["clouds"] = static_cast<double>(set.size());
}

void KnnAgpush(benchmark::State& state) {
  const auto& set = CloudSet(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const auto& c : set) {
      features::NeighbourSearch search;
      search.setInputCloud(c.points);
      pcl::Indices nn;
      std::vector<float> d2;
      for (const auto& p : *c.points) search.nearestKSearch(p, 9, nn, d2);
      benchmark::DoNotOptimize(nn.data());
    }
  }
  state.counters["clouds"] = static_cast<double>(set.size());
}

// The normals, curvatures and index (PrepareCloudInput), and PCL's own
// NormalEstimation on the same clouds.
void Normals(benchmark::State& state) {
  const auto& set = CloudSet(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const auto& c : set) {
      auto in = features::PrepareCloudInput(c, {});
      benchmark::DoNotOptimize(in.normals->data());
    }
  }
  state.counters["clouds"] = static_cast<double>(set.size());
}

void PclNormals(benchmark::State& state) {
  const auto& set = CloudSet(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const auto& c : set) {
      pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
      ne.setInputCloud(c.points);
      ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
      ne.setKSearch(9);
      pcl::PointCloud<pcl::Normal> normals;
      ne.compute(normals);
      benchmark::DoNotOptimize(normals.data());
    }
  }
  state.counters["clouds"] = static_cast<double>(set.size());
}

void PclNormalEstimation(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(s.cloud.points);
    ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    ne.setKSearch(9);
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    benchmark::DoNotOptimize(normals.data());
  }
}

void PrepareInput(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto in = features::PrepareDescriptorInput(s.cloud, s.trajectory, std::nullopt, {}, {});
    benchmark::DoNotOptimize(in.p_A.data());
  }
}

void PclVfh(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
    vfh.setInputCloud(s.cloud.points);
    vfh.setInputNormals(s.input.normals);
    vfh.setSearchMethod(s.input.tree);
    vfh.setNormalizeBins(false);
    vfh.setFillSizeComponent(true);
    pcl::PointCloud<pcl::VFHSignature308> out;
    vfh.compute(out);
    benchmark::DoNotOptimize(out.data());
  }
}

void PclPfh(benchmark::State& state) {
  // PCL's PFH core on the same 501-point pair set pfh-centroid uses.
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::PointCloud<pcl::Normal> normals;
  points.push_back(pcl::PointXYZ(s.input.centroid_W.x(), s.input.centroid_W.y(), s.input.centroid_W.z()));
  normals.push_back(pcl::Normal(0, -1, 0));
  for (int i : features::PfhSubsample(s.input, 500)) {
    points.push_back((*s.cloud.points)[static_cast<std::size_t>(i)]);
    normals.push_back((*s.input.normals)[static_cast<std::size_t>(i)]);
  }
  pcl::Indices all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  for (auto _ : state) {
    pcl::PFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::PFHSignature125> pfh;
    Eigen::VectorXf hist(125);
    pfh.computePointPFHSignature(points, normals, all, 5, hist);
    benchmark::DoNotOptimize(hist.data());
  }
}

void PclGrsd(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    pcl::GRSDEstimation<pcl::PointXYZ, pcl::Normal, pcl::GRSDSignature21> grsd;
    grsd.setInputCloud(s.cloud.points);
    grsd.setInputNormals(s.input.normals);
    grsd.setSearchMethod(s.input.tree);
    grsd.setRadiusSearch(0.02);
    pcl::PointCloud<pcl::GRSDSignature21> out;
    grsd.compute(out);
    benchmark::DoNotOptimize(out.data());
  }
}

void Descriptor(benchmark::State& state, const std::string& name) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const auto spec = features::ParseDescriptorName(name);
  const features::DescriptorOptions options;
  for (auto _ : state) {
    Eigen::VectorXf v = features::ComputeDescriptor(s.input, spec, options);
    benchmark::DoNotOptimize(v.data());
  }
}

// AGOSF-3 from the raw cloud: normals, kd-tree, push and the descriptor.
void Agosf3WithNormals(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto in = features::PrepareDescriptorInput(s.cloud, s.trajectory, std::nullopt, {}, {});
    Eigen::VectorXf v = features::ComputeAgosf(in, 3, features::Grounding::kAction, {});
    benchmark::DoNotOptimize(v.data());
  }
}

// All 17 Table II rows from the raw cloud, sharing one normal estimation.
void AllPaperDescriptors(benchmark::State& state) {
  const Scene& s = GetScene(static_cast<int>(state.range(0)));
  const auto specs = features::ParseDescriptorList("paper");
  const features::DescriptorOptions options;
  for (auto _ : state) {
    auto in = features::PrepareDescriptorInput(s.cloud, s.trajectory, std::nullopt, {}, {});
    for (const auto& spec : specs) {
      Eigen::VectorXf v = features::ComputeDescriptor(in, spec, options);
      benchmark::DoNotOptimize(v.data());
    }
  }
}

void Register() {
  auto add = [](const std::string& name, auto fn) {
    benchmark::RegisterBenchmark(name.c_str(), fn)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
  };
  auto sets = [](const std::string& name, auto fn) {
    auto* b = benchmark::RegisterBenchmark(name.c_str(), fn)->Unit(benchmark::kMillisecond);
    for (int i = 0; i < 2 + static_cast<int>(CloudFolders().size()); ++i) b->Arg(i);
  };
  sets("knn_pcl_kdtree", KnnPclKdTree);
  sets("knn_agpush", KnnAgpush);
  sets("normals_pcl", PclNormals);
  sets("normals_agpush", Normals);
  add("pcl_normal_estimation", PclNormalEstimation);
  add("pcl_vfh", PclVfh);
  add("pcl_pfh_pairset", PclPfh);
  add("pcl_grsd", PclGrsd);
  add("prepare_input", PrepareInput);
  add("agosf3_with_normals", Agosf3WithNormals);
  add("all_17_paper", AllPaperDescriptors);
  for (const char* name : {"pfh-centroid", "pfh-contact", "gfpfh", "grsd", "vfh-origin", "vfh-contact", "agvfh", "agsf",
                           "non-agsf", "omsegi-2", "omsegi-3", "agosf-2", "agosf-3", "non-agosf-3"}) {
    add(name, [name](benchmark::State& st) { Descriptor(st, name); });
  }
}

}  // namespace
}  // namespace agpush::bench

int main(int argc, char** argv) {
  using agpush::bench::Ratio;
  agpush::bench::Register();
  std::vector<Ratio> ratios;
  for (int i = 0; i < 2 + static_cast<int>(agpush::bench::CloudFolders().size()); ++i) {
    const std::string a = "/" + std::to_string(i);
    const std::string sc = " (set " + std::to_string(i) + ")";
    ratios.push_back({"agpush 9-NN of every point / PCL KdTreeFLANN" + sc, "knn_agpush" + a, "knn_pcl_kdtree" + a, 0});
    ratios.push_back({"agpush normals / pcl::NormalEstimation" + sc, "normals_agpush" + a, "normals_pcl" + a, 0});
  }
  for (int i = 0; i < 2; ++i) {
    const std::string a = "/" + std::to_string(i), sc = std::string(" (") + agpush::bench::kSceneNames[i] + ")";
    ratios.push_back({"agvfh / pcl::VFHEstimation" + sc, "agvfh" + a, "pcl_vfh" + a, 1.0});
    ratios.push_back({"vfh-origin / pcl::VFHEstimation" + sc, "vfh-origin" + a, "pcl_vfh" + a, 0});
    ratios.push_back({"pfh-centroid / pcl PFH core, same pair set" + sc, "pfh-centroid" + a, "pcl_pfh_pairset" + a, 0});
    ratios.push_back({"grsd / pcl::GRSDEstimation" + sc, "grsd" + a, "pcl_grsd" + a, 0});
    ratios.push_back({"agpush normals+tree+push / pcl::NormalEstimation" + sc, "prepare_input" + a, "pcl_normal_estimation" + a, 0});
    ratios.push_back({"agosf-3 with normals / pcl::NormalEstimation" + sc, "agosf3_with_normals" + a, "pcl_normal_estimation" + a, 1.2});
    ratios.push_back({"all 17 paper / pcl::NormalEstimation" + sc, "all_17_paper" + a, "pcl_normal_estimation" + a, i == 1 ? 10.0 : 0});
  }
  return agpush::bench::RunWithRatios(argc, argv, ratios);
}
