#include "agpush/pipeline/dataset/merge.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/meta.h"
#include "pipeline/small_dataset.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

std::vector<test::SmallSample> Five() { return {{"topple"}, {"translate", 0.2}, {""}, {"rotate_left", -0.3}, {"topple", 0.1}}; }

std::string ErrorOf(const std::string& out, const std::vector<std::string>& shards) {
  try {
    MergeDatasets(out, shards);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DatasetMerge, ShardsMergeIntoTheWholeDataset) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/whole", Five());
  test::WriteSmallDataset(dir + "/s0", Five(), 0, 2);
  test::WriteSmallDataset(dir + "/s1", Five(), 1, 2);
  const MergeSummary s = MergeDatasets(dir + "/merged", {dir + "/s1", dir + "/s0"});
  EXPECT_EQ(s.samples, 5);
  EXPECT_EQ(s.shards, 2);
  EXPECT_EQ(s.files, 5 * 3);  // cloud, trajectory and poses per sample (no depth)
  for (const char* f : {"samples.csv", "clouds/00000/00000004.pcd", "trajectories/00000/00000003.csv"}) {
    EXPECT_EQ(base::ReadTextFile(dir + "/merged/" + f, "f"), base::ReadTextFile(dir + "/whole/" + f, "f")) << f;
  }
  const DatasetMeta meta = ReadDatasetMeta(dir + "/merged/dataset.yaml");
  EXPECT_EQ(meta.shard_count, 1);
  EXPECT_EQ(meta.count, 5);
}

TEST(DatasetMerge, RefusesIncompleteOrMixedShardsBeforeWriting) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/s0", Five(), 0, 2);
  test::WriteSmallDataset(dir + "/s1", Five(), 1, 2);
  test::WriteSmallDataset(dir + "/other", Five(), 1, 3);
  EXPECT_EQ(ErrorOf(dir + "/m", {dir + "/s0"}), "merge: shard 1/2 is missing");
  EXPECT_EQ(ErrorOf(dir + "/m", {dir + "/s0", dir + "/s0"}),
            "merge: shard 0/2 is given twice (" + dir + "/s0 and " + dir + "/s0)");
  EXPECT_EQ(ErrorOf(dir + "/m", {dir + "/s0", dir + "/other"}),
            "merge: " + dir + "/other and " + dir + "/s0 are shards of different datasets (shard 0/3 vs 0/2)");
  std::filesystem::remove(dir + "/s1/samples.csv");
  EXPECT_FALSE(std::filesystem::exists(dir + "/m"));
  EXPECT_EQ(ErrorOf(dir + "/m", {dir + "/nothing"}), "merge: " + dir + "/nothing: not a dataset (no dataset.yaml)");
}

// A merge cut short leaves OUT/.merge-in-progress (or only its temporary
// file, if the cut came before its rename): the rerun empties OUT and merges
// again, to the same bytes. A folder without the marker is still refused.
TEST(DatasetMerge, AnInterruptedMergeRestartsCleanly) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/whole", Five());
  test::WriteSmallDataset(dir + "/s0", Five(), 0, 2);
  test::WriteSmallDataset(dir + "/s1", Five(), 1, 2);
  for (const std::string marker : {".merge-in-progress", ".merge-in-progress.tmp.123"}) {
    const std::string out = dir + "/m" + std::to_string(marker.size());
    std::filesystem::create_directories(out);
    base::WriteFileAtomically(out + "/" + marker, "s0\ns1\n");
    if (marker == ".merge-in-progress") {
      std::filesystem::create_directories(out + "/clouds/00000");
      base::WriteFileAtomically(out + "/clouds/00000/00000007.pcd", "a stray file of the cut-short merge");
      base::WriteFileAtomically(out + "/samples.csv", "torn");
    }
    const MergeSummary s = MergeDatasets(out, {dir + "/s0", dir + "/s1"});
    EXPECT_EQ(s.samples, 5);
    EXPECT_EQ(base::ReadTextFile(out + "/samples.csv", "f"), base::ReadTextFile(dir + "/whole/samples.csv", "f"));
    EXPECT_FALSE(std::filesystem::exists(out + "/" + marker)) << marker;
    EXPECT_FALSE(std::filesystem::exists(out + "/clouds/00000/00000007.pcd"));
    EXPECT_TRUE(std::filesystem::exists(out + "/dataset.yaml"));
  }
  // Complete merges and other folders are never cleared.
  EXPECT_EQ(ErrorOf(dir + "/m18", {dir + "/s0", dir + "/s1"}), "merge: " + dir + "/m18 exists and is not an empty directory");
  EXPECT_EQ(ErrorOf(dir + "/whole", {dir + "/s0", dir + "/s1"}),
            "merge: " + dir + "/whole exists and is not an empty directory");
}

}  // namespace
}  // namespace agpush::pipeline
