#include "agpush/subcommand_table.h"

#include "support/expect_throws_message.h"

#include <gtest/gtest.h>

#include <set>

namespace agpush::cli {
namespace {

// Pinned: users and scripts read it, and it was written by hand before the
// table generated it.
TEST(SubcommandTable, UsageListsEverySubcommandInItsOrder) {
  EXPECT_EQ(Usage(),
            "usage: agpush <subcommand> [options]\n"
            "\n"
            "subcommands:\n"
            "  paper      the main job: the paper's Table II in simulation, side by side\n"
            "  generate   simulate a scenario into a dataset folder\n"
            "  merge      join the shards of a dataset\n"
            "  convert    rewrite a dataset in the other storage layout (files or tar packs)\n"
            "  inspect    validate a dataset and print its object x label matrix\n"
            "  show       draw one sample (depth, cloud, push, path) or a sheet of samples per label\n"
            "  import-real  bring recorded Kinect pushes into the dataset layout\n"
            "  catalogue  import URDF objects as catalogue entries (mass, resting poses by physics)\n"
            "  describe   compute descriptors of an object cloud and a push\n"
            "  evaluate   random-forest evaluation of descriptors on a dataset\n"
            "  sweep      a grid of evaluations (octree depth, noise, dataset size, ...)\n"
            "  compare    simulated against real data: distributions, cloud statistics, sim<->real F1\n"
            "  train      train one descriptor's forest on a dataset and save it as a model file\n"
            "  predict    apply a model to a dataset, a cloud and trajectory, or a planned push\n"
            "  plan       choose the push of a cloud most likely to give an outcome, by a model\n"
            "  plan-eval  the planner's closed loop in the simulator, against random and oracle pushes\n"
            "\n"
            "  version    print the version and the git describe it was built from (also --version, -V)\n"
            "\n"
            "Run `agpush <subcommand> --help` (or -h) for its options and their defaults.\n");
}

TEST(SubcommandTable, NamesAreUniqueAndFound) {
  std::set<std::string> seen;
  for (const Subcommand& c : Subcommands()) {
    EXPECT_TRUE(seen.insert(c.name).second) << c.name;
    EXPECT_EQ(FindSubcommand(c.name), &c) << c.name;
    EXPECT_TRUE(c.run != nullptr || !c.actions.empty()) << c.name << " runs nothing";
  }
  EXPECT_EQ(FindSubcommand("--version"), FindSubcommand("version"));
  EXPECT_EQ(FindSubcommand("-V"), FindSubcommand("version"));
  EXPECT_EQ(FindSubcommand("frobnicate"), nullptr);
}

// --help prints and returns 0 with no other effect, so it shows that every
// listed subcommand and action reaches its own code.
int HelpExitCode(const Subcommand& c, std::vector<std::string> args, std::string* out) {
  args.push_back("--help");
  testing::internal::CaptureStdout();
  const int code = Dispatch(c, args);
  *out = testing::internal::GetCapturedStdout();
  return code;
}

TEST(SubcommandTable, EverySubcommandAndActionDispatches) {
  for (const Subcommand& c : Subcommands()) {
    std::string out;
    EXPECT_EQ(HelpExitCode(c, {}, &out), 0) << c.name;
    EXPECT_FALSE(out.empty()) << c.name;
    for (const Subcommand& action : c.actions) {
      EXPECT_EQ(HelpExitCode(c, {action.name}, &out), 0) << c.name << " " << action.name;
      EXPECT_NE(out.find("agpush " + c.name + " " + action.name), std::string::npos) << out;
    }
  }
}

TEST(SubcommandTable, CatalogueActions) {
  const Subcommand& catalogue = *FindSubcommand("catalogue");
  EXPECT_EQ(ActionsUsage(catalogue),
            "usage: agpush catalogue import URDF_OR_DIR... --out FILE.yaml [options]\n"
            "  import   catalogue entries from URDF objects: mass from the meshes, resting poses by physics\n");
  testing::internal::CaptureStdout();
  EXPECT_EQ(Dispatch(catalogue, {}), 1);  // no action: the usage, as for `agpush` alone
  EXPECT_EQ(testing::internal::GetCapturedStdout(), ActionsUsage(catalogue));
  EXPECT_THROW_MESSAGE(Dispatch(catalogue, {"export"}), std::invalid_argument,
                       "catalogue: unknown action 'export' (known: import)");
}

}  // namespace
}  // namespace agpush::cli
