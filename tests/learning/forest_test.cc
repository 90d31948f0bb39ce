#include "agpush/learning/forest.h"

#include "learning/synthetic_data.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>

namespace agpush::learning {
namespace {

using test::Labelled;

// 1-D labels alternating every sample: a tree needs ceil(log2(256)) = 8
// levels to separate them, beyond OpenCV's default depth of 5, and leaves of
// one sample, below its default minimum of 10.
Labelled Alternating(int n) {
  Labelled data{Eigen::MatrixXf(n, 1), std::vector<int>(n)};
  for (int i = 0; i < n; ++i) {
    data.X(i, 0) = static_cast<float>(i);
    data.y[i] = i % 2;
  }
  return data;
}

int Correct(const std::vector<int>& predicted, const std::vector<int>& truth) {
  int correct = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) correct += predicted[i] == truth[i];
  return correct;
}

ForestOptions Options(ForestBackend backend, int trees) {
  ForestOptions options;
  options.backend = backend;
  options.trees = trees;
  return options;
}

// The message of the exception f throws (of type E), or "no error".
template <typename E = std::invalid_argument>
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no error";
}

TEST(ForestOptions, DefaultsAreThePapersAndValidate) {
  const ForestOptions options;
  EXPECT_EQ(options.backend, ForestBackend::kAgpush);
  EXPECT_EQ(options.trees, 500);
  EXPECT_EQ(options.max_depth, 0);
  EXPECT_EQ(options.min_samples_per_node, 1);
  EXPECT_EQ(options.mtry, 0);
  EXPECT_FALSE(options.compute_importance);
  EXPECT_EQ(options.threads, 0);
  EXPECT_NO_THROW(options.Validate());
}

TEST(ForestOptions, ValidateNamesTheBadField) {
  auto message = [](ForestOptions options) { return ErrorOf([&] { options.Validate(); }); };
  ForestOptions o;
  o.trees = 0;
  EXPECT_EQ(message(o), "forest: trees must be in [1, 100000], got 0");
  o = ForestOptions();
  o.max_depth = -1;
  EXPECT_EQ(message(o), "forest: max_depth must be 0 (unlimited) or >= 1, got -1");
  o = ForestOptions();
  o.max_depth = 26;  // only RTrees caps the depth
  EXPECT_EQ(message(o), "no error");
  o.backend = ForestBackend::kOpenCvRTrees;
  EXPECT_EQ(message(o), "forest: max_depth must be 0 (as deep as allowed) or 1..25 (OpenCV RTrees' limit), got 26");
  o = ForestOptions();
  o.min_samples_per_node = 0;
  EXPECT_EQ(message(o), "forest: min_samples_per_node must be >= 1, got 0");
  o = ForestOptions();
  o.mtry = -1;
  EXPECT_EQ(message(o), "forest: mtry must be >= 0 (0 = floor(sqrt(d))), got -1");
  o = ForestOptions();
  o.threads = -2;
  EXPECT_EQ(message(o), "forest: threads must be >= 0 (0 = hardware threads), got -2");
}

TEST(ForestEnums, RoundTripTheirNames) {
  for (ForestBackend b : {ForestBackend::kAgpush, ForestBackend::kOpenCvRTrees}) {
    EXPECT_EQ(ForestBackendFromString(ToString(b)), b);
  }
  EXPECT_EQ(ToString(ForestBackend::kAgpush), "agpush");
  EXPECT_EQ(ToString(ForestBackend::kOpenCvRTrees), "opencv-rtrees");
  EXPECT_EQ(ErrorOf([] { ForestBackendFromString("ranger"); }),
            "unknown forest backend 'ranger' (known: agpush, opencv-rtrees)");
  for (ForestTask t : {ForestTask::kClassification, ForestTask::kRegression}) {
    EXPECT_EQ(ForestTaskFromString(ToString(t)), t);
  }
  EXPECT_EQ(ToString(ForestTask::kRegression), "regression");
  EXPECT_EQ(ErrorOf([] { ForestTaskFromString("ranking"); }),
            "unknown forest task 'ranking' (known: classification, regression)");
  for (ImportanceKind k : {ImportanceKind::kPermutation, ImportanceKind::kImpurity}) {
    EXPECT_EQ(ImportanceKindFromString(ToString(k)), k);
  }
  EXPECT_EQ(ToString(ImportanceKind::kPermutation), "permutation");
  EXPECT_EQ(ToString(ImportanceKind::kImpurity), "impurity");
  EXPECT_EQ(ErrorOf([] { ImportanceKindFromString("gini"); }),
            "unknown importance kind 'gini' (known: permutation, impurity)");
}

