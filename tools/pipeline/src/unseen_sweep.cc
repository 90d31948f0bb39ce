#include "agpush/pipeline/unseen_sweep.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/hash.h"
#include "agpush/base/numbers.h"
#include "agpush/learning/metrics.h"
#include "agpush/learning/plots.h"
#include "agpush/learning/regression_cv.h"
#include "agpush/learning/seeding.h"
#include "agpush/pipeline/dataset/targets.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/model/training.h"
#include "agpush/pipeline/unseen_plan_eval.h"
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
};

std::string CellKey(const std::string& descriptor, const std::string& objects, const std::string& samples,
                    const std::string& settings) {
  return descriptor + "|" + objects + "|" + samples + "|" + settings;
}

// Everything but the grid that a cell's numbers depend on.
std::string SettingsHash(const UnseenSweep& s) {
  const auto& f = s.evaluate.forest;
  std::string text;
  for (const UnseenSide* side : {&s.train, &s.test}) {
    text += ScenarioHash(side->scenario) + "/" + std::to_string(side->scenario.seed) + "/" + std::to_string(side->count) + ";";
  }
  for (const auto v : {static_cast<std::int64_t>(f.backend), std::int64_t{f.trees}, std::int64_t{f.max_depth},
                       std::int64_t{f.min_samples_per_node}, std::int64_t{f.mtry}, std::int64_t{s.evaluate.cv.trials},
                       static_cast<std::int64_t>(s.evaluate.cv.seed), std::int64_t{s.plan_trials},
                       std::int64_t{s.plan_candidates}}) {
    text += std::to_string(v) + ",";
  }
  for (const auto& o : s.split.Names(SplitSide::kTrain)) text += o + ",";
  text += s.real;
  return base::ContentHash(text);
}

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
    "accuracy,accuracy_ci95_low,accuracy_ci95_high,r2_forward_m,r2_yaw_change_deg,plan_scenes,planned,planned_lo,"
    "planned_hi,random,random_lo,random_hi,oracle,oracle_lo,oracle_hi,planned_given_oracle,planned_given_oracle_lo,"
    "planned_given_oracle_hi,real_samples,real_accuracy,real_f1,seconds,settings";
constexpr std::size_t kF1Column = 7, kPlannedGivenOracleColumn = 25, kSettingsColumn = 32;

// plan_scenes and the four rates with their intervals, or empty columns.
std::string PlanColumns(const std::optional<PlanEvalResult>& result) {
  if (!result) return std::string(13, ',');
  int scenes = 0;
  for (const PlanEvalTrial& t : result->trials) scenes += t.failure.empty();
  const PlanEvalRow pooled = PooledPlanEvalRow(*result);
  const PlanEvalRow* r = &pooled;
  std::string out = "," + std::to_string(scenes);
  auto rate = [&](int k, int n) {
    if (n == 0) {
      out += ",,,";
      return;
    }
    const auto ci = learning::WilsonInterval(k, n);
    for (const double v : {static_cast<double>(k) / n, ci.lo, ci.hi}) out += "," + base::FormatG9(v);
  };
  rate(r->planned, r->trials);
  rate(r->random, r->trials);
  rate(r->oracle, r->trials);
  rate(r->planned_when_oracle, r->oracle);
  return out;
}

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

