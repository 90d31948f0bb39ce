#include "agpush/learning/cross_validation.h"

#include "agpush/learning/seeding.h"
#include "learning/synthetic_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace agpush::learning {
namespace {

using test::Labelled;

// The paper's class totals (Table I): topple, translate, rotate_left, rotate_right.
const std::vector<int> kPaperCounts = {33, 42, 32, 27};

ForestOptions SmallForest(int trees = 50) {
  ForestOptions options;
  options.trees = trees;
  return options;
}

CvOptions Cv(int trials, int folds, int jobs, ImportanceMode importance = ImportanceMode::kNone) {
  CvOptions options;
  options.trials = trials;
  options.folds = folds;
  options.jobs = jobs;
  options.importance = importance;
  return options;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

void ExpectIdentical(const CvResult& a, const CvResult& b) {
  EXPECT_EQ(a.pooled, b.pooled);
  ASSERT_EQ(a.per_fold.size(), b.per_fold.size());
  for (std::size_t i = 0; i < a.per_fold.size(); ++i) EXPECT_EQ(a.per_fold[i], b.per_fold[i]) << "fold " << i;
  // Bit-equal, not approximately equal.
  EXPECT_EQ(a.pooled_f1.macro_f1, b.pooled_f1.macro_f1);
  EXPECT_EQ(a.f1_fold_mean, b.f1_fold_mean);
  EXPECT_EQ(a.accuracy, b.accuracy);
  EXPECT_EQ(a.f1_per_trial, b.f1_per_trial);
  EXPECT_EQ(a.importance, b.importance);
}

TEST(StratifiedFolds, EachFoldHoldsItsProportionalShareOfEveryClassWithinOne) {
  std::vector<int> y;
  for (int c = 0; c < 4; ++c) y.insert(y.end(), kPaperCounts[c], c);
  const int k = 10;
  const std::vector<int> fold_of = StratifiedFolds(y, 4, k, 77);
  ASSERT_EQ(fold_of.size(), y.size());
  std::vector<std::vector<int>> counts(k, std::vector<int>(4, 0));
  std::vector<int> sizes(k, 0);
  for (std::size_t i = 0; i < y.size(); ++i) {
    ASSERT_GE(fold_of[i], 0);
    ASSERT_LT(fold_of[i], k);
    ++counts[fold_of[i]][y[i]];
    ++sizes[fold_of[i]];
  }
  for (int f = 0; f < k; ++f) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_LT(std::abs(counts[f][c] - kPaperCounts[c] / static_cast<double>(k)), 1.0) << "fold " << f << " class " << c;
    }
  }
  EXPECT_LE(*std::max_element(sizes.begin(), sizes.end()) - *std::min_element(sizes.begin(), sizes.end()), 1);
}

TEST(StratifiedFolds, SameSeedSameFoldsOtherSeedOtherFolds) {
  std::vector<int> y;
  for (int c = 0; c < 4; ++c) y.insert(y.end(), kPaperCounts[c], c);
  EXPECT_EQ(StratifiedFolds(y, 4, 10, 5), StratifiedFolds(y, 4, 10, 5));
  EXPECT_NE(StratifiedFolds(y, 4, 10, 5), StratifiedFolds(y, 4, 10, 6));
  // Trials draw different folds from one master seed.
  EXPECT_NE(StratifiedFolds(y, 4, 10, FoldSeed(1, 0)), StratifiedFolds(y, 4, 10, FoldSeed(1, 1)));
}

TEST(RunRepeatedCv, ReachesAPerfectScoreOnASeparableProblem) {
  const Labelled data = test::Separable(kPaperCounts, 10, 1);
  const CvResult result = RunRepeatedCv(data.X, data.y, 4, SmallForest(), Cv(2, 10, 2));
  EXPECT_EQ(result.pooled_f1.macro_f1, 1.0);
  EXPECT_EQ(result.f1_fold_mean, 1.0);
  EXPECT_EQ(result.accuracy, 1.0);
  EXPECT_EQ(result.f1_per_trial, (std::vector<double>{1.0, 1.0}));
  ASSERT_EQ(result.per_fold.size(), 20u);
  // Every sample is tested once per trial: the pooled diagonal is 2 x counts.
  for (int c = 0; c < 4; ++c) EXPECT_EQ(result.pooled(c, c), 2 * kPaperCounts[c]);
  EXPECT_EQ(result.pooled.sum(), 2 * 134);
  EXPECT_EQ(result.importance.size(), 0);
  EXPECT_TRUE(result.held_out_groups.empty());
  EXPECT_GT(result.seconds, 0.0);
}

