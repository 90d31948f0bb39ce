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

// What one worker needs to run a trial.
struct TrialContext {
  const Scenario* scenario = nullptr;
  const sim::Catalogue* catalogue = nullptr;
  const Model* model = nullptr;
  std::string model_path;
  SceneSettings scene;
  PlanOptions plan;
  std::vector<int> goal_classes;
};

// Every candidate along its own line in the trial's scene.
void ExecuteCandidates(const sim::ObjectModel& object, const SampleSetup& setup,
                       const std::vector<sim::Distractor>& distractors, const sim::SimOptions& sim, PlanEvalTrial* trial) {
  for (const PushCandidate& c : trial->candidates) {
    const sim::ExplicitLine line{c.contact_W, Eigen::Vector3d(c.direction_xy.x(), c.direction_xy.y(), 0)};
    const sim::PushOutcome outcome = sim::SimulatePush(object, sim::WithExplicitLine(setup.push, line), sim, distractors);
    const bool valid = outcome.status == sim::SampleStatus::kValid;
    trial->outcomes.push_back(valid ? outcome.label : sim::Label::kUnknown);
    trial->reasons.push_back(valid ? sim::InvalidReason::kNone : outcome.reason);
  }
}

void ChooseForGoals(const TrialContext& c, std::uint64_t sample_seed, PlanEvalTrial* trial) {
  const auto n = static_cast<int>(trial->candidates.size());
  for (std::size_t g = 0; g < c.goal_classes.size(); ++g) {
    const int goal = c.goal_classes[g];
    GoalTrial choice;
    for (int k = 0; k < n; ++k) {  // the first of the highest: RankCandidates' order
      const double p = trial->candidates[static_cast<std::size_t>(k)].probabilities[goal];
      if (choice.planned < 0 || p > choice.planned_probability) {
        choice.planned = k;
        choice.planned_probability = p;
      }
    }
    std::mt19937_64 rng(SubSeed(sample_seed, kPlanRandomStream + g));
    choice.random = std::uniform_int_distribution<int>(0, n - 1)(rng);
    trial->goals.push_back(choice);
  }
}

PlanEvalTrial RunTrial(const TrialContext& c, int t, std::int64_t scene, ModelCache* models,
                       sim::DepthRenderer* renderer) {
  PlanEvalTrial trial;
  trial.trial = t;
  trial.scene = scene;
  const SampleSetup setup = SampleSetupFor(*c.scenario, *c.catalogue, scene);
  trial.object = setup.object;
  const auto object = models->Get(setup.object, setup.scale, setup.mass, setup.dims);
  const PlacedDistractors distractors = models->Distractors(*object, setup.push, setup.distractors);
  const sim::SettledObject settled = sim::SettleObject(*object, setup.push, c.scene.sim, distractors.placed);
  if (settled.reason != sim::InvalidReason::kNone) {
    trial.failure = sim::ToString(settled.reason);
    return trial;
  }
  std::mt19937_64 rng(setup.depth_noise_seed);
  const sim::DepthImage depth = sim::RenderNoisyDepth(
      *renderer, SceneItems(*object, settled.X_WO_settled, distractors, settled.distractors_settled), c.scene.X_WC,
      c.scene.noise, rng);
  const auto cloud_W = sim::BackProject(depth, c.scene.intrinsics, c.scene.X_WC);
  const sim::SegmentationResult seg =
      sim::SegmentObject(cloud_W, c.scene.X_WC, sim::OpticalAxisLine(c.scene.X_WC), c.scene.segmentation);
  if (!seg.ok) {
    trial.failure = sim::ToString(seg.reason);
    return trial;
  }
  auto start = Clock::now();
  try {
    trial.candidates = ScorePushCandidates(*c.model, c.model_path, seg.object, c.plan).candidates;
  } catch (const std::invalid_argument&) {
    // The model and options were checked before the trials: only a cloud no
    // candidate line meets is left.
    trial.failure = "no_candidate";
    return trial;
  }
  trial.plan_seconds = Since(start);
  start = Clock::now();
  ExecuteCandidates(*object, setup, distractors.placed, c.scene.sim, &trial);
  trial.oracle_seconds = Since(start);
  ChooseForGoals(c, setup.seed, &trial);
  return trial;
}

}  // namespace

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

  TrialContext c;
  c.scenario = &scenario;
  c.catalogue = &catalogue;
  c.model = &model;
  c.model_path = model_path;
  c.scene = SceneSettingsFor(scenario);
  c.plan = options.plan;
  for (const std::string& g : result.goals) c.goal_classes.push_back(GoalClassIndex(model, g));
  ConfigureRasterizerOnce();
  ModelCache models(catalogue);
  result.trials.resize(scenes.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  std::vector<std::unique_ptr<sim::DepthRenderer>> renderers(
      static_cast<std::size_t>(base::ResolveJobs(options.jobs, static_cast<std::int64_t>(scenes.size()))));
  base::ParallelForWorkers(static_cast<std::int64_t>(scenes.size()), options.jobs, [&](std::int64_t t, int worker) {
    auto& renderer = renderers[static_cast<std::size_t>(worker)];
    if (!renderer) renderer = std::make_unique<sim::DepthRenderer>(c.scene.intrinsics);
    result.trials[static_cast<std::size_t>(t)] =
        RunTrial(c, static_cast<int>(t), scenes[static_cast<std::size_t>(t)], &models, renderer.get());
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, scenes.size());
  });
  return result;
}

}  // namespace agpush::pipeline
