#include "agpush/pipeline/dataset/convert.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/sample_source.h"
#include "agpush/pipeline/dataset/tar_pack.h"
#include "pipeline/small_dataset.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

std::vector<test::SmallSample> Five() { return {{"topple"}, {"translate", 0.2}, {""}, {"rotate_left", -0.3}, {"topple", 0.1}}; }

// Every regular file under `dir` but dataset.yaml, relative, with its bytes.
std::map<std::string, std::string> Files(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel != "dataset.yaml") out[rel] = base::ReadTextFile(e.path().string(), "f");
  }
  return out;
}

TEST(ConvertDataset, FilesToTarAndBackIsLossless) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/files", Five());
  const ConvertSummary to_tar = ConvertDataset(dir + "/files", StorageLayout::kTar, dir + "/tar", 2);
  EXPECT_EQ(to_tar.samples, 5);
  EXPECT_EQ(to_tar.files, 5 * 3);  // cloud, trajectory and poses (the small dataset has no depth)
  const DatasetMeta meta = ReadDatasetMeta(dir + "/tar/dataset.yaml");
  EXPECT_EQ(meta.layout, StorageLayout::kTar);
  EXPECT_EQ(meta.pack_size, 2);
  EXPECT_TRUE(meta.shard_by_packs);
  EXPECT_EQ(Files(dir + "/tar").size(), 1u + 3u);  // samples.csv and packs 0, 1, 2
  // Pack 1 holds samples 2 and 3, every member the file it came from.
  const std::vector<PackMember> pack1 = ReadPackMembers(dir + "/tar/packs/00001.tar");
  std::vector<std::string> names;
  for (const auto& m : pack1) names.push_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"00000002.cloud.pcd", "00000002.trajectory.csv", "00000002.poses.csv",
                                             "00000003.cloud.pcd", "00000003.trajectory.csv", "00000003.poses.csv"}));
  EXPECT_TRUE(pack1[3].bytes == base::ReadTextFile(dir + "/files/clouds/00000/00000003.pcd", "pcd"));
  ConvertDataset(dir + "/tar", StorageLayout::kFiles, dir + "/back");
  EXPECT_EQ(Files(dir + "/back"), Files(dir + "/files"));
  DatasetMeta back = ReadDatasetMeta(dir + "/back/dataset.yaml"), first = ReadDatasetMeta(dir + "/files/dataset.yaml");
  EXPECT_EQ(back.DifferenceFrom(first), "");
  EXPECT_EQ(back.created, first.created);
}

TEST(ConvertDataset, RefusesShardsTheSameLayoutAndAnotherFolder) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/s0", Five(), 0, 2);
  test::WriteSmallDataset(dir + "/files", Five());
  EXPECT_THROW_MESSAGE(ConvertDataset(dir + "/s0", StorageLayout::kTar, dir + "/o"), std::invalid_argument,
                       ::testing::StrEq("convert: " + dir + "/s0 is shard 0/2; merge the shards first"));
  EXPECT_THROW_MESSAGE(ConvertDataset(dir + "/files", StorageLayout::kFiles, dir + "/o"), std::invalid_argument,
                       ::testing::StrEq("convert: " + dir + "/files already has the files layout"));
  fs::create_directories(dir + "/busy/x");
  EXPECT_THROW_MESSAGE(ConvertDataset(dir + "/files", StorageLayout::kTar, dir + "/busy"), std::invalid_argument,
                       ::testing::StrEq("convert: " + dir + "/busy exists and is not an empty directory"));
  EXPECT_TRUE(fs::exists(dir + "/busy/x"));
  EXPECT_FALSE(fs::exists(dir + "/o"));
  // A convert cut short (its marker is there) starts again.
  fs::create_directories(dir + "/cut/packs");
  base::WriteFileAtomically(dir + "/cut/.convert-in-progress", dir + "/files\n");
  base::WriteFileAtomically(dir + "/cut/packs/00000.tar", "torn");
  ConvertDataset(dir + "/files", StorageLayout::kTar, dir + "/cut");
  ConvertDataset(dir + "/files", StorageLayout::kTar, dir + "/whole");
  EXPECT_EQ(Files(dir + "/cut"), Files(dir + "/whole"));
}

}  // namespace
}  // namespace agpush::pipeline
