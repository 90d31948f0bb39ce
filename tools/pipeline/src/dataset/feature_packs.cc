#include "agpush/pipeline/dataset/feature_packs.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/npy.h"
#include "agpush/base/numbers.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

std::string PackName(std::int64_t pack) {
  const std::string path = DatasetLayout{}.Pack(pack).filename().string();  // "00012.tar"
  return path.substr(0, path.size() - 4);
}

fs::path NamesFile(const DatasetLayout& layout, const std::string& d) { return FeatureDir(layout, d) / "names.txt"; }
fs::path FailedFile(const DatasetLayout& layout, const std::string& d) { return FeatureDir(layout, d) / "failed.csv"; }

std::string FormatNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += n + "\n";
  return out;
}

std::map<std::int64_t, std::string> ParseFailed(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return {};
  return ParseFailedCsv(base::ReadTextFile(file.string(), "failed samples"), file.string());
}

// The first sequence position at or after `from` whose id lies in a later
// pack than `pack` (ids increase along a sequence).
std::int64_t NextPackPosition(const DatasetLayout& layout, const IndexSequence& s, std::int64_t from, std::int64_t pack) {
  std::int64_t lo = from, hi = s.count;
  while (lo < hi) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (layout.PackOf(s.at(mid)) <= pack) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

std::runtime_error Mismatch(const fs::path& file, const std::string& what) {
  return std::runtime_error(file.string() + ": " + what);
}

// One pack's rows of one descriptor, read and checked against each other.
struct PackRows {
  std::vector<std::int64_t> ids;
  std::vector<float> values;
};

PackRows ReadPackRows(const DatasetLayout& layout, const FeatureStore& store, std::int64_t pack) {
  const fs::path matrix_file = FeatureMatrixFile(layout, store.name, pack), ids_file = FeatureIdsFile(layout, store.name, pack);
  std::error_code ec;
  for (const fs::path& f : {matrix_file, ids_file}) {
    if (!fs::is_regular_file(f, ec)) throw Mismatch(f, "missing (the stored features of pack " + PackName(pack) + ")");
  }
  const base::NpyArray m = base::DecodeNpy(base::ReadTextFile(matrix_file.string(), "features"), matrix_file.string());
  const base::NpyArray i = base::DecodeNpy(base::ReadTextFile(ids_file.string(), "feature ids"), ids_file.string());
  PackRows rows;
  rows.values = base::NpyFloat32Values(m, matrix_file.string());
  rows.ids = base::NpyInt64Values(i, ids_file.string());
  if (m.shape.size() != 2 || m.cols() != store.dims()) {
    throw Mismatch(matrix_file, "has " + std::to_string(m.cols()) + " columns, " + store.name + " has " +
                                    std::to_string(store.dims()));
  }
  if (i.shape.size() != 1 || static_cast<std::int64_t>(rows.ids.size()) != m.rows()) {
    throw Mismatch(ids_file, std::to_string(rows.ids.size()) + " ids for the " + std::to_string(m.rows()) + " rows of " +
                                 matrix_file.filename().string());
  }
  for (std::size_t k = 0; k < rows.ids.size(); ++k) {
    if (rows.ids[k] < 0 || layout.PackOf(rows.ids[k]) != pack || (k > 0 && rows.ids[k] <= rows.ids[k - 1])) {
      throw Mismatch(ids_file, "id " + std::to_string(rows.ids[k]) + " at row " + std::to_string(k) +
                                   " is not an increasing id of pack " + PackName(pack));
    }
  }
  return rows;
}

void WriteRows(const DatasetLayout& layout, const FeatureStore& store, std::int64_t pack, const PackRows& rows) {
  const auto n = static_cast<std::int64_t>(rows.ids.size());
  base::WriteFileAtomically(FeatureMatrixFile(layout, store.name, pack).string(),
                            base::EncodeNpyFloat32(rows.values.data(), n, store.dims()));
  base::WriteFileAtomically(FeatureIdsFile(layout, store.name, pack).string(), base::EncodeNpyInt64(rows.ids.data(), n));
}

void CreateStore(const DatasetLayout& layout, const FeatureStore& store) {
  std::error_code ec;
  fs::create_directories(FeatureDir(layout, store.name), ec);
  if (ec) throw std::runtime_error(FeatureDir(layout, store.name).string() + ": cannot create: " + ec.message());
  const fs::path names = NamesFile(layout, store.name);
  if (!fs::exists(names, ec) || base::ReadTextFile(names.string(), "feature names") != FormatNames(store.feature_names)) {
    base::WriteFileAtomically(names.string(), FormatNames(store.feature_names));
  }
}

}  // namespace