// Behaviour both backends share.
class ForestBackends : public ::testing::TestWithParam<ForestBackend> {
 protected:
  ForestOptions Opts(int trees) const { return Options(GetParam(), trees); }
};

INSTANTIATE_TEST_SUITE_P(Both, ForestBackends,
                         ::testing::Values(ForestBackend::kAgpush, ForestBackend::kOpenCvRTrees),
                         [](const ::testing::TestParamInfo<ForestBackend>& info) {
                           return info.param == ForestBackend::kAgpush ? "agpush" : "rtrees";
                         });

TEST_P(ForestBackends, GrowExactlyTheRequestedTreesEvenOnSeparableData) {
  // RTrees' default criterion stops once the OOB error is below 0.1, which
  // separable data reaches after a few trees.
  const Labelled data = test::Separable({30, 30, 30}, 5, 1);
  for (int trees : {1, 37, 500}) {
    const TrainedForest forest = TrainForest(data.X, data.y, 3, Opts(trees), 7);
    EXPECT_EQ(forest.Stats().trees, trees);
    EXPECT_EQ(forest.backend(), GetParam());
    EXPECT_EQ(forest.task(), ForestTask::kClassification);
  }
}

TEST_P(ForestBackends, FitAProblemThatNeedsDeepTreesPerfectly) {
  const Labelled data = Alternating(256);
  const ForestOptions options = Opts(100);
  const TrainedForest forest = TrainForest(data.X, data.y, 2, options, 3);
  EXPECT_EQ(Correct(forest.Predict(data.X), data.y), 256);
  const ForestStats stats = forest.Stats();
  EXPECT_GE(stats.max_depth, 8);
  if (GetParam() == ForestBackend::kOpenCvRTrees) {
    EXPECT_LE(stats.max_depth, kRTreesMaxDepth);
  }
  // OpenCV's defaults (depth 5, >= 10 samples per node) cannot.
  ForestOptions shallow = options;
  shallow.max_depth = 5;
  shallow.min_samples_per_node = 10;
  const TrainedForest weak = TrainForest(data.X, data.y, 2, shallow, 3);
  EXPECT_LE(weak.Stats().max_depth, 5);
  EXPECT_LT(Correct(weak.Predict(data.X), data.y), 200);
}

TEST_P(ForestBackends, SameSeedGivesTheSameForestAndOtherSeedsAnother) {
  const Labelled train = test::Noise({40, 40, 40, 40}, 12, 5);
  const Labelled probe = test::Noise({50, 50, 50, 50}, 12, 6);
  const ForestOptions options = Opts(50);
  const TrainedForest a = TrainForest(train.X, train.y, 4, options, 11);
  const TrainedForest b = TrainForest(train.X, train.y, 4, options, 11);
  const TrainedForest c = TrainForest(train.X, train.y, 4, options, 12);
  EXPECT_EQ(a.Predict(probe.X), b.Predict(probe.X));
  EXPECT_EQ(a.PredictProba(probe.X), b.PredictProba(probe.X));
  EXPECT_NE(a.Predict(probe.X), c.Predict(probe.X));  // noise labels: forests differ visibly on unseen points
}

