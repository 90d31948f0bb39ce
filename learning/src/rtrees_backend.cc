#include "rtrees_backend.h"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace agpush::learning::internal {
namespace {

cv::Mat ToRowMajorMat(const Eigen::MatrixXf& X) {
  cv::Mat mat(static_cast<int>(X.rows()), static_cast<int>(X.cols()), CV_32F);
  Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      mat.ptr<float>(), X.rows(), X.cols()) = X;
  return mat;
}

// Restores the calling thread's cv::theRNG() on every exit path, so that a
// fit leaves no trace in other OpenCV code running on the same thread.
class ScopedTheRngSeed {
 public:
  explicit ScopedTheRngSeed(std::uint64_t seed) : saved_(cv::theRNG().state) {
    // cv::RNG replaces a zero state by 0xffffffff; any other value is used
    // as is, so distinct seeds give distinct streams.
    cv::theRNG().state = seed;
  }
  ~ScopedTheRngSeed() { cv::theRNG().state = saved_; }
  ScopedTheRngSeed(const ScopedTheRngSeed&) = delete;
  ScopedTheRngSeed& operator=(const ScopedTheRngSeed&) = delete;

 private:
  std::uint64_t saved_;
};

class RTreesModel final : public ForestModel {
 public:
  RTreesModel(cv::Ptr<cv::ml::RTrees> rtrees, bool has_importance)
      : rtrees_(std::move(rtrees)), has_importance_(has_importance) {}

  std::vector<int> Predict(const Eigen::MatrixXf& X) const override {
    cv::Mat responses;
    rtrees_->predict(ToRowMajorMat(X), responses);
    assert(responses.type() == CV_32F && responses.rows == X.rows());
    std::vector<int> labels(static_cast<std::size_t>(X.rows()));
    for (int i = 0; i < responses.rows; ++i) labels[i] = cvRound(responses.at<float>(i));
    return labels;
  }

  Eigen::VectorXf VariableImportance() const override {
    if (!has_importance_) return {};
    const cv::Mat importance = rtrees_->getVarImportance();
    Eigen::VectorXf values(static_cast<Eigen::Index>(importance.total()));
    for (int i = 0; i < values.size(); ++i) values[i] = importance.at<float>(i);
    return values;
  }

  ForestStats Stats() const override {
    const std::vector<int>& roots = rtrees_->getRoots();
    const std::vector<cv::ml::DTrees::Node>& nodes = rtrees_->getNodes();
    ForestStats stats;
    stats.trees = static_cast<int>(roots.size());
    stats.nodes = static_cast<long long>(nodes.size());
    // Depth-first walk; a node with split < 0 is a leaf.
    std::vector<std::pair<int, int>> stack;
    for (int root : roots) {
      stack.emplace_back(root, 0);
      while (!stack.empty()) {
        const auto [index, depth] = stack.back();
        stack.pop_back();
        stats.max_depth = std::max(stats.max_depth, depth);
        const cv::ml::DTrees::Node& node = nodes[index];
        if (node.split < 0) continue;
        stack.emplace_back(node.left, depth + 1);
        stack.emplace_back(node.right, depth + 1);
      }
    }
    return stats;
  }

 private:
  cv::Ptr<cv::ml::RTrees> rtrees_;
  bool has_importance_;
};

}  // namespace

std::unique_ptr<ForestModel> TrainRTrees(const Eigen::MatrixXf& X, const std::vector<int>& y, int /*n_classes*/,
                                         int mtry, const ForestOptions& options, std::uint64_t seed) {
  cv::Ptr<cv::ml::RTrees> rtrees = cv::ml::RTrees::create();
  rtrees->setMaxDepth(options.max_depth == 0 ? kRTreesMaxDepth : options.max_depth);
  rtrees->setMinSampleCount(options.min_samples_per_node);
  rtrees->setRegressionAccuracy(0);
  rtrees->setUseSurrogates(false);
  rtrees->setCVFolds(0);
  rtrees->setUse1SERule(false);
  rtrees->setTruncatePrunedTree(false);
  rtrees->setPriors(cv::Mat());
  rtrees->setActiveVarCount(mtry);
  rtrees->setCalculateVarImportance(options.compute_importance);
  // MAX_ITER alone: with EPS set, RTrees stops as soon as the OOB error is
  // below epsilon, which on separable data is after a handful of trees.
  rtrees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0));

  const int n = static_cast<int>(X.rows());
  const int d = static_cast<int>(X.cols());
  cv::Mat responses(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) responses.at<int>(i) = y[i];
  // Every feature ordered, the response categorical: a classification forest.
  cv::Mat var_type(d + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<uchar>(d) = cv::ml::VAR_CATEGORICAL;
  const cv::Ptr<cv::ml::TrainData> data =
      cv::ml::TrainData::create(ToRowMajorMat(X), cv::ml::ROW_SAMPLE, responses, cv::noArray(), cv::noArray(),
                                cv::noArray(), var_type);

  bool trained = false;
  {
    ScopedTheRngSeed rng_seed(seed);
    try {
      trained = rtrees->train(data);
    } catch (const cv::Exception& e) {
      throw std::runtime_error(std::string("OpenCV RTrees training failed: ") + e.what());
    }
  }
  if (!trained || static_cast<int>(rtrees->getRoots().size()) != options.trees) {
    throw std::runtime_error("OpenCV RTrees training failed: " + std::to_string(rtrees->getRoots().size()) + " of " +
                             std::to_string(options.trees) + " trees were grown");
  }
  return std::make_unique<RTreesModel>(std::move(rtrees), options.compute_importance);
}

}  // namespace agpush::learning::internal