TEST(RunRepeatedCv, LandsNearChanceOnUninformativeLabels) {
  // 4 balanced classes of pure noise: chance-level macro F1 is about 0.25.
  // Over 2 x 10 folds of 200 samples (400 predictions), the standard error of
  // the pooled accuracy is sqrt(0.25 * 0.75 / 400) = 0.022, so 0.25 ± 0.1 is
  // a 4.6-sigma band: it fails only if the forest does find signal in noise
  // (e.g. folds leaking test rows into training).
  const Labelled data = test::Noise({50, 50, 50, 50}, 20, 3);
  const CvResult result = RunRepeatedCv(data.X, data.y, 4, SmallForest(100), Cv(2, 10, 2));
  EXPECT_NEAR(result.pooled_f1.macro_f1, 0.25, 0.1);
  EXPECT_NEAR(result.accuracy, 0.25, 0.1);
}

TEST(RunRepeatedCv, IsBitIdenticalForOneAndTwoJobs) {
  const Labelled data = test::Noise(kPaperCounts, 16, 4);
  for (ImportanceMode mode : {ImportanceMode::kFullFit, ImportanceMode::kAllFolds}) {
    const CvResult one = RunRepeatedCv(data.X, data.y, 4, SmallForest(30), Cv(2, 5, 1, mode), 9);
    const CvResult two = RunRepeatedCv(data.X, data.y, 4, SmallForest(30), Cv(2, 5, 2, mode), 9);
    ExpectIdentical(one, two);
    EXPECT_EQ(one.importance.size(), 16);
  }
}

TEST(RunRepeatedCv, SameSeedReproducesAndOtherSeedsOrKeysDiffer) {
  const Labelled data = test::Noise(kPaperCounts, 16, 4);
  const CvResult a = RunRepeatedCv(data.X, data.y, 4, SmallForest(30), Cv(1, 5, 2), 1);
  const CvResult b = RunRepeatedCv(data.X, data.y, 4, SmallForest(30), Cv(1, 5, 2), 1);
  ExpectIdentical(a, b);
  CvOptions other_seed = Cv(1, 5, 2);
  other_seed.seed = 2;
  EXPECT_NE(RunRepeatedCv(data.X, data.y, 4, SmallForest(30), other_seed, 1).pooled, a.pooled);
  EXPECT_NE(RunRepeatedCv(data.X, data.y, 4, SmallForest(30), Cv(1, 5, 2), 2).pooled, a.pooled);
}

TEST(RunRepeatedCv, PerTrialAndPerFoldScoresAreConsistentWithThePool) {
  const Labelled data = test::Noise(kPaperCounts, 10, 8);
  const CvResult result = RunRepeatedCv(data.X, data.y, 4, SmallForest(20), Cv(3, 5, 2));
  ASSERT_EQ(result.per_fold.size(), 15u);
  EXPECT_EQ(result.pooled, SumConfusions(result.per_fold));
  EXPECT_EQ(result.pooled_f1.macro_f1, PooledF1(result.pooled).macro_f1);
  EXPECT_EQ(result.f1_fold_mean, MeanMacroF1(result.per_fold));
  for (int t = 0; t < 3; ++t) {
    const std::vector<ConfusionMatrix> trial(result.per_fold.begin() + 5 * t, result.per_fold.begin() + 5 * (t + 1));
    EXPECT_EQ(result.f1_per_trial[t], PooledF1(SumConfusions(trial)).macro_f1);
    EXPECT_EQ(SumConfusions(trial).sum(), 134);  // each trial tests every sample once
  }
}

TEST(RunRepeatedCv, FullFitImportanceFindsTheInformativeFeatures) {
  const Labelled data = test::Separable(kPaperCounts, 12, 5);  // features 0..3 carry the classes
  ForestOptions rtrees = SmallForest(100);
  rtrees.backend = ForestBackend::kOpenCvRTrees;  // OpenCV's importance sums to 1
  const CvResult result = RunRepeatedCv(data.X, data.y, 4, rtrees, Cv(1, 5, 2, ImportanceMode::kFullFit));
  ASSERT_EQ(result.importance.size(), 12);
  EXPECT_NEAR(result.importance.sum(), 1.0f, 1e-5f);
  EXPECT_GT(result.importance.head(4).minCoeff(), result.importance.tail(8).maxCoeff());
}