TEST_P(ForestBackends, MtryDefaultsToTheFlooredSquareRootOfTheDimension) {
  // Stumps on 9 features where features 0 and 1 carry the label (each shifts
  // one class): a stump splits on one of them when it is among its mtry
  // candidates, with probability 2/9 for mtry = 1 and 1 - C(7,3)/C(9,3) =
  // 7/12 for mtry = 3, and then votes right for every row; the others vote
  // at random on unseen rows. So the mean vote for the true class is
  // 2/9 + 7/9 · 1/2 = 0.61 and 7/12 + 5/12 · 1/2 = 0.79, and the default
  // forest is the mtry = 3 one.
  const Labelled data = test::Separable({60, 60}, 9, 4);
  const Labelled probe = test::Separable({200, 200}, 9, 40);
  ForestOptions stumps = Opts(400);
  stumps.max_depth = 1;
  auto mean_true_vote = [&](const Eigen::MatrixXd& proba) {
    double sum = 0;
    for (Eigen::Index i = 0; i < proba.rows(); ++i) sum += proba(i, probe.y[i]);
    return sum / static_cast<double>(proba.rows());
  };
  stumps.mtry = 1;
  const Eigen::MatrixXd with_one = TrainForest(data.X, data.y, 2, stumps, 5).PredictProba(probe.X);
  stumps.mtry = 0;  // floor(sqrt(9)) = 3
  const Eigen::MatrixXd with_default = TrainForest(data.X, data.y, 2, stumps, 5).PredictProba(probe.X);
  stumps.mtry = 3;
  const Eigen::MatrixXd with_three = TrainForest(data.X, data.y, 2, stumps, 5).PredictProba(probe.X);
  EXPECT_EQ(with_default, with_three);
  EXPECT_NEAR(mean_true_vote(with_one), 2.0 / 9 + 7.0 / 18, 0.04);
  EXPECT_NEAR(mean_true_vote(with_three), 7.0 / 12 + 5.0 / 24, 0.04);
}

TEST_P(ForestBackends, NeverPredictAClassMissingFromTraining) {
  // Classes 0 and 2 of 3: OpenCV maps labels internally; the original ones
  // must come back, and class 1 gets no votes.
  Labelled data = test::Separable({20, 0, 20}, 3, 3);
  const TrainedForest forest = TrainForest(data.X, data.y, 3, Opts(20), 1);
  EXPECT_EQ(forest.Predict(data.X), data.y);
  const Eigen::MatrixXd proba = forest.PredictProba(data.X);
  ASSERT_EQ(proba.cols(), 3);
  EXPECT_EQ(proba.col(1).maxCoeff(), 0.0);
}

TEST_P(ForestBackends, ProbabilitiesAreVoteFractionsSummingToOneAndPredictIsTheirArgmax) {
  const Labelled train = test::Noise({30, 30, 30}, 6, 2);
  const Labelled probe = test::Noise({40, 40, 40}, 6, 3);
  const int trees = 7;  // odd and small: many ties between two classes
  const TrainedForest forest = TrainForest(train.X, train.y, 3, Opts(trees), 4);
  const Eigen::MatrixXd proba = forest.PredictProba(probe.X);
  const std::vector<int> predicted = forest.Predict(probe.X);
  ASSERT_EQ(proba.rows(), probe.X.rows());
  int ties = 0;
  for (Eigen::Index i = 0; i < proba.rows(); ++i) {
    EXPECT_NEAR(proba.row(i).sum(), 1.0, 1e-12) << "row " << i;
    int best = 0, votes_best = -1, votes_total = 0;
    for (int c = 0; c < 3; ++c) {
      const double votes = proba(i, c) * trees;
      EXPECT_EQ(votes, std::round(votes)) << "row " << i << " class " << c;  // a whole number of trees
      const int v = static_cast<int>(std::lround(votes));
      votes_total += v;
      if (v > votes_best) {
        votes_best = v;
        best = c;
      }
    }
    EXPECT_EQ(votes_total, trees);
    EXPECT_EQ(predicted[i], best) << "row " << i;  // ties to the lowest class
    for (int c = best + 1; c < 3; ++c) ties += static_cast<int>(std::lround(proba(i, c) * trees)) == votes_best;
  }
  EXPECT_GT(ties, 0);  // the tie rule was exercised
}

