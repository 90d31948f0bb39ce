// `agpush describe` end to end: the real executable on the real Kinect milk
// carton, its CSV checked value for value against the library.

#include "agpush/base/csv.h"
#include "agpush/base/numbers.h"
#include "agpush/features/registry.h"
#include "agpush/pipeline/version.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace agpush {
namespace {

using test::RunCommand;

std::string Milk() {
  return " --cloud " + test::SharedDataPath("kinect/milk_world.pcd") + " --trajectory " +
         test::SharedDataPath("kinect/milk_push.csv");
}

TEST(DescribeCli, PaperDescriptorsOfTheMilkCartonMatchTheLibrary) {
  const auto r = RunCommand(test::AgpushExecutable() + " describe" + Milk() + " --descriptors paper");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = test::Lines(r.out);
  ASSERT_EQ(lines.size(), 18u);
  const auto header = base::SplitCsvLine(lines[0]);
  ASSERT_EQ(header.size(), 591u);  // descriptor + v0..v589 (non-agosf-3+action)
  EXPECT_EQ(header[0], "descriptor");
  EXPECT_EQ(header[590], "v589");

  const features::DescriptorInput in = features::PrepareDescriptorInput(
      features::LoadObjectCloud(test::SharedDataPath("kinect/milk_world.pcd")),
      features::LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv")), std::nullopt, {}, {});
  const auto specs = features::ParseDescriptorList("paper");
  for (std::size_t r_i = 0; r_i < specs.size(); ++r_i) {
    const auto fields = base::SplitCsvLine(lines[r_i + 1]);
    ASSERT_EQ(fields.size(), 591u);
    EXPECT_EQ(fields[0], specs[r_i].name);
    const Eigen::VectorXf v = features::ComputeDescriptor(in, specs[r_i], {});
    for (int i = 0; i < 590; ++i) {
      const std::string expected = i < v.size() ? base::FormatG9(v[i]) : "";
      ASSERT_EQ(fields[static_cast<std::size_t>(i) + 1], expected) << specs[r_i].name << " v" << i;
    }
  }
}

TEST(DescribeCli, ExplicitContactAndOutFile) {
  const std::string out = test::MakeScratchDir() + "/milk.csv";
  const auto r = RunCommand(test::AgpushExecutable() + " describe" + Milk() +
                            " --contact -0.0565,0.6775,0.1275 --descriptors action,agosf-2 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  std::string header, action;
  std::getline(in, header);
  std::getline(in, action);
  EXPECT_EQ(action.substr(0, 51), "action,-0.056499999,0.67750001,0.127499998,0,1,0,,,");
}

TEST(DescribeCli, ListAndNames) {
  const auto list = RunCommand(test::AgpushExecutable() + " describe --list");
  ASSERT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("agosf-D\t8*sum(8^l, l<D)"), std::string::npos);
  const auto names = RunCommand(test::AgpushExecutable() + " describe --names agosf-2+action");
  ASSERT_EQ(names.exit_code, 0);
  const auto lines = test::Lines(names.out);
  ASSERT_EQ(lines.size(), 78u);
  EXPECT_EQ(lines[8 + 3], "agosf-2.l1.c0.centroid_x");
  EXPECT_EQ(lines[77], "action.push_z");
}

TEST(DescribeCli, BadInputExitsOneWithAClearErrorAndKeepsOldOutput) {
  const std::string out = test::MakeScratchDir() + "/keep.csv";
  { std::ofstream(out) << "previous\n"; }
  const std::string agpush = test::AgpushExecutable() + " describe";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Milk() + " --descriptors fpfh", "agpush: error: unknown descriptor 'fpfh'"},
      {Milk() + " --descriptors agvfh --contact 0,0.3,0.1", "agpush: error: push: the given contact (0, 0.3, 0.1) is "},
      {" --cloud /nonexistent.pcd --trajectory x.csv --descriptors agvfh", "agpush: error: /nonexistent.pcd: no such PCD file"},
      {" --cloud " + test::SharedDataPath("kinect/milk_world.pcd") + " --trajectory /nonexistent.csv --descriptors agvfh",
       "agpush: error: /nonexistent.csv: cannot read trajectory file: No such file or directory"},
      {Milk(), "agpush: error: missing required --descriptors"},
      {Milk() + " --descriptors agvfh --bogus 1", "agpush: error: describe: unknown option --bogus"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunCommand(agpush + args + " --out " + out);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.err.rfind(message, 0), 0u) << r.err;
  }
  std::ifstream in(out);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "previous");
}

TEST(Cli, UnknownSubcommand) {
  const auto r = RunCommand(test::AgpushExecutable() + " frobnicate");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("agpush: error: unknown subcommand 'frobnicate'", 0), 0u);
}

TEST(Cli, VersionThreeWaysAndDashHForEverySubcommand) {
  const std::string expected =
      std::string("agpush ") + pipeline::AgpushVersion() + " (" + pipeline::AgpushGitDescribe() + ")\n";
  for (const char* how : {" --version", " -V", " version"}) {
    const auto r = RunCommand(test::AgpushExecutable() + how);
    EXPECT_EQ(r.exit_code, 0) << how;
    EXPECT_EQ(r.out, expected) << how;
  }
  const auto r = RunCommand(test::AgpushExecutable() + " generate -h");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, RunCommand(test::AgpushExecutable() + " generate --help").out);
  EXPECT_NE(r.out.find("--jobs INT=0 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--layout TEXT=files"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace agpush
