#include "agpush/pipeline/sweep.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/names.h"
#include "agpush/base/numbers.h"
#include "agpush/base/option_error.h"
#include "agpush/learning/plots.h"
#include "agpush/learning/seeding.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/generation/seeds.h"
#include "agpush/yaml/yaml_reader.h"
#include "sweep_axes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;
using yaml::YamlReader;

namespace {

// A value on a plot's x axis: numbers and counts; none for "all".
std::optional<double> PlotX(const SweepValue& v) {
  if (const auto* d = std::get_if<double>(&v.value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v.value)) return static_cast<double>(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v.value)) return static_cast<double>(*u);
  return std::nullopt;
}

// One cell: the value of every axis, in Sweep::axes order.
using Cell = std::vector<SweepValue>;

// The canonical texts of typed values: a cell's key, an axis's listing.
std::vector<std::string> Texts(const std::vector<SweepValue>& values) {
  std::vector<std::string> texts;
  for (const auto& v : values) texts.push_back(v.text);
  return texts;
}

// A cell's values plus the forest and importance kind that computed it (the
// two columns after the axes in sweep.csv), so a rerun with another backend
// recomputes rather than reusing another forest's numbers.
std::string CellKey(const std::vector<std::string>& cell, const std::string& forest, const std::string& importance_kind) {
  std::string key;
  for (const auto& v : cell) key += v + "|";
  return key + forest + "|" + importance_kind + "|";
}

std::string CellKey(const Sweep& s, const Cell& cell) {
  return CellKey(Texts(cell), learning::ToString(s.evaluate.forest.backend),
                 learning::ToString(s.evaluate.cv.importance_kind));
}

// Every combination, the later axes varying faster and the descriptors (axis
// 0) fastest, so that the cells of one dataset run one after another.
std::vector<Cell> Cells(const Sweep& s) {
  std::vector<Cell> cells(1, Cell(s.axes.size()));
  auto expand = [&](std::size_t a) {
    std::vector<Cell> next;
    for (const auto& c : cells)
      for (const auto& v : s.axes[a].values) {
        Cell n = c;
        n[a] = v;
        next.push_back(std::move(n));
      }
    cells = std::move(next);
  };
  for (std::size_t a = 1; a < s.axes.size(); ++a) expand(a);
  expand(0);
  return cells;
}

// What the cell's values set, each through its axis's row.
CellSettings CellSettingsFor(const Sweep& s, const Cell& cell) {
  CellSettings c;
  c.scenario = s.scenario;
  c.forest = s.evaluate.forest;
  for (std::size_t a = 0; a < s.axes.size(); ++a) FindSweepAxis(s.axes[a].name)->apply(cell[a], &c);
  return c;
}

std::vector<SweepValue> ReadList(const YamlReader& r, const YAML::Node& n, const SweepAxisKind& axis) {
  if (!n.IsSequence() || n.size() == 0) r.Fail(n, std::string("grid: ") + axis.name + " must be a non-empty list of values");
  std::vector<SweepValue> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    for (auto& v : axis.parse(r, n[i], axis.name + ("[" + std::to_string(i) + "]"))) out.push_back(std::move(v));
  }
  return out;
}

double TQuantile975(int df) {
  static const double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                              2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                              2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return df <= 30 ? kT[df - 1] : 1.96;
}

const std::string kMetricColumns = "f1,f1_trial_mean,f1_ci95_low,f1_ci95_high,accuracy,seconds";

