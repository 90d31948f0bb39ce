#include "agpush/base/hash.h"

#include <gtest/gtest.h>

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

TEST(Fnv1a64, MatchesTheReferenceValues) {
  // Test vectors of the FNV reference (Fowler, Noll, Vo).
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

// Hashing the parts in order is hashing the whole: a dataset's fingerprint
// over its files without holding them all.
TEST(ContentHasher, EqualsTheHashOfTheConcatenation) {
  ContentHasher h;
  EXPECT_EQ(h.Hex(), ContentHash(""));
  h.Add("foo");
  h.Add("");
  h.Add("bar");
  EXPECT_EQ(h.Hex(), "85944171f73967e8");
  EXPECT_EQ(Fnv1a64("bar", Fnv1a64("foo")), Fnv1a64("foobar"));
}

TEST(ContentHash, IsSixteenHexDigitsOfFnv1a) {
  EXPECT_EQ(ContentHash(""), "cbf29ce484222325");
  EXPECT_EQ(ContentHash("foobar"), "85944171f73967e8");
}

}  // namespace
}  // namespace agpush::base
