#pragma once
/// @file
/// `agpush evaluate`: descriptors of a dataset (feature_table.h, cached) fed
/// to the random forest under the paper's protocol (learning/), one result
/// per descriptor.
///
/// Three protocols, with the same metrics and outputs:
///   kRepeatedCv   t × k stratified CV (the paper's Sec. IV-C; 10 × 10)
///   kGroupedCv    leave one group out (--group-by object: generalisation to
///                 unseen objects)
///   kTrainTest    train on one dataset, test on another (sim → real)
/// Every descriptor sees the same samples and, in CV, the same folds; each
/// forest is seeded from (seed, descriptor, trial, fold).

#include "agpush/learning/cross_validation.h"
#include "agpush/pipeline/evaluation/feature_table.h"

#include <string>
#include <vector>

namespace agpush::pipeline {

enum class Protocol { kRepeatedCv, kGroupedCv, kTrainTest };

struct EvaluateOptions {
  std::string descriptors = "paper";  ///< features::ParseDescriptorList syntax
  learning::ForestOptions forest;
  learning::CvOptions cv;
  FeatureTableOptions features;
  Protocol protocol = Protocol::kRepeatedCv;
  std::string group_by = "object";    ///< kGroupedCv: a samples.csv column (object, pose, push_category)
  int top_importances = 20;
  void Validate() const;
};

struct DescriptorResult {
  features::DescriptorSpec spec;
  learning::CvResult cv;
  std::vector<std::pair<std::string, float>> top_importance;  ///< empty when importance is off
  double seconds = 0;  ///< forest training and testing
};

struct EvaluationReport {
  Protocol protocol = Protocol::kRepeatedCv;
  std::string dataset, test_dataset;  ///< test_dataset only for kTrainTest
  std::size_t samples = 0, test_samples = 0;
  std::vector<std::string> classes;  ///< the class names, from the data (train ∪ test for kTrainTest)
  std::vector<int> class_counts, test_class_counts;  ///< samples per class, in `classes` order
  std::vector<SkippedSample> skipped, test_skipped;
  std::vector<std::string> groups;  ///< kGroupedCv: the group names, in the order of their indices
  EvaluateOptions options;
  double feature_seconds = 0;
  std::vector<DescriptorResult> results;
};

/// Called as (descriptors done, descriptors) once the features are ready.
using DescriptorProgressFn = std::function<void(std::size_t, std::size_t, const std::string&)>;

/// kRepeatedCv or kGroupedCv on one dataset. Throws std::invalid_argument for
/// a dataset with one class, fewer samples per class than folds, an unknown
/// descriptor or NaN features, and std::runtime_error for a missing dataset.
EvaluationReport EvaluateDataset(const std::string& dataset_dir, const EvaluateOptions& options,
                                 const ProgressFn& feature_progress = {}, const DescriptorProgressFn& progress = {});

/// kTrainTest: forests trained on `train_dir`, tested on `test_dir`.
EvaluationReport EvaluateTrainTest(const std::string& train_dir, const std::string& test_dir,
                                   const EvaluateOptions& options, const ProgressFn& feature_progress = {},
                                   const DescriptorProgressFn& progress = {});

/// kTrainTest on feature tables already built with the same descriptor list
/// (both directions of a comparison share them). feature_seconds is 0.
/// `observe(descriptor, trial, forest)` sees every fit, as
/// learning::EvaluateTrainTest's observer (the forest's classes are the
/// report's).
using TrainTestObserver = std::function<void(std::size_t descriptor, int trial, const learning::TrainedForest&)>;
EvaluationReport EvaluateTrainTest(const FeatureTable& train, const FeatureTable& test, const std::string& train_dir,
                                   const std::string& test_dir, const EvaluateOptions& options,
                                   const DescriptorProgressFn& progress = {}, const TrainTestObserver& observe = {});

/// "repeated-cv", "grouped-cv", "train-test"; throws std::invalid_argument for a
/// value outside the enum.
std::string ToString(Protocol protocol);

}  // namespace agpush::pipeline