void WritePlots(const Sweep& s, const std::vector<std::pair<Cell, double>>& results, const std::string& out_dir) {
  // Series named by the descriptor family and every other varying axis.
  auto series_name = [&](const Cell& c, std::size_t skip_axis, const std::string& descriptor) {
    std::string name = descriptor;
    for (std::size_t a = 1; a < s.axes.size(); ++a)
      if (a != skip_axis && s.axes[a].values.size() > 1) name += " " + s.axes[a].name + "=" + c[a].text;
    return name;
  };
  auto write = [&](const std::string& file, const std::string& title, const std::string& x_label,
                   std::map<std::string, std::map<double, double>>& series) {
    std::vector<learning::LineSeries> lines;
    for (auto& [name, points] : series) {
      if (points.size() < 2) continue;
      learning::LineSeries l;
      l.name = name;
      for (const auto& [x, y] : points) {
        l.x.push_back(x);
        l.y.push_back(y);
      }
      lines.push_back(l);
    }
    if (!lines.empty()) learning::WriteLinePlotPng((fs::path(out_dir) / file).string(), title, x_label, "F1", lines);
  };
  std::map<std::string, std::map<double, double>> depth;
  for (const auto& [cell, f1] : results) {
    const auto spec = features::ParseDescriptorName(cell[0].text);
    if (spec.levels == 0) continue;
    depth[series_name(cell, 0, spec.base + (spec.with_action ? "+action" : ""))][spec.levels] = f1;
  }
  write("f1_vs_octree_depth.png", s.name + ": F1 against octree depth", "octree levels D", depth);
  for (std::size_t a = 1; a < s.axes.size(); ++a) {
    if (!FindSweepAxis(s.axes[a].name)->numeric) continue;
    std::map<std::string, std::map<double, double>> by;
    for (const auto& [cell, f1] : results) {
      if (const auto x = PlotX(cell[a])) by[series_name(cell, a, cell[0].text)][*x] = f1;
    }
    const bool curve = s.axes[a].name == "samples_per_class";
    write(curve ? "learning_curve.png" : "f1_vs_" + s.axes[a].name + ".png",
          s.name + (curve ? ": learning curve" : ": F1 against " + s.axes[a].name),
          curve ? "samples per class (cross-validated)" : s.axes[a].name, by);
  }
}

}  // namespace

