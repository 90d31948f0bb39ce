#include "agpush/pipeline/evaluation/evaluation.h"

#include "agpush/base/enum_names.h"
#include "agpush/base/option_error.h"
#include "agpush/learning/importance.h"
#include "agpush/learning/seeding.h"

#include <chrono>
#include <map>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string GroupValue(const SampleRow& row, const std::string& column) {
  if (column == "object") return row.object;
  if (column == "pose") return row.object + "/" + row.pose;
  if (column == "push_category") return sim::ToString(row.push_category);
  throw base::OptionError({"EvaluateOptions", "group_by"}, "must be object, pose or push_category, got '" + column + "'");
}

DescriptorResult Finish(const DescriptorMatrix& m, learning::CvResult cv, const EvaluateOptions& options,
                        Clock::time_point start) {
  DescriptorResult r;
  r.spec = m.spec;
  if (cv.importance.size() > 0) r.top_importance = learning::TopImportances(cv.importance, m.feature_names, options.top_importances);
  r.cv = std::move(cv);
  r.seconds = Since(start);
  return r;
}

std::vector<int> ClassCounts(const std::vector<int>& labels, std::size_t n_classes) {
  std::vector<int> counts(n_classes, 0);
  for (int y : labels) ++counts[static_cast<std::size_t>(y)];
  return counts;
}

// The table's labels as indices into `classes` (a superset of its own).
std::vector<int> Reindexed(const FeatureTable& t, const std::vector<sim::Label>& classes) {
  std::vector<int> out;
  out.reserve(t.labels.size());
  for (int y : t.labels) {
    const sim::Label l = t.classes[static_cast<std::size_t>(y)];
    out.push_back(static_cast<int>(std::find(classes.begin(), classes.end(), l) - classes.begin()));
  }
  return out;
}

constexpr base::EnumTable<Protocol, 3> kProtocolNames = {
    {{Protocol::kRepeatedCv, "repeated-cv"}, {Protocol::kGroupedCv, "grouped-cv"}, {Protocol::kTrainTest, "train-test"}}};

}  // namespace

std::string ToString(Protocol protocol) { return base::EnumToString(kProtocolNames, protocol); }

namespace {

// Before any descriptor is computed, and by the class's name (learning's own
// check, after the features, knows only class indices).
void CheckClassesFillFolds(const Dataset& dataset, int folds) {
  std::vector<std::size_t> counts(dataset.classes.size(), 0);
  for (std::size_t k : dataset.valid) {
    const int c = dataset.ClassIndex(dataset.rows[k].label);
    if (c >= 0) ++counts[static_cast<std::size_t>(c)];
  }
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] < static_cast<std::size_t>(folds)) {
      throw std::invalid_argument(dataset.layout.SamplesCsv().string() + ": class " + dataset.ClassNames()[c] +
                                  " has " + std::to_string(counts[c]) + " valid samples, fewer than the " +
                                  std::to_string(folds) + " folds; every fold needs at least one (lower the folds)");
    }
  }
}

}  // namespace

void EvaluateOptions::Validate() const {
  forest.Validate();
  cv.Validate();
  features.Validate();
  if (top_importances < 1) throw std::invalid_argument("top_importances must be >= 1");
  learning::CheckImportanceKind(forest, cv);
}

