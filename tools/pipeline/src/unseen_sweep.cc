#include "agpush/pipeline/unseen_sweep.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/learning/metrics.h"
#include "agpush/learning/plots.h"
#include "agpush/learning/regression_cv.h"
#include "agpush/learning/seeding.h"
#include "agpush/pipeline/dataset/targets.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/yaml/yaml_reader.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;
using yaml::YamlReader;

namespace {

const char* kKind = "unseen-objects";

UnseenSide ReadSide(const YamlReader& r, const YAML::Node& root, const std::string& key, const std::string& base_dir) {
  const YAML::Node n = r.Required(root, key, "the sweep");
  if (!n.IsMap()) r.Fail(n, key + " must be a mapping {scenario, count}");
  r.CheckKeys(n, {"scenario", "count"}, key);
  UnseenSide side;
  const YAML::Node scenario = r.Required(n, "scenario", key);
  try {
    side.scenario = LoadScenario((fs::path(base_dir) / r.Scalar<std::string>(scenario, key, "scenario")).lexically_normal().string());
  } catch (const std::exception& e) {
    r.Fail(scenario, key + ": scenario: " + e.what());
  }
  if (!side.scenario.mixture) r.Fail(scenario, key + ": scenario: must be a mixture (a list of objects to push)");
  side.count = n["count"] ? r.Integer<std::int64_t>(n["count"], key, "count", 1, std::int64_t{1} << 40)
                          : side.scenario.count();
  return side;
}

// Every object the side's scenario pushes must be on that side of the split.
void CheckSide(const YamlReader& r, const YAML::Node& at, const UnseenSide& side, const ObjectSplit& split,
               SplitSide expected, const std::string& key) {
  std::map<std::string, SplitSide> side_of;
  for (const auto& o : split.objects) side_of[o.name] = o.side;
  for (const auto& m : side.scenario.mixture->objects) {
    const auto it = side_of.find(m.object);
    if (it == side_of.end()) r.Fail(at, key + ": object '" + m.object + "' of its scenario is not in the split");
    if (it->second != expected) {
      r.Fail(at, key + ": object '" + m.object + "' of its scenario is a " +
                     (it->second == SplitSide::kTrain ? "training" : "test") + " object of the split");
    }
  }
}

std::string ObjectsText(const std::optional<int>& n) { return n ? std::to_string(*n) : "all"; }

struct Cell {
  std::string descriptor;
  std::optional<int> objects;
  std::int64_t samples = 0;
  std::string Key() const { return descriptor + "|" + ObjectsText(objects) + "|" + std::to_string(samples); }
};

// Descriptors fastest, so that one subset's rows serve its descriptors in turn.
std::vector<Cell> Cells(const UnseenSweep& s) {
  std::vector<Cell> cells;
  for (const auto& o : s.train_objects)
    for (const auto n : s.train_samples)
      for (const auto& d : s.descriptors) cells.push_back({d, o, n});
  return cells;
}

const std::string kHeader =
    "cell,descriptor,train_objects,train_samples,status,samples,test_samples,f1,f1_ci95_low,f1_ci95_high,"
    "accuracy,accuracy_ci95_low,accuracy_ci95_high,r2_forward_m,r2_yaw_change_deg,seconds";

const std::vector<std::string> kTargets = {"forward_m", "yaw_change_deg"};

std::string GenerateSide(const UnseenSweep& s, const UnseenSide& side, const std::string& out_dir, const std::string& name,
                         std::size_t cells, const std::function<void(const SweepProgress&)>& progress) {
  GenerateOptions g;
  g.out_dir = (fs::path(out_dir) / "datasets" / name).string();
  g.layout = StorageLayout::kTar;
  g.write_depth = false;
  g.wait_for_lock = true;
  g.jobs = s.evaluate.cv.jobs;
  g.count = side.count;
  std::string features;
  for (const auto& d : s.descriptors) features += (features.empty() ? "" : ",") + d;
  g.features = features;
  // Generating the training set is most of a large sweep's time: its count
  // goes to the progress line.
  GenerateDataset(side.scenario, g, [&](const GenerateProgress& p) {
    if (progress) {
      progress({0, cells, 0, "generating the " + name + " set: " + std::to_string(p.done) + "/" + std::to_string(p.total)});
    }
  });
  return g.out_dir;
}

// The table's rows `rows` (all of them when null) with descriptor `d` only.
FeatureTable Subtable(const FeatureTable& t, std::size_t d, const std::vector<std::size_t>* rows) {
  FeatureTable sub;
  sub.classes = t.classes;
  sub.descriptors.push_back({t.descriptors[d].spec, t.descriptors[d].feature_names, {}, false});
  if (!rows) {
    sub.samples = t.samples;
    sub.labels = t.labels;
    sub.descriptors[0].X = t.descriptors[d].X;
    return sub;
  }
  sub.descriptors[0].X.resize(static_cast<Eigen::Index>(rows->size()), t.descriptors[d].X.cols());
  for (std::size_t k = 0; k < rows->size(); ++k) {
    sub.samples.push_back(t.samples[(*rows)[k]]);
    sub.labels.push_back(t.labels[(*rows)[k]]);
    sub.descriptors[0].X.row(static_cast<Eigen::Index>(k)) = t.descriptors[d].X.row(static_cast<Eigen::Index>((*rows)[k]));
  }
  return sub;
}

}  // namespace

