#include "agpush/pipeline/dataset/consistency.h"

#include "agpush/base/files.h"
#include "agpush/base/hash.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/version.h"

#include "agpush/pipeline/dataset/tar_pack.h"

#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

std::int64_t ShardRowCount(std::int64_t count, int shard_index, int shard_count, std::int64_t block) {
  const std::int64_t full = count / block, rest = count % block;
  const std::int64_t blocks = full > shard_index ? (full - 1 - shard_index) / shard_count + 1 : 0;
  return blocks * block + (rest > 0 && full % shard_count == shard_index ? rest : 0);
}

IndexSequence ShardIds(const DatasetMeta& m) {
  IndexSequence s;
  s.first = m.shard_index;
  s.stride = m.shard_count;
  s.block = m.ShardBlock();
  s.count = ShardRowCount(m.count, m.shard_index, m.shard_count, s.block);
  return s;
}

std::vector<SampleFile> RequiredFiles(const SampleRow& row, bool depth) {
  std::vector<SampleFile> files;
  if (row.points > 0) files.push_back(SampleFile::kCloud);
  if (depth && row.points > 0) files.push_back(SampleFile::kDepth);
  files.push_back(SampleFile::kTrajectory);
  files.push_back(SampleFile::kPoses);
  return files;
}

bool ParseMemberName(const std::string& name, std::int64_t* index, SampleFile* file) {
  if (name.size() < 10 || name[8] != '.') return false;
  for (int k = 0; k < 8; ++k) {
    if (name[static_cast<std::size_t>(k)] < '0' || name[static_cast<std::size_t>(k)] > '9') return false;
  }
  const std::int64_t id = std::stoll(name.substr(0, 8));
  for (SampleFile f : kSampleFiles) {
    if (MemberName(id, f) == name) {
      *index = id;
      *file = f;
      return true;
    }
  }
  return false;
}

namespace {

PackCheck CheckPack(const DatasetLayout& layout, std::int64_t pack, const std::vector<const SampleRow*>& rows,
                    std::int64_t last_committed, bool depth) {
  PackCheck c;
  c.pack = pack;
  const fs::path path = layout.Pack(pack);
  PackScan scan;
  try {
    scan = ScanPack(path);
  } catch (const std::runtime_error& e) {
    c.problem = e.what();
    return c;
  }
  std::set<std::pair<std::int64_t, int>> present;
  std::pair<std::int64_t, int> previous{-1, -1};
  bool extra = false;
  for (const PackEntry& e : scan.entries) {
    std::int64_t id = 0;
    SampleFile file{};
    if (!ParseMemberName(e.name, &id, &file) || layout.PackOf(id) != pack) {
      c.problem = path.string() + ": member '" + e.name + "' is not a file of a sample of pack " + std::to_string(pack);
      return c;
    }
    const std::pair<std::int64_t, int> key{id, static_cast<int>(file)};
    if (key <= previous) {
      c.problem = path.string() + ": member '" + e.name + "' is out of id order";
      return c;
    }
    previous = key;
    if (id > last_committed) {
      extra = true;
      break;
    }
    present.insert(key);
    c.keep_bytes = e.end;
  }
  for (const SampleRow* row : rows) {
    for (SampleFile f : RequiredFiles(*row, depth)) {
      if (!present.count({row->index, static_cast<int>(f)})) {
        c.problem = path.string() + ": lacks member " + MemberName(row->index, f) + " (sample " + SampleId(row->index) +
                    " is in samples.csv)";
        return c;
      }
    }
  }
  c.finished = scan.finished && !extra && c.keep_bytes == scan.complete_bytes;
  return c;
}

}  // namespace

std::vector<PackCheck> CheckPacks(const DatasetLayout& layout, const IndexSequence& sequence,
                                  const std::vector<SampleRow>& committed, bool depth) {
  std::map<std::int64_t, std::vector<const SampleRow*>> by_pack;
  for (const SampleRow& row : committed) by_pack[layout.PackOf(row.index)].push_back(&row);
  const std::int64_t last = committed.empty() ? -1 : committed.back().index;
  std::vector<PackCheck> checks;
  for (const auto& [pack, rows] : by_pack) {
    PackCheck c = CheckPack(layout, pack, rows, last, depth);
    const std::int64_t next = sequence.PositionOf(rows.back()->index) + 1;
    c.all_committed = next >= sequence.count || layout.PackOf(sequence.at(next)) != pack;
    checks.push_back(std::move(c));
  }
  return checks;
}

namespace {

void CheckRowCount(const DatasetLayout& layout, const DatasetMeta& m, const std::vector<SampleRow>& rows,
                   ConsistencyReport* r) {
  const std::int64_t expected = ShardIds(m).count;
  const auto n = static_cast<std::int64_t>(rows.size());
  const std::string shard = m.shard_count > 1 ? " of shard " + std::to_string(m.shard_index) + "/" +
                                                    std::to_string(m.shard_count) + " by " + m.ShardRule()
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

// The packs of the tar layout: each holds its rows' members; in a complete
// dataset each is finished and holds nothing else.
void CheckDatasetPacks(const DatasetLayout& layout, const DatasetMeta& meta, const std::vector<SampleRow>& rows,
                       ConsistencyReport* r) {
  for (const PackCheck& c : CheckPacks(layout, ShardIds(meta), rows, meta.depth)) {
    if (!c.problem.empty()) {
      r->problems.push_back(c.problem);
    } else if (r->complete && (!c.all_committed || !c.finished)) {
      const PackScan scan = ScanPack(layout.Pack(c.pack));
      r->problems.push_back(layout.Pack(c.pack).string() + ": " +
                            (scan.torn ? "truncated inside a member at byte " + std::to_string(scan.complete_bytes)
                             : c.keep_bytes < scan.complete_bytes
                                 ? std::string("holds members of samples that are not rows of samples.csv")
                                 : std::string("has no end-of-archive marker")));
    }
  }
}

}  // namespace

ConsistencyReport CheckDatasetConsistency(const DatasetLayout& layout, const DatasetMeta& meta,
                                          const std::vector<SampleRow>& rows) {
  ConsistencyReport r;
  std::error_code ec;
  r.complete = !fs::exists(layout.PendingDir(), ec);
  CheckRowCount(layout, meta, rows, &r);
  const IndexSequence ids = ShardIds(meta);
  for (const auto& row : rows) {
    if (ids.PositionOf(row.index) < 0) {
      r.problems.push_back("sample " + SampleId(row.index) + " does not belong to this dataset (count " +
                           std::to_string(meta.count) + ", shard " + std::to_string(meta.shard_index) + "/" +
                           std::to_string(meta.shard_count) + " by " + meta.ShardRule() + ")");
      break;
    }
  }
  CheckScenarioHash(layout, meta, &r);
  CheckCameras(layout, rows, &r);
  if (meta.layout == StorageLayout::kTar) CheckDatasetPacks(meta.LayoutAt(layout.root.string()), meta, rows, &r);
  return r;
}

void RequireConsistentDataset(const DatasetLayout& layout, const std::vector<SampleRow>& rows) {
  std::error_code ec;
  if (!fs::exists(layout.DatasetYaml(), ec)) return;
  const ConsistencyReport r = CheckDatasetConsistency(layout, ReadDatasetMeta(layout.DatasetYaml().string()), rows);
  if (!r.problems.empty()) throw std::runtime_error(r.problems.front());
}

}  // namespace agpush::pipeline
