#pragma once
/// @file
/// `agpush train` and `agpush predict`: one descriptor's forest trained on a
/// whole dataset and saved with what it was trained on (model_file.h), then
/// applied to a dataset, or to one cloud with its trajectory or a planned
/// push. This is the sim-to-real path: train on `paper` or `random`, predict
/// on imported real data.

#include "agpush/features/descriptor_input.h"
#include "agpush/pipeline/evaluation/feature_table.h"
#include "agpush/pipeline/model/model_file.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct TrainOptions {
  std::string descriptor = "agosf-3";  ///< one descriptor name
  std::string target = "label";        ///< "label" or a regression target (targets.h)
  learning::ForestOptions forest;
  FeatureTableOptions features;
  std::uint64_t seed = 1;              ///< the forest's seed
  /// Objects whose samples are left out (plan-eval on objects never seen);
  /// each must occur in the dataset.
  std::vector<std::string> exclude_objects;
  void Validate() const;               ///< throws std::invalid_argument naming the field
};

/// Trains on every valid, describable sample of the dataset. Throws
/// std::invalid_argument for bad options, one class only, or an empty
/// regression target (naming the sample), std::runtime_error for a missing
/// dataset.
Model TrainModel(const std::string& dataset_dir, const TrainOptions& options, const ProgressFn& progress = {});

/// What a model says about some samples.
struct Predictions {
  std::vector<std::string> ids;        ///< sample ids or input file names
  std::vector<int> predicted;          ///< classification: class index into the model's classes
  Eigen::MatrixXd probabilities;       ///< classification: n × classes vote fractions
  Eigen::VectorXd values;              ///< regression: one value per sample
  std::vector<std::string> truth;      ///< the dataset's labels (or target values as text); empty for one cloud
  std::vector<SkippedSample> skipped;  ///< samples that could not be described
};

/// Every valid sample of a dataset. Throws std::invalid_argument if the
/// model's descriptor fingerprint is not this build's (CheckModelMatchesBuild).
Predictions PredictDataset(const Model& model, const std::string& model_path, const std::string& dataset_dir,
                           const FeatureTableOptions& features, const ProgressFn& progress = {});

/// One described input (PrepareDescriptorInput, or PrepareCloudInput with
/// SetPush for a planned push), named `id`.
Predictions PredictInput(const Model& model, const std::string& model_path, const features::DescriptorInput& input,
                         const std::string& id, const features::DescriptorOptions& options = {});

/// The model's features of one described input.
Eigen::VectorXf ModelFeatures(const Model& model, const features::DescriptorInput& input,
                              const features::DescriptorOptions& options = {});

/// CSV: `id,predicted,p_<class>...` (classification; plus `truth` when
/// known) or `id,predicted` (regression; plus `truth`).
std::string FormatPredictionsCsv(const Model& model, const Predictions& p);

/// For a labelled dataset and a classification model: accuracy and the
/// paper's macro F1 over the samples whose label is one of the model's
/// classes, and how many were not (a class the model never saw).
/// Accuracy and macro-F1 over every labelled sample; those of classes the
/// model never saw (`unknown_class` of the `scored`) count as errors.
struct PredictionScore {
  double accuracy = 0, macro_f1 = 0;
  std::size_t scored = 0, unknown_class = 0;
};
/// nullopt for a regression model or predictions without truth.
std::optional<PredictionScore> ScorePredictions(const ModelHeader& header, const Predictions& p);

}  // namespace agpush::pipeline
