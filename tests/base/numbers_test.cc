#include "agpush/base/numbers.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace agpush::base {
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

TEST(FormatFixed4, FourDecimalsAndADashForNan) {
  EXPECT_EQ(FormatFixed4(0.95876), "0.9588");
  EXPECT_EQ(FormatFixed4(-12.5), "-12.5000");
  EXPECT_EQ(FormatFixed4(3), "3.0000");
  EXPECT_EQ(FormatFixed4(std::nan("")), "-");
  EXPECT_EQ(FormatFixed4(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatShortest, GivesTheShortestDigitsThatRoundTrip) {
  EXPECT_EQ(FormatShortest(0.03), "0.03");
  EXPECT_EQ(FormatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatShortest(30), "30");
  EXPECT_EQ(FormatShortest(1e6), "1000000");
  EXPECT_EQ(FormatShortest(1e-5), "1e-05");
  EXPECT_EQ(FormatShortest(-2.5), "-2.5");
  EXPECT_EQ(FormatShortest(1e300), "1e+300");
  EXPECT_EQ(FormatShortest(std::numeric_limits<double>::quiet_NaN()), "nan");
  for (double v : {1.0 / 3.0, 6.02214076e23, 0.4645, -1e-300, 123456789.125}) {
    EXPECT_EQ(std::strtod(FormatShortest(v).c_str(), nullptr), v) << FormatShortest(v);
  }
}

TEST(ParseDouble, AcceptsNumbersAndNamesTheFieldOtherwise) {
  EXPECT_DOUBLE_EQ(ParseDouble("-0.056526", "x"), -0.056526);
  EXPECT_DOUBLE_EQ(ParseDouble("1e-3", "x"), 1e-3);
  for (const char* bad : {"", "abc", "1.5x", "nan", "inf", "1e999"}) {
    EXPECT_THROW_MESSAGE(ParseDouble(bad, "line 7: x"), std::invalid_argument, ::testing::HasSubstr("line 7: x"));
  }
}

TEST(ParseInt64, AcceptsWholeNumbersOnly) {
  EXPECT_EQ(ParseInt64("-42", "n"), -42);
  EXPECT_EQ(ParseInt64("9223372036854775807", "n"), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(ParseInt64("-9223372036854775808", "n"), std::numeric_limits<std::int64_t>::min());
  for (const char* bad : {"4.5", "", "-", "+3", " 3", "3 ", "0x10", "1e3", "--1"}) {
    EXPECT_THROW_MESSAGE(ParseInt64(bad, "--jobs"), std::invalid_argument,
                         std::string("--jobs: '") + bad + "' is not an integer");
  }
  EXPECT_THROW_MESSAGE(ParseInt64("99999999999999999999", "n"), std::invalid_argument,
                       "n: '99999999999999999999' is out of range [-9223372036854775808, 9223372036854775807]");
}

TEST(ParseUint64, NegativeAndTooLargeAreOutOfRange) {
  EXPECT_EQ(ParseUint64("18446744073709551615", "seed"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(ParseUint64("0", "seed"), 0u);
  EXPECT_THROW_MESSAGE(ParseUint64("-1", "--seed"), std::invalid_argument,
                       "--seed: '-1' is out of range [0, 18446744073709551615]");
  EXPECT_THROW_MESSAGE(ParseUint64("18446744073709551616", "--seed"), std::invalid_argument,
                       "--seed: '18446744073709551616' is out of range [0, 18446744073709551615]");
  EXPECT_THROW_MESSAGE(ParseUint64("1x", "seed"), std::invalid_argument, "seed: '1x' is not an integer");
  EXPECT_THROW_MESSAGE(ParseUint64("1.0", "seed"), std::invalid_argument, "seed: '1.0' is not an integer");
}

TEST(ParseInteger, NarrowTypesNameTheirOwnRange) {
  EXPECT_EQ(ParseInteger<int>("-2147483648", "--trees"), std::numeric_limits<int>::min());
  EXPECT_THROW_MESSAGE(ParseInteger<int>("2147483648", "--trees"), std::invalid_argument,
                       "--trees: '2147483648' is out of range [-2147483648, 2147483647]");
  EXPECT_EQ(ParseInteger<unsigned>("-0", "k"), 0u);
  EXPECT_THROW_MESSAGE(ParseInteger<unsigned>("-3", "k"), std::invalid_argument, "k: '-3' is out of range [0, 4294967295]");
}

TEST(OutOfRangeMessage, NamesTheBound) {
  EXPECT_EQ(OutOfRangeMessage("--candidates", "1000000000", 1, 100000),
            "--candidates: '1000000000' is out of range [1, 100000]");
}

}  // namespace
}  // namespace agpush::base