TEST_P(ForestBackends, RejectBadInputNamingIt) {
  const Labelled data = test::Separable({5, 5}, 3, 1);
  const ForestOptions options = Opts(3);
  auto message = [&](const Eigen::MatrixXf& X, const std::vector<int>& y, const ForestOptions& o) {
    return ErrorOf([&] { TrainForest(X, y, 2, o, 1); });
  };
  EXPECT_EQ(message(Eigen::MatrixXf(0, 3), {}, options), "training set: the feature matrix is empty (0x3)");
  EXPECT_EQ(message(Eigen::MatrixXf(10, 0), data.y, options), "training set: the feature matrix is empty (10x0)");
  std::vector<int> short_y(data.y.begin(), data.y.end() - 1);
  EXPECT_EQ(message(data.X, short_y, options), "training set: the feature matrix has 10 rows but there are 9 labels");
  Eigen::MatrixXf bad_X = data.X;
  bad_X(4, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(message(bad_X, data.y, options),
            "training set: feature at row 4, column 2 is nan; features must be finite");
  bad_X(4, 2) = 0;
  bad_X(7, 1) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(message(bad_X, data.y, options),
            "training set: feature at row 7, column 1 is inf; features must be finite");
  std::vector<int> bad_y = data.y;
  bad_y[3] = 2;
  EXPECT_EQ(message(data.X, bad_y, options), "training set: label 2 at row 3 is outside 0..1");
  bad_y[3] = -1;
  EXPECT_EQ(message(data.X, bad_y, options), "training set: label -1 at row 3 is outside 0..1");
  EXPECT_EQ(message(data.X, std::vector<int>(10, 1), options),
            "training set: only one class (1) has samples; a classifier needs at least two");
  ForestOptions wide = options;
  wide.mtry = 4;
  EXPECT_EQ(message(data.X, data.y, wide), "forest: mtry 4 exceeds the 3 features");
  ForestOptions no_trees = options;
  no_trees.trees = 0;
  EXPECT_EQ(message(data.X, data.y, no_trees), "forest: trees must be in [1, 100000], got 0");
}

TEST_P(ForestBackends, PredictChecksColumnsFinitenessAndTask) {
  const Labelled data = test::Separable({5, 5}, 3, 1);
  const TrainedForest forest = TrainForest(data.X, data.y, 2, Opts(3), 1);
  EXPECT_EQ(forest.n_features(), 3);
  EXPECT_EQ(forest.n_classes(), 2);
  EXPECT_EQ(ErrorOf([&] { forest.Predict(Eigen::MatrixXf::Zero(2, 4)); }),
            "predict: the forest was trained on 3 features, got a matrix with 4 columns");
  EXPECT_EQ(ErrorOf([&] { forest.PredictProba(Eigen::MatrixXf::Zero(2, 2)); }),
            "predict: the forest was trained on 3 features, got a matrix with 2 columns");
  Eigen::MatrixXf inf_X = Eigen::MatrixXf::Zero(2, 3);
  inf_X(1, 0) = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(ErrorOf([&] { forest.Predict(inf_X); }),
            "predict: feature at row 1, column 0 is -inf; features must be finite");
  EXPECT_TRUE(forest.Predict(Eigen::MatrixXf(0, 3)).empty());
  EXPECT_EQ(forest.PredictProba(Eigen::MatrixXf(0, 3)).cols(), 2);
  EXPECT_EQ(ErrorOf<std::logic_error>([&] { forest.PredictValue(data.X); }),
            "predict: this is a classification forest; use Predict or PredictProba");
}

TEST_P(ForestBackends, ImportanceWithoutComputeImportanceIsAnError) {
  const Labelled data = test::Separable({10, 10}, 3, 2);
  const TrainedForest forest = TrainForest(data.X, data.y, 2, Opts(5), 1);
  EXPECT_EQ(ErrorOf<std::logic_error>([&] { forest.VariableImportance(ImportanceKind::kPermutation); }),
            "variable importance was not computed: train with ForestOptions::compute_importance");
}

TEST_P(ForestBackends, AreMovable) {
  const Labelled data = test::Separable({8, 8}, 2, 1);
  TrainedForest a = TrainForest(data.X, data.y, 2, Opts(5), 1);
  const std::vector<int> before = a.Predict(data.X);
  TrainedForest b = std::move(a);
  EXPECT_EQ(b.Predict(data.X), before);
}

// y = 1 [x0 > 0.5] + 2 [x1 > 0.3] on a grid of 200 values in (0, 1) per
// feature, x2 noise: every leaf of a tree grown to purity holds one of the
// four levels 0, 1, 2, 3. (On the grid each value has its own bin, so splits
// are exact; quantile bins of continuous values would straddle the steps.)
struct StepData {
  Eigen::MatrixXf X;
  Eigen::VectorXd y;
};
StepData Steps(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  StepData data{Eigen::MatrixXf(n, 3), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) data.X(i, j) = (static_cast<float>(rng() % 200) + 0.5f) / 200.0f;
    data.y[i] = (data.X(i, 0) > 0.5f ? 1.0 : 0.0) + (data.X(i, 1) > 0.3f ? 2.0 : 0.0);
  }
  return data;
}

