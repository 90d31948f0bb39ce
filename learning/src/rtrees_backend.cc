#include "rtrees_backend.h"
#include "agpush/base/check.h"

#include "forest_file.h"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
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
  // The task is not stored: OpenCV's model knows whether it regresses.
  RTreesModel(cv::Ptr<cv::ml::RTrees> rtrees, ForestTask /*task*/, int n_classes, Eigen::VectorXf importance)
      : rtrees_(std::move(rtrees)), n_classes_(n_classes), importance_(std::move(importance)) {}

  Eigen::MatrixXd PredictProba(const Eigen::MatrixXf& X) const override {
    cv::Mat votes;
    rtrees_->getVotes(ToRowMajorMat(X), votes, 0);
    // Row 0 holds the class labels seen in training (ascending), the others
    // each sample's votes.
    AGPUSH_DEMAND(votes.type() == CV_32S && votes.rows == X.rows() + 1);
    const double trees = static_cast<double>(rtrees_->getRoots().size());
    Eigen::MatrixXd proba = Eigen::MatrixXd::Zero(X.rows(), n_classes_);
    for (int k = 0; k < votes.cols; ++k) {
      const int label = votes.at<int>(0, k);
      if (label < 0 || label >= n_classes_) {
        throw std::runtime_error("OpenCV RTrees: vote for unknown class " + std::to_string(label));
      }
      for (int i = 0; i < X.rows(); ++i) proba(i, label) = votes.at<int>(i + 1, k) / trees;
    }
    return proba;
  }

  Eigen::VectorXd PredictValue(const Eigen::MatrixXf& X) const override {
    cv::Mat responses;
    rtrees_->predict(ToRowMajorMat(X), responses);
    AGPUSH_DEMAND(responses.type() == CV_32F && responses.rows == X.rows());
    Eigen::VectorXd values(X.rows());
    for (int i = 0; i < responses.rows; ++i) values[i] = responses.at<float>(i);
    return values;
  }

  Eigen::VectorXf VariableImportance(ImportanceKind kind) const override {
    if (kind == ImportanceKind::kImpurity) {
      throw std::invalid_argument(
          "impurity importance is not available for the opencv-rtrees backend (OpenCV keeps no sample counts per "
          "node); use permutation, or the agpush backend");
    }
    return importance_;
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

  // The importance (ours, so it survives whatever OpenCV's reader keeps),
  // then OpenCV's own serialisation, as Algorithm::save writes it.
  std::string Serialize() const override {
    ByteWriter out;
    out.PutU8(importance_.size() > 0 ? 1 : 0);
    out.PutU32(static_cast<std::uint32_t>(importance_.size()));
    for (Eigen::Index j = 0; j < importance_.size(); ++j) out.PutF32(importance_[j]);
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << rtrees_->getDefaultName() << "{";
    rtrees_->write(fs);
    fs << "}";
    const std::string text = fs.releaseAndGetString();
    out.PutU64(text.size());
    out.PutBytes(text);
    return out.bytes();
  }

 private:
  cv::Ptr<cv::ml::RTrees> rtrees_;
  int n_classes_;
  Eigen::VectorXf importance_;  // empty when not computed
};

cv::Ptr<cv::ml::RTrees> MakeRTrees(int mtry, const ForestOptions& options) {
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
  return rtrees;
}

void Train(cv::ml::RTrees& rtrees, const cv::Ptr<cv::ml::TrainData>& data, int trees, std::uint64_t seed) {
  bool trained = false;
  {
    ScopedTheRngSeed rng_seed(seed);
    try {
      trained = rtrees.train(data);
    } catch (const cv::Exception& e) {
      throw std::runtime_error(std::string("OpenCV RTrees training failed: ") + e.what());
    }
  }
  if (!trained || static_cast<int>(rtrees.getRoots().size()) != trees) {
    throw std::runtime_error("OpenCV RTrees training failed: " + std::to_string(rtrees.getRoots().size()) + " of " +
                             std::to_string(trees) + " trees were grown");
  }
}

Eigen::VectorXf ImportanceOf(const cv::ml::RTrees& rtrees, bool computed) {
  if (!computed) return {};
  const cv::Mat importance = rtrees.getVarImportance();
  Eigen::VectorXf values(static_cast<Eigen::Index>(importance.total()));
  for (int i = 0; i < values.size(); ++i) values[i] = importance.at<float>(i);
  return values;
}

}  // namespace

