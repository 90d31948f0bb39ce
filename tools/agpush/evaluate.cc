#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/evaluation_args.h"

#include "agpush/base/csv.h"
#include "agpush/pipeline/evaluation/regression.h"
#include "agpush/pipeline/evaluation/report.h"
#include "agpush/progress.h"

#include <iostream>

namespace agpush::cli {
namespace {

const char* kHelp =
    "Random-forest evaluation of descriptors with the paper's metric (README, \"Learning\").\n"
    "--group-by object holds each object out in turn (generalisation to unseen objects);\n"
    "--train/--test trains on one dataset and tests on another, without CV. Writes\n"
    "OUT/results.csv, OUT/confusion/, OUT/importance/ and OUT/report.md. --target NAME[,NAME]\n"
    "regresses a continuous outcome instead (forward_m, lateral_m, yaw_change_deg, tilt_deg,\n"
    "travel_m) on the same folds: OUT/regression.csv, OUT/regression.md, OUT/scatter/.\n";

}  // namespace

int RunEvaluate(const std::vector<std::string>& argv) {
  Command command("evaluate", kHelp);
  CLI::App& app = command.app();
  std::string dataset, train, test, out, group_by, target;
  const CLI::Option* dataset_option = app.add_option("--dataset", dataset, "the dataset folder to cross-validate on");
  const CLI::Option* train_option = app.add_option("--train", train, "train on this dataset ...");
  const CLI::Option* test_option = app.add_option("--test", test, "... and test on this one, without CV");
  const CLI::Option* out_option = app.add_option("--out", out, "the results folder");
  const CLI::Option* group_option =
      app.add_option("--group-by", group_by, "object|pose|push_category: leave one group out in turn");
  const CLI::Option* target_option = app.add_option(
      "--target", target, "regress NAME[,NAME] (forward_m, lateral_m, yaw_change_deg, tilt_deg, travel_m) instead");
  const EvaluationFlags flags(&command, true);
  if (!command.Parse(argv)) return 0;
  pipeline::EvaluateOptions options = flags.Options();
  Command::Require(out_option);
  const bool train_test = train_option->count() || test_option->count();
  if (train_test && dataset_option->count()) {
    throw std::invalid_argument("evaluate: give --dataset, or --train and --test, not both");
  }
  if (group_option->count()) {
    if (train_test) throw std::invalid_argument("evaluate: --group-by is a CV protocol; it does not combine with --train/--test");
    options.protocol = pipeline::Protocol::kGroupedCv;
    options.group_by = group_by;
  }
  if (train_test) {
    Command::Require(train_option);
    Command::Require(test_option);
  } else {
    Command::Require(dataset_option);
  }
  RefuseOutputOverInputs("evaluate", "--out", out,
                         {{"--dataset", dataset, InputPath::Kind::kDataset}, {"--train", train, InputPath::Kind::kDataset}, {"--test", test, InputPath::Kind::kDataset}});
  EnsureWritableFolder("evaluate", "--out", out);
  ProgressReporters progress("evaluate");
  if (target_option->count()) {
    if (train_test || group_option->count()) {
      throw std::invalid_argument("evaluate: --target runs the repeated CV on --dataset; it does not combine with "
                                  "--train/--test or --group-by");
    }
    const pipeline::RegressionReport report = pipeline::EvaluateRegression(
        dataset, base::SplitCsvLine(target), options, progress.features(), progress.descriptors());
    pipeline::WriteRegressionOutputs(report, out, flags.figures());
    std::cout << pipeline::FormatRegressionMarkdown(report);
    std::cerr << "agpush evaluate: wrote " << out << "/regression.md\n";
    return 0;
  }
  const pipeline::EvaluationReport report =
      train_test ? pipeline::EvaluateTrainTest(train, test, options, progress.features(), progress.descriptors())
                 : pipeline::EvaluateDataset(dataset, options, progress.features(), progress.descriptors());
  pipeline::WriteEvaluationOutputs(report, out, flags.figures());
  std::cout << pipeline::FormatResultsTable({report});
  std::cerr << "agpush evaluate: wrote " << out << "/report.md\n";
  return 0;
}

}  // namespace agpush::cli
