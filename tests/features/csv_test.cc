#include "agpush/features/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace agpush::features {
namespace {

TEST(FormatG9, UsesNineSignificantDigits) {
  EXPECT_EQ(FormatG9(0.1), "0.1");
  EXPECT_EQ(FormatG9(static_cast<double>(0.1f)), "0.100000001");
  EXPECT_EQ(FormatG9(123456789012.0), "1.23456789e+11");
  EXPECT_EQ(FormatG9(-2.5), "-2.5");
  EXPECT_EQ(FormatG9(0), "0");
  EXPECT_EQ(FormatG9(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatG9(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatG9, RoundTripsEveryFloatExactly) {
  for (float f : {0.1f, 1.f / 3.f, 6.02214076e23f, -1.17549435e-38f, 0.464498f}) {
    EXPECT_EQ(static_cast<float>(std::stod(FormatG9(f))), f) << FormatG9(f);
  }
}

TEST(SplitCsvLine, HandlesQuotesAndEmptyFields) {
  EXPECT_EQ(SplitCsvLine("a,b,,c"), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(SplitCsvLine("\"x, y\",\"say \"\"hi\"\"\",z"), (std::vector<std::string>{"x, y", "say \"hi\"", "z"}));
  EXPECT_EQ(SplitCsvLine(""), (std::vector<std::string>{""}));
}

TEST(QuoteCsvField, QuotesOnlyWhenNeededUnlessAsked) {
  EXPECT_EQ(QuoteCsvField("plain"), "plain");
  EXPECT_EQ(QuoteCsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(QuoteCsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(QuoteCsvField("", true), "\"\"");
  EXPECT_EQ(SplitCsvLine(QuoteCsvField("a,\"b\"")), (std::vector<std::string>{"a,\"b\""}));
}

TEST(ParseCsvDouble, AcceptsNumbersAndNamesTheFieldOtherwise) {
  EXPECT_DOUBLE_EQ(ParseCsvDouble("-0.056526", "x"), -0.056526);
  EXPECT_DOUBLE_EQ(ParseCsvDouble("1e-3", "x"), 1e-3);
  for (const char* bad : {"", "abc", "1.5x", "nan", "inf", "1e999"}) {
    try {
      ParseCsvDouble(bad, "line 7: x");
      FAIL() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("line 7: x"), std::string::npos) << e.what();
    }
  }
}

TEST(ReadTextFile, NamesAMissingFile) {
  try {
    ReadTextFile("/nonexistent/file.csv", "trajectory");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/file.csv: cannot read trajectory file");
  }
}

}  // namespace
}  // namespace agpush::features