EvaluationReport EvaluateDataset(const std::string& dataset_dir, const EvaluateOptions& options,
                                 const ProgressFn& feature_progress, const DescriptorProgressFn& progress) {
  options.Validate();
  const auto specs = features::ParseDescriptorList(options.descriptors);
  const Dataset dataset = ReadDataset(dataset_dir);
  // Checked before any descriptor is computed: a classifier needs two classes.
  if (dataset.classes.size() < 2) {
    throw std::invalid_argument(dataset.layout.SamplesCsv().string() + ": " +
                                (dataset.classes.empty() ? std::string("no valid labelled sample")
                                                         : "only one class (" + dataset.ClassNames()[0] + ")") +
                                " among the valid samples; evaluation needs at least two classes");
  }
  if (options.protocol == Protocol::kRepeatedCv) CheckClassesFillFolds(dataset, options.cv.folds);
  const auto t0 = Clock::now();
  const FeatureTable table = BuildFeatureTable(dataset, specs, options.features, feature_progress);
  EvaluationReport report;
  report.protocol = options.protocol;
  report.dataset = dataset_dir;
  report.samples = table.samples.size();
  report.classes = ClassNamesOf(table.classes);
  report.class_counts = ClassCounts(table.labels, table.classes.size());
  report.skipped = table.skipped;
  report.options = options;
  report.feature_seconds = Since(t0);
  std::vector<int> groups;
  if (options.protocol == Protocol::kGroupedCv) {
    std::map<std::string, int> index;
    for (std::size_t k : table.samples) index.emplace(GroupValue(dataset.rows[k], options.group_by), 0);
    for (auto& [name, i] : index) {
      i = static_cast<int>(report.groups.size());
      report.groups.push_back(name);
    }
    for (std::size_t k : table.samples) groups.push_back(index.at(GroupValue(dataset.rows[k], options.group_by)));
  } else if (options.protocol != Protocol::kRepeatedCv) {
    throw std::invalid_argument("EvaluateDataset: use EvaluateTrainTest for train-test evaluation");
  }
  const int n_classes = static_cast<int>(table.classes.size());
  for (std::size_t s = 0; s < table.descriptors.size(); ++s) {
    const DescriptorMatrix& m = table.descriptors[s];
    if (progress) progress(s, table.descriptors.size(), m.spec.name);
    const auto start = Clock::now();
    const std::uint64_t key = learning::FitKey(m.spec.name);
    learning::CvResult cv = options.protocol == Protocol::kGroupedCv
                                ? learning::RunGroupedCv(m.X, table.labels, groups, n_classes, options.forest, options.cv, key)
                                : learning::RunRepeatedCv(m.X, table.labels, n_classes, options.forest, options.cv, key);
    report.results.push_back(Finish(m, std::move(cv), options, start));
  }
  if (progress) progress(table.descriptors.size(), table.descriptors.size(), "");
  return report;
}

EvaluationReport EvaluateTrainTest(const std::string& train_dir, const std::string& test_dir, const EvaluateOptions& options,
                                   const ProgressFn& feature_progress, const DescriptorProgressFn& progress) {
  options.Validate();
  const auto specs = features::ParseDescriptorList(options.descriptors);
  const Dataset train = ReadDataset(train_dir), test = ReadDataset(test_dir);
  const auto t0 = Clock::now();
  const FeatureTable a = BuildFeatureTable(train, specs, options.features, feature_progress);
  const FeatureTable b = BuildFeatureTable(test, specs, options.features, feature_progress);
  const double feature_seconds = Since(t0);
  EvaluationReport report = EvaluateTrainTest(a, b, train_dir, test_dir, options, progress);
  report.feature_seconds = feature_seconds;
  return report;
}

EvaluationReport EvaluateTrainTest(const FeatureTable& a, const FeatureTable& b, const std::string& train_dir,
                                   const std::string& test_dir, const EvaluateOptions& options,
                                   const DescriptorProgressFn& progress, const TrainTestObserver& observe) {
  options.Validate();
  EvaluationReport report;
  report.protocol = Protocol::kTrainTest;
  report.dataset = train_dir;
  report.test_dataset = test_dir;
  report.samples = a.samples.size();
  report.test_samples = b.samples.size();
  const std::vector<sim::Label> classes = UnionOfClasses(a.classes, b.classes);
  const std::vector<int> y_train = Reindexed(a, classes), y_test = Reindexed(b, classes);
  report.classes = ClassNamesOf(classes);
  report.class_counts = ClassCounts(y_train, classes.size());
  report.test_class_counts = ClassCounts(y_test, classes.size());
  report.skipped = a.skipped;
  report.test_skipped = b.skipped;
  report.options = options;
  report.options.protocol = Protocol::kTrainTest;
  const int n_classes = static_cast<int>(classes.size());
  for (std::size_t s = 0; s < a.descriptors.size(); ++s) {
    if (progress) progress(s, a.descriptors.size(), a.descriptors[s].spec.name);
    const auto start = Clock::now();
    learning::CvResult cv = learning::EvaluateTrainTest(a.descriptors[s].X, y_train, b.descriptors[s].X, y_test,
                                                        n_classes, options.forest, options.cv,
                                                        learning::FitKey(a.descriptors[s].spec.name),
                                                        observe ? learning::FitObserver([&, s](int trial, const learning::TrainedForest& f) {
                                                          observe(s, trial, f);
                                                        })
                                                                : learning::FitObserver());
    report.results.push_back(Finish(a.descriptors[s], std::move(cv), options, start));
  }
  if (progress) progress(a.descriptors.size(), a.descriptors.size(), "");
  return report;
}

}  // namespace agpush::pipeline