TEST(RunRepeatedCv, ReportsTheRequestedImportanceKindOfTheFullFit) {
  const Labelled data = test::Separable(kPaperCounts, 12, 5);
  CvOptions cv = Cv(1, 5, 2, ImportanceMode::kFullFit);
  const CvResult permutation = RunRepeatedCv(data.X, data.y, 4, SmallForest(100), cv, 3);
  cv.importance_kind = ImportanceKind::kImpurity;
  const CvResult impurity = RunRepeatedCv(data.X, data.y, 4, SmallForest(100), cv, 3);
  // The same full fit (seed FitSeed(seed, 3, -1, -1)) reports either kind.
  ForestOptions forest = SmallForest(100);
  forest.compute_importance = true;
  const TrainedForest full = TrainForest(data.X, data.y, 4, forest, FitSeed(cv.seed, 3, -1, -1));
  EXPECT_EQ(permutation.importance, full.VariableImportance(ImportanceKind::kPermutation));
  EXPECT_EQ(impurity.importance, full.VariableImportance(ImportanceKind::kImpurity));
  EXPECT_NEAR(impurity.importance.sum(), 1.0f, 1e-5f);
  EXPECT_GT(permutation.importance.head(4).minCoeff(), permutation.importance.tail(8).maxCoeff());
  EXPECT_EQ(permutation.pooled, impurity.pooled);  // the CV fits do not depend on the kind
}

TEST(RunRepeatedCv, AllowsAClassWithoutSamplesAndExcludesIt) {
  const Labelled data = test::Separable({30, 0, 30, 30}, 6, 2);
  const CvResult result = RunRepeatedCv(data.X, data.y, 4, SmallForest(20), Cv(1, 10, 2));
  EXPECT_EQ(result.pooled_f1.excluded_classes, std::vector<int>{1});
  EXPECT_EQ(result.pooled_f1.macro_f1, 1.0);
}

TEST(RunRepeatedCv, RejectsBadInputNamingIt) {
  const Labelled data = test::Separable(kPaperCounts, 4, 1);
  const ForestOptions forest = SmallForest(5);
  const CvOptions cv = Cv(1, 10, 1);
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(data.X, std::vector<int>(134, 2), 4, forest, cv); }),
            "dataset: only one class (2) has samples; a classifier needs at least two");
  const Labelled few = test::Separable({33, 42, 7, 27}, 4, 1);
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(few.X, few.y, 4, forest, cv); }),
            "dataset: class 2 has 7 samples, fewer than the 10 folds; every fold needs at least one");
  Eigen::MatrixXf nan_X = data.X;
  nan_X(17, 3) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(nan_X, data.y, 4, forest, cv); }),
            "dataset: feature at row 17, column 3 is nan; features must be finite");
  nan_X(17, 3) = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(nan_X, data.y, 4, forest, cv); }),
            "dataset: feature at row 17, column 3 is -inf; features must be finite");
  const std::vector<int> short_y(data.y.begin(), data.y.end() - 1);
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(data.X, short_y, 4, forest, cv); }),
            "dataset: the feature matrix has 134 rows but there are 133 labels");
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(data.X, data.y, 4, forest, Cv(0, 10, 1)); }),
            "cross-validation: trials must be in [1, 1000], got 0");
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(data.X, data.y, 4, forest, Cv(1, 1, 1)); }),
            "cross-validation: folds must be in [2, 1000], got 1");
  EXPECT_EQ(ErrorOf([&] { RunRepeatedCv(data.X, data.y, 4, forest, Cv(1, 10, -1)); }),
            "cross-validation: jobs must be >= 0 (0 = hardware threads), got -1");
}

TEST(ImportanceMode, RoundTripsItsNames) {
  for (ImportanceMode mode : {ImportanceMode::kNone, ImportanceMode::kFullFit, ImportanceMode::kAllFolds}) {
    EXPECT_EQ(ImportanceModeFromString(ToString(mode)), mode);
  }
  EXPECT_EQ(ToString(ImportanceMode::kAllFolds), "all");
  EXPECT_THROW(ImportanceModeFromString("some"), std::invalid_argument);
  EXPECT_EQ(CvOptions().importance, ImportanceMode::kFullFit);
  EXPECT_EQ(CvOptions().importance_kind, ImportanceKind::kPermutation);
}

