#include "agpush/learning/metrics.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace agpush::learning {
namespace {

// The paper's 10-trial, 10-fold confusion matrices (rows = truth, cols =
// prediction; topple, translate, rotate_left, rotate_right).
ConfusionMatrix Matrix(std::initializer_list<std::initializer_list<int>> rows) {
  ConfusionMatrix m(static_cast<int>(rows.size()), static_cast<int>(rows.begin()->size()));
  int r = 0;
  for (const auto& row : rows) {
    int c = 0;
    for (int v : row) m(r, c++) = v;
    ++r;
  }
  return m;
}

const ConfusionMatrix kTableIII = Matrix({{280, 50, 0, 0}, {10, 410, 0, 0}, {0, 0, 320, 0}, {0, 0, 0, 270}});
const ConfusionMatrix kTableIV = Matrix({{270, 60, 0, 0}, {80, 330, 10, 0}, {10, 10, 290, 10}, {0, 20, 0, 250}});
const ConfusionMatrix kTableV = Matrix({{270, 60, 0, 0}, {70, 340, 60, 50}, {30, 100, 170, 20}, {10, 110, 0, 150}});

TEST(PooledF1, ReproducesThePapersAgosf3Score) {
  const F1Report report = PooledF1(kTableIII);
  // Topple: TP 280, FP 10, FN 50; translate: TP 410, FP 50, FN 10.
  ASSERT_EQ(report.per_class.size(), 4u);
  EXPECT_DOUBLE_EQ(report.per_class[0], 560.0 / 620.0);
  EXPECT_DOUBLE_EQ(report.per_class[1], 820.0 / 880.0);
  EXPECT_DOUBLE_EQ(report.per_class[2], 1.0);
  EXPECT_DOUBLE_EQ(report.per_class[3], 1.0);
  EXPECT_NEAR(report.macro_f1, 0.9588, 5e-5);  // the paper's text, Sec. IV-C
  EXPECT_DOUBLE_EQ(report.accuracy, 1280.0 / 1340.0);
  EXPECT_TRUE(report.excluded_classes.empty());
}

TEST(PooledF1, ReproducesThePapersAgvfhScore) {
  const F1Report report = PooledF1(kTableIV);
  EXPECT_NEAR(report.macro_f1, 0.8618, 5e-5);  // the paper's text, Sec. IV-C.1
  EXPECT_DOUBLE_EQ(report.per_class[0], 540.0 / (540.0 + 90 + 60));
  EXPECT_DOUBLE_EQ(report.accuracy, 1140.0 / 1340.0);
}

TEST(PooledF1, ReproducesOmsEgi3UpToTheTranslateRowMisprint) {
  // Table V's translate row sums to 520, not Table I's 10 x 42 = 420; with
  // the matrix as printed the F1 is 0.6482 against Table II's 0.6480.
  EXPECT_EQ(kTableV.row(1).sum(), 520);
  EXPECT_EQ(kTableIII.row(1).sum(), 420);
  const F1Report report = PooledF1(kTableV);
  EXPECT_NEAR(report.macro_f1, 0.6482, 5e-5);
  EXPECT_GT(std::abs(report.macro_f1 - 0.6480), 1e-4);
}

TEST(PooledF1, LeavesAClassWithNoTruePositivesFalsePositivesOrNegativesOutOfTheMean) {
  // Topple neither present nor predicted (the book held out alone).
  const ConfusionMatrix m = Matrix({{0, 0, 0, 0}, {0, 5, 1, 0}, {0, 0, 4, 0}, {0, 2, 0, 3}});
  const F1Report report = PooledF1(m);
  EXPECT_EQ(report.excluded_classes, std::vector<int>{0});
  EXPECT_TRUE(std::isnan(report.per_class[0]));
  const double translate = 10.0 / (10 + 2 + 1), left = 8.0 / (8 + 1 + 0), right = 6.0 / (6 + 0 + 2);
  EXPECT_DOUBLE_EQ(report.per_class[1], translate);
  EXPECT_DOUBLE_EQ(report.macro_f1, (translate + left + right) / 3);
  EXPECT_DOUBLE_EQ(report.accuracy, 12.0 / 15.0);
}

TEST(PooledF1, KeepsAnAbsentClassThatIsPredictedAtZero) {
  // Never true but predicted once: FP = 1, so F1 = 0 and it counts.
  const ConfusionMatrix m = Matrix({{3, 1}, {0, 0}});
  const F1Report report = PooledF1(m);
  EXPECT_TRUE(report.excluded_classes.empty());
  EXPECT_DOUBLE_EQ(report.per_class[1], 0.0);
  EXPECT_DOUBLE_EQ(report.macro_f1, (6.0 / 7.0 + 0.0) / 2);
}

TEST(PooledF1, RejectsMalformedMatrices) {
  EXPECT_THROW(PooledF1(ConfusionMatrix(2, 3)), std::invalid_argument);
  EXPECT_THROW(PooledF1(ConfusionMatrix(0, 0)), std::invalid_argument);
  EXPECT_THROW(PooledF1(ConfusionMatrix::Zero(3, 3)), std::invalid_argument);
  EXPECT_THROW(PooledF1(Matrix({{1, -1}, {0, 2}})), std::invalid_argument);
}

TEST(CountConfusion, CountsTruthByPrediction) {
  const ConfusionMatrix m = CountConfusion({0, 0, 1, 2, 2, 2}, {0, 1, 1, 2, 0, 2}, 3);
  EXPECT_EQ(m, Matrix({{1, 1, 0}, {0, 1, 0}, {1, 0, 2}}));
}

TEST(CountConfusion, NamesTheBadSampleOrLengths) {
  EXPECT_THROW_MESSAGE(CountConfusion({0, 1, 3}, {0, 1, 1}, 3), std::invalid_argument,
                       "confusion: sample 2: true label 3 is outside 0..2");
  EXPECT_THROW_MESSAGE(CountConfusion({0, 1}, {0}, 3), std::invalid_argument,
                       "confusion: 2 true labels but 1 predictions");
}

TEST(MeanMacroF1, AveragesEachFoldsOwnMacroScore) {
  const ConfusionMatrix perfect = Matrix({{2, 0}, {0, 2}});
  const ConfusionMatrix half = Matrix({{1, 1}, {1, 1}});
  EXPECT_DOUBLE_EQ(MeanMacroF1({perfect, half}), (1.0 + 0.5) / 2);
  // Pooling differs from averaging: the pooled matrix of these two folds.
  EXPECT_DOUBLE_EQ(PooledF1(SumConfusions({perfect, half})).macro_f1, 0.75);
  const ConfusionMatrix one_class = Matrix({{3, 0}, {0, 0}});  // class 1 excluded in this fold
  EXPECT_DOUBLE_EQ(MeanMacroF1({one_class, half}), (1.0 + 0.5) / 2);
  EXPECT_THROW(MeanMacroF1({}), std::invalid_argument);
}

TEST(SumConfusions, AddsAndRejectsMixedSizes) {
  EXPECT_EQ(SumConfusions({Matrix({{1, 2}, {3, 4}}), Matrix({{1, 0}, {0, 1}})}), Matrix({{2, 2}, {3, 5}}));
  EXPECT_THROW(SumConfusions({ConfusionMatrix::Zero(2, 2), ConfusionMatrix::Zero(3, 3)}), std::invalid_argument);
  EXPECT_THROW(SumConfusions({}), std::invalid_argument);
}

// Values computed by hand from Wilson's formula.
TEST(WilsonInterval, MatchesTheFormulaAndStaysInsideZeroOne) {
  const ProportionInterval a = WilsonInterval(8, 10);
  EXPECT_NEAR(a.lo, 0.49016, 1e-5);
  EXPECT_NEAR(a.hi, 0.94332, 1e-5);
  const ProportionInterval none = WilsonInterval(0, 10);
  EXPECT_NEAR(none.lo, 0.0, 1e-15);
  EXPECT_NEAR(none.hi, 0.27753, 1e-5);
  const ProportionInterval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.lo, 0.72247, 1e-5);
  EXPECT_NEAR(all.hi, 1.0, 1e-15);
  const ProportionInterval b = WilsonInterval(85, 100);
  EXPECT_NEAR(b.lo, 0.76716, 1e-5);
  EXPECT_NEAR(b.hi, 0.90694, 1e-5);
  EXPECT_THROW(WilsonInterval(3, 2), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(0, 0), std::invalid_argument);
}

