#include "agpush/pipeline/dataset/consistency.h"

#include "agpush/pipeline/dataset/tar_pack.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <set>

namespace agpush::pipeline {
namespace {

// The ids of shard I/N listed by brute force: blocks b of `block` ids with
// b mod N == I, below count.
std::vector<std::int64_t> BruteForce(std::int64_t count, int index, int shards, std::int64_t block) {
  std::vector<std::int64_t> ids;
  for (std::int64_t i = 0; i < count; ++i) {
    if ((i / block) % shards == index) ids.push_back(i);
  }
  return ids;
}

TEST(ShardIds, ByIdsAndByPacksListTheRuleIdsInOrder) {
  for (const std::int64_t block : {std::int64_t{1}, std::int64_t{1000}}) {
    for (const std::int64_t count : {1, 999, 1000, 1001, 2300, 5000}) {
      for (int shards = 1; shards <= 3; ++shards) {
        for (int index = 0; index < shards; ++index) {
          const auto expected = BruteForce(count, index, shards, block);
          DatasetMeta m;
          m.count = count;
          m.shard_index = index;
          m.shard_count = shards;
          m.shard_by_packs = block > 1;
          const IndexSequence s = ShardIds(m);
          ASSERT_EQ(s.count, static_cast<std::int64_t>(expected.size())) << count << " " << index << "/" << shards;
          EXPECT_EQ(ShardRowCount(count, index, shards, block), s.count);
          for (std::size_t k = 0; k < expected.size(); ++k) {
            ASSERT_EQ(s.at(static_cast<std::int64_t>(k)), expected[k]);
            ASSERT_EQ(s.PositionOf(expected[k]), static_cast<std::int64_t>(k));
          }
          for (std::int64_t i = 0; i < count; i += 37) {
            const bool in = std::count(expected.begin(), expected.end(), i) > 0;
            EXPECT_EQ(s.PositionOf(i) >= 0, in) << i;
          }
        }
      }
    }
  }
  // 2300 ids by packs over two shards: packs 0 and 2 (1300 ids), pack 1.
  EXPECT_EQ(ShardRowCount(2300, 0, 2, 1000), 1300);
  EXPECT_EQ(ShardRowCount(2300, 1, 2, 1000), 1000);
  EXPECT_EQ(ShardRowCount(2300, 0, 2, 1), 1150);
}

TEST(MemberNames, ParseBackToTheirSampleAndFile) {
  std::int64_t id = 0;
  SampleFile f{};
  ASSERT_TRUE(ParseMemberName("00001234.depth.png", &id, &f));
  EXPECT_EQ(id, 1234);
  EXPECT_EQ(f, SampleFile::kDepth);
  for (const char* bad : {"00001234.depth.pcd", "1234.cloud.pcd", "0000123x.cloud.pcd", "00001234.cloud.pcd.tmp", ""}) {
    EXPECT_FALSE(ParseMemberName(bad, &id, &f)) << bad;
  }
}

SampleRow Row(std::int64_t index, std::int64_t points) {
  SampleRow r;
  r.index = index;
  r.points = points;
  return r;
}

void WritePack(const DatasetLayout& layout, std::int64_t pack, const std::vector<std::string>& names, bool finish) {
  PackWriter w(layout.Pack(pack), 0);
  for (const auto& n : names) w.Append({n, "x"});
  if (finish) w.Finish();
}

TEST(CheckPacks, FindsWhereCommittedMembersEndAndWhatIsMissing) {
  const DatasetLayout layout{test::MakeScratchDir()};
  IndexSequence all;
  all.count = 3;
  const std::vector<SampleRow> two = {Row(0, 5), Row(1, 0)};
  // Sample 1 has no cloud (0 points): its trajectory and poses suffice; a
  // member of uncommitted sample 2 lies past keep_bytes.
  WritePack(layout, 0,
            {"00000000.cloud.pcd", "00000000.depth.png", "00000000.trajectory.csv", "00000000.poses.csv",
             "00000001.trajectory.csv", "00000001.poses.csv", "00000002.cloud.pcd"},
            false);
  auto checks = CheckPacks(layout, all, two, true);
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(checks[0].problem, "");
  EXPECT_EQ(checks[0].keep_bytes, 6u * 1024);
  EXPECT_FALSE(checks[0].all_committed);
  EXPECT_FALSE(checks[0].finished);

  const std::vector<SampleRow> three = {Row(0, 5), Row(1, 0), Row(2, 4)};
  checks = CheckPacks(layout, all, three, false);
  EXPECT_EQ(checks[0].problem, layout.Pack(0).string() + ": lacks member 00000002.trajectory.csv (sample 00000002 is in samples.csv)");
  EXPECT_TRUE(checks[0].all_committed);

  WritePack(layout, 0, {"00000000.trajectory.csv", "00000000.poses.csv", "00001000.poses.csv"}, true);
  checks = CheckPacks(layout, all, {Row(0, 0)}, false);
  EXPECT_EQ(checks[0].problem,
            layout.Pack(0).string() + ": member '00001000.poses.csv' is not a file of a sample of pack 0");
  WritePack(layout, 0, {"00000000.poses.csv", "00000000.trajectory.csv"}, true);
  checks = CheckPacks(layout, all, {Row(0, 0)}, false);
  EXPECT_EQ(checks[0].problem, layout.Pack(0).string() + ": member '00000000.trajectory.csv' is out of id order");

  WritePack(layout, 0, {"00000000.trajectory.csv", "00000000.poses.csv"}, true);
  IndexSequence one;
  one.count = 1;
  checks = CheckPacks(layout, one, {Row(0, 0)}, true);
  EXPECT_EQ(checks[0].problem, "");
  EXPECT_TRUE(checks[0].finished);
  EXPECT_TRUE(checks[0].all_committed);
}

}  // namespace
}  // namespace agpush::pipeline
