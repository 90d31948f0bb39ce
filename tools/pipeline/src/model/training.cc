#include "agpush/pipeline/model/training.h"

#include "agpush/base/numbers.h"
#include "agpush/learning/metrics.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/targets.h"
#include "agpush/pipeline/version.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

// The table without the rows of the named objects; each must occur in the
// dataset (a misspelt name would otherwise exclude nothing).
FeatureTable WithoutObjects(const Dataset& dataset, FeatureTable table, const std::vector<std::string>& exclude) {
  if (exclude.empty()) return table;
  std::set<std::string> present;
  for (const SampleRow& row : dataset.rows) present.insert(row.object);
  for (const std::string& name : exclude) {
    if (!present.count(name)) {
      throw std::invalid_argument("train: --exclude-object '" + name + "' is not an object of " +
                                  dataset.layout.root.string());
    }
  }
  std::vector<Eigen::Index> keep;
  for (std::size_t k = 0; k < table.samples.size(); ++k) {
    const std::string& object = dataset.rows[table.samples[k]].object;
    if (std::find(exclude.begin(), exclude.end(), object) == exclude.end()) keep.push_back(static_cast<Eigen::Index>(k));
  }
  FeatureTable out;
  out.classes = table.classes;
  out.skipped = table.skipped;
  for (Eigen::Index k : keep) {
    out.samples.push_back(table.samples[static_cast<std::size_t>(k)]);
    out.labels.push_back(table.labels[static_cast<std::size_t>(k)]);
  }
  for (DescriptorMatrix& m : table.descriptors) {
    Eigen::MatrixXf X = m.X(keep, Eigen::all);
    m.X = std::move(X);
    out.descriptors.push_back(std::move(m));
  }
  if (out.samples.empty()) throw std::invalid_argument("train: no sample is left after --exclude-object");
  return out;
}

}  // namespace

void TrainOptions::Validate() const {
  features::ParseDescriptorName(descriptor);
  if (target != "label") CheckRegressionTarget(target);
  forest.Validate();
  features.Validate();
}

Model TrainModel(const std::string& dataset_dir, const TrainOptions& options, const ProgressFn& progress) {
  options.Validate();
  const features::DescriptorSpec spec = features::ParseDescriptorName(options.descriptor);
  const Dataset dataset = ReadDataset(dataset_dir);
  const FeatureTable table =
      WithoutObjects(dataset, BuildFeatureTable(dataset, {spec}, options.features, progress), options.exclude_objects);
  const DescriptorMatrix& m = table.descriptors.front();
  ModelHeader h;
  h.agpush_version = AgpushVersion();
  h.descriptor = spec.name;
  h.descriptor_fingerprint = DescriptorFingerprint(options.features.descriptors);
  h.target = options.target;
  h.features = m.feature_names;
  h.samples = static_cast<std::int64_t>(table.samples.size());
  std::set<std::string> objects;
  for (std::size_t r : table.samples) objects.insert(dataset.rows[r].object);
  h.objects.assign(objects.begin(), objects.end());
  const fs::path meta_path = dataset.layout.root / "dataset.yaml";
  if (fs::exists(meta_path)) {
    const DatasetMeta meta = ReadDatasetMeta(meta_path.string());
    h.scenario_hash = meta.scenario_hash;
    h.seed = meta.seed;
  }
  if (h.classification()) {
    h.classes = ClassNamesOf(table.classes);
    learning::TrainedForest forest =
        learning::TrainForest(m.X, table.labels, static_cast<int>(table.classes.size()), options.forest, options.seed);
    return Model{std::move(h), std::move(forest)};
  }
  const Eigen::VectorXd y = RegressionTargets(dataset, table.samples, options.target);
  learning::TrainedForest forest = learning::TrainRegressionForest(m.X, y, options.forest, options.seed);
  return Model{std::move(h), std::move(forest)};
}

Eigen::VectorXf ModelFeatures(const Model& model, const features::DescriptorInput& input,
                              const features::DescriptorOptions& options) {
  return features::ComputeDescriptor(input, features::ParseDescriptorName(model.header.descriptor), options);
}

