#include "agpush/pipeline/dataset/sample_source.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/poses_csv.h"

#include <filesystem>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

SampleSource::SampleSource(const DatasetLayout& layout, StorageLayout storage) : layout_(layout), storage_(storage) {}

std::shared_ptr<const SampleSource> SampleSource::Open(const DatasetLayout& layout) {
  std::error_code ec;
  if (!fs::exists(layout.DatasetYaml(), ec)) return std::make_shared<const SampleSource>(layout, StorageLayout::kFiles);
  const DatasetMeta meta = ReadDatasetMeta(layout.DatasetYaml().string());
  return std::make_shared<const SampleSource>(meta.LayoutAt(layout.root.string()), meta.layout);
}

const SampleSource::PackIndex& SampleSource::IndexOf(std::int64_t pack) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& slot = packs_[pack];
  if (!slot) {
    slot = std::make_unique<PackIndex>();
    try {
      const PackScan scan = ScanPack(layout_.Pack(pack));
      for (const PackEntry& e : scan.entries) slot->members.emplace(e.name, e);
      slot->torn = scan.torn;
    } catch (const std::runtime_error& e) {
      slot->problem = e.what();
    }
  }
  return *slot;
}

std::string SampleSource::Where(std::int64_t index, SampleFile file) const {
  if (storage_ == StorageLayout::kFiles) return layout_.File(index, file).string();
  return layout_.Pack(layout_.PackOf(index)).string() + ":" + MemberName(index, file);
}

bool SampleSource::Has(std::int64_t index, SampleFile file) const {
  std::error_code ec;
  if (storage_ == StorageLayout::kFiles) return fs::is_regular_file(layout_.File(index, file), ec);
  return IndexOf(layout_.PackOf(index)).members.count(MemberName(index, file)) > 0;
}

std::string SampleSource::Read(std::int64_t index, SampleFile file) const {
  const std::string where = Where(index, file);
  if (storage_ == StorageLayout::kFiles) {
    std::error_code ec;
    if (!fs::is_regular_file(layout_.File(index, file), ec)) {
      throw std::runtime_error(where + ": missing (sample " + SampleId(index) + ")");
    }
    return base::ReadTextFile(where, "sample");
  }
  const PackIndex& pack = IndexOf(layout_.PackOf(index));
  if (!pack.problem.empty()) throw std::runtime_error(pack.problem + " (sample " + SampleId(index) + ")");
  const auto it = pack.members.find(MemberName(index, file));
  if (it == pack.members.end()) {
    throw std::runtime_error(where + ": missing (sample " + SampleId(index) + ")" +
                             (pack.torn ? "; the pack is truncated inside a member" : ""));
  }
  return ReadPackMember(layout_.Pack(layout_.PackOf(index)), it->second);
}

features::ObjectCloud SampleSource::Cloud(std::int64_t index) const {
  return features::ParseObjectCloud(Read(index, SampleFile::kCloud), Where(index, SampleFile::kCloud));
}

features::Trajectory SampleSource::Trajectory(std::int64_t index) const {
  return features::ParseTrajectoryCsv(Read(index, SampleFile::kTrajectory), Where(index, SampleFile::kTrajectory));
}

std::vector<sim::PoseSample> SampleSource::Poses(std::int64_t index) const {
  return ParsePosesCsv(Read(index, SampleFile::kPoses), Where(index, SampleFile::kPoses));
}

sim::DepthImage SampleSource::Depth(std::int64_t index) const {
  return sim::DecodeDepthPng(Read(index, SampleFile::kDepth), Where(index, SampleFile::kDepth));
}

}  // namespace agpush::pipeline
