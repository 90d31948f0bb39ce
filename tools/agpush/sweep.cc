#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/progress.h"
#include "agpush/base/files.h"
#include "agpush/pipeline/sweep.h"
#include "agpush/pipeline/unseen_sweep.h"

#include <filesystem>
#include <iostream>
#include <optional>

namespace agpush::cli {
namespace {

// The progress bar of either kind of sweep, made on the first report.
std::function<void(const pipeline::SweepProgress&)> SweepBar(const std::string& name, std::unique_ptr<Progress>* bar) {
  return [name, bar](const pipeline::SweepProgress& p) {
    if (!*bar) *bar = std::make_unique<Progress>("sweep " + name, "cells", p.total);
    (*bar)->Update(p.done, p.cell);
  };
}

int Finish(const pipeline::SweepSummary& summary, const std::string& out, Progress* bar) {
  if (bar) bar->Finish();
  std::cerr << "agpush sweep: " << summary.cells << " cells (" << summary.computed << " computed, " << summary.reused
            << " already in " << out << "/sweep.csv)\n";
  return 0;
}

int RunUnseenSweep(const std::string& path, const std::string& out, const CLI::Option* out_option,
                   std::optional<int> jobs, bool cells, bool one_cell) {
  pipeline::UnseenSweep sweep = pipeline::LoadUnseenSweep(path);
  if (cells) {
    std::cout << sweep.cells() << "\n";
    return 0;
  }
  if (one_cell) throw std::invalid_argument("sweep: --cell: a sweep of kind unseen-objects runs its cells together (they share one training dataset)");
  if (jobs) sweep.evaluate.cv.jobs = sweep.evaluate.features.jobs = *jobs;
  Command::Require(out_option);
  RefuseOutputOverInputs("sweep", "--out", out, {{"SWEEP", path}});
  std::unique_ptr<Progress> bar;
  const auto summary = pipeline::RunUnseenSweep(sweep, out, SweepBar(sweep.name, &bar));
  return Finish(summary, out, bar.get());
}

}  // namespace

int RunSweep(const std::vector<std::string>& argv) {
  Command command("sweep",
                  "Evaluates every cell of the sweep's grid (README, \"Sweeps\"); a rerun skips the cells\n"
                  "already in OUT/sweep.csv. Writes OUT/sweep.csv and line plots (PNG).\n");
  CLI::App& app = command.app();
  std::string path, out;
  int jobs = 0;
  std::int64_t cell_index = 0;
  bool cells = false;
  const CLI::Option* path_option = app.add_option("SWEEP", path, "the sweep YAML");
  const CLI::Option* out_option = app.add_option("--out", out, "the sweep folder");
  const CLI::Option* jobs_option = command.AddInteger("--jobs", &jobs, "worker threads; 0 = all cores", 0);
  const CLI::Option* cell_option = command.AddInteger(
      "--cell", &cell_index, "compute only cell K (0-based) into OUT/cells/K.csv, as a Slurm array task (default: every cell)", std::int64_t{0});
  app.add_flag("--cells", cells, "print the number of cells");
  if (!command.Parse(argv)) return 0;
  if (path_option->count() == 0) {
    std::cout << app.help();
    return 1;
  }
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && pipeline::IsUnseenSweepText(base::ReadTextFile(path, "sweep"))) {
    return RunUnseenSweep(path, out, out_option, jobs_option->count() ? std::optional<int>(jobs) : std::nullopt, cells,
                          cell_option->count() > 0);
  }
  pipeline::Sweep sweep = pipeline::LoadSweep(path);
  if (cells) {
    std::cout << sweep.cells() << "\n";
    return 0;
  }
  std::optional<std::size_t> cell;
  if (cell_option->count()) {
    cell = static_cast<std::size_t>(cell_index);
  }
  if (jobs_option->count()) sweep.evaluate.cv.jobs = sweep.evaluate.features.jobs = jobs;
  Command::Require(out_option);
  RefuseOutputOverInputs("sweep", "--out", out, {{"SWEEP", path}});
  std::unique_ptr<Progress> bar;
  const auto summary = pipeline::RunSweep(sweep, out, SweepBar(sweep.name, &bar), cell);
  return Finish(summary, out, bar.get());
}

}  // namespace agpush::cli