TEST_P(ForestBackends, RegressionRecoversAStepFunction) {
  // With mtry = d every split takes the best feature: x1 at 0.3, then x0 at
  // 0.5, and the four leaves are pure. (With fewer candidates, splits on the
  // noise feature make thin leaves that reach across the steps.)
  const StepData train = Steps(400, 1);
  ForestOptions options = Opts(100);
  options.mtry = 3;
  const TrainedForest forest = TrainRegressionForest(train.X, train.y, options, 2);
  EXPECT_EQ(forest.task(), ForestTask::kRegression);
  EXPECT_EQ(forest.n_classes(), 0);
  // Probes away from the steps (bootstrap rows fill the grid densely, so
  // every tree splits within a few grid steps of 0.3 and 0.5).
  Eigen::MatrixXf probe(4, 3);
  probe << 0.2f, 0.1f, 0.5f,  //
      0.8f, 0.1f, 0.5f,       //
      0.2f, 0.7f, 0.5f,       //
      0.8f, 0.7f, 0.5f;
  const Eigen::VectorXd value = forest.PredictValue(probe);
  if (GetParam() == ForestBackend::kAgpush) {
    EXPECT_EQ(value, (Eigen::VectorXd(4) << 0, 1, 2, 3).finished());  // exactly
  } else {
    EXPECT_TRUE(value.isApprox((Eigen::VectorXd(4) << 0, 1, 2, 3).finished(), 1e-6)) << value.transpose();
  }
  EXPECT_EQ(ErrorOf<std::logic_error>([&] { forest.Predict(probe); }),
            "predict: this is a regression forest; use PredictValue");
}

TEST_P(ForestBackends, RegressionRejectsBadInputNamingIt) {
  const StepData data = Steps(10, 1);
  const ForestOptions options = Opts(3);
  auto message = [&](const Eigen::MatrixXf& X, const Eigen::VectorXd& y) {
    return ErrorOf([&] { TrainRegressionForest(X, y, options, 1); });
  };
  EXPECT_EQ(message(data.X, Eigen::VectorXd(0)), "training set: the regression target is empty");
  EXPECT_EQ(message(Eigen::MatrixXf(0, 3), data.y), "training set: the feature matrix is empty (0x3)");
  EXPECT_EQ(message(data.X, data.y.head(9)), "training set: the feature matrix has 10 rows but there are 9 targets");
  Eigen::VectorXd bad_y = data.y;
  bad_y[6] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message(data.X, bad_y), "training set: target at row 6 is nan; targets must be finite");
  Eigen::MatrixXf bad_X = data.X;
  bad_X(2, 1) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(message(bad_X, data.y), "training set: feature at row 2, column 1 is inf; features must be finite");
}

