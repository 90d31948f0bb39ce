#include "agpush/learning/seeding.h"

#include <gtest/gtest.h>

#include <set>

namespace agpush::learning {
namespace {

TEST(SplitMix64, MatchesTheReferenceSequence) {
  // splitmix64 seeded with 0 (Vigna's reference next() with state += gamma
  // before mixing): its first outputs.
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(SplitMix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(FitKey, IsFnv1aOfTheName) {
  EXPECT_EQ(FitKey(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(FitKey("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_NE(FitKey("agosf-3"), FitKey("agosf-2"));
}

TEST(FitSeed, DiffersInEveryCoordinate) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed : {1u, 2u}) {
    for (std::uint64_t key : {0u, 1u}) {
      for (int trial = -1; trial < 3; ++trial) {
        for (int fold = -1; fold < 3; ++fold) seeds.insert(FitSeed(seed, key, trial, fold));
      }
    }
  }
  EXPECT_EQ(seeds.size(), 2u * 2u * 4u * 4u);
  // Swapping trial and fold must not give the same forest.
  EXPECT_NE(FitSeed(1, 0, 1, 2), FitSeed(1, 0, 2, 1));
  EXPECT_NE(FoldSeed(1, 0), FitSeed(1, 0, 0, 0));
  EXPECT_EQ(FitSeed(7, 3, 2, 1), FitSeed(7, 3, 2, 1));
  EXPECT_NE(FoldSeed(1, 0), FoldSeed(1, 1));
  EXPECT_NE(FoldSeed(1, 0), FoldSeed(2, 0));
}

}  // namespace
}  // namespace agpush::learning
