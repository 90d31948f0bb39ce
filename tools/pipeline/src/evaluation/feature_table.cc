#include "agpush/pipeline/evaluation/feature_table.h"

#include "agpush/pipeline/evaluation/describe_sample.h"
#include "agpush/pipeline/evaluation/feature_cache.h"
#include "agpush/base/option_error.h"
#include "agpush/base/hash.h"
#include "agpush/base/parallel.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/generation/seeds.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <mutex>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

// A cache entry's files: <stem>.npy, <stem>.ids.npy (written last: the entry
// is complete when it exists) and <stem>.failed.csv.
fs::path WithSuffix(const fs::path& stem, const char* suffix) { return stem.string() + suffix; }

std::vector<std::int64_t> ValidIds(const Dataset& d) {
  std::vector<std::int64_t> ids;
  for (std::size_t k : d.valid) ids.push_back(d.rows[k].index);
  return ids;
}

// A cache is disposable: one that cannot be written or read is a warning,
// and the command goes on computing what it would have held.
void WarnUnusableCache(const fs::path& path, const std::string& why) {
  std::cerr << "agpush: warning: feature cache " << path.string() << ": " << why << "; going on without it\n";
}

void WriteCache(const fs::path& stem, const Dataset& d, const CachedDescriptor& c) {
  std::error_code ec;
  fs::create_directories(stem.parent_path(), ec);
  if (ec) return WarnUnusableCache(stem.parent_path(), "cannot create the folder: " + ec.message());
  try {
    base::RemoveOrphanedTemporaries(stem.parent_path().string());
    const FeatureCacheFiles files = FormatFeatureCache(ValidIds(d), c);
    base::WriteFileAtomically(WithSuffix(stem, ".failed.csv").string(), files.failed);
    base::WriteFileAtomically(WithSuffix(stem, ".npy").string(), files.matrix);
    base::WriteFileAtomically(WithSuffix(stem, ".ids.npy").string(), files.ids);
  } catch (const std::exception& e) {
    WarnUnusableCache(stem, e.what());
  }
}

bool ReadCache(const fs::path& stem, const Dataset& d, int dims, CachedDescriptor* c) {
  std::error_code ec;
  const fs::path ids = WithSuffix(stem, ".ids.npy");
  if (!fs::exists(ids, ec)) return false;
  std::optional<CachedDescriptor> parsed;
  try {
    FeatureCacheFiles files;
    files.matrix = base::ReadTextFile(WithSuffix(stem, ".npy").string(), "feature cache");
    files.ids = base::ReadTextFile(ids.string(), "feature cache");
    files.failed = base::ReadTextFile(WithSuffix(stem, ".failed.csv").string(), "feature cache");
    parsed = ParseFeatureCache(files, ValidIds(d), dims);
  } catch (const std::exception& e) {
    WarnUnusableCache(stem, e.what());
    return false;
  }
  if (!parsed) return false;
  *c = std::move(*parsed);
  return true;
}

// Computes the descriptors `missing` of dataset row `row` into row k of
// their matrices; a failure is recorded per descriptor, never thrown.
void ComputeMissing(const Dataset& d, std::size_t row, const std::vector<features::DescriptorSpec>& specs,
                    const std::vector<std::size_t>& missing, const FeatureTableOptions& options,
                    std::vector<CachedDescriptor>* values, std::size_t k, std::vector<std::string>* failures) {
  const std::int64_t index = d.rows[row].index;
  std::vector<features::DescriptorSpec> todo;
  for (std::size_t m : missing) todo.push_back(specs[m]);
  try {
    const auto results = DescribeSample(d.source->Cloud(index), d.source->Trajectory(index), todo, options.descriptors);
    for (std::size_t m = 0; m < missing.size(); ++m) {
      if (!results[m].failure.empty()) {
        (*failures)[m] = results[m].failure;
        continue;
      }
      (*values)[missing[m]].X.row(static_cast<Eigen::Index>(k)) =
          Eigen::Map<const Eigen::RowVectorXf>(results[m].values.data(), static_cast<Eigen::Index>(results[m].values.size()));
    }
  } catch (const std::exception& e) {
    // The files themselves cannot be read (DescribeSample never throws).
    for (auto& f : *failures) f = e.what();
  }
}

