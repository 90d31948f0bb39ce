#include "agpush/command.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

namespace agpush::cli {
namespace {

struct Fixture {
  Command command{"frob", "Frobnicates.\n"};
  std::string out;
  int jobs = 0;
  bool quiet = false;
  std::vector<std::string> inputs;
  CLI::Option* out_option = nullptr;

  Fixture() {
    out_option = command.app().add_option("--out", out, "where");
    command.app().add_option("--jobs", jobs, "threads");
    command.app().add_flag("--quiet", quiet, "say less");
    command.app().add_option("INPUT", inputs, "inputs");
  }
};

TEST(Command, ParsesValuesFlagsAndPositionals) {
  Fixture f;
  ASSERT_TRUE(f.command.Parse({"a", "--out", "dir", "--jobs=3", "b", "--quiet"}));
  EXPECT_EQ(f.out, "dir");
  EXPECT_EQ(f.jobs, 3);
  EXPECT_TRUE(f.quiet);
  EXPECT_EQ(f.inputs, (std::vector<std::string>{"a", "b"}));
  EXPECT_NO_THROW(Command::Require(f.out_option));
}

TEST(Command, TheLastOfARepeatedFlagWins) {
  Fixture f;
  ASSERT_TRUE(f.command.Parse({"--jobs", "3", "--jobs", "4"}));
  EXPECT_EQ(f.jobs, 4);
}

TEST(Command, BadFlagsAreErrorsInAgpushsWords) {
  {
    Fixture f;
    EXPECT_THROW_MESSAGE(f.command.Parse({"--bogus", "1"}), std::invalid_argument, "frob: unknown option --bogus");
  }
  {
    Fixture f;
    EXPECT_THROW_MESSAGE(f.command.Parse({"--bogus=1"}), std::invalid_argument, "frob: unknown option --bogus");
  }
  {
    Fixture f;
    EXPECT_THROW_MESSAGE(f.command.Parse({"--out"}), std::invalid_argument, "frob: --out needs a value");
  }
  {
    Fixture f;
    EXPECT_THROW_MESSAGE(f.command.Parse({"--jobs", "many"}), std::invalid_argument,
                         ::testing::StartsWith("frob: "));
  }
  {
    Fixture f;
    ASSERT_TRUE(f.command.Parse({}));
    EXPECT_THROW_MESSAGE(Command::Require(f.out_option), std::invalid_argument, "missing required --out");
  }
}

TEST(Command, SurplusPositionalsAreErrors) {
  Command command("one", "Takes one.\n");
  std::string only;
  command.app().add_option("ONLY", only, "the one");
  EXPECT_THROW_MESSAGE(command.Parse({"a", "b"}), std::invalid_argument, "one: unexpected argument 'b'");
}

TEST(Command, HelpListsEveryFlagWithItsDescription) {
  Fixture f;
  testing::internal::CaptureStdout();
  EXPECT_FALSE(f.command.Parse({"--help"}));
  const std::string help = testing::internal::GetCapturedStdout();
  for (const char* text : {"Frobnicates.", "--out", "where", "--jobs", "threads", "--quiet", "say less", "--help"}) {
    EXPECT_NE(help.find(text), std::string::npos) << text << " in\n" << help;
  }
}

TEST(Command, DashHIsHelpAndHelpShowsDefaultsUnlessTheTextStatesOne) {
  Fixture f;
  std::string seed = "7";
  f.command.app().add_option("--seed", seed, "the seed (default: the scenario's)");
  testing::internal::CaptureStdout();
  EXPECT_FALSE(f.command.Parse({"-h"}));
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_NE(help.find("--jobs INT=0"), std::string::npos) << help;
  EXPECT_NE(help.find("-h,--help"), std::string::npos) << help;
  EXPECT_NE(help.find("--seed TEXT "), std::string::npos) << help;
  EXPECT_EQ(help.find("=7"), std::string::npos) << help;
}

}  // namespace
}  // namespace agpush::cli