void WritePlot(const UnseenSweep& s, const std::vector<std::pair<Cell, double>>& values, const std::string& file,
               const std::string& title, const std::string& y_label, const std::string& out_dir) {
  std::map<std::string, learning::LineSeries> lines;
  for (const auto& [cell, value] : values) {
    if (!std::isfinite(value)) continue;
    auto& l = lines[cell.descriptor + ", " + ObjectsText(cell.objects) + " objects"];
    l.name = cell.descriptor + ", " + ObjectsText(cell.objects) + " objects";
    l.x.push_back(std::log10(static_cast<double>(cell.samples)));
    l.y.push_back(value);
  }
  std::vector<learning::LineSeries> series;
  for (auto& [_, l] : lines) series.push_back(l);
  if (series.empty()) return;
  learning::WriteLinePlotPng((fs::path(out_dir) / file).string(), s.name + ": " + title, "log10 training samples",
                             y_label, series);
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

namespace {

// evaluate, plan_eval and real: what every cell shares.
void ReadCellSettings(const YamlReader& r, const YAML::Node& root, const std::string& base_dir, UnseenSweep* sweep) {
  UnseenSweep& s = *sweep;
  s.evaluate.cv.importance = learning::ImportanceMode::kNone;
  s.evaluate.cv.trials = 3;
  if (const YAML::Node e = root["evaluate"]) {
    r.CheckKeys(e, {"trials", "trees", "seed", "jobs"}, "evaluate");
    if (e["trials"]) s.evaluate.cv.trials = r.Integer(e["trials"], "evaluate", "trials", 1, learning::kMaxTrials);
    if (e["trees"]) s.evaluate.forest.trees = r.Integer(e["trees"], "evaluate", "trees", 1, learning::kMaxTrees);
    if (e["seed"]) s.evaluate.cv.seed = r.Scalar<std::uint64_t>(e["seed"], "evaluate", "seed");
    if (e["jobs"]) s.evaluate.cv.jobs = s.evaluate.features.jobs = r.Scalar<int>(e["jobs"], "evaluate", "jobs");
  }
  if (const YAML::Node p = root["plan_eval"]) {
    r.CheckKeys(p, {"trials", "candidates"}, "plan_eval");
    if (p["trials"]) s.plan_trials = r.Integer(p["trials"], "plan_eval", "trials", 0, kMaxPlanEvalTrials);
    if (p["candidates"]) s.plan_candidates = r.Integer(p["candidates"], "plan_eval", "candidates", 1, kMaxCandidates);
  }
  if (const YAML::Node real = root["real"]) {
    s.real = (fs::path(base_dir) / r.Scalar<std::string>(real, "the sweep", "real")).lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(fs::path(s.real) / "dataset.yaml", ec)) {
      r.Fail(real, "real: " + s.real + " is not a dataset folder (no dataset.yaml)");
    }
  }
}

// grid: descriptors (ranges expanded), train_objects (counts or all) and
// train_samples.
void ReadUnseenGrid(const YamlReader& r, const YAML::Node& grid, UnseenSweep* sweep) {
  UnseenSweep& s = *sweep;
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
}

}  // namespace

