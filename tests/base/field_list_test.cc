#include "agpush/base/field_list.h"

#include "agpush/base/field_count.h"

#include <gtest/gtest.h>

namespace agpush::base {
namespace {

enum class Colour { kRed, kBlue };

struct Inner {
  int k = 9;
  double radius = 0.1;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(k));
    a->Visit(AGPUSH_NVP(radius));
  }
};

struct Outer {
  Inner inner;
  Colour colour = Colour::kBlue;
  bool flag = true;
  double scale_value = 0.5;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(AGPUSH_NVP(inner));
    a->Visit(AGPUSH_NVP(colour));
    a->Visit(AGPUSH_NVP(flag));
    a->Visit(MakeNameValue("scale", &scale_value));
  }
};

// Nested lists as "outer.inner", 17 significant digits, enums and booleans
// as integers, and a key given explicitly.
TEST(FingerprintText, WritesEveryFieldInListOrder) {
  EXPECT_EQ(FingerprintText(Outer{}), "inner.k=9;inner.radius=0.10000000000000001;colour=1;flag=1;scale=0.5");
  Outer o;
  o.inner.k = 3;
  EXPECT_EQ(FingerprintText(o).substr(0, 10), "inner.k=3;");
}

TEST(VisitedFieldCount, CountsTheListNotTheNesting) {
  EXPECT_EQ(VisitedFieldCount<Outer>(), 4);
  EXPECT_EQ(VisitedFieldCount<Outer>(), static_cast<int>(FieldCount<Outer>()));
  EXPECT_EQ(VisitedFieldCount<Inner>(), static_cast<int>(FieldCount<Inner>()));
  static_assert(HasSerialize<Inner>::value && !HasSerialize<double>::value);
}

}  // namespace
}  // namespace agpush::base
