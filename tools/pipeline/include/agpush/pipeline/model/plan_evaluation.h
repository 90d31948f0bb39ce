#pragma once
/// @file
/// `agpush plan-eval`: the planner's closed loop in the simulator. Per trial,
/// a scene (object, pose, start) is drawn from a scenario with a seed the
/// model was not trained on, settled (sim::SettleObject), rendered through
/// the scenario's camera and noise, and segmented as a real tabletop
/// pipeline would before any push: the cluster nearest the optical axis
/// (sim::OpticalAxisLine). The model scores the candidate pushes of that
/// cloud once (planning.h); every candidate is then executed in the same
/// scene along its own line (sim::ExplicitLine through p_c along its
/// direction; speed, distance past contact and tracker from the scene's draw)
/// and labelled with the scenario's rules.
///
/// From those outcomes, per goal: **planned** succeeds when the candidate
/// ranked first for the goal reaches it; **random** when a candidate drawn
/// uniformly (seeded by the trial, not by time) does; **oracle** when any
/// candidate does, the best any planner could do with these candidates.
/// Trial t is the same scene for every goal. Executing every candidate is
/// what the oracle costs; `planned` alone would need one push.
///
/// Trials spread evenly over the scenario's samples (sample floor(t · n /
/// trials) of the n that match the object filter), so an arrangement of one
/// object after another is sampled across its objects; a mixture takes its
/// first matching samples.

#include "agpush/pipeline/evaluation/feature_table.h"
#include "agpush/pipeline/generation/scenario.h"
#include "agpush/pipeline/model/model_file.h"
#include "agpush/pipeline/model/planning.h"
#include "agpush/sim/labels.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

constexpr int kMaxPlanEvalTrials = 100000;  ///< README, "Bounded counts"

struct PlanEvalOptions {
  std::vector<std::string> goals;     ///< model classes to plan for; empty = all of them
  int trials = 100;                   ///< scenes, 1..kMaxPlanEvalTrials
  std::optional<std::uint64_t> seed;  ///< replaces the scenario's master seed
  std::vector<std::string> objects;   ///< only scenes of these objects; empty = every object
  bool allow_unseen = false;          ///< plan on objects the model was not trained on
  PlanOptions plan;
  int jobs = 0;                       ///< worker threads over the trials; 0 = hardware threads
  void Validate() const;              ///< throws std::invalid_argument naming the field
};

/// What one goal's choices did in one trial; indices into
/// PlanEvalTrial::candidates (generation order).
struct GoalTrial {
  int planned = -1;
  double planned_probability = 0;  ///< the model's goal probability of it
  int random = -1;
};

struct PlanEvalTrial {
  int trial = 0;
  std::int64_t scene = 0;       ///< the scenario sample index
  std::string object;
  /// Why the trial could not be planned on ("" when it was): the settling's
  /// reason (not_settled, ...), the segmentation's (no_object_in_view, ...),
  /// or no_candidate (no candidate line met the cloud).
  std::string failure;
  std::vector<PushCandidate> candidates;   ///< scored, generation order
  std::vector<sim::Label> outcomes;        ///< per candidate; kUnknown for an invalid push
  std::vector<sim::InvalidReason> reasons; ///< per candidate; kNone for a valid one
  std::vector<GoalTrial> goals;            ///< per PlanEvalResult::goals entry
  double plan_seconds = 0;    ///< describing and scoring the candidates
  double oracle_seconds = 0;  ///< executing all of them
};

struct PlanEvalResult {
  std::string descriptor;
  std::uint64_t seed = 0;          ///< the master seed the scenes were drawn with
  std::vector<std::string> goals;  ///< in the model's class order
  std::vector<PlanEvalTrial> trials;
};

/// Throws std::invalid_argument for bad options, a seed equal to the model's
/// training seed, a goal that is not one of the model's classes, a
/// regression model or a fingerprint mismatch, scenes of objects the model
/// never saw (unless allow_unseen), or fewer matching samples than trials.
/// `progress(done, total)` is called after each trial, from one thread at a time.
PlanEvalResult RunPlanEval(const Scenario& scenario, const Model& model, const std::string& model_path,
                           const PlanEvalOptions& options, const ProgressFn& progress = {});

/// A trial's scene before any model: settled, rendered, segmented, its
/// candidate pushes generated and every one executed. Nothing here depends on
/// a model, so one set of scenes serves many (the unseen-objects sweep).
struct PlanEvalScene {
  int trial = 0;
  std::int64_t scene = 0;         ///< the scenario sample index
  std::uint64_t sample_seed = 0;  ///< seeds the random picks (ChooseForGoals)
  std::string object;
  std::string failure;            ///< as PlanEvalTrial::failure
  features::ObjectCloud cloud;    ///< the segmented object, table frame
  std::vector<PushCandidate> candidates;    ///< unscored, generation order
  std::vector<sim::Label> outcomes;         ///< per candidate; kUnknown for an invalid push
  std::vector<sim::InvalidReason> reasons;  ///< per candidate
  double oracle_seconds = 0;
};

/// The scenes at `scenes` (PlanEvalScenes) of the scenario, over `jobs`
/// workers; `progress(done, total)` after each, from one thread at a time.
std::vector<PlanEvalScene> SimulatePlanEvalScenes(const Scenario& scenario, const std::vector<std::int64_t>& scenes,
                                                  const PlanOptions& plan, int jobs, const ProgressFn& progress = {});

/// Per goal class (indices into the candidates' probabilities): the
/// candidate ranked first (the first of the highest, RankCandidates' order)
/// and a uniformly drawn one, seeded by the scene's sample seed and the
/// goal's position in `goal_classes`.
std::vector<GoalTrial> ChooseForGoals(const std::vector<PushCandidate>& scored, const std::vector<int>& goal_classes,
                                      std::uint64_t sample_seed);

/// The scenario sample indices of the trials (file comment).
std::vector<std::int64_t> PlanEvalScenes(const Scenario& scenario, const sim::Catalogue& catalogue, int trials,
                                         const std::vector<std::string>& objects);

/// Success counts of one goal over some trials (successful scenes only).
struct PlanEvalRow {
  std::string goal, object;  ///< object "all" pools every object
  int trials = 0;            ///< scenes planned on
  int planned = 0, random = 0, oracle = 0;
  int planned_when_oracle = 0;  ///< planned successes among the oracle's
};

/// Per goal: one row per object (sorted), then "all".
std::vector<PlanEvalRow> SummarisePlanEval(const PlanEvalResult& result);

/// plan-eval.csv: goal,object,trials,planned,planned_lo,planned_hi,random,…,
/// oracle,…,oracle_trials,planned_given_oracle,… as rates with 95 % Wilson
/// intervals (empty when there are no trials), then per object and for all
/// a `mean` goal row: the mean over goals of each rate.
std::string FormatPlanEvalCsv(const std::vector<PlanEvalRow>& rows);

/// plan-eval-trials.csv: one row per trial and goal (the scene, what was
/// chosen, its outcome, the random pick's, how many candidates succeed).
std::string FormatPlanEvalTrialsCsv(const PlanEvalResult& result);

/// Bars of planned, random and oracle success per goal over all objects,
/// with their 95 % intervals, and planned among the oracle's successes.
/// Written atomically.
void WritePlanEvalPng(const std::string& path, const PlanEvalResult& result, const std::vector<PlanEvalRow>& rows);

}  // namespace agpush::pipeline
