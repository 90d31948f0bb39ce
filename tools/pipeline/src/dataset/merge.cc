#include "agpush/pipeline/dataset/merge.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/consistency.h"
#include "agpush/pipeline/dataset/derived_folder.h"
#include "agpush/pipeline/dataset/feature_packs.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/samples_csv.h"

#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

struct Shard {
  DatasetLayout layout;
  DatasetMeta meta;
  std::string header;               ///< with or without the dimension columns (procedural objects)
  std::vector<std::string> lines;  ///< raw samples.csv rows: merged verbatim
  std::vector<std::int64_t> ids;
};

Shard ReadShard(const std::string& dir) {
  Shard s;
  s.layout.root = dir;
  std::error_code ec;
  if (!fs::is_regular_file(s.layout.DatasetYaml(), ec)) throw std::invalid_argument("merge: " + dir + ": not a dataset (no dataset.yaml)");
  s.meta = ReadDatasetMeta(s.layout.DatasetYaml().string());
  s.layout = s.meta.LayoutAt(dir);
  if (fs::is_directory(s.layout.PendingDir(), ec) && !fs::is_empty(s.layout.PendingDir(), ec)) {
    throw std::invalid_argument("merge: " + dir + ": the shard is incomplete (rows pending in .pending/); rerun its generate command");
  }
  std::istringstream in(base::ReadTextFile(s.layout.SamplesCsv().string(), "samples"));
  std::string line;
  if (!std::getline(in, line) || (line != SamplesCsvHeader() && line != SamplesCsvHeader(true))) {
    throw std::invalid_argument("merge: " + dir + "/samples.csv: bad header");
  }
  s.header = line;
  int n = 1;
  const IndexSequence ids = ShardIds(s.meta);
  std::vector<SampleRow> rows;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const SampleRow row = ParseSampleRow(line, s.layout.SamplesCsv().string() + ":" + std::to_string(n));
    if (ids.PositionOf(row.index) < 0) {
      throw std::invalid_argument("merge: " + dir + ": sample " + SampleId(row.index) + " does not belong to shard " +
                                  std::to_string(s.meta.shard_index) + "/" + std::to_string(s.meta.shard_count) +
                                  " by " + s.meta.ShardRule());
    }
    s.lines.push_back(line);
    s.ids.push_back(row.index);
    rows.push_back(row);
  }
  // Packs are linked whole: each must hold its rows' members and be finished.
  if (s.meta.layout == StorageLayout::kTar) {
    for (const PackCheck& c : CheckPacks(s.layout, ids, rows, s.meta.depth)) {
      if (!c.problem.empty()) throw std::invalid_argument("merge: " + c.problem);
      if (!c.all_committed || !c.finished) {
        throw std::invalid_argument("merge: " + s.layout.Pack(c.pack).string() +
                                    ": the pack is unfinished; rerun its shard's generate command");
      }
    }
  }
  return s;
}

// Every shard is of the first one's dataset, and each shard index is given
// exactly once.
void CheckShardSet(const std::vector<Shard>& shards) {
  const DatasetMeta& first = shards.front().meta;
  std::map<int, std::string> by_index;
  for (const auto& s : shards) {
    DatasetMeta a = s.meta, b = first;
    a.shard_index = b.shard_index = 0;  // compared below
    const std::string diff = a.DifferenceFrom(b);
    if (!diff.empty()) {
      throw std::invalid_argument("merge: " + s.layout.root.string() + " and " + shards.front().layout.root.string() +
                                  " are shards of different datasets (" + diff + ")");
    }
    if (!by_index.emplace(s.meta.shard_index, s.layout.root.string()).second) {
      throw std::invalid_argument("merge: shard " + std::to_string(s.meta.shard_index) + "/" +
                                  std::to_string(s.meta.shard_count) + " is given twice (" + by_index[s.meta.shard_index] +
                                  " and " + s.layout.root.string() + ")");
    }
  }
  for (int i = 0; i < first.shard_count; ++i) {
    if (!by_index.count(i)) {
      throw std::invalid_argument("merge: shard " + std::to_string(i) + "/" + std::to_string(first.shard_count) + " is missing");
    }
  }
}

/// For each sample id of the dataset, its samples.csv row and the shard holding it.
struct SampleOwners {
  std::vector<const std::string*> line_of;
  std::vector<const Shard*> shard_of;
};

