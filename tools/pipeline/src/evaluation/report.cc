#include "agpush/pipeline/evaluation/report.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/learning/importance.h"
#include "agpush/learning/plots.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/evaluation/paper_reference.h"
#include "agpush/pipeline/version.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>

namespace agpush::pipeline {
namespace fs = std::filesystem;
using base::FormatG9;

namespace {

const PaperRow* PaperRowFor(const std::string& descriptor) {
  for (const auto& r : PaperTableII())
    if (r.descriptor == descriptor) return &r;
  return nullptr;
}

struct Stat {
  double mean = NAN, sd = 0;
  int n = 0;
};

Stat Summarise(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / s.n;
  if (s.n > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

std::string MeanSd(const Stat& s) { return s.n > 1 ? base::FormatFixed4(s.mean) + " ± " + base::FormatFixed4(s.sd) : base::FormatFixed4(s.mean); }

// The F1s of each descriptor over the reports, in the first report's order.
std::vector<std::pair<std::string, std::vector<double>>> F1ByDescriptor(const std::vector<EvaluationReport>& reports) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (const auto& r : reports.front().results) out.push_back({r.spec.name, {}});
  for (const auto& report : reports)
    for (const auto& r : report.results)
      for (auto& [name, values] : out)
        if (name == r.spec.name) values.push_back(r.cv.pooled_f1.macro_f1);
  return out;
}

std::string ConfusionCsv(const learning::ConfusionMatrix& m, const std::vector<std::string>& names) {
  std::string out = "truth";
  for (const auto& n : names) out += "," + n;
  out += "\n";
  for (int i = 0; i < m.rows(); ++i) {
    out += names[static_cast<std::size_t>(i)];
    for (int j = 0; j < m.cols(); ++j) out += "," + std::to_string(m(i, j));
    out += "\n";
  }
  return out;
}

// Both kinds, ranked by the one CvOptions::importance_kind chose (the one
// plotted); impurity is empty where the backend has none (opencv-rtrees).
std::string ImportanceCsv(const DescriptorResult& r) {
  const std::vector<std::string> names = features::FeatureNames(r.spec);
  std::vector<int> order(static_cast<std::size_t>(r.cv.importance.size()));
  std::iota(order.begin(), order.end(), 0);
  // Ties by feature index, as TopImportances breaks them.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return r.cv.importance[a] > r.cv.importance[b]; });
  const learning::Importances& both = r.cv.importances;
  std::string csv = "rank,feature,permutation,impurity\n";
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int f = order[i];
    csv += std::to_string(i + 1) + "," + names[static_cast<std::size_t>(f)] + "," +
           (both.permutation.size() ? base::FormatG9(both.permutation[f]) : "") + "," +
           (both.impurity.size() ? base::FormatG9(both.impurity[f]) : "") + "\n";
  }
  return csv;
}

std::string ProtocolLine(const EvaluationReport& r) {
  const auto& o = r.options;
  std::ostringstream s;
  if (r.protocol == Protocol::kRepeatedCv) s << o.cv.trials << " trials × " << o.cv.folds << "-fold stratified CV";
  else if (r.protocol == Protocol::kGroupedCv) s << "leave-one-" << o.group_by << "-out CV, " << o.cv.trials << " trial(s)";
  else s << "train on " << r.dataset << ", test on " << r.test_dataset << ", " << o.cv.trials << " forest(s)";
  s << "; random forest (" << learning::ToString(o.forest.backend) << "), " << o.forest.trees
    << " trees, mtry = floor(sqrt(d)), seed " << o.cv.seed << "; importance: " << learning::ToString(o.cv.importance);
  if (o.cv.importance != learning::ImportanceMode::kNone) s << " (" << learning::ToString(o.cv.importance_kind) << " plotted)";
  return s.str();
}

std::string ClassLine(const std::vector<int>& counts, const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    s += (c ? ", " : "") + names[c] + " " + std::to_string(counts[c]);
  }
  return s;
}

// A report's matrices and counts are indexed by its class list; a report
// assembled by hand without one would index past it.
void CheckClasses(const EvaluationReport& report) {
  for (const auto& r : report.results) {
    if (static_cast<std::size_t>(r.cv.pooled.rows()) != report.classes.size()) {
      throw std::invalid_argument("evaluation report: " + std::to_string(report.classes.size()) + " class names for " +
                                  r.spec.name + "'s " + std::to_string(r.cv.pooled.rows()) + "-class confusion matrix");
    }
  }
}

}  // namespace

