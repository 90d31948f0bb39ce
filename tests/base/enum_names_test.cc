#include "agpush/base/enum_names.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

namespace agpush::base {
namespace {

enum class Colour { kRed, kGreen, kBlue };

constexpr EnumTable<Colour, 3> kColourNames = {
    {{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}}};

TEST(EnumNames, ToStringAndFromStringAreInverse) {
  for (const auto& [colour, word] : kColourNames) {
    EXPECT_EQ(EnumToString(kColourNames, colour), word);
    EXPECT_EQ(EnumFromString(kColourNames, word, "colour"), colour);
  }
  EXPECT_EQ(EnumWords(kColourNames), (std::vector<std::string>{"red", "green", "blue"}));
}

TEST(EnumNames, UnknownWordListsTheKnownOnes) {
  EXPECT_THROW_MESSAGE(EnumFromString(kColourNames, "mauve", "colour"), std::invalid_argument,
                       "unknown colour 'mauve' (known: red, green, blue)");
}

// A value outside the enum comes only from a bad cast: it is an error, not a
// placeholder word in an output file.
TEST(EnumNames, ValueOutsideTheEnumThrows) {
  EXPECT_THROW_MESSAGE(EnumToString(kColourNames, static_cast<Colour>(7)), std::invalid_argument,
                       "enum value 7 has no name");
}

}  // namespace
}  // namespace agpush::base
