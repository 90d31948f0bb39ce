#include "agpush/base/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace agpush::base {
namespace {

TEST(SplitMix64, MatchesTheReferenceSequence) {
  // splitmix64 seeded with 0: its state steps by the golden gamma, and the
  // first outputs are the published ones (Vigna's splitmix64.c).
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(SplitMix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
  static_assert(SplitMix64(1) != SplitMix64(2));
}

TEST(CombineSeed, IsOrderSensitive) {
  EXPECT_EQ(CombineSeed(7, 3), SplitMix64(7 ^ SplitMix64(3)));
  EXPECT_NE(CombineSeed(CombineSeed(1, 2), 3), CombineSeed(CombineSeed(1, 3), 2));
}

// The four derivations, each as first written (their values are in every
// dataset and model already made).
TEST(SeedFormulas, AreTheOriginalOnes) {
  static_assert(SampleSeed(1, 2) == SplitMix64(SplitMix64(1) ^ 2u));
  static_assert(SubSeed(9, 4) == SplitMix64(9 + SplitMix64(4)));
  static_assert(TreeSeed(5, 3) == SplitMix64(SplitMix64(5 ^ 0x74726565ULL) ^ SplitMix64(3)));
  EXPECT_NE(TreeSeed(5, 3), TreeSeed(5, 4));
}

// Seeded with 0 the stream gives splitmix64.c's outputs, so a stream is
// SplitMix64 of its seed plus k golden gammas.
TEST(SplitMixStream, IsTheReferenceGenerator) {
  SplitMixStream s(0);
  EXPECT_EQ(s.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(s.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(s.Next(), 0x06c45d188009454fULL);
}

// Lemire's method is exact: over a full period of a 3-value bound each
// residue appears; and bound 1 always gives 0.
TEST(SplitMixStream, BelowStaysInRangeAndCoversIt) {
  SplitMixStream s(42);
  int seen[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    const std::uint32_t v = s.Below(3);
    ASSERT_LT(v, 3u);
    ++seen[v];
  }
  for (int c : seen) EXPECT_NEAR(c, 1000, 100);
  EXPECT_EQ(s.Below(1), 0u);
}

// xoshiro256+ by hand: state words are the splitmix64 stream of the seed,
// the first output is s0 + s3 and the second follows the published update.
TEST(Xoshiro256Plus, FollowsItsPublishedDefinition) {
  SplitMixStream fill(7);
  std::uint64_t s[4];
  for (auto& w : s) w = fill.Next();
  Xoshiro256Plus x(7);
  EXPECT_EQ(x.Next(), s[0] + s[3]);
  const std::uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = (s[3] << 45) | (s[3] >> 19);
  EXPECT_EQ(x.Next(), s[0] + s[3]);
  EXPECT_EQ(UnitInterval(~0ULL), 1.0 - 0x1.0p-53);
  EXPECT_EQ(UnitInterval(0), 0.0);
}

// Box–Muller over mt19937_64 computed by hand: a pair from two draws.
TEST(BoxMullerNormal, GivesThePairOfTwoDraws) {
  std::mt19937_64 e(11);
  const double u1 = 1.0 - static_cast<double>(e() >> 11) * 0x1.0p-53;
  const double u2 = static_cast<double>(e() >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  BoxMullerNormal n(11);
  EXPECT_EQ(n.Next(), r * std::cos(2.0 * 3.14159265358979323846 * u2));
  EXPECT_EQ(n.Next(), r * std::sin(2.0 * 3.14159265358979323846 * u2));
}

}  // namespace
}  // namespace agpush::base