void WriteEvaluationOutputs(const EvaluationReport& report, const std::string& out_dir, bool figures) {
  CheckClasses(report);
  std::error_code ec;
  for (const char* sub : {"", "confusion", "importance"}) {
    fs::create_directories(fs::path(out_dir) / sub, ec);
    if (ec) throw std::runtime_error(out_dir + "/" + sub + ": cannot create: " + ec.message());
    base::RemoveOrphanedTemporaries((fs::path(out_dir) / sub).string());
  }
  std::string results = "descriptor,dims,f1,f1_fold_mean,accuracy,seconds\n";
  for (const auto& r : report.results) {
    results += r.spec.name + "," + std::to_string(r.spec.dims) + "," + base::FormatG9(r.cv.pooled_f1.macro_f1) + "," +
               base::FormatG9(r.cv.f1_fold_mean) + "," + base::FormatG9(r.cv.accuracy) + "," + base::FormatG9(r.seconds) + "\n";
    const fs::path confusion = fs::path(out_dir) / "confusion" / (r.spec.name + ".csv");
    base::WriteFileAtomically(confusion.string(), ConfusionCsv(r.cv.pooled, report.classes));
    if (figures) {
      learning::WriteConfusionPng((fs::path(out_dir) / "confusion" / (r.spec.name + ".png")).string(), r.cv.pooled,
                                  report.classes, r.spec.name + ": F1 " + base::FormatFixed4(r.cv.pooled_f1.macro_f1));
    }
    if (r.cv.importance.size() > 0) {
      base::WriteFileAtomically((fs::path(out_dir) / "importance" / (r.spec.name + ".csv")).string(), ImportanceCsv(r));
      if (figures) {
        learning::WriteImportancePng((fs::path(out_dir) / "importance" / (r.spec.name + ".png")).string(),
                                     r.top_importance, r.spec.name + ": top " + std::to_string(r.top_importance.size()) + " " +
                                         learning::ToString(report.options.cv.importance_kind) + " importances");
      }
    }
  }
  base::WriteFileAtomically((fs::path(out_dir) / "results.csv").string(), results);
  base::WriteFileAtomically((fs::path(out_dir) / "report.md").string(), FormatReportMarkdown({report}));
}

// Right-aligns UTF-8 text (the ± of mean ± sd is two bytes, one column).
std::string RightAligned(const std::string& text, std::size_t width) {
  std::size_t columns = 0;
  for (unsigned char c : text) columns += (c & 0xC0) != 0x80;
  return std::string(width > columns ? width - columns : 0, ' ') + text;
}

std::string FormatResultsTable(const std::vector<EvaluationReport>& reports) {
  std::string out;
  char line[256];
  const bool several = reports.size() > 1;
  const std::size_t f1_width = several ? 17 : 8;
  std::snprintf(line, sizeof(line), "%-22s %6s %s %10s\n", "descriptor", "dims", RightAligned("F1", f1_width).c_str(),
                "paper F1");
  out += line;
  for (const auto& [name, values] : F1ByDescriptor(reports)) {
    const PaperRow* paper = PaperRowFor(name);
    int dims = 0;
    for (const auto& r : reports.front().results)
      if (r.spec.name == name) dims = r.spec.dims;
    std::snprintf(line, sizeof(line), "%-22s %6d %s %10s\n", name.c_str(), dims,
                  RightAligned(MeanSd(Summarise(values)), f1_width).c_str(), paper ? base::FormatFixed4(paper->table_ii_f1).c_str() : "");
    out += line;
  }
  return out;
}

