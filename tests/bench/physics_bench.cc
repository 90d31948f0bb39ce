// Pushes simulated per second on one core for every catalogue object, physics
// only (no rendering), next to the cost of one Bullet step of a box resting on
// the table measured in the same run.
//
// BM_BoxOnPlaneStep    one step of the book (an 8-vertex hull) at rest: the baseline
// BM_RestingStep/NAME  one step of NAME at rest in its first pose
// BM_Push/NAME         one whole sample: settle, push, settle, label; it cycles
//                      through the five categories at yaw 0 and 30 degrees
//
// The table after the run gives pushes/s/core (thread CPU time), steps per
// push and the mean cost of a step within a push (with the fingertip in
// contact for part of it), also as a multiple of the baseline step.

#include "agpush/sim/push_simulation.h"
#include "ratio_reporter.h"
#include "sim/catalogue_models.h"

#include <benchmark/benchmark.h>

#include <time.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

using namespace agpush::sim;

const char* kCatalogue = AGPUSH_SOURCE_DIR "/assets/objects.yaml";
const Catalogue& Repo() { return agpush::test::RepoCatalogue(kCatalogue); }
const ObjectModel& Model(const std::string& name) { return agpush::test::RepoModel(kCatalogue, name); }

// CPU time of this thread: the machine is shared, and the goal is per core.
double ThreadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct PushStats {
  double pushes_per_second = 0;
  double steps_per_push = 0;
  int valid = 0, total = 0;
};
std::map<std::string, PushStats> g_push_stats;
double g_baseline_step_seconds = 0;

// A world with the object settled in its first pose.
std::unique_ptr<PhysicsWorld> RestingWorld(const ObjectModel& m) {
  auto world = std::make_unique<PhysicsWorld>(WorldSettings{});
  const PoseGeometry& pose = m.poses.front();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = pose.pose.q_OP.toRotationMatrix();
  X.translation() = Eigen::Vector3d(0, 0.7, -pose.box_min.z());
  ObjectMaterial material;
  material.friction = m.friction;
  world->AddObject(m, X, material);
  for (int k = 0; k < 240; ++k) world->Step();
  return world;
}

void BM_BoxOnPlaneStep(benchmark::State& state) {
  auto world = RestingWorld(Model("book"));
  long steps = 0;
  const double t0 = ThreadSeconds();
  for (auto _ : state) {
    world->Step();
    ++steps;
  }
  g_baseline_step_seconds = (ThreadSeconds() - t0) / static_cast<double>(steps);
}
BENCHMARK(BM_BoxOnPlaneStep);

void BM_RestingStep(benchmark::State& state, const std::string& name) {
  auto world = RestingWorld(Model(name));
  for (auto _ : state) world->Step();
}

void BM_Push(benchmark::State& state, const std::string& name) {
  const ObjectModel& m = Model(name);
  std::vector<PushSetup> setups;
  for (double yaw : {0.0, 30.0}) {
    for (PushCategory c : AllPushCategories()) {
      PushSetup s;
      s.pose = m.poses.front().pose.name;
      s.category = c;
      s.start_yaw_deg = yaw;
      setups.push_back(s);
    }
  }
  const SimOptions options;
  long steps = 0, pushes = 0;
  int valid = 0;
  const double t0 = ThreadSeconds();
  for (auto _ : state) {
    const PushOutcome o = SimulatePush(m, setups[static_cast<std::size_t>(pushes) % setups.size()], options);
    steps += o.steps;
    valid += o.status == SampleStatus::kValid ? 1 : 0;
    ++pushes;
    benchmark::DoNotOptimize(o.X_WO_final);
  }
  const double seconds = ThreadSeconds() - t0;
  state.SetItemsProcessed(pushes);
  state.counters["steps/push"] = static_cast<double>(steps) / static_cast<double>(pushes);
  state.counters["step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  g_push_stats[name] = {static_cast<double>(pushes) / seconds, static_cast<double>(steps) / static_cast<double>(pushes),
                        valid, static_cast<int>(pushes)};
}

const char* Kind(const ObjectSpec& spec) {
  if (spec.name.rfind("ycb_", 0) == 0) return "YCB scan";
  return spec.convex_pieces ? "concave" : "convex";
}

}  // namespace

int main(int argc, char** argv) {
  using agpush::bench::Ratio;
  std::vector<Ratio> ratios;
  for (const auto& spec : Repo().objects) {
    const ObjectModel& m = Model(spec.name);
    benchmark::RegisterBenchmark(("BM_RestingStep/" + spec.name).c_str(), BM_RestingStep, spec.name);
    benchmark::RegisterBenchmark(("BM_Push/" + spec.name).c_str(), BM_Push, spec.name)->Unit(benchmark::kMillisecond);
    ratios.push_back({"resting step " + spec.name + " (" + std::to_string(m.pieces.size()) + " pieces) / box step",
                      "BM_RestingStep/" + spec.name, "BM_BoxOnPlaneStep", 0});
  }
  const int rc = agpush::bench::RunWithRatios(argc, argv, ratios);

  std::printf("\n%-20s %-9s %6s %13s %11s %10s %9s %7s\n", "object", "kind", "pieces", "pushes/s/core", "steps/push",
              "us/step", "step/box", "valid");
  for (const auto& spec : Repo().objects) {
    const auto it = g_push_stats.find(spec.name);
    if (it == g_push_stats.end()) continue;  // filtered out
    const PushStats& s = it->second;
    const double step_us = 1e6 / (s.pushes_per_second * s.steps_per_push);
    std::printf("%-20s %-9s %6zu %13.0f %11.0f %10.2f %9s %3d/%-3d%s\n", spec.name.c_str(), Kind(spec),
                Model(spec.name).pieces.size(), s.pushes_per_second, s.steps_per_push, step_us,
                g_baseline_step_seconds > 0
                    ? (std::to_string(step_us * 1e-6 / g_baseline_step_seconds).substr(0, 5) + "x").c_str()
                    : "-",
                s.valid, s.total,
                std::string(Kind(spec)) == "convex" ? (s.pushes_per_second >= 200 ? "  goal >= 200: met" : "  goal >= 200: MISSED") : "");
  }
  if (g_baseline_step_seconds > 0)
    std::printf("baseline: one step of a box (8-vertex hull) resting on the table: %.2f us\n", g_baseline_step_seconds * 1e6);
  return rc;
}
