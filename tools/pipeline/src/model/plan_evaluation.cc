#include "agpush/pipeline/model/plan_evaluation.h"

#include "agpush/base/numbers.h"
#include "agpush/base/parallel.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/generation/model_cache.h"
#include "agpush/pipeline/generation/seeds.h"
#include "agpush/sim/back_projection.h"
#include "agpush/sim/depth_noise.h"
#include "agpush/sim/depth_renderer.h"
#include "agpush/sim/segmentation.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The goals in the model's class order; all of them for an empty list.
std::vector<std::string> CheckedGoals(const Model& model, const std::vector<std::string>& goals) {
  if (goals.empty()) return model.header.classes;
  std::set<int> wanted;
  for (const std::string& g : goals) wanted.insert(GoalClassIndex(model, g));
  std::vector<std::string> out;
  for (int k : wanted) out.push_back(model.header.classes[static_cast<std::size_t>(k)]);
  return out;
}

void CheckSeenObjects(const Model& model, const std::string& model_path, const std::vector<std::string>& objects) {
  const auto& known = model.header.objects;
  std::vector<std::string> unseen;
  for (const std::string& o : objects) {
    if (std::find(known.begin(), known.end(), o) == known.end()) unseen.push_back(o);
  }
  if (unseen.empty()) return;
  const std::string trained = known.empty() ? "it records none (a version-1 model file)" : "it knows " + JoinNames(known);
  throw std::invalid_argument("plan-eval: " + model_path + " was never trained on " + JoinNames(unseen) + " (" +
                              trained + "); pass --allow-unseen to plan on them anyway");
}

// What one worker needs to simulate a scene.
struct SceneContext {
  const Scenario* scenario = nullptr;
  const sim::Catalogue* catalogue = nullptr;
  SceneSettings scene;
  PlanOptions plan;
};

// Every candidate along its own line in the scene.
void ExecuteCandidates(const sim::ObjectModel& object, const SampleSetup& setup,
                       const std::vector<sim::Distractor>& distractors, const sim::SimOptions& sim, PlanEvalScene* scene) {
  for (const PushCandidate& c : scene->candidates) {
    const sim::ExplicitLine line{c.contact_W, Eigen::Vector3d(c.direction_xy.x(), c.direction_xy.y(), 0)};
    const sim::PushOutcome outcome = sim::SimulatePush(object, sim::WithExplicitLine(setup.push, line), sim, distractors);
    const bool valid = outcome.status == sim::SampleStatus::kValid;
    scene->outcomes.push_back(valid ? outcome.label : sim::Label::kUnknown);
    scene->reasons.push_back(valid ? sim::InvalidReason::kNone : outcome.reason);
  }
}

PlanEvalScene SimulateScene(const SceneContext& c, int t, std::int64_t index, ModelCache* models,
                            sim::DepthRenderer* renderer) {
  PlanEvalScene scene;
  scene.trial = t;
  scene.scene = index;
  const SampleSetup setup = SampleSetupFor(*c.scenario, *c.catalogue, index);
  scene.object = setup.object;
  scene.sample_seed = setup.seed;
  const auto object = models->Get(setup.object, setup.scale, setup.mass, setup.dims);
  const PlacedDistractors distractors = models->Distractors(*object, setup.push, setup.distractors);
  const sim::SettledObject settled = sim::SettleObject(*object, setup.push, c.scene.sim, distractors.placed);
  if (settled.reason != sim::InvalidReason::kNone) {
    scene.failure = sim::ToString(settled.reason);
    return scene;
  }
  std::mt19937_64 rng(setup.depth_noise_seed);
  const sim::DepthImage depth = sim::RenderNoisyDepth(
      *renderer, SceneItems(*object, settled.X_WO_settled, distractors, settled.distractors_settled), c.scene.X_WC,
      c.scene.noise, rng);
  const auto cloud_W = sim::BackProject(depth, c.scene.intrinsics, c.scene.X_WC);
  sim::SegmentationResult seg =
      sim::SegmentObject(cloud_W, c.scene.X_WC, sim::OpticalAxisLine(c.scene.X_WC), c.scene.segmentation);
  if (!seg.ok) {
    scene.failure = sim::ToString(seg.reason);
    return scene;
  }
  scene.cloud = std::move(seg.object);
  try {
    scene.candidates = CandidatePushes(scene.cloud, c.plan);
  } catch (const std::invalid_argument&) {
    // The options were checked before the scenes: only a cloud no candidate
    // line meets is left.
    scene.failure = "no_candidate";
    return scene;
  }
  const auto start = Clock::now();
  ExecuteCandidates(*object, setup, distractors.placed, c.scene.sim, &scene);
  scene.oracle_seconds = Since(start);
  return scene;
}