namespace {

// The header: datasets, protocol, sample counts, held-out groups, version.
void WriteReportHeader(std::ostringstream& md, const std::vector<EvaluationReport>& reports) {
  const EvaluationReport& first = reports.front();
  md << "# agpush evaluation\n\n";
  md << "- Dataset" << (reports.size() > 1 ? "s" : "") << ":";
  for (const auto& r : reports) md << " `" << r.dataset << "`" << (r.test_dataset.empty() ? "" : " → `" + r.test_dataset + "`");
  md << "\n- Protocol: " << ProtocolLine(first) << "\n";
  for (const auto& r : reports) {
    md << "- " << r.samples << " samples (" << ClassLine(r.class_counts, r.classes) << ")";
    if (!r.test_dataset.empty()) md << ", tested on " << r.test_samples << " (" << ClassLine(r.test_class_counts, r.classes) << ")";
    if (!r.skipped.empty()) md << "; " << r.skipped.size() << " skipped (e.g. " << SampleId(r.skipped[0].index) << ": " << r.skipped[0].reason << ")";
    md << "\n";
  }
  if (first.protocol == Protocol::kGroupedCv) {
    md << "- Held-out groups (" << first.options.group_by << "):";
    for (const auto& g : first.groups) md << " " << g;
    md << "\n";
  }
  md << "- agpush " << AgpushVersion() << " (" << AgpushGitDescribe() << "), " << UtcTimestamp() << "\n";
  if (reports.size() > 1) md << "- F1 is the mean ± sd over the " << reports.size() << " datasets above.\n";
}

using F1Columns = std::vector<std::pair<std::string, std::vector<double>>>;

// Rows numbered by the paper's Table II order, so that a descriptor missing
// from this run leaves a gap rather than renumbering the rest.
void WriteTableII(std::ostringstream& md, const F1Columns& f1) {
  md << "\n## Table II, side by side\n\n";
  md << "| # | descriptor | paper's name | paper F1 (Table II) | this run F1 | difference |\n|---|---|---|---|---|---|\n";
  int row = 0;
  for (const auto& p : PaperTableII()) {
    ++row;
    const auto it = std::find_if(f1.begin(), f1.end(), [&](const auto& e) { return e.first == p.descriptor; });
    if (it == f1.end()) continue;
    const Stat s = Summarise(it->second);
    md << "| " << row << " | `" << p.descriptor << "` | " << p.paper_name << " | " << base::FormatFixed4(p.table_ii_f1)
       << (p.text_f1 ? (p.descriptor == "agosf-3" ? " [a]" : " [b]") : "") << " | " << MeanSd(s) << " | "
       << (s.mean - p.table_ii_f1 >= 0 ? "+" : "") << base::FormatFixed4(s.mean - p.table_ii_f1) << " |\n";
  }
  md << "\n[a] The paper's text gives 0.9588 for AGOSF-3, computed from its confusion matrix (Table III); Table II "
        "prints 0.9526.\n[b] The paper's text gives 0.8618 for AGVFH (Table IV); Table II prints 0.8889.\n";
}

// Table II, the rank correlation and the paper's findings; nothing when no
// descriptor of this run is in the paper.
void WritePaperComparison(std::ostringstream& md, const F1Columns& f1, const std::map<std::string, double>& means) {
  std::vector<double> ours, paper;
  for (const auto& [name, values] : f1) {
    if (const PaperRow* p = PaperRowFor(name)) {
      ours.push_back(Summarise(values).mean);
      paper.push_back(p->table_ii_f1);
    }
  }
  if (ours.empty()) return;
  WriteTableII(md, f1);
  if (ours.size() >= 2) {
    md << "\nSpearman rank correlation between the two F1 columns over " << ours.size()
       << " rows: **" << base::FormatFixed4(SpearmanRank(ours, paper)) << "**.\n";
  }
  const auto findings = CheckPaperFindings(means);
  if (!findings.empty()) {
    md << "\n## The paper's findings\n\n";
    for (const auto& f : findings) md << "- " << f.statement << ": **" << (f.holds ? "holds" : "does not hold") << "** (" << f.detail << ")\n";
  }
}

void WriteGeneralisation(std::ostringstream& md, const EvaluationReport& first, const std::map<std::string, double>& means) {
  const auto best = std::max_element(means.begin(), means.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  md << "\n## Generalisation to unseen " << first.options.group_by << "s\n\nWith each " << first.options.group_by
     << " held out in turn, `" << best->first << "` generalises best (F1 " << base::FormatFixed4(best->second)
     << "); the paper measured no such thing.\n";
}

void WriteAllDescriptors(std::ostringstream& md, const EvaluationReport& first) {
  md << "\n## All descriptors\n\n| descriptor | dims | F1 | per-fold mean F1 | accuracy | classes left out | seconds |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : first.results) {
    std::string excluded;
    for (int c : r.cv.pooled_f1.excluded_classes) excluded += (excluded.empty() ? "" : ", ") + first.classes[static_cast<std::size_t>(c)];
    md << "| `" << r.spec.name << "` | " << r.spec.dims << " | " << base::FormatFixed4(r.cv.pooled_f1.macro_f1) << " | " << base::FormatFixed4(r.cv.f1_fold_mean)
       << " | " << base::FormatFixed4(r.cv.accuracy) << " | " << (excluded.empty() ? "-" : excluded) << " | " << base::FormatFixed4(r.seconds) << " |\n";
  }
  md << "\nA class with TP + FP + FN = 0 over all trials and folds (absent and never predicted) has no F1 and is "
        "left out of the macro mean; the table names it.\n";
}

void WriteConfusionSection(std::ostringstream& md, const DescriptorResult& r, const std::vector<std::string>& classes) {
  md << "\n### `" << r.spec.name << "`\n\n![confusion](confusion/" << r.spec.name << ".png)\n\n| truth \\ prediction |";
  for (const auto& n : classes) md << " " << n << " |";
  md << "\n|---|";
  for (std::size_t c = 0; c < classes.size(); ++c) md << "---|";
  md << "\n";
  for (int i = 0; i < r.cv.pooled.rows(); ++i) {
    md << "| " << classes[static_cast<std::size_t>(i)] << " |";
    for (int j = 0; j < r.cv.pooled.cols(); ++j) md << " " << r.cv.pooled(i, j) << " |";
    md << "\n";
  }
  if (!r.top_importance.empty()) {
    md << "\nTop " << r.top_importance.size() << " importances: ";
    for (std::size_t i = 0; i < r.top_importance.size(); ++i) md << (i ? ", " : "") << "`" << r.top_importance[i].first << "`";
    md << "\n\n![importance](importance/" << r.spec.name << ".png)\n";
  }
}

}  // namespace

std::string FormatReportMarkdown(const std::vector<EvaluationReport>& reports) {
  const EvaluationReport& first = reports.front();
  for (const EvaluationReport& r : reports) CheckClasses(r);
  std::ostringstream md;
  WriteReportHeader(md, reports);

  const auto f1 = F1ByDescriptor(reports);
  std::map<std::string, double> means;
  for (const auto& [name, values] : f1) means[name] = Summarise(values).mean;
  WritePaperComparison(md, f1, means);
  if (first.protocol == Protocol::kGroupedCv && !f1.empty()) WriteGeneralisation(md, first, means);
  WriteAllDescriptors(md, first);

  md << "\n## Pooled confusion matrices and importances\n";
  for (const auto& r : first.results) WriteConfusionSection(md, r, first.classes);
  return md.str();
}

}  // namespace agpush::pipeline