TEST(BootstrapMacroF1Interval, FollowsTheBinomialSpreadOfASymmetricTwoClassMatrix) {
  // 80 of 100 right, errors split evenly: macro F1 = accuracy = 0.8, whose
  // sampling spread is about sqrt(0.8 * 0.2 / 100) = 0.04.
  ConfusionMatrix c(2, 2);
  c << 40, 10, 10, 40;
  const auto ci = BootstrapMacroF1Interval({c}, 4000, 7);
  EXPECT_NEAR(ci.lo, 0.8 - 1.96 * 0.04, 0.012);
  EXPECT_NEAR(ci.hi, 0.8 + 1.96 * 0.04, 0.012);
  // Four times the samples halve it; the same seed repeats it exactly.
  const auto wide = BootstrapMacroF1Interval({c * 4}, 4000, 7);
  EXPECT_NEAR((wide.hi - wide.lo) / (ci.hi - ci.lo), 0.5, 0.06);
  const auto again = BootstrapMacroF1Interval({c}, 4000, 7);
  EXPECT_EQ(again.lo, ci.lo);
  EXPECT_EQ(again.hi, ci.hi);
}

TEST(BootstrapMacroF1Interval, IsAPointForAPerfectClassifierAndRejectsBadInput) {
  ConfusionMatrix perfect = ConfusionMatrix::Zero(3, 3);
  perfect.diagonal() << 5, 7, 9;
  const auto ci = BootstrapMacroF1Interval({perfect, perfect}, 200, 1);
  EXPECT_EQ(ci.lo, 1.0);
  EXPECT_EQ(ci.hi, 1.0);
  EXPECT_THROW(BootstrapMacroF1Interval({}, 10, 1), std::invalid_argument);
  EXPECT_THROW(BootstrapMacroF1Interval({perfect}, 0, 1), std::invalid_argument);
  EXPECT_THROW(BootstrapMacroF1Interval({ConfusionMatrix::Zero(2, 2)}, 10, 1), std::invalid_argument);
}

}  // namespace
}  // namespace agpush::learning