std::size_t Sweep::cells() const {
  std::size_t n = 1;
  for (const auto& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::string> SweepAxis::texts() const { return Texts(values); }

std::vector<std::string> DescriptorAxisNames(const std::string& value) {
  std::vector<std::string> names;
  for (const auto& name : ExpandDescriptorRange(value)) names.push_back(features::ParseDescriptorName(name).name);
  return names;
}

std::pair<double, double> ConfidenceInterval95(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  if (v.size() < 2) return {mean, mean};
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double half = TQuantile975(static_cast<int>(v.size()) - 1) * std::sqrt(ss / (n - 1)) / std::sqrt(n);
  return {mean - half, mean + half};
}

namespace {

// An enum under evaluate:, by its FromString (whose error names the words).
template <typename FromString>
auto ReadWord(const YamlReader& r, const YAML::Node& n, const char* key, FromString from_string) {
  try {
    return from_string(r.Scalar<std::string>(n, "evaluate", key));
  } catch (const std::invalid_argument& ex) {
    r.Fail(n, std::string("evaluate: ") + ex.what());
  }
}

// evaluate: the CV and forest settings every cell shares.
void ReadEvaluate(const YamlReader& r, const YAML::Node& e, EvaluateOptions* o) {
  r.CheckKeys(e, {"trials", "folds", "trees", "seed", "importance", "importance_kind", "forest", "jobs"}, "evaluate");
  if (e["trials"]) o->cv.trials = r.Integer(e["trials"], "evaluate", "trials", 1, learning::kMaxTrials);
  if (e["folds"]) o->cv.folds = r.Integer(e["folds"], "evaluate", "folds", 2, learning::kMaxFolds);
  if (e["trees"]) o->forest.trees = r.Integer(e["trees"], "evaluate", "trees", 1, learning::kMaxTrees);
  if (e["seed"]) o->cv.seed = r.Scalar<std::uint64_t>(e["seed"], "evaluate", "seed");
  if (e["jobs"]) o->cv.jobs = o->features.jobs = r.Scalar<int>(e["jobs"], "evaluate", "jobs");
  if (e["forest"]) o->forest.backend = ReadWord(r, e["forest"], "forest", learning::ForestBackendFromString);
  if (e["importance_kind"]) {
    o->cv.importance_kind = ReadWord(r, e["importance_kind"], "importance_kind", learning::ImportanceKindFromString);
  }
  if (e["importance"]) o->cv.importance = ReadWord(r, e["importance"], "importance", learning::ImportanceModeFromString);
  try {
    o->Validate();
  } catch (const base::OptionError& ex) {
    r.Fail(e, std::string("evaluate: ") + ex.Naming(ex.about().field));  // the file's own key
  } catch (const std::invalid_argument& ex) {
    r.Fail(e, std::string("evaluate: ") + ex.what());
  }
}

// grid: the axes, "descriptors" first (agosf-3 when absent).
void ReadGrid(const YamlReader& r, const YAML::Node& grid, Sweep* sweep) {
  Sweep& s = *sweep;
  if (grid["labels.topple_tilt_deg"]) r.Fail(grid["labels.topple_tilt_deg"], std::string("grid: ") + kRetiredToppleTilt);
  std::vector<std::string> names;
  for (const auto& a : SweepAxisKinds()) names.emplace_back(a.name);
  r.CheckKeys(grid, names, "grid");
  if (grid.size() == 0) r.Fail(grid, "grid: no axis: the sweep has no cell");
  SweepAxis descriptors{"descriptors", {SweepValue{"agosf-3", std::string("agosf-3")}}};
  if (grid["descriptors"]) descriptors.values = ReadList(r, grid["descriptors"], *FindSweepAxis("descriptors"));
  s.axes.push_back(descriptors);
  for (const auto& kv : grid) {
    const std::string axis = kv.first.as<std::string>();
    if (axis == "descriptors") continue;
    s.axes.push_back({axis, ReadList(r, kv.second, *FindSweepAxis(axis))});
  }
  const sim::Catalogue catalogue = sim::LoadCatalogue(s.scenario.catalogue);
  for (const auto& a : s.axes) {
    if (a.name != "objects") continue;
    for (const auto& v : a.values) {
      const auto* objects = std::get_if<std::vector<std::string>>(&v.value);
      for (const std::string& o : objects ? *objects : std::vector<std::string>{}) {
        try {
          catalogue.Find(o);
        } catch (const std::invalid_argument& e) {
          r.Fail(grid["objects"], std::string("grid: objects: ") + e.what());
        }
      }
    }
  }
}

}  // namespace

Sweep ParseSweep(const std::string& text, const std::string& source, const std::string& base_dir) {
  const YAML::Node root = yaml::ParseYaml(text, source);
  const YamlReader r(source);
  r.CheckKeys(root, {"name", "description", "scenario", "count", "evaluate", "grid"}, "the sweep");
  Sweep s;
  s.source = source;
  s.name = r.Scalar<std::string>(r.Required(root, "name", "the sweep"), "the sweep", "name");
  const std::string scenario = r.Scalar<std::string>(r.Required(root, "scenario", "the sweep"), "the sweep", "scenario");
  try {
    s.scenario = LoadScenario((fs::path(base_dir) / scenario).lexically_normal().string());
  } catch (const std::exception& e) {
    r.Fail(root["scenario"], std::string("scenario: ") + e.what());
  }
  if (root["count"]) {
    s.count = r.Scalar<std::int64_t>(root["count"], "the sweep", "count");
    if (*s.count < 1) r.Fail(root["count"], "count must be >= 1");
  }
  s.evaluate.cv.importance = learning::ImportanceMode::kNone;
  if (const YAML::Node e = root["evaluate"]) ReadEvaluate(r, e, &s.evaluate);
  ReadGrid(r, r.Required(root, "grid", "the sweep"), &s);
  return s;
}

Sweep LoadSweep(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such sweep file");
  return ParseSweep(base::ReadTextFile(path, "sweep"), path, fs::absolute(path).parent_path().string());
}

namespace {

std::string SweepHeader(const Sweep& s) {
  std::string header = "cell";
  for (const auto& a : s.axes) header += "," + (a.name == "descriptors" ? std::string("descriptor") : a.name);
  return header + ",forest,importance_kind,dims," + kMetricColumns;
}

// Cells already computed, by key: the rows of OUT/sweep.csv, and the cells
// computed one at a time (--cell) that wait in OUT/cells/. Their rows are
// kept as they are.
std::map<std::string, std::string> DoneCells(const Sweep& s, const std::vector<Cell>& cells, const std::string& header,
                                             const fs::path& csv_path, const fs::path& cells_dir) {
  std::map<std::string, std::string> done;
  if (fs::exists(csv_path)) {
    std::istringstream in(base::ReadTextFile(csv_path.string(), "sweep"));
    std::string line;
    std::getline(in, line);
    if (line != header) {
      throw std::runtime_error(csv_path.string() + ": its columns are not this sweep's; use another output folder");
    }
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const auto f = base::SplitCsvLine(line);
      const std::size_t axes = s.axes.size();
      if (f.size() < axes + 3) continue;
      done[CellKey(std::vector<std::string>(f.begin() + 1, f.begin() + 1 + static_cast<long>(axes)), f[axes + 1],
                   f[axes + 2])] = line;
    }
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const fs::path f = cells_dir / (std::to_string(i) + ".csv");
    if (done.count(CellKey(s, cells[i])) || !fs::exists(f)) continue;
    std::istringstream in(base::ReadTextFile(f.string(), "sweep cell"));
    std::string h, line;
    std::getline(in, h);
    if (h == header && std::getline(in, line)) done[CellKey(s, cells[i])] = line;
  }
  return done;
}

// The cell's dataset, generated once per scenario hash and shared.
std::string CellDataset(const Sweep& s, const Scenario& scenario, const std::string& out_dir,
                        std::map<std::string, std::string>* generated) {
  const std::string hash = ScenarioHash(scenario);
  const std::string dataset_dir =
      (fs::path(out_dir) / "datasets" /
       (scenario.name + "-" + hash.substr(0, 12) + (s.count ? "-n" + std::to_string(*s.count) : ""))).string();
  if (!generated->count(hash)) {
    GenerateOptions g;
    g.out_dir = dataset_dir;
    g.wait_for_lock = true;
    g.jobs = s.evaluate.cv.jobs;
    g.write_depth = false;
    g.count = s.count;
    GenerateDataset(scenario, g);
    (*generated)[hash] = dataset_dir;
  }
  return dataset_dir;
}

// The cell's rows of the table: the object subset, then samples_per_class per
// class (a seeded shuffle; the kept rows stay in dataset order).
std::vector<std::size_t> CellRows(const Sweep& s, const CellSettings& cell, const Dataset& dataset,
                                  const FeatureTable& table) {
  const std::set<std::string> keep_objects(cell.objects.begin(), cell.objects.end());
  std::vector<std::vector<std::size_t>> by_class(table.classes.size());
  for (std::size_t r = 0; r < table.samples.size(); ++r) {
    if (!keep_objects.empty() && !keep_objects.count(dataset.rows[table.samples[r]].object)) continue;
    by_class[static_cast<std::size_t>(table.labels[r])].push_back(r);
  }
  std::vector<std::size_t> selected;
  for (std::size_t c = 0; c < by_class.size(); ++c) {
    std::vector<std::size_t> rows_c = by_class[c];
    if (cell.samples_per_class) {
      std::mt19937_64 rng(SubSeed(s.evaluate.cv.seed, c));
      for (std::size_t k = rows_c.size(); k > 1; --k) std::swap(rows_c[k - 1], rows_c[rng() % k]);
      rows_c.resize(std::min(rows_c.size(), static_cast<std::size_t>(*cell.samples_per_class)));
    }
    selected.insert(selected.end(), rows_c.begin(), rows_c.end());
  }
  std::sort(selected.begin(), selected.end());
  return selected;
}

struct CellResult {
  std::string row;  ///< its sweep.csv line
  double f1 = 0;
};

// Generates (or reuses) the cell's dataset and runs its CV.
CellResult ComputeCell(const Sweep& s, const Cell& cell, std::size_t index, const std::string& out_dir,
                       std::map<std::string, std::string>* generated) {
  const auto start = std::chrono::steady_clock::now();
  const CellSettings settings = CellSettingsFor(s, cell);
  const std::string dataset_dir = CellDataset(s, settings.scenario, out_dir, generated);
  const auto spec = features::ParseDescriptorName(settings.descriptor);
  FeatureTableOptions fo = s.evaluate.features;
  fo.cache_dir = (fs::path(out_dir) / ".feature-cache").string();
  const Dataset dataset = ReadDataset(dataset_dir);
  const FeatureTable table = BuildFeatureTable(dataset, {spec}, fo);
  const std::vector<std::size_t> selected = CellRows(s, settings, dataset, table);
  Eigen::MatrixXf X(static_cast<Eigen::Index>(selected.size()), spec.dims);
  std::vector<int> y;
  for (std::size_t k = 0; k < selected.size(); ++k) {
    X.row(static_cast<Eigen::Index>(k)) = table.descriptors[0].X.row(static_cast<Eigen::Index>(selected[k]));
    y.push_back(table.labels[selected[k]]);
  }
  const learning::ForestOptions& forest = settings.forest;
  const learning::CvResult cv = learning::RunRepeatedCv(X, y, static_cast<int>(table.classes.size()), forest,
                                                        s.evaluate.cv, learning::FitKey(spec.name));
  const auto [lo, hi] = ConfidenceInterval95(cv.f1_per_trial);
  const double trial_mean = std::accumulate(cv.f1_per_trial.begin(), cv.f1_per_trial.end(), 0.0) /
                            static_cast<double>(cv.f1_per_trial.size());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CellResult r;
  r.row = std::to_string(index);
  for (const auto& v : cell) r.row += "," + v.text;
  r.row += "," + learning::ToString(forest.backend) + "," + learning::ToString(s.evaluate.cv.importance_kind);
  r.row += "," + std::to_string(spec.dims);
  for (double v : {cv.pooled_f1.macro_f1, trial_mean, lo, hi, cv.accuracy, seconds}) r.row += "," + base::FormatG9(v);
  r.f1 = cv.pooled_f1.macro_f1;
  return r;
}

// sweep.csv with the rows so far; cells of a previous run not reached yet stay.
void WriteSweepCsv(const fs::path& path, const std::string& header, const std::vector<std::string>& rows,
                   const std::map<std::string, std::string>& done) {
  std::string text = header + "\n";
  for (const auto& r : rows) text += r + "\n";
  for (const auto& [k, line] : done)
    if (std::find(rows.begin(), rows.end(), line) == rows.end()) text += line + "\n";
  base::WriteFileAtomically(path.string(), text);
}

}  // namespace

SweepSummary RunSweep(const Sweep& s, const std::string& out_dir, const std::function<void(const SweepProgress&)>& progress,
                      std::optional<std::size_t> only_cell) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create: " + ec.message());
  const fs::path csv_path = fs::path(out_dir) / "sweep.csv", cells_dir = fs::path(out_dir) / "cells";
  const std::string header = SweepHeader(s);
  const std::vector<Cell> cells = Cells(s);
  std::map<std::string, std::string> done = DoneCells(s, cells, header, csv_path, cells_dir);
  if (only_cell && *only_cell >= cells.size()) {
    throw base::OptionError({"RunSweep", "only_cell"},
                            std::to_string(*only_cell) + " is out of range: the sweep has " +
                                std::to_string(cells.size()) + " cells (0.." + std::to_string(cells.size() - 1) + ")",
                            "sweep");
  }
  SweepSummary summary;
  summary.cells = cells.size();
  std::vector<std::string> rows;
  std::vector<std::pair<Cell, double>> results;
  std::map<std::string, std::string> generated;  // scenario hash → dataset dir
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& cell = cells[i];
    const std::string key = CellKey(s, cell);
    if (only_cell && i != *only_cell) continue;
    if (progress) progress({i, cells.size(), summary.reused, cell[0].text});
    if (done.count(key)) {
      rows.push_back(done[key]);
      results.push_back({cell, base::ParseDouble(base::SplitCsvLine(done[key])[s.axes.size() + 4], "sweep.csv f1")});
      ++summary.reused;
      continue;
    }
    const CellResult r = ComputeCell(s, cell, i, out_dir, &generated);
    rows.push_back(r.row);
    results.push_back({cell, r.f1});
    ++summary.computed;
    if (only_cell) {
      fs::create_directories(cells_dir, ec);
      base::WriteFileAtomically((cells_dir / (std::to_string(i) + ".csv")).string(), header + "\n" + r.row + "\n");
      return summary;
    }
    WriteSweepCsv(csv_path, header, rows, done);
  }
  if (only_cell) {
    summary.reused = 1;  // it was computed before
    return summary;
  }
  if (progress) progress({cells.size(), cells.size(), summary.reused, ""});
  WriteSweepCsv(csv_path, header, rows, {});
  WritePlots(s, results, out_dir);
  return summary;
}

}  // namespace agpush::pipeline
