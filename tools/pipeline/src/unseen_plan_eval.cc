#include "agpush/pipeline/unseen_plan_eval.h"

#include "agpush/base/parallel.h"
#include "agpush/pipeline/generation/scenario.h"
#include "agpush/sim/catalogue.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace agpush::pipeline {

SharedPlanEval PrepareSharedPlanEval(const Scenario& scenario, int trials, const PlanOptions& plan,
                                     const std::vector<features::DescriptorSpec>& specs,
                                     const std::vector<std::string>& goals, int jobs, const ProgressFn& progress) {
  SharedPlanEval shared;
  shared.goals = goals;
  const sim::Catalogue catalogue = sim::LoadCatalogue(scenario.catalogue);
  const std::vector<std::int64_t> indices = PlanEvalScenes(scenario, catalogue, trials, {});
  const std::size_t n = indices.size();
  shared.scenes = SimulatePlanEvalScenes(scenario, indices, plan, jobs, [&](std::size_t done, std::size_t) {
    if (progress) progress(done, 2 * n);
  });
  shared.rows.resize(n);
  std::mutex progress_mutex;
  std::size_t done = 0;
  base::ParallelFor(static_cast<std::int64_t>(n), jobs, [&](std::int64_t s) {
    const PlanEvalScene& scene = shared.scenes[static_cast<std::size_t>(s)];
    if (scene.failure.empty()) {
      shared.rows[static_cast<std::size_t>(s)] = DescribeCandidates(scene.cloud, scene.candidates, specs, plan);
    }
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(n + ++done, 2 * n);
  });
  return shared;
}

CellVotes::CellVotes(const SharedPlanEval& shared, std::size_t descriptor, int trials)
    : shared_(shared), descriptor_(descriptor), votes_(static_cast<std::size_t>(trials)) {}

void CellVotes::Add(int trial, const learning::TrainedForest& forest) {
  // Each trial writes its own slot only.
  std::vector<Eigen::MatrixXd>& mine = votes_.at(static_cast<std::size_t>(trial));
  mine.resize(shared_.scenes.size());
  for (std::size_t s = 0; s < shared_.scenes.size(); ++s) {
    if (shared_.rows[s].empty() || !shared_.rows[s][descriptor_].failure.empty()) continue;
    mine[s] = forest.PredictProba(shared_.rows[s][descriptor_].X);
  }
}

std::vector<Eigen::MatrixXd> CellVotes::Mean() const {
  std::vector<Eigen::MatrixXd> mean(shared_.scenes.size());
  for (std::size_t s = 0; s < mean.size(); ++s) {
    for (const auto& trial : votes_) {
      if (trial.size() <= s || trial[s].size() == 0) continue;
      mean[s] = mean[s].size() ? Eigen::MatrixXd(mean[s] + trial[s]) : trial[s];
    }
    if (mean[s].size()) mean[s] /= static_cast<double>(votes_.size());
  }
  return mean;
}

PlanEvalResult ScoreSharedPlanEval(const SharedPlanEval& shared, const std::vector<Eigen::MatrixXd>& votes,
                                   const std::vector<std::string>& classes) {
  if (votes.size() != shared.scenes.size()) {
    throw std::invalid_argument("ScoreSharedPlanEval: " + std::to_string(votes.size()) + " vote matrices for " +
                                std::to_string(shared.scenes.size()) + " scenes");
  }
  std::vector<int> column;  // per goal: the forest's class index, or -1
  for (const std::string& g : shared.goals) {
    const auto it = std::find(classes.begin(), classes.end(), g);
    column.push_back(it == classes.end() ? -1 : static_cast<int>(it - classes.begin()));
  }
  std::vector<int> goal_index(shared.goals.size());
  for (std::size_t g = 0; g < goal_index.size(); ++g) goal_index[g] = static_cast<int>(g);
  PlanEvalResult result;
  result.goals = shared.goals;
  for (std::size_t s = 0; s < shared.scenes.size(); ++s) {
    const PlanEvalScene& scene = shared.scenes[s];
    PlanEvalTrial trial;
    trial.trial = scene.trial;
    trial.scene = scene.scene;
    trial.object = scene.object;
    trial.failure = scene.failure;
    if (trial.failure.empty() && votes[s].size() == 0) trial.failure = "no_candidate";  // not describable
    if (trial.failure.empty()) {
      trial.candidates = scene.candidates;
      for (std::size_t k = 0; k < trial.candidates.size(); ++k) {
        Eigen::VectorXd p(static_cast<Eigen::Index>(column.size()));
        for (std::size_t g = 0; g < column.size(); ++g) {
          p[static_cast<Eigen::Index>(g)] = column[g] < 0 ? 0.0 : votes[s](static_cast<Eigen::Index>(k), column[g]);
        }
        trial.candidates[k].probabilities = p;
      }
      trial.outcomes = scene.outcomes;
      trial.reasons = scene.reasons;
      trial.oracle_seconds = scene.oracle_seconds;
      trial.goals = ChooseForGoals(trial.candidates, goal_index, scene.sample_seed);
    }
    result.trials.push_back(std::move(trial));
  }
  return result;
}

PlanEvalRow PooledPlanEvalRow(const PlanEvalResult& result) {
  PlanEvalRow pooled;
  pooled.goal = "pooled";
  pooled.object = "all";
  for (const PlanEvalRow& r : SummarisePlanEval(result)) {
    if (r.object != "all") continue;
    pooled.trials += r.trials;
    pooled.planned += r.planned;
    pooled.random += r.random;
    pooled.oracle += r.oracle;
    pooled.planned_when_oracle += r.planned_when_oracle;
  }
  return pooled;
}

}  // namespace agpush::pipeline