UnseenSweep ParseUnseenSweep(const std::string& text, const std::string& source, const std::string& base_dir) {
  const YAML::Node root = yaml::ParseYaml(text, source);
  const YamlReader r(source);
  r.CheckKeys(root, {"kind", "name", "description", "split", "train", "test", "evaluate", "plan_eval", "real", "grid"},
              "the sweep");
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
  ReadCellSettings(r, root, base_dir, &s);
  ReadUnseenGrid(r, r.Required(root, "grid", "the sweep"), &s);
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

namespace {

// The test dataset's classes in sim::Label order: the plan-eval goals.
std::vector<std::string> GoalsOf(const FeatureTable& test) {
  std::vector<sim::Label> classes = test.classes;
  std::sort(classes.begin(), classes.end());
  std::vector<std::string> goals;
  for (const sim::Label l : classes) goals.push_back(sim::ToString(l));
  return goals;
}

// What every computed cell needs.
struct SweepData {
  std::string train_dir, test_dir;
  Dataset train, test;
  FeatureTable train_table, test_table;
  std::vector<std::string> row_objects;  // per training row
  std::optional<SharedPlanEval> plan;
  std::optional<FeatureTable> real;
  std::vector<std::string> real_truth;   // per real row
};

SweepData LoadSweepData(const UnseenSweep& s, const std::string& out_dir, std::size_t cells,
                        const std::function<void(const SweepProgress&)>& progress) {
  SweepData d;
  d.train_dir = GenerateSide(s, s.train, out_dir, "train", cells, progress);
  d.test_dir = GenerateSide(s, s.test, out_dir, "test", cells, progress);
  std::vector<features::DescriptorSpec> specs;
  for (const auto& name : s.descriptors) specs.push_back(features::ParseDescriptorName(name));
  d.train = ReadDataset(d.train_dir);
  d.test = ReadDataset(d.test_dir);
  d.train_table = BuildFeatureTable(d.train, specs, s.evaluate.features);
  d.test_table = BuildFeatureTable(d.test, specs, s.evaluate.features);
  for (const std::size_t r : d.train_table.samples) d.row_objects.push_back(d.train.rows[r].object);
  if (!s.real.empty()) {
    const Dataset real = ReadDataset(s.real);
    d.real = BuildFeatureTable(real, specs, s.evaluate.features);
    for (const std::size_t r : d.real->samples) d.real_truth.push_back(sim::ToString(real.rows[r].label));
  }
  if (s.plan_trials > 0) {
    PlanOptions plan = PlanOptions::ForCandidates(s.plan_candidates);
    plan.descriptors = s.evaluate.features.descriptors;
    d.plan = PrepareSharedPlanEval(s.test.scenario, s.plan_trials, plan, specs, GoalsOf(d.test_table),
                                   s.evaluate.cv.jobs, [&](std::size_t done, std::size_t total) {
                                     if (progress) {
                                       progress({0, cells, 0, "plan-eval scenes (simulated, then described): " +
                                                                  std::to_string(done) + "/" + std::to_string(total)});
                                     }
                                   });
  }
  return d;
}

// The row of a cell whose objects hold fewer samples than it asks for.
std::string LeftOutRow(const SweepData& d, const std::vector<std::string>& objects, const std::string& n_test,
                       const std::string& settings) {
  const std::set<std::string> chosen(objects.begin(), objects.end());
  std::size_t available = 0;
  for (const auto& o : d.row_objects) available += chosen.count(o);
  return ",left out: its " + std::to_string(objects.size()) + " objects hold " + std::to_string(available) +
         " describable samples," + std::to_string(available) + "," + n_test + std::string(25, ',') + "," + settings;
}

void WritePlanEvalCell(const PlanEvalResult& plan, const std::string& out_dir, std::size_t index) {
  const fs::path dir = fs::path(out_dir) / "plan-eval";
  fs::create_directories(dir);
  base::WriteFileAtomically((dir / ("cell-" + std::to_string(index) + ".csv")).string(),
                            FormatPlanEvalCsv(SummarisePlanEval(plan)));
}

// real_samples, real_accuracy, real_f1: every trial's predictions of the real
// dataset in turn, scored by their summed confusion as f1 pools.
std::string RealColumns(const SweepData& d, const std::vector<std::string>& classes,
                        const std::vector<std::vector<int>>& real_predicted) {
  if (!d.real) return ",,,";
  if (d.real_truth.empty()) return ",0,,";
  ModelHeader header;
  header.classes = classes;
  Predictions p;
  for (const auto& predicted : real_predicted) {
    p.predicted.insert(p.predicted.end(), predicted.begin(), predicted.end());
    p.truth.insert(p.truth.end(), d.real_truth.begin(), d.real_truth.end());
  }
  const std::optional<PredictionScore> score = ScorePredictions(header, p);
  return "," + std::to_string(d.real_truth.size()) + "," + base::FormatG9(score->accuracy) + "," +
         base::FormatG9(score->macro_f1);
}

// One cell's row after `cell,descriptor,train_objects,train_samples`.
std::string ComputeCell(const UnseenSweep& s, const SweepData& d, const Cell& c, std::size_t index,
                        const std::string& out_dir, const std::string& settings) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> all_objects = s.split.Names(SplitSide::kTrain);
  const std::size_t n_objects = c.objects ? static_cast<std::size_t>(*c.objects) : all_objects.size();
  const std::vector<std::string> objects(all_objects.begin(), all_objects.begin() + static_cast<std::ptrdiff_t>(n_objects));
  const auto picked = NestedTrainingRows(d.row_objects, objects, c.samples);
  const std::string n_test = std::to_string(d.test_table.samples.size());
  if (!picked) return LeftOutRow(d, objects, n_test, settings);
  const std::size_t k = static_cast<std::size_t>(
      std::find(s.descriptors.begin(), s.descriptors.end(), c.descriptor) - s.descriptors.begin());
  EvaluateOptions options = s.evaluate;
  options.descriptors = c.descriptor;
  options.protocol = Protocol::kTrainTest;
  std::optional<CellVotes> votes;
  if (d.plan) votes.emplace(*d.plan, k, s.evaluate.cv.trials);
  std::vector<std::vector<int>> real_predicted(static_cast<std::size_t>(s.evaluate.cv.trials));
  const EvaluationReport report = EvaluateTrainTest(
      Subtable(d.train_table, k, &*picked), Subtable(d.test_table, k, nullptr), d.train_dir, d.test_dir, options, {},
      [&](std::size_t, int trial, const learning::TrainedForest& forest) {
        if (votes) votes->Add(trial, forest);
        if (d.real) real_predicted[static_cast<std::size_t>(trial)] = forest.Predict(d.real->descriptors[k].X);
      });
  const learning::CvResult& cv = report.results.front().cv;
  // Over the test samples, one forest fit (trial) per resample: the test set,
  // not the forest's seed, is what limits these numbers.
  const auto f1_ci = learning::BootstrapMacroF1Interval(cv.per_fold, 1000, s.evaluate.cv.seed);
  // Over the test samples (the trials' fits see the same ones).
  const auto n = static_cast<std::int64_t>(d.test_table.samples.size());
  const auto acc = learning::WilsonInterval(std::llround(cv.accuracy * static_cast<double>(n)), n);
  std::vector<double> r2;
  for (const auto& target : kTargets) {
    r2.push_back(HeldOutR2(d.train, d.train_table, *picked, d.test, d.test_table, k, target, s.evaluate.forest,
                           learning::FitSeed(s.evaluate.cv.seed, learning::FitKey(c.descriptor + "/" + target), 0, 0)));
  }
  std::optional<PlanEvalResult> plan;
  if (votes) {
    plan = ScoreSharedPlanEval(*d.plan, votes->Mean(), report.classes);
    WritePlanEvalCell(*plan, out_dir, index);
  }
  std::string row = ",ok," + std::to_string(picked->size()) + "," + n_test;
  for (const double v : {cv.pooled_f1.macro_f1, f1_ci.lo, f1_ci.hi, cv.accuracy, acc.lo, acc.hi, r2[0], r2[1]}) {
    row += "," + base::FormatG9(v);
  }
  row += PlanColumns(plan) + RealColumns(d, report.classes, real_predicted);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row + "," + base::FormatG9(seconds) + "," + settings;
}

double Number(const std::string& text) { return text.empty() ? std::nan("") : std::strtod(text.c_str(), nullptr); }

}  // namespace

