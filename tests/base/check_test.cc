#include "agpush/base/check.h"

#include <gtest/gtest.h>

#include <string>

namespace agpush::base {
namespace {

// Checked in Release too (CI's builds are Release): a false condition
// throws, naming itself and where it is.
TEST(AgpushDemand, ThrowsAnInvariantErrorNamingTheConditionAndPlace) {
  int calls = 0;
  AGPUSH_DEMAND(++calls == 1);  // evaluated once, and true
  EXPECT_EQ(calls, 1);
  try {
    AGPUSH_DEMAND(calls == 2);
    FAIL() << "no throw";
  } catch (const InvariantError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("internal error: calls == 2 failed at "), std::string::npos) << what;
    EXPECT_NE(what.find("check_test.cc:17"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace agpush::base