// The matrices `generate --features` stored with the dataset, when they were
// computed with these options; another options key is a note and the values
// are computed afresh. Stored files that disagree with the dataset are an
// error naming the file (ReadStoredFeatures), never a silent recompute.
bool ReadDatasetFeatures(const Dataset& d, const features::DescriptorSpec& spec, const FeatureTableOptions& options,
                         CachedDescriptor* c) {
  if (!d.meta || std::find(d.meta->features.begin(), d.meta->features.end(), spec.name) == d.meta->features.end()) {
    return false;
  }
  const std::string key = DescriptorOptionsKey(options.descriptors);
  if (d.meta->features_options != key) {
    std::cerr << "agpush: note: " << FeatureDir(d.layout, spec.name).string() << " holds " << spec.name
              << " for other descriptor options (" << d.meta->features_options << ", these are " << key
              << "); computing them afresh\n";
    return false;
  }
  StoredFeatures stored = ReadStoredFeatures(d.layout, d.meta->count, FeatureStoresOf({spec}).front(), ValidIds(d));
  c->X = std::move(stored.X);
  c->failed = std::move(stored.failed);
  return true;
}

}  // namespace

void FeatureTableOptions::Validate() const {
  descriptors.Validate();
  if (jobs < 0) throw base::OptionError({"FeatureTableOptions", "jobs"}, "must be >= 0, got " + std::to_string(jobs));
}

std::string DatasetFingerprint(const Dataset& d) {
  // The bytes the features are computed from, not the files' times: a
  // copied or converted dataset is the same dataset.
  base::ContentHasher hash;
  hash.Add(base::ReadTextFile(d.layout.SamplesCsv().string(), "samples"));
  for (std::size_t k : d.valid) {
    for (SampleFile f : {SampleFile::kCloud, SampleFile::kTrajectory}) hash.Add(d.source->Read(d.rows[k].index, f));
  }
  return hash.Hex();
}

std::size_t EstimateTableBytes(const Dataset& d, const std::vector<features::DescriptorSpec>& specs) {
  std::size_t dims = 0;
  for (const auto& s : specs) dims += static_cast<std::size_t>(s.dims);
  return dims * d.valid.size() * sizeof(float);
}

void CheckTableFitsInMemory(const Dataset& d, const std::vector<features::DescriptorSpec>& specs) {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t kb = 0, available = 0;
  std::string unit;
  while (meminfo >> key >> kb >> unit) {
    if (key == "MemAvailable:") available = kb * 1024;
  }
  const std::size_t need = EstimateTableBytes(d, specs);
  // Training copies the matrix (OpenCV wants its own layout): leave room for two.
  if (available > 0 && 2 * need > available) {
    std::ostringstream msg;
    msg << "the feature table needs about " << (2 * need) / (1 << 20) << " MiB (" << d.valid.size() << " samples × ";
    for (std::size_t i = 0; i < specs.size(); ++i) msg << (i ? " + " : "") << specs[i].name << " " << specs[i].dims;
    msg << " dims, twice for training), more than the " << available / (1 << 20) << " MiB available";
    throw std::runtime_error(msg.str());
  }
}

