#include "agpush/pipeline/dataset/convert.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/consistency.h"
#include "agpush/pipeline/dataset/derived_folder.h"
#include "agpush/pipeline/dataset/feature_packs.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/sample_source.h"
#include "agpush/pipeline/dataset/samples_writer.h"

#include <filesystem>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

// Only a whole dataset (unsharded, nothing pending) changes layout, and only
// to another layout.
void CheckConvertible(const std::string& dir, const DatasetLayout& in, const DatasetMeta& meta, StorageLayout to,
                      std::int64_t pack_size) {
  std::error_code ec;
  if (to != StorageLayout::kTar && pack_size != kSamplesPerPack) {
    throw std::invalid_argument("convert: the pack size (--pack-size) applies to the tar layout only");
  }
  if (pack_size < 1 || pack_size > kMaxSamplesPerPack) {
    throw std::invalid_argument("convert: pack size " + std::to_string(pack_size) + " is out of range [1, " +
                                std::to_string(kMaxSamplesPerPack) + "]");
  }
  if (meta.layout == to) throw std::invalid_argument("convert: " + dir + " already has the " + ToString(to) + " layout");
  if (meta.shard_count != 1) {
    throw std::invalid_argument("convert: " + dir + " is shard " + std::to_string(meta.shard_index) + "/" +
                                std::to_string(meta.shard_count) + "; merge the shards first");
  }
  if (fs::exists(in.PendingDir(), ec)) {
    throw std::invalid_argument("convert: " + dir + " is incomplete (rows pending in .pending/); rerun its generate command");
  }
}

// Writes each row's files into out, as pack members or as files.
void CopySampleFiles(const std::vector<SampleRow>& rows, const SampleSource& source, const DatasetLayout& out,
                     StorageLayout to, std::int64_t count, ConvertSummary& summary) {
  std::error_code ec;
  IndexSequence all;
  all.count = count;
  PackAppender packs(out, all);
  for (const SampleRow& row : rows) {
    std::vector<PackMember> members;
    for (SampleFile f : kSampleFiles) {
      if (!source.Has(row.index, f)) continue;
      std::string bytes = source.Read(row.index, f);
      ++summary.files;
      if (to == StorageLayout::kTar) {
        members.push_back({MemberName(row.index, f), std::move(bytes)});
      } else {
        fs::create_directories(out.File(row.index, f).parent_path(), ec);
        base::WriteFileAtomically(out.File(row.index, f).string(), bytes);
      }
    }
    // A complete unsharded dataset holds every id, so its id is its position.
    if (to == StorageLayout::kTar) packs.Append(row.index, members);
    ++summary.samples;
  }
}

}  // namespace

ConvertSummary ConvertDataset(const std::string& dir, StorageLayout to, const std::string& out_dir,
                              std::int64_t pack_size) {
  DatasetLayout in{dir};
  std::error_code ec;
  if (!fs::is_regular_file(in.DatasetYaml(), ec)) throw std::invalid_argument("convert: " + dir + ": not a dataset (no dataset.yaml)");
  DatasetMeta meta = ReadDatasetMeta(in.DatasetYaml().string());
  in = meta.LayoutAt(dir);
  CheckConvertible(dir, in, meta, to, pack_size);
  const std::vector<SampleRow> rows = ReadSamplesCsv(in.SamplesCsv().string());
  RequireConsistentDataset(in, rows);
  const SampleSource source(in, meta.layout);
  PrepareDerivedFolder("convert", out_dir, {dir});
  const DatasetLayout out{out_dir, pack_size};
  ConvertSummary summary;
  CopySampleFiles(rows, source, out, to, meta.count, summary);
  // Stored features regrouped into the new layout's packs.
  if (!meta.features.empty()) MergeStoredFeatures(out, meta.count, {in}, ReadFeatureStores(in, meta.features));
  for (const char* name : {"samples.csv", "cameras.csv"}) {
    // Copied, not linked: generate appends to a samples.csv in place.
    if (fs::is_regular_file(in.root / name, ec)) {
      base::WriteFileAtomically((out.root / name).string(), base::ReadTextFile((in.root / name).string(), name));
    }
  }
  meta.layout = to;
  meta.shard_by_packs = to == StorageLayout::kTar;
  meta.pack_size = to == StorageLayout::kTar ? pack_size : kSamplesPerPack;
  WriteDatasetMeta(out.DatasetYaml().string(), meta);
  FinishDerivedFolder("convert", out_dir);
  return summary;
}

}  // namespace agpush::pipeline
