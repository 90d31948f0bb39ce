#pragma once
/// @file
/// `agpush sweep` of kind `unseen-objects`: learning curves on objects never
/// seen in training. One training dataset and one test dataset are generated
/// once (tar layout, with their features); every cell trains on a nested
/// subset of the training dataset and is scored on the whole test dataset.
///
/// ```yaml
/// kind: unseen-objects
/// name: unseen-objects
/// split: ../household-split.yaml               # training and test objects (object_split.h)
/// train: {scenario: ../household-train.yaml, count: 100000}
/// test: {scenario: ../household-test.yaml, count: 5000}
/// evaluate: {trees: 500, trials: 3, seed: 1, jobs: 0}
/// plan_eval: {trials: 100, candidates: 200}     # scenes of the test scenario; trials 0 = none
/// real: ../../tests/data/real/dataset            # optional: a real dataset every cell also predicts
/// grid:
///   descriptors: [agosf-3, agsf, agvfh, vfh-contact+action]
///   train_objects: [6, 15, 30, all]          # the split's first N training objects
///   train_samples: [300, 1000, 3000, 10000, 30000, 100000]
/// ```
///
/// The training scenario must push only the split's training objects and the
/// test scenario only its test objects. A cell's training rows are the first
/// `train_samples` of its objects' valid samples taken round-robin (each
/// object's in id order, objects in the split's order), so the subsets are
/// nested and stratified by object; a cell whose objects hold fewer samples
/// is left out, with the reason in sweep.csv's `status`.
///
/// OUT/sweep.csv: cell, descriptor, train_objects, train_samples, status,
/// samples (training rows used), test_samples, f1 (pooled over the trials'
/// fits, as `agpush evaluate --test` computes it), f1_ci95_low/high (a
/// bootstrap over the test samples, learning::BootstrapMacroF1Interval),
/// accuracy, accuracy_ci95_low/high (Wilson, over the test samples),
/// r2_forward_m and r2_yaw_change_deg (HeldOutR2); plan_scenes (scenes
/// planned on), then planned, random, oracle and planned_given_oracle, each
/// a rate with its 95 % Wilson interval (`_lo`, `_hi`) over the (scene, goal)
/// pairs of the cell's plan-eval (unseen_plan_eval.h; `--allow-unseen` is
/// implied: the test objects are unseen by construction); real_samples,
/// real_accuracy, real_f1 (the trials' fits predicting the `real` dataset,
/// pooled, scored as ScorePredictions does); seconds; settings
/// (a hash of everything but the grid that a cell's numbers depend on: a row
/// is reused only when it matches). OUT/plan-eval/cell-<i>.csv: the cell's
/// plan-eval.csv. PNG: F1 and planned success (given the oracle's) against
/// training samples, one line per descriptor and object count.

#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/evaluation/evaluation.h"
#include "agpush/pipeline/generation/object_split.h"
#include "agpush/pipeline/generation/scenario.h"
#include "agpush/pipeline/sweep.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct UnseenSide {
  Scenario scenario;
  std::int64_t count = 0;
};

struct UnseenSweep {
  std::string source, name;
  ObjectSplit split;
  UnseenSide train, test;
  EvaluateOptions evaluate;  ///< forest and trials of every cell (no descriptors)
  int plan_trials = 100;     ///< plan-eval scenes of the test scenario; 0 = no plan-eval
  int plan_candidates = 200; ///< PlanOptions::ForCandidates
  std::string real;          ///< a real dataset folder every cell predicts; "" = none
  std::vector<std::string> descriptors;             ///< canonical names
  std::vector<std::optional<int>> train_objects;    ///< nullopt = all training objects
  std::vector<std::int64_t> train_samples;

  std::size_t cells() const { return descriptors.size() * train_objects.size() * train_samples.size(); }
};

/// Whether a sweep file's text declares `kind: unseen-objects`.
bool IsUnseenSweepText(const std::string& text);

/// Loads and validates the sweep: unknown keys, bad values, a scenario that
/// pushes an object of the other side (or one not in the split), an object
/// count above the split's are errors naming the file, line and key.
UnseenSweep LoadUnseenSweep(const std::string& path);
UnseenSweep ParseUnseenSweep(const std::string& text, const std::string& source, const std::string& base_dir);

/// The training rows of a cell: `row_objects` names each candidate row's
/// object (rows in id order); the rows of `objects` are dealt round-robin,
/// object by object in that order, each object's rows in order, and the first
/// `samples` kept, in row order. nullopt when they hold fewer.
std::optional<std::vector<std::size_t>> NestedTrainingRows(const std::vector<std::string>& row_objects,
                                                           const std::vector<std::string>& objects,
                                                           std::int64_t samples);

/// R² on the test table of a regression forest trained on `rows` of the
/// training table (descriptor `descriptor`) for a targets.h target, with
/// `seed`; rows whose target is undefined sit out. NaN with fewer than 2
/// rows on a side.
double HeldOutR2(const Dataset& train, const FeatureTable& train_table, const std::vector<std::size_t>& rows,
                 const Dataset& test, const FeatureTable& test_table, std::size_t descriptor, const std::string& target,
                 const learning::ForestOptions& forest, std::uint64_t seed);

/// Generates OUT/datasets/{train,test} once, then runs every cell not yet in
/// OUT/sweep.csv and writes it and the plot.
SweepSummary RunUnseenSweep(const UnseenSweep& sweep, const std::string& out_dir,
                            const std::function<void(const SweepProgress&)>& progress = {});

}  // namespace agpush::pipeline