namespace {

/// Each descriptor's values as the table is built, in specs order.
struct TableValues {
  std::vector<CachedDescriptor> values;
  std::vector<fs::path> cache_paths;  ///< empty where no cache was asked or the dataset stores the descriptor
  std::vector<std::size_t> missing;   ///< the descriptors neither stored nor cached, to compute
};

// Takes each descriptor from the dataset's stored features, else from the
// cache; any other is zeroed and listed as missing.
TableValues LoadKnownValues(const Dataset& d, const std::vector<features::DescriptorSpec>& specs,
                            const FeatureTableOptions& options) {
  // Hashing every cloud costs a read of the dataset: only when the cache is asked.
  std::string fingerprint;
  const std::string options_hash = base::ContentHash(features::OptionsFingerprint(options.descriptors)).substr(0, 8);
  const std::size_t n = d.valid.size();
  TableValues t;
  t.values.resize(specs.size());
  t.cache_paths.resize(specs.size());
  for (std::size_t s = 0; s < specs.size(); ++s) {
    if (ReadDatasetFeatures(d, specs[s], options, &t.values[s])) continue;
    if (!options.cache_dir.empty()) {
      if (fingerprint.empty()) fingerprint = DatasetFingerprint(d);
      t.cache_paths[s] = fs::path(options.cache_dir) / fingerprint /
                         (specs[s].name + "-v" + std::to_string(features::kDescriptorVersion) + "-" + options_hash);
      if (ReadCache(t.cache_paths[s], d, specs[s].dims, &t.values[s])) continue;
    }
    t.values[s] = CachedDescriptor{Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(n), specs[s].dims), {}};
    t.missing.push_back(s);
  }
  return t;
}

// Computes the missing descriptors of every valid sample in parallel, then
// records the failures and caches the results.
void ComputeMissingValues(const Dataset& d, const std::vector<features::DescriptorSpec>& specs,
                          const FeatureTableOptions& options, const ProgressFn& progress, TableValues& t) {
  const std::size_t n = d.valid.size();
  std::vector<std::vector<std::string>> failures(n, std::vector<std::string>(t.missing.size()));
  std::mutex progress_mutex;
  std::size_t done = 0;
  base::ParallelFor(static_cast<std::int64_t>(n), options.jobs, [&](std::int64_t task) {
    const auto k = static_cast<std::size_t>(task);
    ComputeMissing(d, d.valid[k], specs, t.missing, options, &t.values, k, &failures[k]);
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, n);
  });
  // Recorded after the parallel loop: the failed maps are not thread-safe.
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t m = 0; m < t.missing.size(); ++m) {
      if (!failures[k][m].empty()) t.values[t.missing[m]].failed[d.rows[d.valid[k]].index] = failures[k][m];
    }
  }
  for (std::size_t s : t.missing) {
    if (!options.cache_dir.empty()) WriteCache(t.cache_paths[s], d, t.values[s]);
  }
}

// The table keeps the samples every descriptor could describe; a sample
// that failed for any descriptor is skipped, with the reason.
FeatureTable AssembleTable(const Dataset& d, const std::vector<features::DescriptorSpec>& specs, const TableValues& t) {
  const std::size_t n = d.valid.size();
  FeatureTable table;
  table.classes = d.classes;
  std::map<std::int64_t, std::string> skipped;
  for (const auto& v : t.values) skipped.insert(v.failed.begin(), v.failed.end());
  std::vector<Eigen::Index> keep;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& row = d.rows[d.valid[k]];
    if (skipped.count(row.index)) continue;
    keep.push_back(static_cast<Eigen::Index>(k));
    table.samples.push_back(d.valid[k]);
    table.labels.push_back(d.ClassIndex(row.label));
  }
  for (const auto& [index, reason] : skipped) table.skipped.push_back({index, reason});
  for (std::size_t s = 0; s < specs.size(); ++s) {
    DescriptorMatrix m;
    m.spec = specs[s];
    m.feature_names = features::FeatureNames(specs[s]);
    m.from_cache = std::find(t.missing.begin(), t.missing.end(), s) == t.missing.end();
    m.X.resize(static_cast<Eigen::Index>(keep.size()), specs[s].dims);
    for (std::size_t r = 0; r < keep.size(); ++r) m.X.row(static_cast<Eigen::Index>(r)) = t.values[s].X.row(keep[r]);
    table.descriptors.push_back(std::move(m));
  }
  return table;
}

}  // namespace

FeatureTable BuildFeatureTable(const Dataset& d, const std::vector<features::DescriptorSpec>& specs,
                               const FeatureTableOptions& options, const ProgressFn& progress) {
  options.Validate();
  CheckTableFitsInMemory(d, specs);
  TableValues t = LoadKnownValues(d, specs, options);
  if (!t.missing.empty()) ComputeMissingValues(d, specs, options, progress, t);
  return AssembleTable(d, specs, t);
}

}  // namespace agpush::pipeline
