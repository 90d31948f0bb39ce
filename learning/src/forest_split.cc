// Split search: thresholds between bins, and BestSplit, the kernels of
// forest_split.h run on one node for tests.

#include "forest_split.h"

#include <algorithm>

namespace agpush::learning::internal {

float SplitThreshold(float a, float b) {
  const float middle = static_cast<float>(0.5 * (static_cast<double>(a) + static_cast<double>(b)));
  return middle < b ? middle : a;
}

float BinAlignedThreshold(const FeatureBins& bins, int bin, int next_bin, int* bin_threshold) {
  const float middle = SplitThreshold(bins.upper[bin], bins.lower[next_bin]);
  // The last bin whose values are all <= middle.
  const int last = static_cast<int>(std::upper_bound(bins.upper.begin() + bin, bins.upper.begin() + next_bin, middle) -
                                    bins.upper.begin()) -
                   1;
  *bin_threshold = last;
  if (bins.lower[last + 1] > middle) return middle;
  return SplitThreshold(bins.upper[last], bins.lower[last + 1]);
}

Split BestSplit(const BinnedMatrix& binned, const std::vector<int>& rows, const std::vector<int>& weights,
                const std::vector<int>& labels, const std::vector<double>& targets, int n_classes,
                const std::vector<int>& features) {
  std::vector<Sample> samples;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    AppendSample(&samples, static_cast<std::uint32_t>(rows[k]),
                 static_cast<std::uint16_t>(n_classes > 0 ? labels[rows[k]] : 0),
                 static_cast<std::uint32_t>(weights[k]));
  }
  Split best;
  auto run = [&](auto& kernel) {
    kernel.BeginNode(samples.data(), samples.size());
    for (int f : features) kernel.Evaluate(binned.Column(f), samples.data(), samples.size(), f, &best);
  };
  if (n_classes > 0) {
    WithClassKernel(n_classes, run);
  } else {
    RegressionKernel kernel(targets.data());
    run(kernel);
  }
  if (best.found) {
    int bin_threshold = 0;
    best.threshold = BinAlignedThreshold(binned.features[best.feature], best.bin, best.next_bin, &bin_threshold);
  }
  return best;
}

}  // namespace agpush::learning::internal
