// The agpush forest's accuracy against scikit-learn's RandomForestClassifier
// (500 trees, max_features = "sqrt", bootstrap, min_samples_leaf = 1) on the
// same 10 x 10 stratified folds of three UCI datasets. scikit-learn's numbers
// and the folds were stored by tools/scripts/bench/sklearn_reference.py in
// tests/data/sklearn (see its README); this test needs no scikit-learn.

#include "agpush/learning/forest.h"
#include "agpush/learning/seeding.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace agpush::learning {
namespace {

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    std::string cell;
    while (std::getline(cells_in, cell, ',')) cells.push_back(cell);
    rows.push_back(std::move(cells));
  }
  return rows;
}

struct Reference {
  int rows = 0, features = 0, classes = 0, trials = 0, folds = 0;
  double accuracy = 0, fold_mean = 0;
};

Reference ReadReference(const std::string& name) {
  for (const auto& r : ReadCsv(agpush::test::TestDataPath("sklearn/reference.csv"))) {
    if (r.at(0) != name) continue;
    return Reference{std::stoi(r.at(1)), std::stoi(r.at(2)), std::stoi(r.at(3)), std::stoi(r.at(4)),
                     std::stoi(r.at(5)), std::stod(r.at(6)), std::stod(r.at(7))};
  }
  throw std::runtime_error("sklearn/reference.csv: no row for " + name);
}

class ForestAccuracy : public ::testing::TestWithParam<std::string> {};

TEST_P(ForestAccuracy, IsWithinOnePointOfScikitLearnOnTheSameFolds) {
  const std::string name = GetParam();
  const Reference ref = ReadReference(name);
  const auto data = ReadCsv(agpush::test::TestDataPath("sklearn/" + name + ".csv"));
  const auto folds = ReadCsv(agpush::test::TestDataPath("sklearn/" + name + "_folds.csv"));
  ASSERT_EQ(static_cast<int>(data.size()), ref.rows);
  ASSERT_EQ(static_cast<int>(folds.size()), ref.rows);
  Eigen::MatrixXf X(ref.rows, ref.features);
  std::vector<int> y(ref.rows);
  for (int i = 0; i < ref.rows; ++i) {
    ASSERT_EQ(static_cast<int>(data[i].size()), ref.features + 1);
    y[i] = std::stoi(data[i][0]);
    for (int j = 0; j < ref.features; ++j) X(i, j) = std::strtof(data[i][j + 1].c_str(), nullptr);
  }
  ForestOptions options;  // the defaults: agpush, 500 trees, mtry = floor(sqrt(d))
  ASSERT_EQ(options.backend, ForestBackend::kAgpush);
  long long correct = 0, tested = 0;
  for (int trial = 0; trial < ref.trials; ++trial) {
    for (int fold = 0; fold < ref.folds; ++fold) {
      std::vector<int> train, test_rows;
      for (int i = 0; i < ref.rows; ++i) (std::stoi(folds[i][trial]) == fold ? test_rows : train).push_back(i);
      std::vector<int> y_train, y_test;
      for (int i : train) y_train.push_back(y[i]);
      for (int i : test_rows) y_test.push_back(y[i]);
      const TrainedForest forest =
          TrainForest(X(train, Eigen::all), y_train, ref.classes, options, FitSeed(1, FitKey(name), trial, fold));
      const std::vector<int> predicted = forest.Predict(X(test_rows, Eigen::all));
      for (std::size_t k = 0; k < y_test.size(); ++k) correct += predicted[k] == y_test[k];
      tested += static_cast<long long>(y_test.size());
    }
  }
  ASSERT_EQ(tested, static_cast<long long>(ref.rows) * ref.trials);
  const double accuracy = static_cast<double>(correct) / static_cast<double>(tested);
  std::printf("%s: agpush %.4f, scikit-learn %.4f (difference %+.4f)\n", name.c_str(), accuracy, ref.accuracy,
              accuracy - ref.accuracy);
  RecordProperty("agpush_accuracy", std::to_string(accuracy));
  RecordProperty("sklearn_accuracy", std::to_string(ref.accuracy));
  EXPECT_NEAR(accuracy, ref.accuracy, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Uci, ForestAccuracy, ::testing::Values("wine", "breast_cancer", "digits"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace agpush::learning