std::unique_ptr<ForestModel> TrainRTrees(const Eigen::MatrixXf& X, const std::vector<int>& y, int n_classes,
                                         int mtry, const ForestOptions& options, std::uint64_t seed) {
  cv::Ptr<cv::ml::RTrees> rtrees = MakeRTrees(mtry, options);
  const int n = static_cast<int>(X.rows());
  const int d = static_cast<int>(X.cols());
  cv::Mat responses(n, 1, CV_32S);
  for (int i = 0; i < n; ++i) responses.at<int>(i) = y[i];
  // Every feature ordered, the response categorical: a classification forest.
  cv::Mat var_type(d + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<uchar>(d) = cv::ml::VAR_CATEGORICAL;
  Train(*rtrees,
        cv::ml::TrainData::create(ToRowMajorMat(X), cv::ml::ROW_SAMPLE, responses, cv::noArray(), cv::noArray(),
                                  cv::noArray(), var_type),
        options.trees, seed);
  Eigen::VectorXf importance = ImportanceOf(*rtrees, options.compute_importance);
  return std::make_unique<RTreesModel>(std::move(rtrees), ForestTask::kClassification, n_classes,
                                       std::move(importance));
}

std::unique_ptr<ForestModel> TrainRTreesRegression(const Eigen::MatrixXf& X, const Eigen::VectorXd& y, int mtry,
                                                   const ForestOptions& options, std::uint64_t seed) {
  cv::Ptr<cv::ml::RTrees> rtrees = MakeRTrees(mtry, options);
  const int n = static_cast<int>(X.rows());
  const int d = static_cast<int>(X.cols());
  cv::Mat responses(n, 1, CV_32F);
  for (int i = 0; i < n; ++i) responses.at<float>(i) = static_cast<float>(y[i]);
  // Every variable ordered, the response too: a regression forest.
  cv::Mat var_type(d + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  Train(*rtrees,
        cv::ml::TrainData::create(ToRowMajorMat(X), cv::ml::ROW_SAMPLE, responses, cv::noArray(), cv::noArray(),
                                  cv::noArray(), var_type),
        options.trees, seed);
  Eigen::VectorXf importance = ImportanceOf(*rtrees, options.compute_importance);
  return std::make_unique<RTreesModel>(std::move(rtrees), ForestTask::kRegression, 0, std::move(importance));
}

std::unique_ptr<ForestModel> ParseRTrees(const std::string& bytes, ForestTask task, int n_features, int n_classes) {
  ByteReader in(bytes, "opencv-rtrees forest");
  const bool has_importance = in.GetU8() != 0;
  const std::uint32_t n_importance = in.GetCount(4, "importance");
  if (has_importance != (n_importance > 0) ||
      (has_importance && n_importance != static_cast<std::uint32_t>(n_features))) {
    throw std::runtime_error("opencv-rtrees forest: corrupt: " + std::to_string(n_importance) +
                             " importance values for " + std::to_string(n_features) + " features");
  }
  Eigen::VectorXf importance(n_importance);
  for (std::uint32_t j = 0; j < n_importance; ++j) importance[j] = in.GetF32();
  const std::uint64_t size = in.GetU64();
  if (size > in.remaining()) {
    throw std::runtime_error("opencv-rtrees forest: truncated: OpenCV's model announces " + std::to_string(size) +
                             " bytes, " + std::to_string(in.remaining()) + " left");
  }
  const std::string text = in.GetBytes(static_cast<std::size_t>(size));
  in.ExpectEnd();
  cv::Ptr<cv::ml::RTrees> rtrees;
  try {
    rtrees = cv::Algorithm::loadFromString<cv::ml::RTrees>(text);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(std::string("opencv-rtrees forest: OpenCV cannot read its model: ") + e.what());
  }
  if (!rtrees || rtrees->getRoots().empty() || rtrees->getVarCount() != n_features ||
      rtrees->isClassifier() != (task == ForestTask::kClassification)) {
    throw std::runtime_error("opencv-rtrees forest: OpenCV's model does not match the header (" +
                             std::to_string(n_features) + " features, " + ToString(task) + ")");
  }
  return std::make_unique<RTreesModel>(std::move(rtrees), task, n_classes, std::move(importance));
}

}  // namespace agpush::learning::internal