// OpenCV RTrees specifics.

TEST(RTreesForest, ResultDoesNotDependOnTheThreadOrOpenCvThreadCount) {
  const Labelled train = test::Noise({40, 40, 40}, 20, 8);
  const Labelled probe = test::Noise({60, 60, 60}, 20, 9);
  ForestOptions options = Options(ForestBackend::kOpenCvRTrees, 60);
  options.compute_importance = true;
  auto fit = [&]() {
    const TrainedForest forest = TrainForest(train.X, train.y, 3, options, 99);
    return std::make_pair(forest.Predict(probe.X), forest.VariableImportance(ImportanceKind::kPermutation));
  };
  const auto here = fit();
  // A worker thread starts with its own cv::theRNG() state.
  std::pair<std::vector<int>, Eigen::VectorXf> there;
  std::thread worker([&]() {
    cv::theRNG().state = 12345;
    there = fit();
  });
  worker.join();
  EXPECT_EQ(here.first, there.first);
  EXPECT_EQ(here.second, there.second);
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const auto single = fit();
  cv::setNumThreads(threads);
  EXPECT_EQ(here.first, single.first);
  EXPECT_EQ(here.second, single.second);
}

TEST(RTreesForest, LeavesTheCallersOpenCvRngAsItWas) {
  const Labelled data = test::Separable({10, 10}, 3, 2);
  cv::theRNG().state = 424242;
  TrainForest(data.X, data.y, 2, Options(ForestBackend::kOpenCvRTrees, 5), 1);
  EXPECT_EQ(cv::theRNG().state, 424242u);
}

TEST(RTreesForest, ImportanceRanksTheInformativeFeatureFirst) {
  const Labelled data = test::Separable({40, 40}, 8, 6);  // feature 0 separates the classes
  ForestOptions options = Options(ForestBackend::kOpenCvRTrees, 100);
  options.compute_importance = true;
  const Eigen::VectorXf importance =
      TrainForest(data.X, data.y, 2, options, 2).VariableImportance(ImportanceKind::kPermutation);
  ASSERT_EQ(importance.size(), 8);
  Eigen::Index best;
  importance.maxCoeff(&best);
  EXPECT_EQ(best, 0);
  EXPECT_NEAR(importance.sum(), 1.0f, 1e-5f);
  EXPECT_GE(importance.minCoeff(), 0.0f);
}

TEST(RTreesForest, ImportanceGivesEveryFeatureTheCommonOpenCvFloor) {
  // OpenCV compares the forest-so-far's OOB hits with one permuted tree's
  // (see VariableImportance), so pure-noise features score well above 0,
  // all about alike; the informative ones (0..3) still rank first.
  const Labelled data = test::Separable({33, 42, 32, 27}, 24, 5);
  ForestOptions options = Options(ForestBackend::kOpenCvRTrees, 100);
  options.compute_importance = true;
  const Eigen::VectorXf importance =
      TrainForest(data.X, data.y, 4, options, 5).VariableImportance(ImportanceKind::kPermutation);
  const Eigen::VectorXf noise = importance.tail(20);
  std::printf("opencv-rtrees permutation importance: informative %.4f %.4f %.4f %.4f, noise in [%.4f, %.4f]\n",
              importance[0], importance[1], importance[2], importance[3], noise.minCoeff(), noise.maxCoeff());
  EXPECT_GT(noise.minCoeff(), 0.02f);
  EXPECT_LT(noise.maxCoeff(), 1.3f * noise.minCoeff());
  EXPECT_GT(importance.head(4).minCoeff(), 1.3f * noise.maxCoeff());
}