double HeldOutR2(const Dataset& train, const FeatureTable& train_table, const std::vector<std::size_t>& rows,
                 const Dataset& test, const FeatureTable& test_table, std::size_t descriptor, const std::string& target,
                 const learning::ForestOptions& forest, std::uint64_t seed) {
  // Rows whose target is undefined (forward_m of a push with no extent in
  // the table plane) sit out, on either side.
  auto defined = [&](const Dataset& d, const FeatureTable& t, const std::vector<std::size_t>& candidates,
                     Eigen::MatrixXf* X, Eigen::VectorXd* y) {
    std::vector<std::size_t> keep;
    std::vector<double> values;
    for (const std::size_t r : candidates) {
      const double v = RegressionTarget(d.rows[t.samples[r]], target);
      if (std::isfinite(v)) {
        keep.push_back(r);
        values.push_back(v);
      }
    }
    X->resize(static_cast<Eigen::Index>(keep.size()), t.descriptors[descriptor].X.cols());
    for (std::size_t k = 0; k < keep.size(); ++k) {
      X->row(static_cast<Eigen::Index>(k)) = t.descriptors[descriptor].X.row(static_cast<Eigen::Index>(keep[k]));
    }
    *y = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  };
  std::vector<std::size_t> all_test(test_table.samples.size());
  std::iota(all_test.begin(), all_test.end(), std::size_t{0});
  Eigen::MatrixXf X_train, X_test;
  Eigen::VectorXd y_train, y_test;
  defined(train, train_table, rows, &X_train, &y_train);
  defined(test, test_table, all_test, &X_test, &y_test);
  if (y_train.size() < 2 || y_test.size() < 2) return std::nan("");
  const learning::TrainedForest model = learning::TrainRegressionForest(X_train, y_train, forest, seed);
  return learning::ComputeRegressionMetrics(y_test, model.PredictValue(X_test)).r2;
}

namespace {

void WritePlot(const UnseenSweep& s, const std::vector<std::pair<Cell, double>>& f1, const std::string& out_dir) {
  std::map<std::string, learning::LineSeries> lines;
  for (const auto& [cell, value] : f1) {
    auto& l = lines[cell.descriptor + ", " + ObjectsText(cell.objects) + " objects"];
    l.name = cell.descriptor + ", " + ObjectsText(cell.objects) + " objects";
    l.x.push_back(std::log10(static_cast<double>(cell.samples)));
    l.y.push_back(value);
  }
  std::vector<learning::LineSeries> series;
  for (auto& [_, l] : lines) series.push_back(l);
  if (series.empty()) return;
  learning::WriteLinePlotPng((fs::path(out_dir) / "f1_vs_train_samples.png").string(),
                             s.name + ": macro-F1 on unseen objects", "log10 training samples", "F1", series);
}

}  // namespace

bool IsUnseenSweepText(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    return root.IsMap() && root["kind"] && root["kind"].IsScalar() && root["kind"].Scalar() == kKind;
  } catch (const YAML::Exception&) {
    return false;  // ParseSweep reports the syntax error
  }
}

