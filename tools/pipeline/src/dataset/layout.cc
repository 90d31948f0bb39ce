#include "agpush/pipeline/dataset/layout.h"

#include "agpush/base/enum_names.h"

#include <cstdio>
#include <stdexcept>

namespace agpush::pipeline {
namespace {
std::string Padded(std::int64_t value, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%0*lld", digits, static_cast<long long>(value));
  return buf;
}
}  // namespace

std::string SampleId(std::int64_t index) {
  if (index < 0 || index >= 100000000) {
    throw std::invalid_argument("sample index " + std::to_string(index) + " is outside [0, 99999999]");
  }
  return Padded(index, 8);
}

std::string SampleBucket(std::int64_t index) {
  SampleId(index);  // validates
  return Padded(index / kSamplesPerBucket, 5);
}

std::string DatasetLayout::Relative(const std::string& kind, std::int64_t i, const std::string& extension) {
  return kind + "/" + SampleBucket(i) + "/" + SampleId(i) + extension;
}

std::filesystem::path DatasetLayout::File(std::int64_t i, SampleFile file) const {
  switch (file) {
    case SampleFile::kCloud: return Cloud(i);
    case SampleFile::kDepth: return Depth(i);
    case SampleFile::kTrajectory: return Trajectory(i);
    case SampleFile::kPoses: return Poses(i);
  }
  throw std::logic_error("DatasetLayout::File: unknown SampleFile");
}

std::filesystem::path DatasetLayout::Pack(std::int64_t pack) const {
  if (pack < 0 || pack >= 100000) throw std::invalid_argument("pack " + std::to_string(pack) + " is outside [0, 99999]");
  return PacksDir() / (Padded(pack, 5) + ".tar");
}

std::string MemberName(std::int64_t index, SampleFile file) {
  switch (file) {
    case SampleFile::kCloud: return SampleId(index) + ".cloud.pcd";
    case SampleFile::kDepth: return SampleId(index) + ".depth.png";
    case SampleFile::kTrajectory: return SampleId(index) + ".trajectory.csv";
    case SampleFile::kPoses: return SampleId(index) + ".poses.csv";
  }
  throw std::logic_error("MemberName: unknown SampleFile");
}

namespace {
inline constexpr base::EnumTable<StorageLayout, 2> kLayoutNames = {
    {{StorageLayout::kFiles, "files"}, {StorageLayout::kTar, "tar"}}};
}  // namespace

std::string ToString(StorageLayout layout) { return base::EnumToString(kLayoutNames, layout); }

StorageLayout StorageLayoutFromString(const std::string& word, const std::string& what) {
  return base::EnumFromString(kLayoutNames, word, what);
}

}  // namespace agpush::pipeline