namespace {

// Fills the prediction columns for the rows of X.
void Predict(const Model& model, const Eigen::MatrixXf& X, Predictions* p) {
  if (model.header.classification()) {
    p->probabilities = model.forest.PredictProba(X);
    p->predicted = model.forest.Predict(X);
  } else {
    p->values = model.forest.PredictValue(X);
  }
}

}  // namespace

Predictions PredictDataset(const Model& model, const std::string& model_path, const std::string& dataset_dir,
                           const FeatureTableOptions& features, const ProgressFn& progress) {
  CheckModelMatchesBuild(model.header, model_path, features.descriptors);
  const features::DescriptorSpec spec = features::ParseDescriptorName(model.header.descriptor);
  const Dataset dataset = ReadDataset(dataset_dir);
  const FeatureTable table = BuildFeatureTable(dataset, {spec}, features, progress);
  Predictions p;
  p.skipped = table.skipped;
  for (std::size_t k = 0; k < table.samples.size(); ++k) {
    const SampleRow& row = dataset.rows[table.samples[k]];
    p.ids.push_back(SampleId(row.index));
    if (model.header.classification()) {
      p.truth.push_back(sim::ToString(row.label));
    } else {
      const double v = RegressionTarget(row, model.header.target);
      p.truth.push_back(std::isfinite(v) ? base::FormatG9(v) : "");
    }
  }
  if (!table.samples.empty()) Predict(model, table.descriptors.front().X, &p);
  return p;
}

Predictions PredictInput(const Model& model, const std::string& model_path, const features::DescriptorInput& input,
                         const std::string& id, const features::DescriptorOptions& options) {
  CheckModelMatchesBuild(model.header, model_path, options);
  Predictions p;
  p.ids.push_back(id);
  const Eigen::VectorXf x = ModelFeatures(model, input, options);
  Predict(model, x.transpose(), &p);
  return p;
}

std::string FormatPredictionsCsv(const Model& model, const Predictions& p) {
  const bool truth = !p.truth.empty();
  std::string out = "id,predicted";
  if (model.header.classification()) {
    for (const std::string& c : model.header.classes) out += ",p_" + c;
  }
  out += truth ? ",truth\n" : "\n";
  for (std::size_t i = 0; i < p.ids.size(); ++i) {
    out += p.ids[i] + ",";
    const auto r = static_cast<Eigen::Index>(i);
    if (model.header.classification()) {
      out += model.header.classes[static_cast<std::size_t>(p.predicted[i])];
      for (Eigen::Index c = 0; c < p.probabilities.cols(); ++c) out += "," + base::FormatG9(p.probabilities(r, c));
    } else {
      out += base::FormatG9(p.values[r]);
    }
    out += truth ? "," + p.truth[i] + "\n" : "\n";
  }
  return out;
}

std::optional<PredictionScore> ScorePredictions(const ModelHeader& header, const Predictions& p) {
  if (!header.classification() || p.truth.empty()) return std::nullopt;
  // A true class the model lacks gets an index of its own that no
  // prediction can hit: its samples count as errors, and its F1 of 0 enters
  // the macro average, as a user testing on such data would score it.
  std::vector<std::string> classes = header.classes;
  PredictionScore s;
  std::vector<int> truth, predicted;
  for (std::size_t i = 0; i < p.truth.size(); ++i) {
    auto it = std::find(classes.begin(), classes.end(), p.truth[i]);
    if (it == classes.end()) {
      classes.push_back(p.truth[i]);
      it = classes.end() - 1;
    }
    const auto c = static_cast<int>(it - classes.begin());
    if (c >= static_cast<int>(header.classes.size())) ++s.unknown_class;
    truth.push_back(c);
    predicted.push_back(p.predicted[i]);
  }
  s.scored = truth.size();
  if (truth.empty()) return s;
  const learning::F1Report f1 = learning::PooledF1(learning::CountConfusion(truth, predicted, static_cast<int>(classes.size())));
  s.accuracy = f1.accuracy;
  s.macro_f1 = f1.macro_f1;
  return s;
}

}  // namespace agpush::pipeline
