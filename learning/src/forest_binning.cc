// Binning: every feature of a fit into at most kMaxBins bins, once, from the
// training rows (agpush_forest.h says why).

#include "agpush/base/parallel.h"
#include "agpush_forest.h"

#include <algorithm>
#include <cstring>

namespace agpush::learning::internal {
namespace {

// An unsigned key with the order of the finite floats; -0 and +0 share one.
inline std::uint64_t FloatKey(float v) {
  if (v == 0) v = 0;
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof(bits));
  return (bits & 0x80000000u) != 0 ? ~bits : (bits | 0x80000000u);
}

inline float KeyFloat(std::uint32_t key) {
  const std::uint32_t bits = (key & 0x80000000u) != 0 ? (key & 0x7fffffffu) : ~key;
  float v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

// Sorts items (key << 32 | row) ascending. LSD radix sort on the key's four
// bytes, skipping bytes all items share; std::sort for small inputs.
void SortItems(std::vector<std::uint64_t>& items, std::vector<std::uint64_t>& buffer) {
  if (items.size() < 1024) {
    std::sort(items.begin(), items.end());
    return;
  }
  std::uint32_t counts[4][256] = {};
  for (std::uint64_t item : items) {
    for (int p = 0; p < 4; ++p) ++counts[p][(item >> (32 + 8 * p)) & 0xff];
  }
  buffer.resize(items.size());
  for (int p = 0; p < 4; ++p) {
    std::uint32_t* count = counts[p];
    if (count[(items[0] >> (32 + 8 * p)) & 0xff] == items.size()) continue;  // one digit value
    std::uint32_t offset = 0;
    for (int b = 0; b < 256; ++b) {
      const std::uint32_t c = count[b];
      count[b] = offset;
      offset += c;
    }
    for (std::uint64_t item : items) buffer[count[(item >> (32 + 8 * p)) & 0xff]++] = item;
    items.swap(buffer);
  }
}

// Bins one column (n values) into `out` and returns its bins.
FeatureBins BinColumn(const float* column, std::size_t n, std::uint8_t* out, std::vector<std::uint64_t>& items,
                      std::vector<std::uint64_t>& buffer) {
  items.resize(n);
  for (std::size_t i = 0; i < n; ++i) items[i] = FloatKey(column[i]) << 32 | i;
  SortItems(items, buffer);
  auto key = [&](std::size_t i) { return static_cast<std::uint32_t>(items[i] >> 32); };
  auto row = [&](std::size_t i) { return static_cast<std::uint32_t>(items[i]); };
  std::size_t distinct = 1;
  for (std::size_t i = 1; i < n; ++i) distinct += key(i) != key(i - 1);
  FeatureBins bins;
  if (distinct <= static_cast<std::size_t>(kMaxBins)) {
    int bin = -1;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0 || key(i) != key(i - 1)) {
        ++bin;
        bins.upper.push_back(KeyFloat(key(i)));
      }
      out[row(i)] = static_cast<std::uint8_t>(bin);
    }
    bins.lower = bins.upper;
    return bins;
  }
  std::vector<std::uint32_t> upper_keys;
  for (std::size_t k = 1; k <= static_cast<std::size_t>(kMaxBins); ++k) {
    const std::uint32_t edge = key((k * n + kMaxBins - 1) / kMaxBins - 1);  // the ceil(k n / 256)-th smallest
    if (upper_keys.empty() || edge > upper_keys.back()) upper_keys.push_back(edge);
  }
  std::size_t bin = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0) bins.lower.push_back(KeyFloat(key(i)));
    while (key(i) > upper_keys[bin]) {
      ++bin;
      bins.lower.push_back(KeyFloat(key(i)));
    }
    out[row(i)] = static_cast<std::uint8_t>(bin);
  }
  for (std::uint32_t k : upper_keys) bins.upper.push_back(KeyFloat(k));
  return bins;
}

}  // namespace

BinnedMatrix BinFeatures(const Eigen::MatrixXf& X, int jobs) {
  BinnedMatrix binned;
  binned.rows = static_cast<int>(X.rows());
  binned.cols = static_cast<int>(X.cols());
  const std::size_t n = static_cast<std::size_t>(X.rows());
  binned.bins.resize(n * static_cast<std::size_t>(X.cols()));
  binned.features.resize(static_cast<std::size_t>(X.cols()));
  const int workers = base::ResolveJobs(jobs, binned.cols);
  // Contiguous ranges of columns per task, so each reuses its buffers.
  const int tasks = std::min(binned.cols, workers * 8);
  base::ParallelFor(tasks, workers, [&](std::int64_t t) {
    std::vector<std::uint64_t> items, buffer;
    const int first = static_cast<int>(static_cast<long long>(binned.cols) * t / tasks);
    const int last = static_cast<int>(static_cast<long long>(binned.cols) * (t + 1) / tasks);
    for (int f = first; f < last; ++f) {
      binned.features[f] = BinColumn(X.data() + static_cast<std::size_t>(f) * n, n,
                                     binned.bins.data() + static_cast<std::size_t>(f) * n, items, buffer);
    }
  });
  return binned;
}

}  // namespace agpush::learning::internal
