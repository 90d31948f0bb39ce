#include "agpush/evaluation_args.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/generation/embedded_scenarios.h"
#include "agpush/pipeline/evaluation/regression.h"
#include "agpush/pipeline/evaluation/report.h"
#include "agpush/pipeline/generation/generator.h"

#include <chrono>
#include <iostream>

namespace agpush::cli {
namespace {

// Each seed is a whole generation and evaluation (about 30 s).
constexpr int kMaxSeeds = 100;

const char* kHelp =
    "The main job: generates the paper's scenario (built in; scenarios/paper.yaml), evaluates\n"
    "the 17 descriptors of Table II with 10 x 10 CV and prints them next to the paper's F1.\n"
    "--seeds N repeats the generation with N seeds and reports mean +/- sd. Writes OUT\n"
    "(default agpush-paper): dataset*/ and, per seed, results; OUT/report.md compares all.\n"
    "--regression adds the 17 descriptors' regression of forward_m and yaw_change_deg on the\n"
    "same folds (OUT/results*/regression.md), timed separately.\n";

}  // namespace

int RunPaper(const std::vector<std::string>& argv) {
  Command command("paper", kHelp);
  CLI::App& app = command.app();
  std::string out = "agpush-paper", scenario_path;
  int seeds = 1;
  bool regression = false;
  app.add_option("--out", out, "the output folder (default agpush-paper)");
  command.AddInteger("--seeds", &seeds, "repeat generation with N seeds and report mean +/- sd", 1, kMaxSeeds);
  const CLI::Option* scenario_option =
      app.add_option("--scenario", scenario_path, "a scenario file instead of the built-in scenarios/paper.yaml");
  app.add_flag("--regression", regression, "also regress forward_m and yaw_change_deg (off by default)");
  const EvaluationFlags flags(&command, true);
  if (!command.Parse(argv)) return 0;
  RefuseOutputOverInputs("paper", "--out", out, {{"--scenario", scenario_path}});
  const auto start = std::chrono::steady_clock::now();
  const pipeline::Scenario scenario =
      scenario_option->count() ? pipeline::LoadScenario(scenario_path) : pipeline::EmbeddedPaperScenario();
  pipeline::EvaluateOptions options = flags.Options();
  // The paper run keeps its own cache beside its datasets unless told otherwise.
  if (!flags.cache_chosen()) options.features.cache_dir = out + "/.feature-cache";

  std::vector<pipeline::EvaluationReport> reports;
  double regression_seconds = 0;
  for (int k = 0; k < seeds; ++k) {
    const std::uint64_t seed = scenario.seed + static_cast<std::uint64_t>(k);
    const std::string suffix = seeds > 1 ? "-seed" + std::to_string(seed) : "";
    pipeline::GenerateOptions g;
    g.out_dir = out + "/dataset" + suffix;
    g.seed = seed;
    g.jobs = options.cv.jobs;
    std::cerr << "agpush paper: generating " << scenario.name << " (seed " << seed << ") into " << g.out_dir << "\n";
    std::unique_ptr<Progress> bar;
    pipeline::GenerateDataset(scenario, g, [&](const pipeline::GenerateProgress& p) {
      if (!bar) bar = std::make_unique<Progress>("paper generate", "samples", static_cast<std::size_t>(p.total));
      bar->Update(static_cast<std::size_t>(p.done));
    });
    if (bar) bar->Finish();
    ProgressReporters progress("paper");
    reports.push_back(pipeline::EvaluateDataset(g.out_dir, options, progress.features(), progress.descriptors()));
    pipeline::WriteEvaluationOutputs(reports.back(), out + "/results" + suffix, flags.figures());
    if (regression) {
      ProgressReporters regression_progress("paper regression");
      const pipeline::RegressionReport r = pipeline::EvaluateRegression(
          g.out_dir, {"forward_m", "yaw_change_deg"}, options, {}, regression_progress.descriptors());
      pipeline::WriteRegressionOutputs(r, out + "/results" + suffix, flags.figures());
      regression_seconds += r.seconds;
      std::cout << pipeline::FormatRegressionMarkdown(r);
    }
  }
  base::WriteFileAtomically(out + "/report.md", pipeline::FormatReportMarkdown(reports));
  std::cout << pipeline::FormatResultsTable(reports);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "agpush paper: " << out << "/report.md (" << static_cast<int>(seconds) << " s";
  if (regression) std::cerr << ", of which " << static_cast<int>(regression_seconds) << " s regression CV";
  std::cerr << ")\n";
  return 0;
}

}  // namespace agpush::cli
