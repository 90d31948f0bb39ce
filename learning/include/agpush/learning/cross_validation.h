#pragma once
/// @file
/// Repeated stratified k-fold cross-validation as the paper ran it (t = 10
/// trials of k = 10 folds, Sec. IV-C), leave-one-group-out CV, and
/// train-on-A / test-on-B evaluation, all reporting the same metrics.
///
/// Determinism: trial i's folds come from a std::mt19937_64 seeded with
/// FoldSeed(seed, i), the same for every descriptor; the forest of (trial i,
/// fold j) is seeded with FitSeed(seed, fit_key, i, j). Fits run in parallel
/// on `jobs` threads and are gathered in (trial, fold) order, so every field
/// but `seconds` is bit-identical for any job count.

#include "agpush/learning/forest.h"
#include "agpush/learning/metrics.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace agpush::learning {

/// Which fits variable importance comes from. OpenCV's out-of-bag
/// permutation importance is costly (about ten times a plain fit: 3.5 s
/// against 0.36 s for 500 trees on 134 × 584), hence the default of one extra
/// fit; the agpush forest's costs about 1.1-1.5 times a plain fit.
enum class ImportanceMode {
  kNone,     ///< none; CvResult::importance is empty
  kFullFit,  ///< one extra fit on the whole dataset (seed FitSeed(seed, fit_key, -1, -1))
  kAllFolds, ///< averaged over every CV fit, as the paper did
};
std::string ToString(ImportanceMode mode);                    ///< "none", "full", "all"
ImportanceMode ImportanceModeFromString(const std::string& name);  ///< throws std::invalid_argument

/// Bounds of the counts a user types (README, "Bounded counts").
constexpr int kMaxTrials = 1000;
constexpr int kMaxFolds = 1000;

struct CvOptions {
  int trials = 10;          ///< repetitions with fresh folds and forests, 1..kMaxTrials
  int folds = 10;           ///< k, 2..kMaxFolds; every class with samples needs >= k of them
  std::uint64_t seed = 1;   ///< master seed of folds and forests
  int jobs = 0;             ///< worker threads; 0 = std::thread::hardware_concurrency()
  ImportanceMode importance = ImportanceMode::kFullFit;
  ImportanceKind importance_kind = ImportanceKind::kPermutation;  ///< see ImportanceKind
  void Validate() const;    ///< throws std::invalid_argument naming the bad field
};

/// Throws std::invalid_argument before any fit when `options` asks RTrees for
/// impurity importance, which OpenCV cannot give (no per-node sample counts).
void CheckImportanceKind(const ForestOptions& forest, const CvOptions& options);

/// Both kinds of variable importance, per feature (see ImportanceKind).
struct Importances {
  Eigen::VectorXf permutation;
  Eigen::VectorXf impurity;  ///< empty for opencv-rtrees, which cannot compute it
};

struct CvResult {
  ConfusionMatrix pooled;                ///< sum of per_fold
  std::vector<ConfusionMatrix> per_fold; ///< trials × folds, in (trial, fold) order
  F1Report pooled_f1;                    ///< the paper's F1, from `pooled`
  double f1_fold_mean = 0;               ///< mean of the per-fold macro F1s
  double accuracy = 0;                   ///< pooled accuracy
  std::vector<double> f1_per_trial;      ///< macro F1 of each trial's pooled matrix
  /// Per feature, of CvOptions::importance_kind (see ImportanceKind: agpush's
  /// permutation importance is raw and may be negative, RTrees' and the
  /// impurity kind sum to 1); averaged over the fits for kAllFolds; empty for
  /// kNone. A copy of one of `importances`.
  Eigen::VectorXf importance;
  Importances importances;               ///< both kinds, from the same fits; empty for kNone
  std::vector<int> held_out_groups;      ///< RunGroupedCv: the group of each fold; else empty
  double seconds = 0;                    ///< wall time; the only field that varies between runs
};

/// Stratified fold assignment: each class's samples, in an order shuffled by
/// a std::mt19937_64 seeded with `fold_seed` (Fisher-Yates, portable across
/// standard libraries), are dealt round-robin into the folds, continuing from class to
/// class, so every fold holds floor or ceil of n_c / folds samples of class c
/// and the fold sizes differ by at most one. Returns the fold of each sample.
/// Labels must lie in 0..n_classes-1 (throws std::invalid_argument).
std::vector<int> StratifiedFolds(const std::vector<int>& y, int n_classes, int folds, std::uint64_t fold_seed);

/// `options.trials` × `options.folds` stratified CV of a forest on X (n × d)
/// with labels y in 0..n_classes-1. A class without samples is allowed (it
/// ends up in pooled_f1.excluded_classes). Throws std::invalid_argument for
/// bad options, X rows ≠ y size, a label out of range, a non-finite feature
/// (naming row and column), fewer than two classes with samples, or a class
/// with fewer samples than folds (naming the class and its count).
CvResult RunRepeatedCv(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                       const ForestOptions& forest, const CvOptions& options, std::uint64_t fit_key = 0);

/// Leave-one-group-out CV: each distinct value of `groups` (one per row, e.g.
/// the object) is held out in turn, in ascending order, and the forest is
/// trained on the rest; `options.trials` repeats it with fresh forests (the
/// folds are fixed by the groups; options.folds is not used). Classes absent
/// from a held-out group and never predicted there are excluded from that
/// fold's macro mean. Throws std::invalid_argument as RunRepeatedCv, for
/// groups of the wrong size, or fewer than two groups.
CvResult RunGroupedCv(const Eigen::MatrixXf& X, const std::vector<int>& y, const std::vector<int>& groups,
                      int n_classes, const ForestOptions& forest, const CvOptions& options,
                      std::uint64_t fit_key = 0);

/// Trains on (X_train, y_train) and tests on (X_test, y_test), e.g. sim to
/// real. `options.trials` fits with seeds FitSeed(seed, fit_key, trial, 0)
/// give per_fold (one matrix per trial) and the pooled metrics; importance
/// as in RunRepeatedCv, from the training set. options.folds is not used.
/// `observe(trial, forest)`, when given, sees each trial's forest before it
/// is dropped (to score other rows with it), from worker threads, several at
/// once. Throws std::invalid_argument for bad options, mismatched column
/// counts, a training set with fewer than two classes, or the errors above.
using FitObserver = std::function<void(int trial, const TrainedForest& forest)>;
CvResult EvaluateTrainTest(const Eigen::MatrixXf& X_train, const std::vector<int>& y_train,
                           const Eigen::MatrixXf& X_test, const std::vector<int>& y_test, int n_classes,
                           const ForestOptions& forest, const CvOptions& options, std::uint64_t fit_key = 0,
                           const FitObserver& observe = {});

}  // namespace agpush::learning