// Runs `f(t, scene)` for every scene index over `jobs` workers, each with
// its own renderer; `progress` after each.
template <typename F>
void ForEachScene(const SceneContext& c, const std::vector<std::int64_t>& scenes, int jobs, const ProgressFn& progress,
                  F f) {
  ConfigureRasterizerOnce();
  ModelCache models(*c.catalogue);
  std::mutex progress_mutex;
  std::size_t done = 0;
  std::vector<std::unique_ptr<sim::DepthRenderer>> renderers(
      static_cast<std::size_t>(base::ResolveJobs(jobs, static_cast<std::int64_t>(scenes.size()))));
  base::ParallelForWorkers(static_cast<std::int64_t>(scenes.size()), jobs, [&](std::int64_t t, int worker) {
    auto& renderer = renderers[static_cast<std::size_t>(worker)];
    if (!renderer) renderer = std::make_unique<sim::DepthRenderer>(c.scene.intrinsics);
    f(static_cast<std::size_t>(t),
      SimulateScene(c, static_cast<int>(t), scenes[static_cast<std::size_t>(t)], &models, renderer.get()));
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, scenes.size());
  });
}

SceneContext ContextFor(const Scenario& scenario, const sim::Catalogue& catalogue, const PlanOptions& plan) {
  SceneContext c;
  c.scenario = &scenario;
  c.catalogue = &catalogue;
  c.scene = SceneSettingsFor(scenario);
  c.plan = plan;
  return c;
}

// The model's plan on a simulated scene.
PlanEvalTrial ScoreScene(PlanEvalScene scene, const Model& model, const features::DescriptorSpec& spec,
                         const PlanOptions& plan, const std::vector<int>& goal_classes) {
  PlanEvalTrial trial;
  trial.trial = scene.trial;
  trial.scene = scene.scene;
  trial.object = scene.object;
  trial.failure = scene.failure;
  if (!trial.failure.empty()) return trial;
  const auto start = Clock::now();
  const auto rows = DescribeCandidates(scene.cloud, scene.candidates, {spec}, plan);
  if (!rows.front().failure.empty()) {
    trial.failure = "no_candidate";  // as a cloud no candidate meets: nothing can be planned
    return trial;
  }
  trial.candidates = std::move(scene.candidates);
  ScoreCandidates(model.forest, rows.front().X, &trial.candidates);
  trial.plan_seconds = Since(start);
  trial.outcomes = std::move(scene.outcomes);
  trial.reasons = std::move(scene.reasons);
  trial.oracle_seconds = scene.oracle_seconds;
  trial.goals = ChooseForGoals(trial.candidates, goal_classes, scene.sample_seed);
  return trial;
}

}  // namespace

std::vector<GoalTrial> ChooseForGoals(const std::vector<PushCandidate>& scored, const std::vector<int>& goal_classes,
                                      std::uint64_t sample_seed) {
  const auto n = static_cast<int>(scored.size());
  std::vector<GoalTrial> out;
  for (std::size_t g = 0; g < goal_classes.size(); ++g) {
    const int goal = goal_classes[g];
    GoalTrial choice;
    for (int k = 0; k < n; ++k) {  // the first of the highest: RankCandidates' order
      const double p = scored[static_cast<std::size_t>(k)].probabilities[goal];
      if (choice.planned < 0 || p > choice.planned_probability) {
        choice.planned = k;
        choice.planned_probability = p;
      }
    }
    std::mt19937_64 rng(SubSeed(sample_seed, kPlanRandomStream + g));
    choice.random = std::uniform_int_distribution<int>(0, n - 1)(rng);
    out.push_back(choice);
  }
  return out;
}

