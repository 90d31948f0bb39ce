#include "agpush/learning/forest.h"

#include "learning/synthetic_data.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <limits>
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

TEST(ForestOptions, DefaultsAreThePapersAndValidate) {
  const ForestOptions options;
  EXPECT_EQ(options.trees, 500);
  EXPECT_EQ(options.max_depth, 0);
  EXPECT_EQ(options.min_samples_per_node, 1);
  EXPECT_EQ(options.mtry, 0);
  EXPECT_FALSE(options.compute_importance);
  EXPECT_NO_THROW(options.Validate());
}

TEST(ForestOptions, ValidateNamesTheBadField) {
  auto message = [](ForestOptions options) {
    try {
      options.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ForestOptions o;
  o.trees = 0;
  EXPECT_EQ(message(o), "forest: trees must be >= 1, got 0");
  o = ForestOptions();
  o.max_depth = 26;
  EXPECT_EQ(message(o), "forest: max_depth must be 0 (as deep as allowed) or 1..25 (OpenCV RTrees' limit), got 26");
  o = ForestOptions();
  o.min_samples_per_node = 0;
  EXPECT_EQ(message(o), "forest: min_samples_per_node must be >= 1, got 0");
  o = ForestOptions();
  o.mtry = -1;
  EXPECT_EQ(message(o), "forest: mtry must be >= 0 (0 = floor(sqrt(d))), got -1");
}

TEST(ForestBackend, RoundTripsItsName) {
  EXPECT_EQ(ToString(ForestBackend::kOpenCvRTrees), "opencv-rtrees");
  EXPECT_EQ(ForestBackendFromString("opencv-rtrees"), ForestBackend::kOpenCvRTrees);
  EXPECT_THROW(ForestBackendFromString("ranger"), std::invalid_argument);
}

TEST(TrainForest, GrowsExactlyTheRequestedTreesEvenOnSeparableData) {
  // RTrees' default criterion stops once the OOB error is below 0.1, which
  // separable data reaches after a few trees.
  const Labelled data = test::Separable({30, 30, 30}, 5, 1);
  for (int trees : {1, 37, 500}) {
    ForestOptions options;
    options.trees = trees;
    const TrainedForest forest = TrainForest(data.X, data.y, 3, options, 7);
    EXPECT_EQ(forest.Stats().trees, trees);
  }
}

TEST(TrainForest, FitsAProblemThatNeedsDeepTreesPerfectly) {
  const Labelled data = Alternating(256);
  ForestOptions options;
  options.trees = 100;
  const TrainedForest forest = TrainForest(data.X, data.y, 2, options, 3);
  EXPECT_EQ(Correct(forest.Predict(data.X), data.y), 256);
  const ForestStats stats = forest.Stats();
  EXPECT_GE(stats.max_depth, 8);
  EXPECT_LE(stats.max_depth, kRTreesMaxDepth);
  // OpenCV's defaults (depth 5, >= 10 samples per node) cannot.
  ForestOptions shallow = options;
  shallow.max_depth = 5;
  shallow.min_samples_per_node = 10;
  const TrainedForest weak = TrainForest(data.X, data.y, 2, shallow, 3);
  EXPECT_LE(weak.Stats().max_depth, 5);
  EXPECT_LT(Correct(weak.Predict(data.X), data.y), 200);
}

TEST(TrainForest, SameSeedGivesTheSameForestAndOtherSeedsAnother) {
  const Labelled train = test::Noise({40, 40, 40, 40}, 12, 5);
  const Labelled probe = test::Noise({50, 50, 50, 50}, 12, 6);
  ForestOptions options;
  options.trees = 50;
  const std::vector<int> a = TrainForest(train.X, train.y, 4, options, 11).Predict(probe.X);
  const std::vector<int> b = TrainForest(train.X, train.y, 4, options, 11).Predict(probe.X);
  const std::vector<int> c = TrainForest(train.X, train.y, 4, options, 12).Predict(probe.X);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // noise labels: forests differ visibly on unseen points
}

TEST(TrainForest, ResultDoesNotDependOnTheThreadOrOpenCvThreadCount) {
  const Labelled train = test::Noise({40, 40, 40}, 20, 8);
  const Labelled probe = test::Noise({60, 60, 60}, 20, 9);
  ForestOptions options;
  options.trees = 60;
  options.compute_importance = true;
  auto fit = [&]() {
    const TrainedForest forest = TrainForest(train.X, train.y, 3, options, 99);
    return std::make_pair(forest.Predict(probe.X), forest.VariableImportance());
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

TEST(TrainForest, LeavesTheCallersOpenCvRngAsItWas) {
  const Labelled data = test::Separable({10, 10}, 3, 2);
  cv::theRNG().state = 424242;
  ForestOptions options;
  options.trees = 5;
  TrainForest(data.X, data.y, 2, options, 1);
  EXPECT_EQ(cv::theRNG().state, 424242u);
}

TEST(TrainForest, MtryDefaultsToTheFlooredSquareRootOfTheDimension) {
  // mtry = 1 on 9 features where only feature 0 carries the label: each split
  // sees it with probability 1/9, so shallow trees miss it more often than
  // with mtry = 3. Probed through training accuracy at depth 1.
  const Labelled data = test::Separable({60, 60}, 9, 4);
  ForestOptions stumps;
  stumps.trees = 200;
  stumps.max_depth = 1;
  stumps.mtry = 1;
  const int with_one = Correct(TrainForest(data.X, data.y, 2, stumps, 5).Predict(data.X), data.y);
  stumps.mtry = 0;  // floor(sqrt(9)) = 3
  const int with_default = Correct(TrainForest(data.X, data.y, 2, stumps, 5).Predict(data.X), data.y);
  stumps.mtry = 3;
  const int with_three = Correct(TrainForest(data.X, data.y, 2, stumps, 5).Predict(data.X), data.y);
  EXPECT_EQ(with_default, with_three);
  EXPECT_EQ(with_three, 120);
  EXPECT_LT(with_one, 120);
}

TEST(TrainForest, ImportanceRanksTheInformativeFeatureFirst) {
  const Labelled data = test::Separable({40, 40}, 8, 6);  // feature 0 separates the classes
  ForestOptions options;
  options.trees = 100;
  options.compute_importance = true;
  const Eigen::VectorXf importance = TrainForest(data.X, data.y, 2, options, 2).VariableImportance();
  ASSERT_EQ(importance.size(), 8);
  Eigen::Index best;
  importance.maxCoeff(&best);
  EXPECT_EQ(best, 0);
  EXPECT_NEAR(importance.sum(), 1.0f, 1e-5f);
  EXPECT_GE(importance.minCoeff(), 0.0f);
}

TEST(TrainForest, ImportanceGivesEveryFeatureTheCommonOpenCvFloor) {
  // OpenCV compares the forest-so-far's OOB hits with one permuted tree's
  // (see VariableImportance), so pure-noise features score well above 0,
  // all about alike; the informative ones (0..3) still rank first.
  const Labelled data = test::Separable({33, 42, 32, 27}, 24, 5);
  ForestOptions options;
  options.trees = 100;
  options.compute_importance = true;
  const Eigen::VectorXf importance = TrainForest(data.X, data.y, 4, options, 5).VariableImportance();
  const Eigen::VectorXf noise = importance.tail(20);
  EXPECT_GT(noise.minCoeff(), 0.02f);
  EXPECT_LT(noise.maxCoeff(), 1.3f * noise.minCoeff());
  EXPECT_GT(importance.head(4).minCoeff(), 1.3f * noise.maxCoeff());
}

TEST(TrainForest, ImportanceWithoutComputeImportanceIsAnError) {
  const Labelled data = test::Separable({10, 10}, 3, 2);
  ForestOptions options;
  options.trees = 5;
  const TrainedForest forest = TrainForest(data.X, data.y, 2, options, 1);
  EXPECT_THROW(forest.VariableImportance(), std::logic_error);
}

TEST(TrainForest, NeverPredictsAClassMissingFromTraining) {
  // Classes 0 and 2 of 3: OpenCV maps labels internally; the original ones
  // must come back.
  Labelled data = test::Separable({20, 0, 20}, 3, 3);
  ForestOptions options;
  options.trees = 20;
  const std::vector<int> predicted = TrainForest(data.X, data.y, 3, options, 1).Predict(data.X);
  EXPECT_EQ(predicted, data.y);
}

TEST(TrainForest, RejectsBadInputNamingIt) {
  const Labelled data = test::Separable({5, 5}, 3, 1);
  ForestOptions options;
  options.trees = 3;
  auto message = [&](const Eigen::MatrixXf& X, const std::vector<int>& y, const ForestOptions& o) {
    try {
      TrainForest(X, y, 2, o, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::vector<int> short_y(data.y.begin(), data.y.end() - 1);
  EXPECT_EQ(message(data.X, short_y, options), "training set: the feature matrix has 10 rows but there are 9 labels");
  Eigen::MatrixXf nan_X = data.X;
  nan_X(4, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(message(nan_X, data.y, options),
            "training set: feature at row 4, column 2 is nan; features must be finite");
  std::vector<int> bad_y = data.y;
  bad_y[3] = 2;
  EXPECT_EQ(message(data.X, bad_y, options), "training set: label 2 at row 3 is outside 0..1");
  ForestOptions wide = options;
  wide.mtry = 4;
  EXPECT_EQ(message(data.X, data.y, wide), "forest: mtry 4 exceeds the 3 features");
}

TEST(TrainedForest, PredictChecksColumnsAndFiniteness) {
  const Labelled data = test::Separable({5, 5}, 3, 1);
  ForestOptions options;
  options.trees = 3;
  const TrainedForest forest = TrainForest(data.X, data.y, 2, options, 1);
  EXPECT_EQ(forest.n_features(), 3);
  EXPECT_EQ(forest.n_classes(), 2);
  EXPECT_THROW(forest.Predict(Eigen::MatrixXf::Zero(2, 4)), std::invalid_argument);
  Eigen::MatrixXf inf_X = Eigen::MatrixXf::Zero(2, 3);
  inf_X(1, 0) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(forest.Predict(inf_X), std::invalid_argument);
  EXPECT_TRUE(forest.Predict(Eigen::MatrixXf(0, 3)).empty());
}

TEST(TrainedForest, IsMovable) {
  const Labelled data = test::Separable({8, 8}, 2, 1);
  ForestOptions options;
  options.trees = 5;
  TrainedForest a = TrainForest(data.X, data.y, 2, options, 1);
  const std::vector<int> before = a.Predict(data.X);
  TrainedForest b = std::move(a);
  EXPECT_EQ(b.Predict(data.X), before);
}

}  // namespace
}  // namespace agpush::learning
