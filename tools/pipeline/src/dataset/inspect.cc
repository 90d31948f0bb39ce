#include "agpush/pipeline/dataset/inspect.h"

#include "agpush/base/files.h"
#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/pipeline/dataset/consistency.h"
#include "agpush/pipeline/dataset/feature_packs.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/dataset/poses_csv.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/sim/depth_image.h"

#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxProblems = 50;

void Problem(InspectReport* r, const std::string& what) {
  if (r->problems.size() < kMaxProblems) r->problems.push_back(what);
  else if (r->problems.size() == kMaxProblems) r->problems.push_back("... (further problems not listed)");
}

template <typename F>
void Check(InspectReport* r, const F& f) {
  try {
    f();
  } catch (const std::exception& e) {
    Problem(r, e.what());
  }
}

// Counts the row in the object × label matrix or under its invalid reason,
// and notes a repeated or out-of-order id.
void TallyRow(InspectReport* r, const std::vector<SampleRow>& rows, std::size_t k, std::set<std::int64_t>& seen) {
  const SampleRow& row = rows[k];
  const std::string id = SampleId(row.index);
  ++r->rows;
  if (!seen.insert(row.index).second) Problem(r, "sample " + id + " appears twice in samples.csv");
  if (k > 0 && row.index < rows[k - 1].index) Problem(r, "samples.csv is not in id order at " + id);
  if (!r->matrix.count(row.object)) {
    r->objects.push_back(row.object);
    r->matrix[row.object].assign(sim::ClassLabels().size(), 0);
  }
  if (row.valid()) {
    ++r->valid;
    const int c = sim::ClassLabelIndex(row.label);
    if (c >= 0) ++r->matrix[row.object][static_cast<std::size_t>(c)];
  } else {
    ++r->invalid;
    ++r->invalid_reasons[sim::ToString(row.reason)];
  }
}

// Reads each of the row's files; meta is null when dataset.yaml could not be
// read, and then whether depth images belong is unknown.
void CheckSampleFiles(InspectReport* r, const SampleSource& source, const SampleRow& row, const DatasetMeta* meta) {
  Check(r, [&] { source.Trajectory(row.index); });
  Check(r, [&] { source.Poses(row.index); });
  if (row.points > 0) {
    Check(r, [&] {
      const auto cloud = source.Cloud(row.index);
      if (static_cast<std::int64_t>(cloud.points->size()) != row.points) {
        throw std::runtime_error(source.Where(row.index, SampleFile::kCloud) + ": " +
                                 std::to_string(cloud.points->size()) + " points, samples.csv says " +
                                 std::to_string(row.points));
      }
    });
  } else if (row.valid()) {
    Problem(r, "sample " + SampleId(row.index) + " is valid but has no cloud (points = 0)");
  }
  const bool depth = meta && meta->depth;
  if (depth && source.Has(row.index, SampleFile::kDepth)) {
    Check(r, [&] { source.Depth(row.index); });
  } else if (depth && row.points > 0) {
    Problem(r, source.Where(row.index, SampleFile::kDepth) + ": missing");
  }
}

// Each stored feature table must hold a row for every valid sample.
void CheckStoredFeatures(InspectReport* r, const DatasetLayout& layout, const DatasetMeta& meta,
                         const std::vector<SampleRow>& rows) {
  std::vector<std::int64_t> valid;
  for (const SampleRow& row : rows) {
    if (row.valid()) valid.push_back(row.index);
  }
  Check(r, [&] {
    for (const FeatureStore& store : ReadFeatureStores(layout, meta.features)) {
      Check(r, [&] { ReadStoredFeatures(layout, meta.count, store, valid); });
    }
  });
}

}  // namespace