// Each id in [0, count) must come from exactly one shard.
SampleOwners AssignSamples(const std::vector<Shard>& shards, std::int64_t count) {
  SampleOwners owners;
  owners.line_of.assign(static_cast<std::size_t>(count), nullptr);
  owners.shard_of.assign(static_cast<std::size_t>(count), nullptr);
  for (const auto& s : shards) {
    for (std::size_t k = 0; k < s.ids.size(); ++k) {
      const std::int64_t id = s.ids[k];
      if (id < 0 || id >= count) {
        throw std::invalid_argument("merge: " + s.layout.root.string() + ": sample " + SampleId(id) + " is outside the " +
                                    std::to_string(count) + " samples of the dataset");
      }
      if (owners.line_of[static_cast<std::size_t>(id)]) {
        throw std::invalid_argument("merge: sample " + SampleId(id) + " appears twice");
      }
      owners.line_of[static_cast<std::size_t>(id)] = &s.lines[k];
      owners.shard_of[static_cast<std::size_t>(id)] = &s;
    }
  }
  std::int64_t missing = 0, first_missing = -1;
  for (std::int64_t id = 0; id < count; ++id) {
    if (!owners.line_of[static_cast<std::size_t>(id)]) {
      if (first_missing < 0) first_missing = id;
      ++missing;
    }
  }
  if (missing > 0) {
    throw std::invalid_argument("merge: " + std::to_string(missing) + " sample(s) missing, the first " +
                                SampleId(first_missing) + "; is every shard complete?");
  }
  return owners;
}

// Links (or copies) sample id's files into out: its whole pack when id opens
// one (tar layout), else each per-sample file that exists. Returns the count.
int LinkSampleFiles(const DatasetMeta& first, const DatasetLayout& out, const Shard& s, std::int64_t id) {
  if (first.layout == StorageLayout::kTar) {
    if (id % first.pack_size != 0) return 0;
    LinkOrCopy(s.layout.Pack(s.layout.PackOf(id)), out.Pack(out.PackOf(id)));
    return 1;
  }
  std::error_code ec;
  int files = 0;
  for (const auto& [from, to] : {std::pair{s.layout.Cloud(id), out.Cloud(id)}, {s.layout.Trajectory(id), out.Trajectory(id)},
                                 {s.layout.Poses(id), out.Poses(id)}, {s.layout.Depth(id), out.Depth(id)}}) {
    if (!fs::exists(from, ec)) continue;
    LinkOrCopy(from, to);
    ++files;
  }
  return files;
}

}  // namespace

MergeSummary MergeDatasets(const std::string& out_dir, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw std::invalid_argument("merge: no shard directories given");
  std::vector<Shard> shards;
  for (const auto& d : shard_dirs) shards.push_back(ReadShard(d));
  CheckShardSet(shards);
  const DatasetMeta& first = shards.front().meta;
  const SampleOwners owners = AssignSamples(shards, first.count);

  PrepareDerivedFolder("merge", out_dir, shard_dirs);
  const DatasetLayout out = first.LayoutAt(out_dir);
  MergeSummary summary;
  summary.shards = static_cast<int>(shards.size());
  // Shards of one dataset (the same scenario hash) share the header.
  std::string csv = shards.front().header + "\n";
  for (std::int64_t id = 0; id < first.count; ++id) {
    csv += *owners.line_of[static_cast<std::size_t>(id)] + "\n";
    summary.files += LinkSampleFiles(first, out, *owners.shard_of[static_cast<std::size_t>(id)], id);
  }
  if (!first.features.empty()) {
    std::vector<DatasetLayout> layouts;
    for (const auto& s : shards) layouts.push_back(s.layout);
    MergeStoredFeatures(out, first.count, layouts, ReadFeatureStores(shards.front().layout, first.features));
  }
  base::WriteFileAtomically(out.SamplesCsv().string(), csv);
  DatasetMeta meta = first;
  meta.shard_index = 0;
  meta.shard_count = 1;  // the shard rule (by ids or packs) stays recorded
  meta.created = UtcTimestamp();
  WriteDatasetMeta(out.DatasetYaml().string(), meta);
  FinishDerivedFolder("merge", out_dir);
  summary.samples = first.count;
  return summary;
}

}  // namespace agpush::pipeline
