#include "agpush/learning/cross_validation.h"

#include "agpush/learning/seeding.h"
#include "dataset_checks.h"
#include "agpush/base/option_error.h"
#include "agpush/base/enum_names.h"
#include "agpush/base/parallel.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <random>
#include <stdexcept>

namespace agpush::learning {
namespace {

// Uniform in [0, bound] by rejection: unlike std::uniform_int_distribution,
// whose algorithm each standard library chooses, this gives the same folds
// everywhere.
std::uint64_t UniformUpTo(std::mt19937_64& rng, std::uint64_t bound) {
  if (bound == 0) return 0;
  const std::uint64_t range = bound + 1;
  if (range == 0) return rng();  // bound = 2^64 - 1
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  std::uint64_t draw;
  do {
    draw = rng();
  } while (draw >= limit);
  return draw % range;
}

void Shuffle(std::vector<int>& values, std::mt19937_64& rng) {
  for (std::size_t i = values.size(); i > 1; --i) {
    std::swap(values[i - 1], values[UniformUpTo(rng, i - 1)]);
  }
}

// Both kinds of one forest; impurity only where the backend has it (RTrees
// keeps no per-node sample counts).
Importances ImportancesOf(const TrainedForest& trained) {
  Importances out;
  out.permutation = trained.VariableImportance(ImportanceKind::kPermutation);
  if (trained.backend() == ForestBackend::kAgpush) out.impurity = trained.VariableImportance(ImportanceKind::kImpurity);
  return out;
}

ConfusionMatrix FitAndTest(const Eigen::MatrixXf& X_train, const std::vector<int>& y_train,
                           const Eigen::MatrixXf& X_test, const std::vector<int>& y_test, int n_classes,
                           ForestOptions forest, std::uint64_t seed, Importances* importance,
                           const std::function<void(const TrainedForest&)>& observe = {}) {
  forest.compute_importance = importance != nullptr;
  const TrainedForest trained = TrainForest(X_train, y_train, n_classes, forest, seed);
  if (importance) *importance = ImportancesOf(trained);
  if (observe) observe(trained);
  return CountConfusion(y_test, trained.Predict(X_test), n_classes);
}

// Trains on the rows whose part is not `held_out` and tests on the others.
ConfusionMatrix FitHeldOut(const Eigen::MatrixXf& X, const std::vector<int>& y, const std::vector<int>& part_of,
                           int held_out, int n_classes, const ForestOptions& forest, std::uint64_t seed,
                           Importances* importance) {
  std::vector<int> train_rows, test_rows;
  for (std::size_t row = 0; row < y.size(); ++row) {
    (part_of[row] == held_out ? test_rows : train_rows).push_back(static_cast<int>(row));
  }
  std::vector<int> y_train(train_rows.size()), y_test(test_rows.size());
  for (std::size_t i = 0; i < train_rows.size(); ++i) y_train[i] = y[train_rows[i]];
  for (std::size_t i = 0; i < test_rows.size(); ++i) y_test[i] = y[test_rows[i]];
  return FitAndTest(X(train_rows, Eigen::all), y_train, X(test_rows, Eigen::all), y_test, n_classes, forest, seed,
                    importance);
}

Importances FullFitImportance(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                              ForestOptions forest, std::uint64_t seed) {
  forest.compute_importance = true;
  return ImportancesOf(TrainForest(X, y, n_classes, forest, seed));
}

// Accumulated in double, in fit order, so the mean is independent of jobs.
Eigen::VectorXf MeanOf(const std::vector<Importances>& importances, Eigen::VectorXf Importances::*kind) {
  if ((importances.front().*kind).size() == 0) return {};
  Eigen::VectorXd sum = Eigen::VectorXd::Zero((importances.front().*kind).size());
  for (const Importances& importance : importances) sum += (importance.*kind).cast<double>();
  return (sum / static_cast<double>(importances.size())).cast<float>();
}

Importances MeanImportance(const std::vector<Importances>& importances) {
  return {MeanOf(importances, &Importances::permutation), MeanOf(importances, &Importances::impurity)};
}

CvResult Summarize(std::vector<ConfusionMatrix> per_fold, int trials, Importances importance, ImportanceKind kind) {
  CvResult result;
  result.per_fold = std::move(per_fold);
  result.pooled = SumConfusions(result.per_fold);
  result.pooled_f1 = PooledF1(result.pooled);
  result.f1_fold_mean = MeanMacroF1(result.per_fold);
  result.accuracy = result.pooled_f1.accuracy;
  const std::size_t per_trial = result.per_fold.size() / static_cast<std::size_t>(trials);
  for (int t = 0; t < trials; ++t) {
    const auto begin = result.per_fold.begin() + static_cast<std::ptrdiff_t>(t * per_trial);
    result.f1_per_trial.push_back(
        PooledF1(SumConfusions(std::vector<ConfusionMatrix>(begin, begin + static_cast<std::ptrdiff_t>(per_trial))))
            .macro_f1);
  }
  result.importance = kind == ImportanceKind::kImpurity ? importance.impurity : importance.permutation;
  result.importances = std::move(importance);
  return result;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The fits of one evaluation: an optional whole-training-set importance fit
// first (it is the longest, so it starts first), then `n_fits` fits, each
// producing a confusion matrix and, for kAllFolds, an importance vector.
struct FitPlan {
  int n_fits = 0;
  bool full_fit = false;
  bool importance_per_fit = false;
};

template <typename FullFitFn, typename FitFn>
Importances RunPlan(const FitPlan& plan, int jobs, const FullFitFn& full_fit, const FitFn& fit,
                        std::vector<ConfusionMatrix>* confusions) {
  const int extra = plan.full_fit ? 1 : 0;
  confusions->assign(plan.n_fits, ConfusionMatrix());
  std::vector<Importances> importances(plan.importance_per_fit ? plan.n_fits : 0);
  Importances full_importance;
  const int n_tasks = extra + plan.n_fits;
  base::ParallelFor(n_tasks, jobs, [&](std::int64_t task) {
    if (task < extra) {
      full_importance = full_fit();
      return;
    }
    const int i = static_cast<int>(task) - extra;
    (*confusions)[i] = fit(i, plan.importance_per_fit ? &importances[i] : nullptr);
  });
  if (plan.full_fit) return full_importance;
  if (plan.importance_per_fit) return MeanImportance(importances);
  return {};
}

constexpr base::EnumTable<ImportanceMode, 3> kImportanceModeNames = {
    {{ImportanceMode::kNone, "none"}, {ImportanceMode::kFullFit, "full"}, {ImportanceMode::kAllFolds, "all"}}};

FitPlan MakePlan(int n_fits, ImportanceMode mode) {
  FitPlan plan;
  plan.n_fits = n_fits;
  plan.full_fit = mode == ImportanceMode::kFullFit;
  plan.importance_per_fit = mode == ImportanceMode::kAllFolds;
  return plan;
}

}  // namespace

void CheckImportanceKind(const ForestOptions& forest, const CvOptions& options) {
  if (options.importance != ImportanceMode::kNone && options.importance_kind == ImportanceKind::kImpurity &&
      forest.backend == ForestBackend::kOpenCvRTrees) {
    throw base::OptionError({"CvOptions", "importance_kind"},
                            "impurity needs the agpush forest: opencv-rtrees keeps no per-node sample counts");
  }
}

std::string ToString(ImportanceMode mode) { return base::EnumToString(kImportanceModeNames, mode); }

ImportanceMode ImportanceModeFromString(const std::string& name) {
  return base::EnumFromString(kImportanceModeNames, name, "importance mode");
}

void CvOptions::Validate() const {
  if (trials < 1 || trials > kMaxTrials) {
    throw std::invalid_argument("cross-validation: trials must be in [1, " + std::to_string(kMaxTrials) + "], got " +
                                std::to_string(trials));
  }
  if (folds < 2 || folds > kMaxFolds) {
    throw std::invalid_argument("cross-validation: folds must be in [2, " + std::to_string(kMaxFolds) + "], got " +
                                std::to_string(folds));
  }
  if (jobs < 0) {
    throw std::invalid_argument("cross-validation: jobs must be >= 0 (0 = hardware threads), got " +
                                std::to_string(jobs));
  }
  ToString(importance);       // rejects a value outside the enum
  ToString(importance_kind);  // likewise
}

std::vector<int> StratifiedFolds(const std::vector<int>& y, int n_classes, int folds, std::uint64_t fold_seed) {
  if (folds < 1) throw std::invalid_argument("folds: need >= 1 fold, got " + std::to_string(folds));
  std::vector<std::vector<int>> members(static_cast<std::size_t>(std::max(n_classes, 0)));
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] < 0 || y[i] >= n_classes) {
      throw std::invalid_argument("folds: label " + std::to_string(y[i]) + " at row " + std::to_string(i) +
                                  " is outside 0.." + std::to_string(n_classes - 1));
    }
    members[y[i]].push_back(static_cast<int>(i));
  }
  std::mt19937_64 rng(fold_seed);
  std::vector<int> fold_of(y.size(), -1);
  int position = 0;
  for (std::vector<int>& rows : members) {
    Shuffle(rows, rng);
    for (int row : rows) fold_of[row] = position++ % folds;
  }
  return fold_of;
}

