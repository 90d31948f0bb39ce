#include "agpush/pipeline/dataset/feature_packs.h"

#include "agpush/base/files.h"
#include "agpush/base/npy.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

const FeatureStore kStore{"two", {"a", "b"}};

DescriptorResult Values(std::int64_t id) { return {{static_cast<float>(id), -0.5f * static_cast<float>(id)}, ""}; }
DescriptorResult Failed(const std::string& why) { return {{}, why}; }

IndexSequence All(std::int64_t n) {
  IndexSequence s;
  s.count = n;
  return s;
}

// Seven samples in packs of three: 3 fails, 5 is invalid (not described).
void WriteSeven(const DatasetLayout& layout, std::int64_t from = 0) {
  FeatureAppender a(layout, All(7), {kStore});
  for (std::int64_t i = std::max(from, a.FirstIncompletePosition()); i < 7; ++i) {
    if (i == 3) a.Append(i, {Failed("no contact:\nmissed")});
    else if (i == 5) a.Append(i, {});
    else a.Append(i, {Values(i)});
  }
}

TEST(FeaturePacks, EachPackHoldsItsDescribedSamplesInIdOrder) {
  const DatasetLayout layout{test::MakeScratchDir(), 3};
  WriteSeven(layout);
  const auto ids = [&](std::int64_t p) {
    return base::NpyInt64Values(base::DecodeNpy(base::ReadTextFile(FeatureIdsFile(layout, "two", p).string(), "i"), "i"), "i");
  };
  EXPECT_EQ(ids(0), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(ids(1), (std::vector<std::int64_t>{4}));
  EXPECT_EQ(ids(2), (std::vector<std::int64_t>{6}));
  const base::NpyArray m = base::DecodeNpy(base::ReadTextFile(FeatureMatrixFile(layout, "two", 1).string(), "m"), "m");
  EXPECT_EQ(m.shape, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(base::NpyFloat32Values(m, "m"), (std::vector<float>{4.f, -2.f}));
  EXPECT_EQ(base::ReadTextFile((FeatureDir(layout, "two") / "failed.csv").string(), "f"),
            "id,reason\n00000003,\"no contact: missed\"\n");
  EXPECT_EQ(base::ReadTextFile((FeatureDir(layout, "two") / "names.txt").string(), "n"), "a\nb\n");

  const StoredFeatures s = ReadStoredFeatures(layout, 7, kStore, {0, 1, 2, 3, 4, 6});
  ASSERT_EQ(s.X.rows(), 6);
  EXPECT_EQ(s.X(4, 0), 4.f);
  EXPECT_EQ(s.X(5, 1), -3.f);
  EXPECT_EQ(s.X.row(3), Eigen::RowVector2f(0, 0));  // the failed sample
  EXPECT_EQ(s.failed.at(3), "no contact: missed");
}

// A resume starts at the first pack without its ids file, keeps the
// failures of the packs before it and writes the same bytes.
TEST(FeaturePacks, AResumeContinuesAtTheFirstIncompletePack) {
  const std::string dir = test::MakeScratchDir();
  const DatasetLayout whole{dir + "/whole", 3}, cut{dir + "/cut", 3};
  WriteSeven(whole);
  WriteSeven(cut);
  fs::remove(FeatureIdsFile(cut, "two", 1));
  {
    FeatureAppender a(cut, All(7), {kStore});
    EXPECT_EQ(a.FirstIncompletePosition(), 3);
    a.Append(2, {Failed("already stored: ignored")});
  }
  WriteSeven(cut, 3);
  for (const auto& f : fs::directory_iterator(FeatureDir(whole, "two"))) {
    EXPECT_EQ(base::ReadTextFile(f.path().string(), "w"),
              base::ReadTextFile((FeatureDir(cut, "two") / f.path().filename()).string(), "c"))
        << f.path().filename();
  }
}

TEST(FeaturePacks, FilesThatDisagreeWithTheDatasetNameTheFile) {
  const DatasetLayout layout{test::MakeScratchDir(), 3};
  WriteSeven(layout);
  const std::vector<std::int64_t> valid = {0, 1, 2, 3, 4, 6};
  const std::string ids1 = FeatureIdsFile(layout, "two", 1).string();
  const std::string ids0 = FeatureIdsFile(layout, "two", 0).string();
  const std::string before = base::ReadTextFile(ids1, "i");
  const std::int64_t two[] = {4, 5};
  base::WriteFileAtomically(ids1, base::EncodeNpyInt64(two, 2));
  EXPECT_THROW_MESSAGE(ReadStoredFeatures(layout, 7, kStore, valid), std::runtime_error,
                       ::testing::StrEq(ids1 + ": 2 ids for the 1 rows of 00001.npy"));
  base::WriteFileAtomically(ids1, before);
  EXPECT_THROW_MESSAGE(ReadStoredFeatures(layout, 7, kStore, {0, 1, 2, 3, 4, 5, 6}), std::runtime_error,
                       ::testing::StrEq(ids1 + ": has no row for valid sample 00000005, and failed.csv no reason"));
  EXPECT_THROW_MESSAGE(ReadStoredFeatures(layout, 7, kStore, {0, 1, 3, 4, 6}), std::runtime_error,
                       ::testing::StrEq(ids0 + ": sample 00000002 is not a valid sample of samples.csv"));
  EXPECT_THROW_MESSAGE(ReadStoredFeatures(layout, 7, FeatureStore{"two", {"a", "c"}}, valid), std::runtime_error,
                       ::testing::StrEq((FeatureDir(layout, "two") / "names.txt").string() +
                                        ": does not list the 2 features of two"));
  fs::remove(FeatureMatrixFile(layout, "two", 2));
  EXPECT_THROW_MESSAGE(ReadStoredFeatures(layout, 7, kStore, valid), std::runtime_error,
                       ::testing::StrEq(FeatureMatrixFile(layout, "two", 2).string() +
                                        ": missing (the stored features of pack 00002)"));
}

// Shards of the files layout hold every other id: each pack is partial, and
// the merge interleaves them into the whole dataset's packs, even of another
// pack size.
TEST(FeaturePacks, MergeInterleavesPartialPacksAndRegroupsThem) {
  const std::string dir = test::MakeScratchDir();
  const DatasetLayout whole{dir + "/whole", 3}, merged{dir + "/merged", 3}, regrouped{dir + "/regrouped", 2};
  WriteSeven(whole);
  std::vector<DatasetLayout> shards;
  for (int i = 0; i < 2; ++i) {
    const DatasetLayout shard{dir + "/s" + std::to_string(i), 3};
    IndexSequence s = All(7);
    s.first = i;
    s.stride = 2;
    s.count = i == 0 ? 4 : 3;
    FeatureAppender a(shard, s, {kStore});
    for (std::int64_t k = 0; k < s.count; ++k) {
      const std::int64_t id = s.at(k);
      a.Append(k, id == 3 ? std::vector<DescriptorResult>{Failed("no contact:\nmissed")}
                  : id == 5 ? std::vector<DescriptorResult>{}
                            : std::vector<DescriptorResult>{Values(id)});
    }
    shards.push_back(shard);
  }
  MergeStoredFeatures(merged, 7, shards, {kStore});
  for (const auto& f : fs::directory_iterator(FeatureDir(whole, "two"))) {
    EXPECT_EQ(base::ReadTextFile(f.path().string(), "w"),
              base::ReadTextFile((FeatureDir(merged, "two") / f.path().filename()).string(), "m"))
        << f.path().filename();
  }
  MergeStoredFeatures(regrouped, 7, {whole}, {kStore});
  const StoredFeatures a = ReadStoredFeatures(whole, 7, kStore, {0, 1, 2, 3, 4, 6});
  const StoredFeatures b = ReadStoredFeatures(regrouped, 7, kStore, {0, 1, 2, 3, 4, 6});
  EXPECT_EQ(a.X, b.X);
  EXPECT_EQ(a.failed, b.failed);
  EXPECT_TRUE(fs::exists(FeatureIdsFile(regrouped, "two", 3)));  // ids 6 of 0..6 in packs of 2
}

}  // namespace
}  // namespace agpush::pipeline
