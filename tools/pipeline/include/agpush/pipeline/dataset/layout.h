#pragma once
/// @file
/// Where every file of an agpush dataset lives (documented in the README, so
/// that other labs can read datasets without agpush):
///
///   DIR/dataset.yaml                    resolved scenario, seed, version, creation time
///   DIR/samples.csv                     one row per complete sample, in id order
///   DIR/clouds/<bucket>/<id>.pcd        segmented pre-push object cloud (binary_compressed, W, VIEWPOINT = X_WC)
///   DIR/trajectories/<bucket>/<id>.csv  fingertip t,x,y,z at 60 Hz (W)
///   DIR/poses/<bucket>/<id>.csv         object t,x,y,z,qw,qx,qy,qz at 60 Hz (W)
///   DIR/depth/<bucket>/<id>.png         16-bit depth in mm, 0 = invalid
///
/// `id` is the zero-padded 8-digit sample index (00000123) and `bucket` is
/// id / 1000 padded to 5 digits, so that no folder holds more than 1000 files
/// of a kind.
///
/// The tar layout (`generate --layout tar`) keeps dataset.yaml and
/// samples.csv and holds the per-sample files as members of
///
///   DIR/packs/<pack>.tar                pack p: the samples 1000p … 1000p + 999 (pack size 1000)
///
/// named the WebDataset way, in id order and per sample in this order:
/// <id>.cloud.pcd, <id>.depth.png, <id>.trajectory.csv, <id>.poses.csv
/// (the same bytes as the files layout's files; see tar_pack.h). DIR/.pending/ holds, transiently, the rows of samples that are
/// complete on disk but not yet appended to samples.csv (see samples_writer.h).

#include <cstdint>
#include <filesystem>
#include <string>

namespace agpush::pipeline {

constexpr int kSamplesPerBucket = 1000;
/// Samples per tar pack by default (`generate --pack-size`, recorded in
/// dataset.yaml): a pack is then a bucket of the files layout.
constexpr int kSamplesPerPack = kSamplesPerBucket;
/// The largest pack size: a pack stays well below ustar's 8 GiB members
/// and any file system's file size limit.
constexpr int kMaxSamplesPerPack = 100000;

/// How a dataset stores its per-sample files.
enum class StorageLayout { kFiles, kTar };
std::string ToString(StorageLayout layout);  ///< "files", "tar"
/// Throws std::invalid_argument naming `what` and the allowed words.
StorageLayout StorageLayoutFromString(const std::string& word, const std::string& what);

/// A sample's files, in the order a pack holds them.
enum class SampleFile { kCloud, kDepth, kTrajectory, kPoses };
inline constexpr SampleFile kSampleFiles[] = {SampleFile::kCloud, SampleFile::kDepth, SampleFile::kTrajectory,
                                              SampleFile::kPoses};
/// "00000123.cloud.pcd": the tar member name.
std::string MemberName(std::int64_t index, SampleFile file);

/// "00000123" for 123. Throws std::invalid_argument outside [0, 10^8).
std::string SampleId(std::int64_t index);
/// "00000" for ids 0..999, "00001" for 1000..1999, ...
std::string SampleBucket(std::int64_t index);

struct DatasetLayout {
  std::filesystem::path root;
  std::int64_t pack_size = kSamplesPerPack;  ///< samples per pack (the tar layout)

  std::filesystem::path DatasetYaml() const { return root / "dataset.yaml"; }
  std::filesystem::path SamplesCsv() const { return root / "samples.csv"; }
  std::filesystem::path Cloud(std::int64_t i) const { return PerSample("clouds", i, ".pcd"); }
  std::filesystem::path Trajectory(std::int64_t i) const { return PerSample("trajectories", i, ".csv"); }
  std::filesystem::path Poses(std::int64_t i) const { return PerSample("poses", i, ".csv"); }
  std::filesystem::path Depth(std::int64_t i) const { return PerSample("depth", i, ".png"); }
  std::filesystem::path File(std::int64_t i, SampleFile file) const;
  std::filesystem::path PacksDir() const { return root / "packs"; }
  /// DIR/packs/00012.tar for pack 12.
  std::filesystem::path Pack(std::int64_t pack) const;
  /// The pack that holds sample `index`: pack p holds p·pack_size …
  /// (p + 1)·pack_size − 1.
  std::int64_t PackOf(std::int64_t index) const { return index / pack_size; }
  std::filesystem::path PendingDir() const { return root / ".pending"; }
  std::filesystem::path Pending(std::int64_t i) const { return PendingDir() / (SampleId(i) + ".csv"); }

  /// The relative path of a per-sample file, e.g. "clouds/00000/00000123.pcd".
  static std::string Relative(const std::string& kind, std::int64_t i, const std::string& extension);

 private:
  std::filesystem::path PerSample(const std::string& kind, std::int64_t i, const std::string& extension) const {
    return root / Relative(kind, i, extension);
  }
};

}  // namespace agpush::pipeline