CvResult RunRepeatedCv(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                       const ForestOptions& forest, const CvOptions& options, std::uint64_t fit_key) {
  const auto start = std::chrono::steady_clock::now();
  forest.Validate();
  options.Validate();
  CheckImportanceKind(forest, options);
  internal::CheckLabelledMatrix(X, y, n_classes, "dataset");
  const std::vector<int> counts = internal::ClassCounts(y, n_classes);
  internal::CheckTwoClasses(counts, "dataset");
  for (int c = 0; c < n_classes; ++c) {
    if (counts[c] > 0 && counts[c] < options.folds) {
      throw std::invalid_argument("dataset: class " + std::to_string(c) + " has " + std::to_string(counts[c]) +
                                  " samples, fewer than the " + std::to_string(options.folds) +
                                  " folds; every fold needs at least one");
    }
  }

  std::vector<std::vector<int>> fold_of(options.trials);
  for (int t = 0; t < options.trials; ++t) {
    fold_of[t] = StratifiedFolds(y, n_classes, options.folds, FoldSeed(options.seed, t));
  }
  auto full_fit = [&]() {
    return FullFitImportance(X, y, n_classes, forest, FitSeed(options.seed, fit_key, -1, -1));
  };
  auto fit = [&](int i, Importances* importance) {
    const int trial = i / options.folds, fold = i % options.folds;
    return FitHeldOut(X, y, fold_of[trial], fold, n_classes, forest,
                      FitSeed(options.seed, fit_key, trial, fold), importance);
  };
  std::vector<ConfusionMatrix> per_fold;
  Importances importance =
      RunPlan(MakePlan(options.trials * options.folds, options.importance), options.jobs, full_fit, fit, &per_fold);
  CvResult result = Summarize(std::move(per_fold), options.trials, std::move(importance), options.importance_kind);
  result.seconds = SecondsSince(start);
  return result;
}