TEST(RTreesForest, HasNoImpurityImportance) {
  const Labelled data = test::Separable({10, 10}, 3, 2);
  ForestOptions options = Options(ForestBackend::kOpenCvRTrees, 5);
  options.compute_importance = true;
  const TrainedForest forest = TrainForest(data.X, data.y, 2, options, 1);
  EXPECT_EQ(ErrorOf([&] { forest.VariableImportance(ImportanceKind::kImpurity); }),
            "impurity importance is not available for the opencv-rtrees backend (OpenCV keeps no sample counts per "
            "node); use permutation, or the agpush backend");
}

// agpush forest specifics.

TEST(AgpushForest, IsBitIdenticalForOneTwoAndThreeThreadsAndAcrossRuns) {
  const Labelled train = test::Noise({40, 35, 45}, 30, 8);
  const Labelled probe = test::Noise({60, 60, 60}, 30, 9);
  ForestOptions options = Options(ForestBackend::kAgpush, 40);
  options.compute_importance = true;
  options.threads = 1;
  const TrainedForest reference = TrainForest(train.X, train.y, 3, options, 99);
  const std::vector<int> predicted = reference.Predict(probe.X);
  const Eigen::MatrixXd proba = reference.PredictProba(probe.X);
  const Eigen::VectorXf permutation = reference.VariableImportance(ImportanceKind::kPermutation);
  const Eigen::VectorXf impurity = reference.VariableImportance(ImportanceKind::kImpurity);
  for (int threads : {1, 2, 3}) {
    options.threads = threads;
    const TrainedForest forest = TrainForest(train.X, train.y, 3, options, 99);
    EXPECT_EQ(forest.Predict(probe.X), predicted) << threads << " threads";
    EXPECT_EQ(forest.PredictProba(probe.X), proba) << threads << " threads";
    EXPECT_EQ(forest.VariableImportance(ImportanceKind::kPermutation), permutation) << threads << " threads";
    EXPECT_EQ(forest.VariableImportance(ImportanceKind::kImpurity), impurity) << threads << " threads";
    EXPECT_EQ(forest.Stats().nodes, reference.Stats().nodes);
  }
}

TEST(AgpushForest, ImportanceDoesNotChangeTheTrees) {
  const Labelled train = test::Noise({40, 40}, 10, 3);
  ForestOptions options = Options(ForestBackend::kAgpush, 30);
  const TrainedForest plain = TrainForest(train.X, train.y, 2, options, 5);
  options.compute_importance = true;
  const TrainedForest with_importance = TrainForest(train.X, train.y, 2, options, 5);
  EXPECT_EQ(plain.PredictProba(train.X), with_importance.PredictProba(train.X));
  EXPECT_EQ(plain.Stats().nodes, with_importance.Stats().nodes);
}

TEST(AgpushForest, PermutationImportanceIsBreimansMeanDecreaseInAccuracy) {
  // 4 informative features (feature c shifts class c by +10) and 20 noise
  // ones. Permuting a feature no path of a tree uses changes nothing, so a
  // noise feature scores about 0 (in accuracy units), not OpenCV's floor.
  const Labelled data = test::Separable({33, 42, 32, 27}, 24, 5);
  ForestOptions options = Options(ForestBackend::kAgpush, 500);
  options.compute_importance = true;
  const Eigen::VectorXf importance =
      TrainForest(data.X, data.y, 4, options, 5).VariableImportance(ImportanceKind::kPermutation);
  ASSERT_EQ(importance.size(), 24);
  const Eigen::VectorXf noise = importance.tail(20);
  std::printf("agpush permutation importance: informative %.4f %.4f %.4f %.4f, noise in [%.4f, %.4f]\n",
              importance[0], importance[1], importance[2], importance[3], noise.minCoeff(), noise.maxCoeff());
  EXPECT_LE(noise.cwiseAbs().maxCoeff(), 0.01f) << importance.transpose();
  EXPECT_GT(importance.head(4).minCoeff(), noise.maxCoeff()) << importance.transpose();
  // A tree whose root splits on feature c sends class c one way and the rest
  // the other; permuting feature c then misroutes most OOB rows of class c
  // and a share of the others, a decrease of several points.
  EXPECT_GT(importance.head(4).minCoeff(), 0.05f) << importance.transpose();
}