InspectReport InspectDataset(const std::string& dir) {
  DatasetLayout layout{dir};
  std::error_code ec;
  if (!fs::is_regular_file(layout.SamplesCsv(), ec)) throw std::runtime_error(dir + ": not an agpush dataset (no samples.csv)");
  InspectReport r;
  DatasetMeta meta;
  bool have_meta = false;
  Check(&r, [&] {
    meta = ReadDatasetMeta(layout.DatasetYaml().string());
    have_meta = true;
    layout = meta.LayoutAt(dir);
  });
  std::vector<SampleRow> rows;
  Check(&r, [&] { rows = ReadSamplesCsv(layout.SamplesCsv().string()); });
  if (have_meta) {
    Check(&r, [&] {
      ConsistencyReport c = CheckDatasetConsistency(layout, meta, rows);
      for (const auto& p : c.problems) Problem(&r, p);
      r.notes = std::move(c.notes);
    });
  }
  const auto source = SampleSource::Open(layout);
  std::set<std::int64_t> seen;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    TallyRow(&r, rows, k, seen);
    CheckSampleFiles(&r, *source, rows[k], have_meta ? &meta : nullptr);
  }
  if (have_meta && !meta.features.empty()) CheckStoredFeatures(&r, layout, meta, rows);
  return r;
}

namespace {

// The classes shown: the paper's four always, any other only when it occurs.
std::vector<std::size_t> ShownClasses(const std::vector<std::int64_t>& total) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < total.size(); ++c) {
    if (c < sim::PaperLabelOrder().size() || total[c] > 0) out.push_back(c);
  }
  return out;
}

// Table I's column headings for the paper's classes, the label itself for
// any other, each at least 7 wide.
std::vector<std::pair<std::string, int>> InspectColumns(const std::vector<std::size_t>& shown) {
  std::vector<std::pair<std::string, int>> out;
  for (std::size_t c : shown) {
    const sim::Label l = sim::ClassLabels()[c];
    switch (l) {
      case sim::Label::kTopple: out.push_back({"Topple", 7}); break;
      case sim::Label::kTranslate: out.push_back({"Trans.", 7}); break;
      case sim::Label::kRotateLeft: out.push_back({"Left Rot.", 9}); break;
      case sim::Label::kRotateRight: out.push_back({"Right Rot.", 10}); break;
      default: out.push_back({sim::ToString(l), std::max<int>(7, static_cast<int>(sim::ToString(l).size()))});
    }
  }
  return out;
}

std::string InspectLine(const std::string& name, const std::vector<std::int64_t>& counts,
                        const std::vector<std::size_t>& shown) {
  const auto columns = InspectColumns(shown);
  char cell[64];
  std::snprintf(cell, sizeof(cell), "%-22s", name.c_str());
  std::string line = cell;
  std::int64_t total = 0;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    std::snprintf(cell, sizeof(cell), " %*lld", columns[k].second, static_cast<long long>(counts[shown[k]]));
    line += cell;
    total += counts[shown[k]];
  }
  std::snprintf(cell, sizeof(cell), " %7lld\n", static_cast<long long>(total));
  return line + cell;
}

}  // namespace

std::string FormatInspectReport(const InspectReport& r) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-22s", "");
  out += line;
  std::vector<std::int64_t> total(sim::ClassLabels().size(), 0);
  for (const auto& object : r.objects) {
    const auto& m = r.matrix.at(object);
    for (std::size_t c = 0; c < total.size(); ++c) total[c] += m[c];
  }
  const std::vector<std::size_t> shown = ShownClasses(total);
  for (const auto& [heading, width] : InspectColumns(shown)) {
    std::snprintf(line, sizeof(line), " %*s", width, heading.c_str());
    out += line;
  }
  out += "   Total\n";
  for (const auto& object : r.objects) out += InspectLine(object, r.matrix.at(object), shown);
  out += InspectLine("Total", total, shown);
  out += "\n" + std::to_string(r.rows) + " samples: " + std::to_string(r.valid) + " valid, " + std::to_string(r.invalid) +
         " invalid\n";
  for (const auto& [reason, count] : r.invalid_reasons) {
    std::snprintf(line, sizeof(line), "  %-20s %lld\n", reason.c_str(), static_cast<long long>(count));
    out += line;
  }
  for (const auto& note : r.notes) out += "note: " + note + "\n";
  if (r.ok()) {
    out += "dataset OK\n";
  } else {
    out += std::to_string(r.problems.size()) + " problem(s):\n";
    for (const auto& p : r.problems) out += "  " + p + "\n";
  }
  return out;
}

}  // namespace agpush::pipeline
