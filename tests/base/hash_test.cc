#include "agpush/base/hash.h"

#include <gtest/gtest.h>

namespace agpush::base {
namespace {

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
