#include "agpush/pipeline/evaluation/feature_cache.h"

#include <gtest/gtest.h>

#include <cstring>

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

TEST(FeatureCache, RoundTripsExactly) {
  const std::string bytes = FormatFeatureCache("agvfh", kIds, TwoByThree());
  const std::string text = "AGPUSH-FEATURES 1\ndescriptor agvfh\nrows 2 cols 3\nfailed 1\n7 no contact: the line misses\n";
  ASSERT_EQ(bytes.substr(0, text.size()), text);
  EXPECT_EQ(bytes.size(), text.size() + 2 * 8 + 6 * 4);
  const auto back = ParseFeatureCache(bytes, "agvfh", kIds, 3);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->X, TwoByThree().X);
  ASSERT_EQ(back->failed.size(), 1u);
  EXPECT_EQ(back->failed.at(7), "no contact: the line misses");
}

TEST(FeatureCache, AnythingElseIsAMiss) {
  const std::string bytes = FormatFeatureCache("agvfh", kIds, TwoByThree());
  EXPECT_FALSE(ParseFeatureCache(bytes, "agosf-3", kIds, 3));             // another descriptor
  EXPECT_FALSE(ParseFeatureCache(bytes, "agvfh", {3, 8}, 3));             // other samples
  EXPECT_FALSE(ParseFeatureCache(bytes, "agvfh", {3}, 3));                // fewer samples
  EXPECT_FALSE(ParseFeatureCache(bytes, "agvfh", kIds, 4));               // another width
  EXPECT_FALSE(ParseFeatureCache(bytes.substr(0, bytes.size() - 1), "agvfh", kIds, 3));  // truncated
  EXPECT_FALSE(ParseFeatureCache(bytes + "x", "agvfh", kIds, 3));                          // trailing bytes
  std::string huge = bytes;
  huge.replace(huge.find("failed 1"), 8, "failed 99999999999999999999");
  EXPECT_FALSE(ParseFeatureCache(huge, "agvfh", kIds, 3));
  std::string negative = bytes;
  negative.replace(negative.find("\n7 "), 3, "\n-7 ");
  EXPECT_FALSE(ParseFeatureCache(negative, "agvfh", kIds, 3));
  EXPECT_FALSE(ParseFeatureCache("", "agvfh", kIds, 3));
}

}  // namespace
}  // namespace agpush::pipeline
