#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/features/registry.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/progress.h"
#include "agpush/shard_environment.h"
#include "agpush/sim/labels.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace agpush::cli {
namespace {

const char* kHelp =
    "Generates the dataset SCENARIO describes into DIR (see README, \"Dataset format\").\n"
    "Rerunning the same command resumes a run that was interrupted. --shard I/N (zero-based)\n"
    "writes only the ids i with i mod N == I (with --layout tar: the packs p with p mod N == I,\n"
    "1000 ids each); without it, Slurm array and Kubernetes indexed-job\n"
    "variables choose the shard (README, \"Running on a cluster\").\n";

std::string LabelCounts(const pipeline::GenerateProgress& p) {
  std::string s;
  for (std::size_t c = 0; c < p.labels.size(); ++c) {
    if (c >= sim::PaperLabelOrder().size() && p.labels[c] == 0) continue;  // roll only when it occurs
    s += sim::ToString(sim::ClassLabels()[c]) + " " + std::to_string(p.labels[c]) + " ";
  }
  return s + "invalid " + std::to_string(p.invalid);
}

}  // namespace

std::optional<GenerateRequest> ParseGenerateArgs(const std::vector<std::string>& argv) {
  Command command("generate", kHelp);
  CLI::App& app = command.app();
  GenerateRequest r;
  std::string out, shard;
  std::uint64_t seed = 0;
  std::int64_t count = 0;
  const CLI::Option* scenario = app.add_option("SCENARIO", r.scenario_path, "a scenarios/*.yaml file");
  const CLI::Option* out_option = app.add_option("--out", out, "the dataset folder (created, or resumed)");
  const CLI::Option* seed_option = command.AddInteger("--seed", &seed, "master seed (default: the scenario's)");
  command.AddInteger("--jobs", &r.options.jobs, "worker threads; 0 = all cores", 0);
  const CLI::Option* shard_option = app.add_option("--shard", shard, "I/N: write the ids i with i mod N == I");
  const CLI::Option* count_option = command.AddInteger("--count", &count, "generate only the first N ids (default: all of the scenario's)", std::int64_t{0});
  std::string layout = "files";
  app.add_option("--layout", layout, "files (one file per sample file) or tar (packs/<NNNNN>.tar of 1000 samples)")
      ->capture_default_str();
  command.AddInteger("--pack-size", &r.options.pack_size, "samples per pack with --layout tar (default 1000)",
                     std::int64_t{1}, std::int64_t{pipeline::kMaxSamplesPerPack});
  app.add_option("--features", r.options.features,
                 "descriptors to compute and store per pack as samples are made (e.g. agosf-3,agvfh; see describe)");
  bool no_depth = false, profile = false;
  app.add_flag("--no-depth", no_depth, "write no depth PNGs");
  command.AddInteger("--png-compression", &r.options.png_compression, "depth PNG deflate level 0-9 (default 1)", 0, 9);
  app.add_flag("--profile", profile, "print where the run's time went");
  if (!command.Parse(argv)) return std::nullopt;
  if (scenario->count() == 0) throw std::invalid_argument("generate: missing SCENARIO (a scenarios/*.yaml file)");
  Command::Require(out_option);
  RefuseOutputOverInputs("generate", "--out", out, {{"SCENARIO", r.scenario_path}});
  r.options.out_dir = out;
  if (seed_option->count()) r.options.seed = seed;
  if (count_option->count()) r.options.count = count;
  r.options.write_depth = !no_depth;
  r.options.layout = LayoutFromFlag("generate", layout);
  if (!r.options.features.empty()) {
    try {
      features::ParseDescriptorList(r.options.features);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("generate: --features: ") + e.what());
    }
  }
  r.profile = profile;
  r.shard = shard_option->count() ? ShardFromFlag(shard) : ShardFromEnvironment();
  r.options.shard_index = r.shard.index;
  r.options.shard_count = r.shard.count;
  return r;
}

int RunGenerate(const std::vector<std::string>& argv) {
  const std::optional<GenerateRequest> request = ParseGenerateArgs(argv);
  if (!request) return 0;
  const pipeline::Scenario scenario = pipeline::LoadScenario(request->scenario_path);
  const pipeline::GenerateOptions& options = request->options;
  const ShardChoice& shard = request->shard;
  std::cerr << "agpush generate: " << scenario.name << " -> " << options.out_dir << ", shard " << shard.index << "/"
            << shard.count << " (" << shard.source << ")\n";

  std::unique_ptr<Progress> bar;
  const auto summary = pipeline::GenerateDataset(scenario, options, [&](const pipeline::GenerateProgress& p) {
    if (!bar) bar = std::make_unique<Progress>("generate", "samples", static_cast<std::size_t>(p.total));
    bar->Update(static_cast<std::size_t>(p.done), LabelCounts(p));
  });
  if (bar) bar->Finish(LabelCounts(summary.progress));
  std::cerr << "agpush generate: " << summary.progress.done << " samples in " << options.out_dir << " ("
            << summary.resumed << " already there";
  if (summary.restored) std::cerr << ", of which " << summary.restored << " had lost files, now restored";
  std::cerr << "), " << summary.progress.invalid << " invalid";
  for (const auto& [reason, n] : summary.invalid_reasons) std::cerr << ", " << reason << " " << n;
  std::cerr << "\n";
  if (request->profile) {
    const auto& p = summary.profile;
    const double total = std::max(p.total(), 1e-12);
    std::cerr << "profile (worker seconds, share):\n";
    for (const auto& [name, t] : {std::pair{"setup and model", p.setup}, {"physics", p.physics}, {"render + noise", p.render},
                                  {"depth PNG", p.depth_png}, {"back-projection", p.back_project},
                                  {"segmentation", p.segment}, {"cloud PCD", p.cloud_pcd}, {"CSVs and row", p.csv},
                                  {"describe", p.describe}}) {
      char line[128];
      std::snprintf(line, sizeof(line), "  %-18s %9.3f s %6.1f %%\n", name, t, 100 * t / total);
      std::cerr << line;
    }
  }
  return 0;
}

}  // namespace agpush::cli
