#include "agpush/pipeline/dataset/consistency.h"

#include "agpush/base/files.h"
#include "agpush/base/hash.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/version.h"

#include <filesystem>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

std::int64_t ShardRowCount(std::int64_t count, int shard_index, int shard_count) {
  return count > shard_index ? (count - shard_index + shard_count - 1) / shard_count : 0;
}

namespace {

void CheckRowCount(const DatasetLayout& layout, const DatasetMeta& m, const std::vector<SampleRow>& rows,
                   ConsistencyReport* r) {
  const std::int64_t expected = ShardRowCount(m.count, m.shard_index, m.shard_count);
  const auto n = static_cast<std::int64_t>(rows.size());
  const std::string shard = m.shard_count > 1 ? " of shard " + std::to_string(m.shard_index) + "/" +
                                                    std::to_string(m.shard_count)
                                              : "";
  const std::string rule = std::to_string(expected) + " rows" + shard + " (dataset.yaml: count " +
                           std::to_string(m.count) + ")";
  if (r->complete && n != expected) {
    r->problems.push_back(layout.SamplesCsv().string() + ": " + std::to_string(n) + " rows, but a complete dataset holds " +
                          rule);
  } else if (!r->complete && n > expected) {
    r->problems.push_back(layout.SamplesCsv().string() + ": " + std::to_string(n) + " rows, more than the " + rule);
  }
  if (!r->complete) {
    r->notes.push_back(layout.root.string() + ": incomplete: " + std::to_string(n) + " of " + rule +
                       " (rows pending in .pending/); rerun its generate command");
  }
}

void CheckScenarioHash(const DatasetLayout& layout, const DatasetMeta& m, ConsistencyReport* r) {
  const std::string file = layout.DatasetYaml().string();
  if (m.source != "generated") {
    r->notes.push_back(file + ": scenario_hash is of the " + m.source + " dataset's manifest, not checked here");
    return;
  }
  if (m.agpush_version != AgpushVersion()) {
    r->notes.push_back(file + ": scenario_hash cannot be checked: written by agpush " + m.agpush_version +
                       ", this is " + AgpushVersion());
    return;
  }
  // dataset.yaml holds the resolved scenario as emitted; reading it back
  // re-emits the same text, whose hash is scenario_hash.
  const std::string hash = base::ContentHash(m.scenario_yaml);
  if (hash != m.scenario_hash) {
    r->problems.push_back(file + ": scenario_hash is " + m.scenario_hash + ", the embedded scenario hashes to " + hash +
                          " (edited after generation?)");
  }
}

void CheckCameras(const DatasetLayout& layout, const std::vector<SampleRow>& rows, ConsistencyReport* r) {
  const fs::path file = layout.root / "cameras.csv";
  std::error_code ec;
  if (!fs::exists(file, ec)) return;
  try {
    const auto cameras = ParseCamerasCsv(base::ReadTextFile(file.string(), "cameras"), file.string());
    std::set<std::int64_t> ids;
    for (const auto& row : rows) ids.insert(row.index);
    for (const auto& [id, pinhole] : cameras) {
      if (!ids.count(id)) {
        r->problems.push_back(file.string() + ": sample " + std::to_string(id) + " is not a row of samples.csv");
        break;
      }
    }
  } catch (const std::exception& e) {
    r->problems.push_back(e.what());
  }
}

}  // namespace

ConsistencyReport CheckDatasetConsistency(const DatasetLayout& layout, const DatasetMeta& meta,
                                          const std::vector<SampleRow>& rows) {
  ConsistencyReport r;
  std::error_code ec;
  r.complete = !fs::exists(layout.PendingDir(), ec);
  CheckRowCount(layout, meta, rows, &r);
  for (const auto& row : rows) {
    if (row.index >= meta.count || row.index % meta.shard_count != meta.shard_index) {
      r.problems.push_back("sample " + SampleId(row.index) + " does not belong to this dataset (count " +
                           std::to_string(meta.count) + ", shard " + std::to_string(meta.shard_index) + "/" +
                           std::to_string(meta.shard_count) + ")");
      break;
    }
  }
  CheckScenarioHash(layout, meta, &r);
  CheckCameras(layout, rows, &r);
  return r;
}

void RequireConsistentDataset(const DatasetLayout& layout, const std::vector<SampleRow>& rows) {
  std::error_code ec;
  if (!fs::exists(layout.DatasetYaml(), ec)) return;
  const ConsistencyReport r = CheckDatasetConsistency(layout, ReadDatasetMeta(layout.DatasetYaml().string()), rows);
  if (!r.problems.empty()) throw std::runtime_error(r.problems.front());
}

}  // namespace agpush::pipeline
