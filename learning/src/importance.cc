#include "agpush/learning/importance.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace agpush::learning {

std::vector<std::pair<std::string, float>> TopImportances(const Eigen::VectorXf& importance,
                                                          const std::vector<std::string>& names, int k) {
  if (static_cast<std::size_t>(importance.size()) != names.size()) {
    throw std::invalid_argument("importance: " + std::to_string(importance.size()) + " values but " +
                                std::to_string(names.size()) + " feature names");
  }
  if (k < 0) throw std::invalid_argument("importance: k must be >= 0, got " + std::to_string(k));
  for (Eigen::Index i = 0; i < importance.size(); ++i) {
    if (!std::isfinite(importance[i])) {
      throw std::invalid_argument("importance: the value of '" + names[i] + "' is not finite");
    }
  }
  std::vector<int> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  const auto top = order.begin() + std::min<std::ptrdiff_t>(k, static_cast<std::ptrdiff_t>(order.size()));
  std::partial_sort(order.begin(), top, order.end(), [&](int a, int b) {
    return importance[a] != importance[b] ? importance[a] > importance[b] : a < b;
  });
  std::vector<std::pair<std::string, float>> ranked;
  for (auto it = order.begin(); it != top; ++it) ranked.emplace_back(names[*it], importance[*it]);
  return ranked;
}

}  // namespace agpush::learning