std::string FormatFailedCsv(const std::map<std::int64_t, std::string>& failed) {
  std::string out = "id,reason\n";
  for (const auto& [id, reason] : failed) {
    std::string one_line = reason;
    std::replace(one_line.begin(), one_line.end(), '\n', ' ');
    out += SampleId(id) + "," + base::QuoteCsvField(one_line, true) + "\n";
  }
  return out;
}

std::map<std::int64_t, std::string> ParseFailedCsv(const std::string& text, const std::string& source) {
  std::map<std::int64_t, std::string> failed;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "id,reason") throw std::invalid_argument(source + ":1: not an id,reason header");
  for (int n = 2; std::getline(in, line); ++n) {
    const auto f = base::SplitCsvLine(line);
    const std::string where = source + ":" + std::to_string(n);
    if (f.size() != 2) throw std::invalid_argument(where + ": expected id,reason");
    failed[base::ParseIntegerIn<std::int64_t>(f[0], where + ": id", 0, 99999999)] = f[1];
  }
  return failed;
}

fs::path FeatureDir(const DatasetLayout& layout, const std::string& descriptor) {
  return layout.root / "features" / descriptor;
}

fs::path FeatureMatrixFile(const DatasetLayout& layout, const std::string& descriptor, std::int64_t pack) {
  return FeatureDir(layout, descriptor) / (PackName(pack) + ".npy");
}

fs::path FeatureIdsFile(const DatasetLayout& layout, const std::string& descriptor, std::int64_t pack) {
  return FeatureDir(layout, descriptor) / (PackName(pack) + ".ids.npy");
}

FeatureAppender::FeatureAppender(const DatasetLayout& layout, const IndexSequence& sequence, std::vector<FeatureStore> stores)
    : layout_(layout), sequence_(sequence), stores_(std::move(stores)), pending_(stores_.size()) {
  for (const FeatureStore& s : stores_) CreateStore(layout_, s);
  std::error_code ec;
  first_incomplete_ = 0;
  while (first_incomplete_ < sequence_.count) {
    const std::int64_t pack = layout_.PackOf(sequence_.at(first_incomplete_));
    const bool complete = std::all_of(stores_.begin(), stores_.end(), [&](const FeatureStore& s) {
      return fs::exists(FeatureIdsFile(layout_, s.name, pack), ec);
    });
    if (!complete) break;
    first_incomplete_ = NextPackPosition(layout_, sequence_, first_incomplete_, pack);
  }
  const std::int64_t first_id = first_incomplete_ < sequence_.count ? sequence_.at(first_incomplete_) : INT64_MAX;
  for (std::size_t s = 0; s < stores_.size(); ++s) {
    for (const auto& [id, reason] : ParseFailed(FailedFile(layout_, stores_[s].name))) {
      if (id < first_id) pending_[s].failed[id] = reason;
    }
  }
}

void FeatureAppender::Append(std::int64_t position, const std::vector<DescriptorResult>& results) {
  // A pack stored before a crash whose last row did not reach samples.csv:
  // that sample is generated again, its features are already stored.
  if (position < first_incomplete_) return;
  const std::int64_t index = sequence_.at(position);
  if (!results.empty() && results.size() != stores_.size()) {
    throw std::logic_error("FeatureAppender::Append: " + std::to_string(results.size()) + " results for " +
                           std::to_string(stores_.size()) + " descriptors");
  }
  for (std::size_t s = 0; s < results.size(); ++s) {
    if (!results[s].failure.empty()) {
      pending_[s].failed[index] = results[s].failure;
      continue;
    }
    if (static_cast<int>(results[s].values.size()) != stores_[s].dims()) {
      throw std::logic_error("FeatureAppender::Append: " + stores_[s].name + " gave " +
                             std::to_string(results[s].values.size()) + " values");
    }
    pending_[s].ids.push_back(index);
    pending_[s].values.insert(pending_[s].values.end(), results[s].values.begin(), results[s].values.end());
  }
  const std::int64_t pack = layout_.PackOf(index);
  if (position + 1 == sequence_.count || layout_.PackOf(sequence_.at(position + 1)) != pack) WritePack(pack);
}

void FeatureAppender::WritePack(std::int64_t pack) {
  for (std::size_t s = 0; s < stores_.size(); ++s) {
    base::WriteFileAtomically(FailedFile(layout_, stores_[s].name).string(), FormatFailedCsv(pending_[s].failed));
    WriteRows(layout_, stores_[s], pack, PackRows{pending_[s].ids, pending_[s].values});
    pending_[s].ids.clear();
    pending_[s].values.clear();
  }
}

