#include "agpush/learning/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace agpush::learning {

ConfusionMatrix CountConfusion(const std::vector<int>& truth, const std::vector<int>& predicted, int n_classes) {
  if (n_classes < 1) throw std::invalid_argument("confusion: n_classes must be >= 1, got " + std::to_string(n_classes));
  if (truth.size() != predicted.size()) {
    throw std::invalid_argument("confusion: " + std::to_string(truth.size()) + " true labels but " +
                                std::to_string(predicted.size()) + " predictions");
  }
  ConfusionMatrix confusion = ConfusionMatrix::Zero(n_classes, n_classes);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    for (const auto& [what, label] : {std::pair{"true label", truth[i]}, std::pair{"prediction", predicted[i]}}) {
      if (label < 0 || label >= n_classes) {
        throw std::invalid_argument("confusion: sample " + std::to_string(i) + ": " + what + " " +
                                    std::to_string(label) + " is outside 0.." + std::to_string(n_classes - 1));
      }
    }
    ++confusion(truth[i], predicted[i]);
  }
  return confusion;
}

F1Report PooledF1(const ConfusionMatrix& confusion) {
  if (confusion.rows() == 0 || confusion.rows() != confusion.cols()) {
    throw std::invalid_argument("F1: the confusion matrix must be square and non-empty, got " +
                                std::to_string(confusion.rows()) + "x" + std::to_string(confusion.cols()));
  }
  if (confusion.minCoeff() < 0) throw std::invalid_argument("F1: the confusion matrix has a negative count");
  // Pooled counts over 100 folds of real datasets stay far below 2^31, but
  // the sums are taken in 64 bits so that a large sweep cannot overflow.
  const Eigen::Matrix<long long, Eigen::Dynamic, Eigen::Dynamic> counts = confusion.cast<long long>();
  const long long total = counts.sum();
  if (total == 0) throw std::invalid_argument("F1: the confusion matrix holds no samples");

  F1Report report;
  const int n = static_cast<int>(confusion.rows());
  report.per_class.assign(n, std::numeric_limits<double>::quiet_NaN());
  double sum = 0;
  int included = 0;
  for (int c = 0; c < n; ++c) {
    const long long tp = counts(c, c);
    const long long fp = counts.col(c).sum() - tp;
    const long long fn = counts.row(c).sum() - tp;
    const long long denominator = 2 * tp + fp + fn;
    if (denominator == 0) {
      report.excluded_classes.push_back(c);
      continue;
    }
    report.per_class[c] = 2.0 * static_cast<double>(tp) / static_cast<double>(denominator);
    sum += report.per_class[c];
    ++included;
  }
  // total > 0 puts at least one sample in some row, so some class is included.
  report.macro_f1 = sum / included;
  report.accuracy = static_cast<double>(counts.trace()) / static_cast<double>(total);
  return report;
}

double MeanMacroF1(const std::vector<ConfusionMatrix>& confusions) {
  if (confusions.empty()) throw std::invalid_argument("mean F1: no confusion matrices");
  double sum = 0;
  for (const ConfusionMatrix& confusion : confusions) sum += PooledF1(confusion).macro_f1;
  return sum / static_cast<double>(confusions.size());
}

ConfusionMatrix SumConfusions(const std::vector<ConfusionMatrix>& confusions) {
  if (confusions.empty()) throw std::invalid_argument("sum of confusions: no confusion matrices");
  ConfusionMatrix sum = ConfusionMatrix::Zero(confusions.front().rows(), confusions.front().cols());
  for (std::size_t i = 0; i < confusions.size(); ++i) {
    if (confusions[i].rows() != sum.rows() || confusions[i].cols() != sum.cols()) {
      throw std::invalid_argument("sum of confusions: matrix " + std::to_string(i) + " is " +
                                  std::to_string(confusions[i].rows()) + "x" + std::to_string(confusions[i].cols()) +
                                  ", the first is " + std::to_string(sum.rows()) + "x" + std::to_string(sum.cols()));
    }
    sum += confusions[i];
  }
  return sum;
}

ProportionInterval WilsonInterval(std::int64_t successes, std::int64_t trials) {
  if (trials < 1 || successes < 0 || successes > trials) {
    throw std::invalid_argument("WilsonInterval: need 0 <= successes <= trials and trials >= 1, got " +
                                std::to_string(successes) + " of " + std::to_string(trials));
  }
  constexpr double z = 1.959963984540054;  // the 97.5th percentile of the standard normal
  const double n = static_cast<double>(trials), p = static_cast<double>(successes) / n;
  const double d = 1 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / d;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

ProportionInterval BootstrapMacroF1Interval(const std::vector<ConfusionMatrix>& confusions, int rounds,
                                            std::uint64_t seed) {
  if (confusions.empty()) throw std::invalid_argument("BootstrapMacroF1Interval: no confusion matrix");
  if (rounds < 1) throw std::invalid_argument("BootstrapMacroF1Interval: rounds must be >= 1, got " + std::to_string(rounds));
  // Each matrix's cells as a cumulative count, to map a uniform draw to a cell.
  std::vector<std::vector<std::int64_t>> cumulative;
  for (const auto& c : confusions) {
    PooledF1(c);  // validates
    std::vector<std::int64_t> cum;
    std::int64_t total = 0;
    for (Eigen::Index j = 0; j < c.size(); ++j) cum.push_back(total += c.data()[j]);
    cumulative.push_back(std::move(cum));
  }
  std::mt19937_64 rng(seed);
  std::vector<double> f1(static_cast<std::size_t>(rounds));
  for (int r = 0; r < rounds; ++r) {
    const std::size_t m = static_cast<std::size_t>(rng() % confusions.size());
    const auto& cum = cumulative[m];
    const auto n = static_cast<std::uint64_t>(cum.back());
    ConfusionMatrix resampled = ConfusionMatrix::Zero(confusions[m].rows(), confusions[m].cols());
    for (std::uint64_t k = 0; k < n; ++k) {
      const auto draw = static_cast<std::int64_t>(rng() % n);
      resampled.data()[std::upper_bound(cum.begin(), cum.end(), draw) - cum.begin()] += 1;
    }
    f1[static_cast<std::size_t>(r)] = PooledF1(resampled).macro_f1;
  }
  std::sort(f1.begin(), f1.end());
  auto quantile = [&](double q) {
    const double at = q * static_cast<double>(rounds - 1);
    const auto lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, f1.size() - 1);
    return f1[lo] + (at - static_cast<double>(lo)) * (f1[hi] - f1[lo]);
  };
  return {quantile(0.025), quantile(0.975)};
}

}  // namespace agpush::learning
