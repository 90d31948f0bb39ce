#pragma once
/// @file
/// Plan-eval in the unseen-objects sweep (unseen_sweep.h), paid for once and
/// shared by every cell. The test scenario's plan-eval scenes are simulated
/// once (PlanEvalScene: settled, rendered, segmented, every candidate
/// executed), since the outcome of a candidate does not depend on the model,
/// and every candidate is described once per descriptor. A cell then only
/// scores: the vote fractions of its trials' forests on the candidates,
/// averaged over the trials (one forest of trials × trees), choose the
/// planned push of each goal (plan_evaluation.h, ChooseForGoals).
///
/// The goals are the test dataset's classes in sim::Label order; the random
/// pick of goal g uses the goal's position there, so it is the same in every
/// cell. Rates pool every (scene, goal) pair of the scenes planned on.

#include "agpush/features/registry.h"
#include "agpush/learning/forest.h"
#include "agpush/pipeline/model/plan_evaluation.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct SharedPlanEval {
  std::vector<std::string> goals;                ///< class names, sim::Label order
  std::vector<PlanEvalScene> scenes;
  std::vector<std::vector<CandidateRows>> rows;  ///< [scene][descriptor]; empty for a failed scene
};

/// Simulates `trials` scenes of the scenario (PlanEvalScenes over all its
/// objects) and describes their candidates with every spec; `progress(done,
/// total)` counts scenes, simulating then describing (total 2 × trials).
SharedPlanEval PrepareSharedPlanEval(const Scenario& scenario, int trials, const PlanOptions& plan,
                                     const std::vector<features::DescriptorSpec>& specs,
                                     const std::vector<std::string>& goals, int jobs, const ProgressFn& progress = {});

/// The vote fractions of a cell's fits on every scene's candidates, summed
/// per fit (trial) and averaged by Mean; Add is called from several threads
/// at once (learning::FitObserver).
class CellVotes {
 public:
  CellVotes(const SharedPlanEval& shared, std::size_t descriptor, int trials);
  void Add(int trial, const learning::TrainedForest& forest);
  /// Per scene: candidates × classes, the mean over the trials in trial order
  /// (empty for a scene not planned on).
  std::vector<Eigen::MatrixXd> Mean() const;

 private:
  const SharedPlanEval& shared_;
  std::size_t descriptor_;
  std::vector<std::vector<Eigen::MatrixXd>> votes_;  // [trial][scene]
};

/// The cell's plan-eval: `classes` are the forest's classes in order (the
/// columns of `votes`); a goal that is not one of them has probability 0
/// everywhere, so its planned push is the first candidate. The result's
/// candidate probabilities are per goal (in `goals` order). Scenes whose descriptor rows failed count as failed trials
/// (no_candidate), as in RunPlanEval.
PlanEvalResult ScoreSharedPlanEval(const SharedPlanEval& shared, const std::vector<Eigen::MatrixXd>& votes,
                                   const std::vector<std::string>& classes);

/// Success counts pooled over the goals: the "all"-object rows of
/// SummarisePlanEval summed (goal "pooled").
PlanEvalRow PooledPlanEvalRow(const PlanEvalResult& result);

}  // namespace agpush::pipeline
