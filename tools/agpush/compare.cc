#include "agpush/evaluation_args.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/pipeline/evaluation/compare.h"

#include <iostream>

namespace agpush::cli {

int RunCompare(const std::vector<std::string>& argv) {
  Command command("compare",
                  "Compares a simulated with a real dataset: label distributions, cloud statistics per\n"
                  "object, and F1 trained on one and tested on the other. Writes OUT/report.md and PNGs.\n");
  CLI::App& app = command.app();
  std::string sim, real, out;
  const CLI::Option* sim_option = app.add_option("--sim", sim, "the simulated dataset");
  const CLI::Option* real_option = app.add_option("--real", real, "the real dataset (agpush import-real)");
  const CLI::Option* out_option = app.add_option("--out", out, "the report folder");
  const EvaluationFlags flags(&command, false);
  if (!command.Parse(argv)) return 0;
  pipeline::CompareOptions options;
  options.evaluate = flags.Options();
  options.evaluate.cv.importance = learning::ImportanceMode::kNone;
  options.figures = flags.figures();
  Command::Require(out_option);
  Command::Require(sim_option);
  Command::Require(real_option);
  RefuseOutputOverInputs("compare", "--out", out, {{"--sim", sim, InputPath::Kind::kDataset}, {"--real", real, InputPath::Kind::kDataset}});
  ProgressReporters progress("compare");
  const auto s = pipeline::RunCompare(sim, real, out, options, progress.features(),
                                      progress.descriptors());
  std::cerr << "agpush compare: " << s.sim_samples << " simulated and " << s.real_samples << " real samples; wrote " << out
            << "/report.md\n";
  return 0;
}

}  // namespace agpush::cli
