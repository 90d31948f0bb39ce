#include "agpush/pipeline/unseen_plan_eval.h"

#include "agpush/pipeline/generation/seeds.h"

#include <gtest/gtest.h>

#include <random>

namespace agpush::pipeline {
namespace {

// Two scenes of three candidates each, by hand; the second could not be
// planned on.
SharedPlanEval TwoScenes() {
  SharedPlanEval shared;
  shared.goals = {"topple", "translate"};
  PlanEvalScene a;
  a.trial = 0;
  a.scene = 4;
  a.sample_seed = 77;
  a.object = "mug";
  a.candidates.resize(3);
  a.outcomes = {sim::Label::kTranslate, sim::Label::kTopple, sim::Label::kUnknown};
  a.reasons = {sim::InvalidReason::kNone, sim::InvalidReason::kNone, sim::InvalidReason::kNoContact};
  PlanEvalScene b;
  b.trial = 1;
  b.scene = 9;
  b.object = "bowl";
  b.failure = "no_object_in_view";
  shared.scenes = {a, b};
  shared.rows.resize(2);
  return shared;
}

int RandomPick(std::uint64_t sample_seed, std::size_t goal, int n) {
  std::mt19937_64 rng(SubSeed(sample_seed, kPlanRandomStream + goal));
  return std::uniform_int_distribution<int>(0, n - 1)(rng);
}

TEST(ScoreSharedPlanEval, ChoosesTheHighestVoteOfEachGoalAndCountsLikePlanEval) {
  const SharedPlanEval shared = TwoScenes();
  // Forest classes in another order than the goals, one goal missing.
  Eigen::MatrixXd votes(3, 2);
  votes << 0.7, 0.1,   // rotate_left, translate
           0.2, 0.3,
           0.1, 0.3;   // ties with candidate 1 for translate: the first wins
  const PlanEvalResult r = ScoreSharedPlanEval(shared, {votes, Eigen::MatrixXd()}, {"rotate_left", "translate"});
  ASSERT_EQ(r.trials.size(), 2u);
  EXPECT_EQ(r.trials[1].failure, "no_object_in_view");
  const PlanEvalTrial& t = r.trials[0];
  ASSERT_EQ(t.goals.size(), 2u);
  EXPECT_EQ(t.goals[0].planned, 0);  // topple is no class of the forest: all 0, the first candidate
  EXPECT_EQ(t.goals[0].planned_probability, 0.0);
  EXPECT_EQ(t.goals[1].planned, 1);
  EXPECT_EQ(t.goals[1].planned_probability, 0.3);
  EXPECT_EQ(t.goals[0].random, RandomPick(77, 0, 3));
  EXPECT_EQ(t.goals[1].random, RandomPick(77, 1, 3));
  EXPECT_EQ(t.candidates[2].probabilities, Eigen::Vector2d(0.0, 0.3));

  // Topple: planned 0 (translate) fails, the oracle has candidate 1.
  // Translate: planned 1 (topple) fails, the oracle has candidate 0.
  const PlanEvalRow pooled = PooledPlanEvalRow(r);
  EXPECT_EQ(pooled.trials, 2);
  EXPECT_EQ(pooled.planned, 0);
  EXPECT_EQ(pooled.oracle, 2);
  EXPECT_EQ(pooled.planned_when_oracle, 0);
  const int random = (RandomPick(77, 0, 3) == 1) + (RandomPick(77, 1, 3) == 0);
  EXPECT_EQ(pooled.random, random);
}

TEST(CellVotes, MeanIsTheAverageOfTheTrialsForestsVotes) {
  SharedPlanEval shared = TwoScenes();
  // Scene 0's candidates described by one feature; the forests learn x > 0.5.
  shared.rows[0].resize(1);
  Eigen::MatrixXf& candidates = shared.rows[0][0].X;
  candidates.resize(3, 1);
  candidates(0, 0) = 0.1f;
  candidates(1, 0) = 0.9f;
  candidates(2, 0) = 0.6f;
  Eigen::MatrixXf X(40, 1);
  std::vector<int> y;
  for (int i = 0; i < 40; ++i) {
    X(i, 0) = static_cast<float>(i) / 40;
    y.push_back(i >= 20);
  }
  learning::ForestOptions forest;
  forest.trees = 15;
  const learning::TrainedForest f0 = learning::TrainForest(X, y, 2, forest, 3);
  const learning::TrainedForest f1 = learning::TrainForest(X, y, 2, forest, 4);
  CellVotes votes(shared, 0, 2);
  votes.Add(1, f1);  // in any order, as worker threads finish
  votes.Add(0, f0);
  const std::vector<Eigen::MatrixXd> mean = votes.Mean();
  ASSERT_EQ(mean.size(), 2u);
  EXPECT_EQ(mean[1].size(), 0);  // the failed scene
  const Eigen::MatrixXd expected = (f0.PredictProba(shared.rows[0][0].X) + f1.PredictProba(shared.rows[0][0].X)) / 2.0;
  EXPECT_EQ(mean[0], expected);
  EXPECT_NEAR(mean[0](0, 0), 1.0, 1e-12);  // x = 0.1: every tree says class 0
  EXPECT_NEAR(mean[0](1, 1), 1.0, 1e-12);
}

}  // namespace
}  // namespace agpush::pipeline
