#include "agpush/pipeline/dataset/reader.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/pipeline/dataset/consistency.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

std::vector<std::string> ClassNamesOf(const std::vector<sim::Label>& classes) {
  std::vector<std::string> names;
  for (sim::Label l : classes) names.push_back(sim::ToString(l));
  return names;
}

std::vector<sim::Label> UnionOfClasses(const std::vector<sim::Label>& a, const std::vector<sim::Label>& b) {
  std::vector<sim::Label> out;
  for (sim::Label l : sim::ClassLabels()) {
    if (std::count(a.begin(), a.end(), l) || std::count(b.begin(), b.end(), l)) out.push_back(l);
  }
  return out;
}

std::vector<std::string> Dataset::ClassNames() const { return ClassNamesOf(classes); }

int Dataset::ClassIndex(sim::Label label) const {
  const auto it = std::find(classes.begin(), classes.end(), label);
  return it == classes.end() ? -1 : static_cast<int>(it - classes.begin());
}

Dataset ReadDataset(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": no such dataset directory");
  Dataset d;
  d.layout.root = dir;
  if (!fs::is_regular_file(d.layout.SamplesCsv(), ec)) {
    throw std::runtime_error(dir + ": not an agpush dataset (no samples.csv)");
  }
  d.rows = pipeline::ReadSamplesCsv(d.layout.SamplesCsv().string());
  RequireConsistentDataset(d.layout, d.rows);
  if (fs::exists(d.layout.DatasetYaml(), ec)) d.meta = ReadDatasetMeta(d.layout.DatasetYaml().string());
  d.source = SampleSource::Open(d.layout);
  d.layout = d.source->layout();
  for (std::size_t k = 0; k < d.rows.size(); ++k) {
    const auto& r = d.rows[k];
    if (k > 0 && r.index <= d.rows[k - 1].index) {
      throw std::runtime_error(d.layout.SamplesCsv().string() + ": ids are not increasing at " + pipeline::SampleId(r.index));
    }
    if (!r.valid()) continue;
    for (SampleFile f : {SampleFile::kCloud, SampleFile::kTrajectory}) {
      if (!d.source->Has(r.index, f)) {
        throw std::runtime_error(d.source->Where(r.index, f) + ": missing (sample " + pipeline::SampleId(r.index) + ")");
      }
    }
    d.valid.push_back(k);
  }
  std::vector<bool> seen(sim::ClassLabels().size(), false);
  for (std::size_t k : d.valid) {
    const int c = sim::ClassLabelIndex(d.rows[k].label);
    if (c >= 0) seen[static_cast<std::size_t>(c)] = true;
  }
  for (std::size_t c = 0; c < seen.size(); ++c) {
    if (seen[c]) d.classes.push_back(sim::ClassLabels()[c]);
  }
  return d;
}

std::map<std::int64_t, DatasetMeta::Pinhole> ParseCamerasCsv(const std::string& text, const std::string& source) {
  std::map<std::int64_t, DatasetMeta::Pinhole> out;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kCamerasCsvHeader) {
    throw std::invalid_argument(source + ":1: not a cameras.csv header (expected '" + kCamerasCsvHeader + "')");
  }
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(n);
    const auto f = base::SplitCsvLine(line);
    if (f.size() != 7) throw std::invalid_argument(where + ": expected 7 fields, got " + std::to_string(f.size()));
    const auto size = [&](const std::string& text, const char* what) {
      return base::ParseIntegerIn<int>(text, where + ": " + what, 1, kMaxImageSize);
    };
    DatasetMeta::Pinhole p{size(f[1], "width"), size(f[2], "height"), base::ParseDouble(f[3], where + ": fx"),
                           base::ParseDouble(f[4], where + ": fy"), base::ParseDouble(f[5], where + ": cx"),
                           base::ParseDouble(f[6], where + ": cy")};
    if (!(p.fx > 0 && p.fy > 0)) throw std::invalid_argument(where + ": focal lengths must be positive");
    if (!out.emplace(base::ParseInt64(f[0], where + ": id"), p).second) {
      throw std::invalid_argument(where + ": sample " + f[0] + " appears twice");
    }
  }
  return out;
}

std::map<std::int64_t, DatasetMeta::Pinhole> ReadSampleCameras(const Dataset& d, const DatasetMeta& meta) {
  const fs::path file = d.layout.root / "cameras.csv";
  if (fs::exists(file)) return ParseCamerasCsv(base::ReadTextFile(file.string(), "cameras"), file.string());
  std::map<std::int64_t, DatasetMeta::Pinhole> out;
  if (meta.camera) {
    for (const auto& row : d.rows) out[row.index] = *meta.camera;
  }
  return out;
}

}  // namespace agpush::pipeline