TEST(RunGroupedCv, HoldsOutEachGroupAndExcludesClassesAbsentFromIt) {
  // Group 0 has classes 0 and 1, group 1 classes 1 and 2, group 2 all three.
  Labelled data = test::Separable({20, 30, 20}, 4, 6);
  std::vector<int> groups(data.y.size());
  std::vector<int> seen(3, 0);
  for (std::size_t i = 0; i < data.y.size(); ++i) {
    const int c = data.y[i], k = seen[c]++;
    if (c == 0) groups[i] = k < 10 ? 0 : 2;
    if (c == 1) groups[i] = k % 3;
    if (c == 2) groups[i] = k < 10 ? 1 : 2;
  }
  const CvResult result = RunGroupedCv(data.X, data.y, groups, 3, SmallForest(30), Cv(2, 10, 2));
  EXPECT_EQ(result.held_out_groups, (std::vector<int>{0, 1, 2, 0, 1, 2}));
  ASSERT_EQ(result.per_fold.size(), 6u);
  EXPECT_EQ(result.per_fold[0].row(2).sum(), 0);  // no class 2 in group 0
  EXPECT_EQ(PooledF1(result.per_fold[0]).excluded_classes, std::vector<int>{2});
  EXPECT_EQ(PooledF1(result.per_fold[1]).excluded_classes, std::vector<int>{0});
  EXPECT_EQ(result.pooled_f1.macro_f1, 1.0);
  EXPECT_EQ(result.f1_fold_mean, 1.0);
  EXPECT_EQ(result.pooled.sum(), 2 * 70);
  const CvResult one_job = RunGroupedCv(data.X, data.y, groups, 3, SmallForest(30), Cv(2, 10, 1));
  ExpectIdentical(result, one_job);
}

TEST(RunGroupedCv, RejectsTooFewGroupsOrMismatchedSizes) {
  const Labelled data = test::Separable({10, 10}, 3, 1);
  EXPECT_EQ(ErrorOf([&] { RunGroupedCv(data.X, data.y, std::vector<int>(20, 4), 2, SmallForest(5), Cv(1, 10, 1)); }),
            "grouped cross-validation: need at least two groups, got 1");
  EXPECT_EQ(ErrorOf([&] { RunGroupedCv(data.X, data.y, std::vector<int>(19, 0), 2, SmallForest(5), Cv(1, 10, 1)); }),
            "grouped cross-validation: 19 groups for 20 samples");
}

TEST(EvaluateTrainTest, ScoresTheTestSetOncePerTrial) {
  const Labelled train = test::Separable({20, 20, 20}, 5, 1);
  const Labelled test_set = test::Separable({7, 5, 9}, 5, 2);
  const CvResult result =
      EvaluateTrainTest(train.X, train.y, test_set.X, test_set.y, 3, SmallForest(30), Cv(3, 10, 2, ImportanceMode::kFullFit));
  ASSERT_EQ(result.per_fold.size(), 3u);
  for (const ConfusionMatrix& m : result.per_fold) EXPECT_EQ(m.sum(), 21);
  EXPECT_EQ(result.pooled_f1.macro_f1, 1.0);
  EXPECT_EQ(result.importance.size(), 5);
  const CvResult one_job =
      EvaluateTrainTest(train.X, train.y, test_set.X, test_set.y, 3, SmallForest(30), Cv(3, 10, 1, ImportanceMode::kFullFit));
  ExpectIdentical(result, one_job);
}

TEST(EvaluateTrainTest, RejectsMismatchedFeaturesAndOneClassTraining) {
  const Labelled train = test::Separable({10, 10}, 3, 1);
  const Labelled wide = test::Separable({4, 4}, 4, 2);
  EXPECT_EQ(ErrorOf([&] { EvaluateTrainTest(train.X, train.y, wide.X, wide.y, 2, SmallForest(5), Cv(1, 10, 1)); }),
            "train/test: the training set has 3 features, the test set 4");
  EXPECT_EQ(ErrorOf([&] {
              EvaluateTrainTest(train.X, std::vector<int>(20, 0), train.X, train.y, 2, SmallForest(5), Cv(1, 10, 1));
            }),
            "training set: only one class (0) has samples; a classifier needs at least two");
}

}  // namespace
}  // namespace agpush::learning
