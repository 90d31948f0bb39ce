#include "learning/synthetic_data.h"

#include <algorithm>
#include <random>

namespace agpush::learning::test {
namespace {

Labelled Make(const std::vector<int>& per_class, int d, std::uint64_t seed, float shift) {
  std::vector<int> y;
  std::vector<int> left = per_class;
  // Interleave classes so that no test depends on the rows being sorted.
  while (std::any_of(left.begin(), left.end(), [](int n) { return n > 0; })) {
    for (std::size_t c = 0; c < left.size(); ++c) {
      if (left[c] > 0) {
        y.push_back(static_cast<int>(c));
        --left[c];
      }
    }
  }
  std::mt19937_64 rng(seed);
  Labelled data{Eigen::MatrixXf(static_cast<Eigen::Index>(y.size()), d), y};
  for (Eigen::Index r = 0; r < data.X.rows(); ++r) {
    for (int c = 0; c < d; ++c) data.X(r, c) = static_cast<float>(rng() >> 40) / static_cast<float>(1 << 24);
    if (y[r] < d) data.X(r, y[r]) += shift;
  }
  return data;
}

}  // namespace

Labelled Separable(const std::vector<int>& per_class, int d, std::uint64_t seed) {
  return Make(per_class, d, seed, 10.0f);
}

Labelled Noise(const std::vector<int>& per_class, int d, std::uint64_t seed) { return Make(per_class, d, seed, 0.0f); }

}  // namespace agpush::learning::test