StoredFeatures ReadStoredFeatures(const DatasetLayout& layout, std::int64_t count, const FeatureStore& store,
                                  const std::vector<std::int64_t>& valid_ids) {
  const fs::path names = NamesFile(layout, store.name);
  std::error_code ec;
  if (!fs::is_regular_file(names, ec)) throw Mismatch(names, "missing");
  if (base::ReadTextFile(names.string(), "feature names") != FormatNames(store.feature_names)) {
    throw Mismatch(names, "does not list the " + std::to_string(store.dims()) + " features of " + store.name);
  }
  StoredFeatures out;
  out.X = Eigen::MatrixXf::Zero(static_cast<Eigen::Index>(valid_ids.size()), store.dims());
  out.failed = ParseFailed(FailedFile(layout, store.name));
  std::map<std::int64_t, std::size_t> row_of;
  for (std::size_t k = 0; k < valid_ids.size(); ++k) row_of[valid_ids[k]] = k;
  std::set<std::int64_t> packs;
  for (std::int64_t id : valid_ids) packs.insert(layout.PackOf(id));
  std::vector<bool> seen(valid_ids.size(), false);
  for (const auto& [id, reason] : out.failed) {
    const auto it = row_of.find(id);
    if (it == row_of.end() || id >= count) {
      throw Mismatch(FailedFile(layout, store.name), "sample " + SampleId(id) + " is not a valid sample of samples.csv");
    }
    seen[it->second] = true;
  }
  for (std::int64_t pack : packs) {
    const PackRows rows = ReadPackRows(layout, store, pack);
    for (std::size_t r = 0; r < rows.ids.size(); ++r) {
      const auto it = row_of.find(rows.ids[r]);
      if (it == row_of.end() || seen[it->second]) {
        throw Mismatch(FeatureIdsFile(layout, store.name, pack),
                       "sample " + SampleId(rows.ids[r]) +
                           (it == row_of.end() ? " is not a valid sample of samples.csv" : " is also in failed.csv"));
      }
      seen[it->second] = true;
      out.X.row(static_cast<Eigen::Index>(it->second)) =
          Eigen::Map<const Eigen::RowVectorXf>(rows.values.data() + r * static_cast<std::size_t>(store.dims()), store.dims());
    }
  }
  for (std::size_t k = 0; k < valid_ids.size(); ++k) {
    if (!seen[k]) {
      throw Mismatch(FeatureIdsFile(layout, store.name, layout.PackOf(valid_ids[k])),
                     "has no row for valid sample " + SampleId(valid_ids[k]) + ", and failed.csv no reason");
    }
  }
  return out;
}

void MergeStoredFeatures(const DatasetLayout& out, std::int64_t count, const std::vector<DatasetLayout>& shards,
                         const std::vector<FeatureStore>& stores) {
  const std::int64_t packs = (count + out.pack_size - 1) / out.pack_size;
  std::error_code ec;
  for (const FeatureStore& store : stores) {
    CreateStore(out, store);
    std::map<std::int64_t, std::string> failed;
    for (const DatasetLayout& s : shards) {
      const auto f = ParseFailed(FailedFile(s, store.name));
      failed.insert(f.begin(), f.end());
    }
    base::WriteFileAtomically(FailedFile(out, store.name).string(), FormatFailedCsv(failed));
    // Every shard's rows (a shard's packs may be of another size: convert),
    // regrouped into OUT's packs in id order. One descriptor's matrix at a
    // time in memory: 100 000 samples of agvfh are 123 MB.
    std::vector<std::pair<std::int64_t, const float*>> rows;
    std::vector<PackRows> parts;
    for (const DatasetLayout& s : shards) {
      for (std::int64_t pack = 0; pack < (count + s.pack_size - 1) / s.pack_size; ++pack) {
        if (fs::exists(FeatureIdsFile(s, store.name, pack), ec)) parts.push_back(ReadPackRows(s, store, pack));
      }
    }
    for (const PackRows& p : parts) {
      for (std::size_t r = 0; r < p.ids.size(); ++r) {
        rows.push_back({p.ids[r], p.values.data() + r * static_cast<std::size_t>(store.dims())});
      }
    }
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::size_t next = 0;
    for (std::int64_t pack = 0; pack < packs; ++pack) {
      PackRows merged;
      for (; next < rows.size() && out.PackOf(rows[next].first) == pack; ++next) {
        merged.ids.push_back(rows[next].first);
        merged.values.insert(merged.values.end(), rows[next].second, rows[next].second + store.dims());
      }
      WriteRows(out, store, pack, merged);
    }
  }
}

std::vector<FeatureStore> ReadFeatureStores(const DatasetLayout& layout, const std::vector<std::string>& descriptors) {
  std::vector<FeatureStore> stores;
  for (const std::string& d : descriptors) {
    const fs::path names = NamesFile(layout, d);
    std::error_code ec;
    if (!fs::is_regular_file(names, ec)) throw Mismatch(names, "missing");
    FeatureStore s{d, {}};
    std::istringstream in(base::ReadTextFile(names.string(), "feature names"));
    for (std::string line; std::getline(in, line);) s.feature_names.push_back(line);
    stores.push_back(std::move(s));
  }
  return stores;
}

}  // namespace agpush::pipeline