TEST(AgpushForest, ImpurityImportanceSumsToOneAndRanksTheInformativeFeaturesFirst) {
  const Labelled data = test::Separable({33, 42, 32, 27}, 24, 5);
  ForestOptions options = Options(ForestBackend::kAgpush, 200);
  options.compute_importance = true;
  const Eigen::VectorXf importance =
      TrainForest(data.X, data.y, 4, options, 5).VariableImportance(ImportanceKind::kImpurity);
  std::printf("agpush impurity importance: informative %.4f %.4f %.4f %.4f, noise in [%.4f, %.4f]\n",
              importance[0], importance[1], importance[2], importance[3], importance.tail(20).minCoeff(),
              importance.tail(20).maxCoeff());
  EXPECT_NEAR(importance.cast<double>().sum(), 1.0, 1e-6);
  EXPECT_GE(importance.minCoeff(), 0.0f);
  EXPECT_GT(importance.head(4).minCoeff(), importance.tail(20).maxCoeff()) << importance.transpose();
}

TEST(AgpushForest, AllowsTreesDeeperThanRTreesCap) {
  const Labelled data = Alternating(300);
  ForestOptions options = Options(ForestBackend::kAgpush, 20);
  options.max_depth = 40;
  const TrainedForest forest = TrainForest(data.X, data.y, 2, options, 1);
  EXPECT_LE(forest.Stats().max_depth, 40);
  options.max_depth = 3;
  EXPECT_LE(TrainForest(data.X, data.y, 2, options, 1).Stats().max_depth, 3);
}

TEST(AgpushForest, RegressionImportanceIsTheIncreaseInOutOfBagMse) {
  // Trees with mtry = d split on x1 and x0 only (see
  // RegressionRecoversAStepFunction), so x2's importance is exactly 0.
  // Permuting x0 (a step of 1 at 0.5) moves a row across the step with
  // probability 2 p (1 - p) = 0.5, adding 1² to its squared error: 0.5.
  // Likewise x1 (a step of 2 at 0.3): 2 · 0.3 · 0.7 · 4 = 1.68. The trees'
  // own OOB error is about 0, and the estimates are means over ~370 OOB rows
  // and 200 trees.
  const StepData train = Steps(1000, 3);
  ForestOptions options = Options(ForestBackend::kAgpush, 200);
  options.compute_importance = true;
  options.mtry = 3;
  const TrainedForest forest = TrainRegressionForest(train.X, train.y, options, 4);
  const Eigen::VectorXf permutation = forest.VariableImportance(ImportanceKind::kPermutation);
  const Eigen::VectorXf impurity = forest.VariableImportance(ImportanceKind::kImpurity);
  std::printf("regression importance: permutation %.4f %.4f %.4f (hand: 0.5, 1.68, 0), impurity %.4f %.4f %.4f\n",
              permutation[0], permutation[1], permutation[2], impurity[0], impurity[1], impurity[2]);
  EXPECT_NEAR(permutation[0], 0.5, 0.05);
  EXPECT_NEAR(permutation[1], 1.68, 0.12);
  EXPECT_EQ(permutation[2], 0.0f);
  // Variance decreases: the x1 step explains 4 · 0.21 = 0.84 of the variance
  // of y, the x0 step 0.25 of it: shares 0.77 and 0.23.
  EXPECT_NEAR(impurity.cast<double>().sum(), 1.0, 1e-6);
  EXPECT_NEAR(impurity[1], 0.84 / 1.09, 0.02);
  EXPECT_NEAR(impurity[0], 0.25 / 1.09, 0.02);
  EXPECT_EQ(impurity[2], 0.0f);
}

}  // namespace
}  // namespace agpush::learning
