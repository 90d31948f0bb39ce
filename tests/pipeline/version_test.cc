#include "agpush/pipeline/version.h"

#include <gtest/gtest.h>

#include <string>

namespace agpush::pipeline {
namespace {

TEST(Version, NamesTheReleaseAndTheSource) {
  EXPECT_STREQ(AgpushVersion(), "0.1.0");
  // git describe of this checkout: a hash or tag, never empty.
  const std::string describe = AgpushGitDescribe();
  EXPECT_FALSE(describe.empty());
  EXPECT_EQ(describe.find(' '), std::string::npos);
}

}  // namespace
}  // namespace agpush::pipeline