std::vector<PlanEvalScene> SimulatePlanEvalScenes(const Scenario& scenario, const std::vector<std::int64_t>& scenes,
                                                  const PlanOptions& plan, int jobs, const ProgressFn& progress) {
  plan.Validate();
  if (jobs < 0) throw std::invalid_argument("plan-eval: jobs must be >= 0, got " + std::to_string(jobs));
  const sim::Catalogue catalogue = sim::LoadCatalogue(scenario.catalogue);
  const SceneContext c = ContextFor(scenario, catalogue, plan);
  std::vector<PlanEvalScene> out(scenes.size());
  ForEachScene(c, scenes, jobs, progress, [&](std::size_t t, PlanEvalScene scene) { out[t] = std::move(scene); });
  return out;
}

void PlanEvalOptions::Validate() const {
  if (trials < 1 || trials > kMaxPlanEvalTrials) {
    throw std::invalid_argument("plan-eval: trials must be in [1, " + std::to_string(kMaxPlanEvalTrials) + "], got " +
                                std::to_string(trials));
  }
  if (jobs < 0) throw std::invalid_argument("plan-eval: jobs must be >= 0, got " + std::to_string(jobs));
  plan.Validate();
}

std::vector<std::int64_t> PlanEvalScenes(const Scenario& scenario, const sim::Catalogue& catalogue, int trials,
                                         const std::vector<std::string>& objects) {
  auto wanted = [&](std::int64_t i) {
    return objects.empty() ||
           std::find(objects.begin(), objects.end(), SampleSetupFor(scenario, catalogue, i).object) != objects.end();
  };
  std::vector<std::int64_t> matching;
  if (scenario.mixture) {
    const std::int64_t limit = std::max<std::int64_t>(scenario.count(), 1000LL * trials);
    for (std::int64_t i = 0; i < limit && static_cast<int>(matching.size()) < trials; ++i) {
      if (wanted(i)) matching.push_back(i);
    }
  } else {
    for (std::int64_t i = 0; i < scenario.count(); ++i) {
      if (wanted(i)) matching.push_back(i);
    }
  }
  const std::string which = objects.empty() ? "" : " of " + JoinNames(objects);
  if (static_cast<int>(matching.size()) < trials) {
    throw std::invalid_argument("plan-eval: scenario '" + scenario.name + "' has " + std::to_string(matching.size()) +
                                " samples" + which + ", fewer than the " + std::to_string(trials) + " trials asked for");
  }
  std::vector<std::int64_t> scenes;
  const auto n = static_cast<std::int64_t>(matching.size());
  for (int t = 0; t < trials; ++t) scenes.push_back(matching[static_cast<std::size_t>(t * n / trials)]);
  return scenes;
}

PlanEvalResult RunPlanEval(const Scenario& scenario_in, const Model& model, const std::string& model_path,
                           const PlanEvalOptions& options, const ProgressFn& progress) {
  options.Validate();
  CheckClassificationModel(model, model_path);
  CheckModelMatchesBuild(model.header, model_path, options.plan.descriptors);
  Scenario scenario = scenario_in;
  if (options.seed) scenario.seed = *options.seed;
  if (scenario.seed == model.header.seed) {
    throw std::invalid_argument("plan-eval: seed " + std::to_string(scenario.seed) + " is the seed " + model_path +
                                " was trained with; plan on scenes it has not seen (--seed)");
  }
  PlanEvalResult result;
  result.descriptor = model.header.descriptor;
  result.seed = scenario.seed;
  result.goals = CheckedGoals(model, options.goals);
  const sim::Catalogue catalogue = sim::LoadCatalogue(scenario.catalogue);
  for (const std::string& o : options.objects) catalogue.Find(o);  // an unknown name is an error naming it
  const std::vector<std::int64_t> scenes = PlanEvalScenes(scenario, catalogue, options.trials, options.objects);
  if (!options.allow_unseen) {
    std::set<std::string> objects;
    for (std::int64_t i : scenes) objects.insert(SampleSetupFor(scenario, catalogue, i).object);
    CheckSeenObjects(model, model_path, {objects.begin(), objects.end()});
  }

  std::vector<int> goal_classes;
  for (const std::string& g : result.goals) goal_classes.push_back(GoalClassIndex(model, g));
  const features::DescriptorSpec spec = features::ParseDescriptorName(model.header.descriptor);
  const SceneContext c = ContextFor(scenario, catalogue, options.plan);
  result.trials.resize(scenes.size());
  ForEachScene(c, scenes, options.jobs, progress, [&](std::size_t t, PlanEvalScene scene) {
    result.trials[t] = ScoreScene(std::move(scene), model, spec, options.plan, goal_classes);
  });
  return result;
}

}  // namespace agpush::pipeline
