#include "agpush/pipeline/evaluation/feature_cache.h"

#include "agpush/base/npy.h"

#include <gtest/gtest.h>

namespace agpush::pipeline {
namespace {

CachedDescriptor TwoByThree() {
  CachedDescriptor c;
  c.X.resize(2, 3);
  c.X << 1, 2, 3, 4.5f, -5, 6;
  c.failed[7] = "no contact:\nthe line misses";
  return c;
}

const std::vector<std::int64_t> kIds = {3, 7};

TEST(FeatureCache, RoundTripsExactlyAsNumpyFiles) {
  const FeatureCacheFiles f = FormatFeatureCache(kIds, TwoByThree());
  EXPECT_EQ(f.failed, "id,reason\n00000007,\"no contact: the line misses\"\n");
  const base::NpyArray m = base::DecodeNpy(f.matrix, "m");
  EXPECT_EQ(m.shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(base::NpyFloat32Values(m, "m"), (std::vector<float>{1, 2, 3, 4.5f, -5, 6}));  // row-major
  EXPECT_EQ(base::NpyInt64Values(base::DecodeNpy(f.ids, "i"), "i"), kIds);
  const auto back = ParseFeatureCache(f, kIds, 3);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->X, TwoByThree().X);
  ASSERT_EQ(back->failed.size(), 1u);
  EXPECT_EQ(back->failed.at(7), "no contact: the line misses");
}

TEST(FeatureCache, AnythingElseIsAMiss) {
  const FeatureCacheFiles f = FormatFeatureCache(kIds, TwoByThree());
  EXPECT_FALSE(ParseFeatureCache(f, {3, 8}, 3));  // other samples
  EXPECT_FALSE(ParseFeatureCache(f, {3}, 3));     // fewer samples
  EXPECT_FALSE(ParseFeatureCache(f, kIds, 4));    // another width
  FeatureCacheFiles cut = f;
  cut.matrix.pop_back();
  EXPECT_FALSE(ParseFeatureCache(cut, kIds, 3));  // truncated
  FeatureCacheFiles longer = f;
  longer.matrix += "x";
  EXPECT_FALSE(ParseFeatureCache(longer, kIds, 3));  // trailing bytes
  FeatureCacheFiles stranger = f;
  stranger.failed = "id,reason\n00000005,\"not one of the ids\"\n";
  EXPECT_FALSE(ParseFeatureCache(stranger, kIds, 3));
  FeatureCacheFiles negative = f;
  negative.failed = "id,reason\n-7,x\n";
  EXPECT_FALSE(ParseFeatureCache(negative, kIds, 3));
  EXPECT_FALSE(ParseFeatureCache({}, kIds, 3));
}

}  // namespace
}  // namespace agpush::pipeline
