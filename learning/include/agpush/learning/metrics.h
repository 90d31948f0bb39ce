#pragma once
/// @file
/// The paper's classification metrics (Sec. IV-C).
///
/// The paper sums TP, FP and FN per class over every trial and fold, i.e. it
/// reads them off the pooled confusion matrix, computes
/// F1_c = 2·TP_c / (2·TP_c + FP_c + FN_c) per class and reports the mean over
/// the classes (macro F1). A class with TP + FP + FN = 0 (never present and
/// never predicted, e.g. topple when only the book is held out) has no F1; it
/// is left out of the mean and listed in F1Report::excluded_classes.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace agpush::learning {

/// Counts of (truth, prediction) pairs: rows = truth, cols = prediction, class
/// order as given (agpush uses the paper's: topple, translate, rotate_left,
/// rotate_right). Square, entries >= 0.
using ConfusionMatrix = Eigen::MatrixXi;

struct F1Report {
  double macro_f1 = 0;               ///< mean of per_class over the classes not excluded
  std::vector<double> per_class;     ///< F1_c per class; NaN for an excluded class
  std::vector<int> excluded_classes; ///< classes with TP + FP + FN == 0, ascending
  double accuracy = 0;               ///< trace / total
};

/// The confusion matrix of `predicted` against `truth` (same length, labels
/// in 0..n_classes-1). Throws std::invalid_argument naming the bad index and
/// label, or the two lengths.
ConfusionMatrix CountConfusion(const std::vector<int>& truth, const std::vector<int>& predicted, int n_classes);

/// The paper's F1 from a (pooled) confusion matrix. Throws
/// std::invalid_argument for a non-square or empty matrix, a negative entry,
/// or one whose total is 0.
F1Report PooledF1(const ConfusionMatrix& confusion);

/// Mean over the matrices of each one's macro F1 (each with its own class
/// exclusions): the per-fold mean F1 most other work reports, next to the
/// paper's pooled one. Throws std::invalid_argument for an empty list or a
/// matrix PooledF1 rejects.
double MeanMacroF1(const std::vector<ConfusionMatrix>& confusions);

/// Sum of the matrices (all the same size; throws std::invalid_argument
/// otherwise or for an empty list).
ConfusionMatrix SumConfusions(const std::vector<ConfusionMatrix>& confusions);

/// Wilson's score interval of a proportion at 95 % (z = 1.959964): for
/// `successes` of `trials` (0 <= successes <= trials, trials >= 1; throws
/// std::invalid_argument otherwise). Unlike the normal approximation it stays
/// inside [0, 1] and is not empty at 0 or n successes (Wilson 1927).
struct ProportionInterval {
  double lo = 0, hi = 0;
};
ProportionInterval WilsonInterval(std::int64_t successes, std::int64_t trials);

/// A 95 % percentile-bootstrap interval of macro F1 over the test samples:
/// each of `rounds` resamples draws one of the matrices (e.g. one per forest
/// fit on the same test set) and then as many samples as it holds from its
/// cells, with replacement (a sample is a (truth, prediction) pair, so
/// resampling samples is resampling cells), and takes PooledF1's macro F1.
/// Seeded std::mt19937_64 draws, the same on every platform. Throws
/// std::invalid_argument for an empty list, rounds < 1 or a matrix PooledF1
/// rejects.
ProportionInterval BootstrapMacroF1Interval(const std::vector<ConfusionMatrix>& confusions, int rounds,
                                            std::uint64_t seed);

}  // namespace agpush::learning