SweepSummary RunUnseenSweep(const UnseenSweep& s, const std::string& out_dir,
                            const std::function<void(const SweepProgress&)>& progress) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create: " + ec.message());
  const fs::path csv_path = fs::path(out_dir) / "sweep.csv";
  const std::vector<Cell> cells = Cells(s);
  const std::string settings = SettingsHash(s);
  std::map<std::string, std::string> done;  // cell key -> its row
  if (fs::exists(csv_path)) {
    std::istringstream in(base::ReadTextFile(csv_path.string(), "sweep"));
    std::string line;
    std::getline(in, line);
    if (line != kHeader) throw std::runtime_error(csv_path.string() + ": its columns are not this sweep's; use another output folder");
    while (std::getline(in, line)) {
      const auto f = base::SplitCsvLine(line);
      if (f.size() > kSettingsColumn) done[CellKey(f[1], f[2], f[3], f[kSettingsColumn])] = line;
    }
  }
  SweepSummary summary;
  summary.cells = cells.size();
  std::optional<SweepData> data;  // only when some cell is not reused
  std::vector<std::string> rows;
  std::vector<std::pair<Cell, double>> f1, planned;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = cells[i];
    if (progress) progress({i, cells.size(), summary.reused, c.descriptor + " " + ObjectsText(c.objects) + " objects " + std::to_string(c.samples)});
    const std::string head = std::to_string(i) + "," + c.descriptor + "," + ObjectsText(c.objects) + "," + std::to_string(c.samples);
    std::string row;
    if (const auto it = done.find(CellKey(c.descriptor, ObjectsText(c.objects), std::to_string(c.samples), settings));
        it != done.end()) {
      row = std::to_string(i) + it->second.substr(it->second.find(','));  // renumbered if the grid changed
      ++summary.reused;
    } else {
      if (!data) data = LoadSweepData(s, out_dir, cells.size(), progress);
      row = head + ComputeCell(s, *data, c, i, out_dir, settings);
      ++summary.computed;
    }
    const auto fields = base::SplitCsvLine(row);
    if (fields[4] == "ok") {
      f1.push_back({c, Number(fields[kF1Column])});
      planned.push_back({c, Number(fields[kPlannedGivenOracleColumn])});
    }
    rows.push_back(row);
    std::string text = kHeader + "\n";
    for (const auto& r : rows) text += r + "\n";
    base::WriteFileAtomically(csv_path.string(), text);
  }
  if (progress) progress({cells.size(), cells.size(), summary.reused, ""});
  WritePlot(s, f1, "f1_vs_train_samples.png", "macro-F1 on unseen objects", "F1", out_dir);
  WritePlot(s, planned, "planned_success_vs_train_samples.png", "planned success on unseen objects (oracle succeeds)",
            "planned success", out_dir);
  return summary;
}

}  // namespace agpush::pipeline
