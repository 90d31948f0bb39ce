#include "agpush/pipeline/dataset/sample_source.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/convert.h"
#include "pipeline/small_dataset.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

std::vector<test::SmallSample> Three() { return {{"topple"}, {"translate", 0.2}, {"rotate_left", -0.3}}; }

TEST(SampleSource, BothLayoutsGiveTheSameBytesAndClouds) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/files", Three());
  ConvertDataset(dir + "/files", StorageLayout::kTar, dir + "/tar", 2);
  const auto files = SampleSource::Open(DatasetLayout{dir + "/files"});
  const auto tar = SampleSource::Open(DatasetLayout{dir + "/tar"});
  EXPECT_EQ(files->storage(), StorageLayout::kFiles);
  EXPECT_EQ(tar->storage(), StorageLayout::kTar);
  EXPECT_EQ(tar->layout().pack_size, 2);
  EXPECT_EQ(files->Where(2, SampleFile::kCloud), dir + "/files/clouds/00000/00000002.pcd");
  EXPECT_EQ(tar->Where(2, SampleFile::kCloud), dir + "/tar/packs/00001.tar:00000002.cloud.pcd");
  for (std::int64_t i = 0; i < 3; ++i) {
    for (SampleFile f : {SampleFile::kCloud, SampleFile::kTrajectory, SampleFile::kPoses}) {
      ASSERT_TRUE(tar->Has(i, f));
      EXPECT_EQ(tar->Read(i, f), base::ReadTextFile(files->Where(i, f), "f")) << tar->Where(i, f);
    }
    EXPECT_FALSE(tar->Has(i, SampleFile::kDepth));
    const auto a = files->Cloud(i), b = tar->Cloud(i);
    ASSERT_EQ(a.points->size(), b.points->size());
    EXPECT_EQ(a.points->back().getVector3fMap(), b.points->back().getVector3fMap());
    EXPECT_TRUE(a.X_WC.isApprox(b.X_WC, 0.0));
    EXPECT_EQ(b.source, tar->Where(i, SampleFile::kCloud));
    EXPECT_EQ(files->Trajectory(i).size(), tar->Trajectory(i).size());
  }
}

TEST(SampleSource, MissingTruncatedAndCorruptPacksNameTheMember) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir + "/files", Three());
  ConvertDataset(dir + "/files", StorageLayout::kTar, dir + "/tar", 2);
  const std::string pack0 = dir + "/tar/packs/00000.tar";
  const std::string bytes = base::ReadTextFile(pack0, "pack");
  {
    const auto tar = SampleSource::Open(DatasetLayout{dir + "/tar"});
    EXPECT_THROW_MESSAGE(tar->Read(0, SampleFile::kDepth), std::runtime_error,
                         ::testing::StrEq(pack0 + ":00000000.depth.png: missing (sample 00000000)"));
  }
  // Cut inside sample 1's cloud: sample 0 still reads, sample 1 says why not.
  base::WriteFileAtomically(pack0, bytes.substr(0, bytes.size() - 2000));
  {
    const auto tar = SampleSource::Open(DatasetLayout{dir + "/tar"});
    EXPECT_EQ(tar->Read(0, SampleFile::kCloud), base::ReadTextFile(dir + "/files/clouds/00000/00000000.pcd", "f"));
    EXPECT_THROW_MESSAGE(tar->Read(1, SampleFile::kPoses), std::runtime_error,
                         ::testing::StrEq(pack0 + ":00000001.poses.csv: missing (sample 00000001); the pack is "
                                                  "truncated inside a member"));
  }
  fs::remove(pack0);
  {
    const auto tar = SampleSource::Open(DatasetLayout{dir + "/tar"});
    EXPECT_THROW_MESSAGE(tar->Cloud(0), std::runtime_error, ::testing::StrEq(pack0 + ": missing pack (sample 00000000)"));
  }
}

}  // namespace
}  // namespace agpush::pipeline
