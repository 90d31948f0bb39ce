#pragma once
// Deterministic labelled matrices for the learning tests. Values come from
// std::mt19937_64 (whose output the standard fixes) through plain
// arithmetic, not from <random> distributions (whose algorithms vary).

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace agpush::learning::test {

struct Labelled {
  Eigen::MatrixXf X;
  std::vector<int> y;
};

/// `per_class[c]` samples of class c, in class-interleaved order; `d`
/// features uniform in [0, 1), except that feature c (c < d) of class c is
/// shifted by +10: separable by one threshold per class.
Labelled Separable(const std::vector<int>& per_class, int d, std::uint64_t seed);

/// The same features with no shift: the labels carry no information.
Labelled Noise(const std::vector<int>& per_class, int d, std::uint64_t seed);

}  // namespace agpush::learning::test