UnseenSweep ParseUnseenSweep(const std::string& text, const std::string& source, const std::string& base_dir) {
  const YAML::Node root = yaml::ParseYaml(text, source);
  const YamlReader r(source);
  r.CheckKeys(root, {"kind", "name", "description", "split", "train", "test", "evaluate", "grid"}, "the sweep");
  if (r.Scalar<std::string>(r.Required(root, "kind", "the sweep"), "the sweep", "kind") != kKind) {
    r.Fail(root["kind"], std::string("kind must be ") + kKind);
  }
  UnseenSweep s;
  s.source = source;
  s.name = r.Scalar<std::string>(r.Required(root, "name", "the sweep"), "the sweep", "name");
  const YAML::Node split = r.Required(root, "split", "the sweep");
  try {
    s.split = LoadObjectSplit((fs::path(base_dir) / r.Scalar<std::string>(split, "the sweep", "split")).lexically_normal().string());
  } catch (const std::exception& e) {
    r.Fail(split, std::string("split: ") + e.what());
  }
  s.train = ReadSide(r, root, "train", base_dir);
  s.test = ReadSide(r, root, "test", base_dir);
  CheckSide(r, root["train"], s.train, s.split, SplitSide::kTrain, "train");
  CheckSide(r, root["test"], s.test, s.split, SplitSide::kTest, "test");
  s.evaluate.cv.importance = learning::ImportanceMode::kNone;
  s.evaluate.cv.trials = 3;
  if (const YAML::Node e = root["evaluate"]) {
    r.CheckKeys(e, {"trials", "trees", "seed", "jobs"}, "evaluate");
    if (e["trials"]) s.evaluate.cv.trials = r.Integer(e["trials"], "evaluate", "trials", 1, learning::kMaxTrials);
    if (e["trees"]) s.evaluate.forest.trees = r.Integer(e["trees"], "evaluate", "trees", 1, learning::kMaxTrees);
    if (e["seed"]) s.evaluate.cv.seed = r.Scalar<std::uint64_t>(e["seed"], "evaluate", "seed");
    if (e["jobs"]) s.evaluate.cv.jobs = s.evaluate.features.jobs = r.Scalar<int>(e["jobs"], "evaluate", "jobs");
  }
  const YAML::Node grid = r.Required(root, "grid", "the sweep");
  r.CheckKeys(grid, {"descriptors", "train_objects", "train_samples"}, "grid");
  auto list = [&](const std::string& axis) {
    const YAML::Node n = r.Required(grid, axis, "grid");
    if (!n.IsSequence() || n.size() == 0) r.Fail(n, "grid: " + axis + " must be a non-empty list of values");
    return n;
  };
  for (const YAML::Node& v : list("descriptors")) {
    const std::string value = r.Scalar<std::string>(v, "grid", "descriptors");
    try {
      for (const auto& name : DescriptorAxisNames(value)) s.descriptors.push_back(name);
    } catch (const std::invalid_argument& e) {
      r.Fail(v, std::string("grid: descriptors: ") + e.what());
    }
  }
  const int n_train = static_cast<int>(s.split.Names(SplitSide::kTrain).size());
  for (const YAML::Node& v : list("train_objects")) {
    if (v.IsScalar() && v.Scalar() == "all") {
      s.train_objects.push_back(std::nullopt);
    } else {
      s.train_objects.push_back(r.Integer(v, "grid", "train_objects", 1, n_train));
    }
  }
  for (const YAML::Node& v : list("train_samples")) {
    s.train_samples.push_back(r.Integer<std::int64_t>(v, "grid", "train_samples", 1, std::int64_t{1} << 40));
  }
  return s;
}

UnseenSweep LoadUnseenSweep(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such sweep file");
  return ParseUnseenSweep(base::ReadTextFile(path, "sweep"), path, fs::absolute(path).parent_path().string());
}

std::optional<std::vector<std::size_t>> NestedTrainingRows(const std::vector<std::string>& row_objects,
                                                           const std::vector<std::string>& objects,
                                                           std::int64_t samples) {
  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < objects.size(); ++i) position[objects[i]] = i;
  std::vector<std::vector<std::size_t>> rows_of(objects.size());
  for (std::size_t r = 0; r < row_objects.size(); ++r) {
    const auto it = position.find(row_objects[r]);
    if (it != position.end()) rows_of[it->second].push_back(r);
  }
  std::vector<std::size_t> picked;
  for (std::size_t rank = 0; static_cast<std::int64_t>(picked.size()) < samples; ++rank) {
    bool any = false;
    for (const auto& rows : rows_of) {
      if (rank >= rows.size()) continue;
      any = true;
      picked.push_back(rows[rank]);
      if (static_cast<std::int64_t>(picked.size()) == samples) break;
    }
    if (!any) return std::nullopt;
  }
  std::sort(picked.begin(), picked.end());
  return picked;
}