CvResult RunGroupedCv(const Eigen::MatrixXf& X, const std::vector<int>& y, const std::vector<int>& groups,
                      int n_classes, const ForestOptions& forest, const CvOptions& options, std::uint64_t fit_key) {
  const auto start = std::chrono::steady_clock::now();
  forest.Validate();
  options.Validate();
  CheckImportanceKind(forest, options);
  internal::CheckLabelledMatrix(X, y, n_classes, "dataset");
  internal::CheckTwoClasses(internal::ClassCounts(y, n_classes), "dataset");
  if (groups.size() != y.size()) {
    throw std::invalid_argument("grouped cross-validation: " + std::to_string(groups.size()) + " groups for " +
                                std::to_string(y.size()) + " samples");
  }
  std::vector<int> distinct = groups;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 2) {
    throw std::invalid_argument("grouped cross-validation: need at least two groups, got " +
                                std::to_string(distinct.size()));
  }
  const int n_groups = static_cast<int>(distinct.size());

  auto full_fit = [&]() {
    return FullFitImportance(X, y, n_classes, forest, FitSeed(options.seed, fit_key, -1, -1));
  };
  auto fit = [&](int i, Importances* importance) {
    const int trial = i / n_groups, fold = i % n_groups;
    return FitHeldOut(X, y, groups, distinct[fold], n_classes, forest,
                      FitSeed(options.seed, fit_key, trial, fold), importance);
  };
  std::vector<ConfusionMatrix> per_fold;
  Importances importance =
      RunPlan(MakePlan(options.trials * n_groups, options.importance), options.jobs, full_fit, fit, &per_fold);
  CvResult result = Summarize(std::move(per_fold), options.trials, std::move(importance), options.importance_kind);
  for (int t = 0; t < options.trials; ++t) {
    result.held_out_groups.insert(result.held_out_groups.end(), distinct.begin(), distinct.end());
  }
  result.seconds = SecondsSince(start);
  return result;
}

CvResult EvaluateTrainTest(const Eigen::MatrixXf& X_train, const std::vector<int>& y_train,
                           const Eigen::MatrixXf& X_test, const std::vector<int>& y_test, int n_classes,
                           const ForestOptions& forest, const CvOptions& options, std::uint64_t fit_key,
                           const FitObserver& observe) {
  const auto start = std::chrono::steady_clock::now();
  forest.Validate();
  options.Validate();
  CheckImportanceKind(forest, options);
  internal::CheckLabelledMatrix(X_train, y_train, n_classes, "training set");
  internal::CheckLabelledMatrix(X_test, y_test, n_classes, "test set");
  if (X_test.cols() != X_train.cols()) {
    throw std::invalid_argument("train/test: the training set has " + std::to_string(X_train.cols()) +
                                " features, the test set " + std::to_string(X_test.cols()));
  }
  internal::CheckTwoClasses(internal::ClassCounts(y_train, n_classes), "training set");

  auto full_fit = [&]() {
    return FullFitImportance(X_train, y_train, n_classes, forest, FitSeed(options.seed, fit_key, -1, -1));
  };
  auto fit = [&](int trial, Importances* importance) {
    std::function<void(const TrainedForest&)> seen;
    if (observe) seen = [&, trial](const TrainedForest& f) { observe(trial, f); };
    return FitAndTest(X_train, y_train, X_test, y_test, n_classes, forest, FitSeed(options.seed, fit_key, trial, 0),
                      importance, seen);
  };
  std::vector<ConfusionMatrix> per_fold;
  Importances importance =
      RunPlan(MakePlan(options.trials, options.importance), options.jobs, full_fit, fit, &per_fold);
  CvResult result = Summarize(std::move(per_fold), options.trials, std::move(importance), options.importance_kind);
  result.seconds = SecondsSince(start);
  return result;
}

}  // namespace agpush::learning
