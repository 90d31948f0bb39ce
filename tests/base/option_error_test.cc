#include "agpush/base/option_error.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace agpush::base {
namespace {

TEST(OptionError, NamesTheStructsFieldAfterTheContext) {
  const OptionError e({"GenerateOptions", "jobs"}, "must be >= 0, got -1", "generate");
  EXPECT_STREQ(e.what(), "generate: GenerateOptions::jobs must be >= 0, got -1");
  EXPECT_EQ(e.about().options, "GenerateOptions");
  EXPECT_EQ(e.about().field, "jobs");
  EXPECT_EQ(e.about().Name(), "GenerateOptions::jobs");
}

TEST(OptionError, WithoutContextStartsWithTheField) {
  const OptionError e({"SheetOptions", "per_label"}, "must be in [1, 200], got 0");
  EXPECT_STREQ(e.what(), "SheetOptions::per_label must be in [1, 200], got 0");
  EXPECT_EQ(e.Naming("--per-label"), "--per-label must be in [1, 200], got 0");
}

TEST(OptionError, NamingChangesOnlyTheFieldsName) {
  const OptionError e({"GenerateOptions", "count"}, "3 exceeds the 2 samples scenario 's' arranges", "generate");
  EXPECT_EQ(e.Naming("--count"), "generate: --count 3 exceeds the 2 samples scenario 's' arranges");
}

TEST(OptionError, MissingIsEmptyInTheStructAndRequiredAsAFlag) {
  const OptionError e = OptionError::Missing({"ImportOptions", "out_dir"}, "import-real");
  EXPECT_STREQ(e.what(), "import-real: ImportOptions::out_dir is empty");
  EXPECT_EQ(e.Naming("--out"), "import-real: --out is required");
}

TEST(OptionError, IsAnInvalidArgument) {
  try {
    throw OptionError({"EvaluateOptions", "group_by"}, "must be object, pose or push_category, got 'colour'");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "EvaluateOptions::group_by must be object, pose or push_category, got 'colour'");
    return;
  }
  FAIL() << "not caught as std::invalid_argument";
}

}  // namespace
}  // namespace agpush::base