SweepSummary RunUnseenSweep(const UnseenSweep& s, const std::string& out_dir,
                            const std::function<void(const SweepProgress&)>& progress) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create: " + ec.message());
  const fs::path csv_path = fs::path(out_dir) / "sweep.csv";
  const std::vector<Cell> cells = Cells(s);
  std::map<std::string, std::string> done;  // cell key -> its row
  if (fs::exists(csv_path)) {
    std::istringstream in(base::ReadTextFile(csv_path.string(), "sweep"));
    std::string line;
    std::getline(in, line);
    if (line != kHeader) throw std::runtime_error(csv_path.string() + ": its columns are not this sweep's; use another output folder");
    while (std::getline(in, line)) {
      const auto f = base::SplitCsvLine(line);
      if (f.size() > 3) done[f[1] + "|" + f[2] + "|" + f[3]] = line;
    }
  }
  SweepSummary summary;
  summary.cells = cells.size();
  const std::string train_dir = GenerateSide(s, s.train, out_dir, "train", cells.size(), progress);
  const std::string test_dir = GenerateSide(s, s.test, out_dir, "test", cells.size(), progress);
  std::vector<features::DescriptorSpec> specs;
  for (const auto& d : s.descriptors) specs.push_back(features::ParseDescriptorName(d));
  const Dataset train = ReadDataset(train_dir), test = ReadDataset(test_dir);
  const FeatureTable train_table = BuildFeatureTable(train, specs, s.evaluate.features);
  const FeatureTable test_table = BuildFeatureTable(test, specs, s.evaluate.features);
  std::vector<std::string> row_objects;
  for (const std::size_t r : train_table.samples) row_objects.push_back(train.rows[r].object);
  const std::vector<std::string> train_objects = s.split.Names(SplitSide::kTrain);

  std::vector<std::string> rows;
  std::vector<std::pair<Cell, double>> f1;
  auto write_csv = [&] {
    std::string text = kHeader + "\n";
    for (const auto& r : rows) text += r + "\n";
    base::WriteFileAtomically(csv_path.string(), text);
  };
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = cells[i];
    if (progress) progress({i, cells.size(), summary.reused, c.descriptor + " " + ObjectsText(c.objects) + " objects " + std::to_string(c.samples)});
    const auto start = std::chrono::steady_clock::now();
    std::string row;
    if (const auto it = done.find(c.Key()); it != done.end()) {
      row = it->second;
      ++summary.reused;
    } else {
      const std::size_t n_objects = c.objects ? static_cast<std::size_t>(*c.objects) : train_objects.size();
      const std::vector<std::string> objects(train_objects.begin(), train_objects.begin() + static_cast<std::ptrdiff_t>(n_objects));
      const auto picked = NestedTrainingRows(row_objects, objects, c.samples);
      row = std::to_string(i) + "," + c.descriptor + "," + ObjectsText(c.objects) + "," + std::to_string(c.samples);
      if (!picked) {
        const std::set<std::string> chosen(objects.begin(), objects.end());
        std::size_t available = 0;
        for (const auto& o : row_objects) available += chosen.count(o);
        row += ",left out: its " + std::to_string(n_objects) + " objects hold " + std::to_string(available) +
               " describable samples," + std::to_string(available) + "," + std::to_string(test_table.samples.size()) + ",,,,,,,,,";
      } else {
        const std::size_t d = static_cast<std::size_t>(
            std::find(s.descriptors.begin(), s.descriptors.end(), c.descriptor) - s.descriptors.begin());
        EvaluateOptions options = s.evaluate;
        options.descriptors = c.descriptor;
        options.protocol = Protocol::kTrainTest;
        const EvaluationReport report = EvaluateTrainTest(Subtable(train_table, d, &*picked), Subtable(test_table, d, nullptr),
                                                          train_dir, test_dir, options);
        const learning::CvResult& cv = report.results.front().cv;
        // Over the test samples, one forest fit (trial) per resample: the
        // test set, not the forest's seed, is what limits these numbers.
        const auto f1_ci = learning::BootstrapMacroF1Interval(cv.per_fold, 1000, s.evaluate.cv.seed);
        // Over the test samples (the trials' fits see the same ones).
        const auto n_test = static_cast<std::int64_t>(test_table.samples.size());
        const auto acc = learning::WilsonInterval(std::llround(cv.accuracy * static_cast<double>(n_test)), n_test);
        std::vector<double> r2;
        for (const auto& target : kTargets) {
          r2.push_back(HeldOutR2(train, train_table, *picked, test, test_table, d, target, s.evaluate.forest,
                                 learning::FitSeed(s.evaluate.cv.seed, learning::FitKey(c.descriptor + "/" + target), 0, 0)));
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        row += ",ok," + std::to_string(picked->size()) + "," + std::to_string(test_table.samples.size());
        for (const double v : {cv.pooled_f1.macro_f1, f1_ci.lo, f1_ci.hi, cv.accuracy, acc.lo, acc.hi, r2[0], r2[1], seconds}) {
          row += "," + base::FormatG9(v);
        }
      }
      ++summary.computed;
    }
    const auto fields = base::SplitCsvLine(row);
    if (fields[4] == "ok") f1.push_back({c, std::strtod(fields[7].c_str(), nullptr)});
    rows.push_back(row);
    write_csv();
  }
  if (progress) progress({cells.size(), cells.size(), summary.reused, ""});
  WritePlot(s, f1, out_dir);
  return summary;
}

}  // namespace agpush::pipeline
