#include "agpush/subcommand_table.h"

#include "agpush/subcommands.h"

#include "agpush/base/names.h"
#include "agpush/pipeline/version.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace agpush::cli {
namespace {

// Most subcommands have just these three; the few with more set the rest after.
Subcommand Leaf(std::string name, std::string summary, RunFunction run) {
  Subcommand c;
  c.name = std::move(name);
  c.summary = std::move(summary);
  c.run = run;
  return c;
}

int RunVersion(const std::vector<std::string>&) {
  std::cout << "agpush " << pipeline::AgpushVersion() << " (" << pipeline::AgpushGitDescribe() << ")\n";
  return 0;
}

Subcommand Catalogue() {
  Subcommand c = Leaf("catalogue", "import URDF objects as catalogue entries (mass, resting poses by physics)", nullptr);
  c.actions = {Leaf("import", "catalogue entries from URDF objects: mass from the meshes, resting poses by physics",
                    RunCatalogueImport)};
  c.actions_synopsis = "catalogue import URDF_OR_DIR... --out FILE.yaml [options]";
  return c;
}

Subcommand Version() {
  Subcommand v = Leaf("version", "print the version and the git describe it was built from (also --version, -V)",
                      RunVersion);
  v.aliases = {"--version", "-V"};
  v.after_gap = true;
  return v;
}

std::vector<Subcommand> AllSubcommands() {
  return {
      Leaf("paper", "the main job: the paper's Table II in simulation, side by side", RunPaper),
      Leaf("generate", "simulate a scenario into a dataset folder", RunGenerate),
      Leaf("merge", "join the shards of a dataset", RunMerge),
      Leaf("convert", "rewrite a dataset in the other storage layout (files or tar packs)", RunConvert),
      Leaf("inspect", "validate a dataset and print its object x label matrix", RunInspect),
      Leaf("show", "draw one sample (depth, cloud, push, path) or a sheet of samples per label", RunShow),
      Leaf("import-real", "bring recorded Kinect pushes into the dataset layout", RunImportReal),
      Catalogue(),
      Leaf("describe", "compute descriptors of an object cloud and a push", RunDescribe),
      Leaf("evaluate", "random-forest evaluation of descriptors on a dataset", RunEvaluate),
      Leaf("sweep", "a grid of evaluations (octree depth, noise, dataset size, ...)", RunSweep),
      Leaf("compare", "simulated against real data: distributions, cloud statistics, sim<->real F1", RunCompare),
      Leaf("train", "train one descriptor's forest on a dataset and save it as a model file", RunTrain),
      Leaf("predict", "apply a model to a dataset, a cloud and trajectory, or a planned push", RunPredict),
      Leaf("plan", "choose the push of a cloud most likely to give an outcome, by a model", RunPlan),
      Leaf("plan-eval", "the planner's closed loop in the simulator, against random and oracle pushes", RunPlanEval),
      Version(),
  };
}

// "  name      summary": the summaries start at `column`, or two spaces after
// a longer name.
std::string Listing(const std::vector<Subcommand>& commands, std::size_t column) {
  std::string text;
  for (const Subcommand& c : commands) {
    if (c.after_gap) text += "\n";
    text += "  " + c.name + std::string(std::max<std::size_t>(2, column - std::min(column, c.name.size())), ' ') +
            c.summary + "\n";
  }
  return text;
}

std::vector<std::string> Names(const std::vector<Subcommand>& commands) {
  std::vector<std::string> names;
  for (const Subcommand& c : commands) names.push_back(c.name);
  return names;
}

}  // namespace

const std::vector<Subcommand>& Subcommands() {
  static const std::vector<Subcommand> kSubcommands = AllSubcommands();
  return kSubcommands;
}

const Subcommand* FindSubcommand(const std::string& word) {
  for (const Subcommand& c : Subcommands()) {
    if (c.name == word || std::find(c.aliases.begin(), c.aliases.end(), word) != c.aliases.end()) return &c;
  }
  return nullptr;
}

std::string Usage() {
  return "usage: agpush <subcommand> [options]\n"
         "\n"
         "subcommands:\n" +
         Listing(Subcommands(), 11) +
         "\n"
         "Run `agpush <subcommand> --help` (or -h) for its options and their defaults.\n";
}

std::string ActionsUsage(const Subcommand& command) {
  return "usage: agpush " + command.actions_synopsis + "\n" + Listing(command.actions, 9);
}

int Dispatch(const Subcommand& command, const std::vector<std::string>& args) {
  if (command.actions.empty()) return command.run(args);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << ActionsUsage(command);
    return args.empty() ? 1 : 0;
  }
  for (const Subcommand& action : command.actions) {
    if (action.name == args[0]) return Dispatch(action, std::vector<std::string>(args.begin() + 1, args.end()));
  }
  throw std::invalid_argument(command.name + ": unknown action '" + args[0] + "' (known: " +
                              base::JoinNames(Names(command.actions)) + ")");
}

}  // namespace agpush::cli
