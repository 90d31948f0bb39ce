#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/model/plan_evaluation.h"
#include "agpush/progress.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

namespace agpush::cli {
namespace {

const char* kHelp =
    "Closes the planner's loop in the simulator. Each trial draws a scene from SCENARIO with a\n"
    "seed the model was not trained on, renders and segments it (the cluster nearest the optical\n"
    "axis), plans with the model, and executes every candidate push in that scene. It reports how\n"
    "often the planned push reaches each goal, next to a random candidate and the oracle (any\n"
    "candidate succeeds). Writes OUT/plan-eval.csv, OUT/plan-eval-trials.csv and OUT/plan-eval.png.\n";

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void PrintSummary(const pipeline::PlanEvalResult& result, const std::vector<pipeline::PlanEvalRow>& rows) {
  std::printf("%-14s %7s %9s %9s %9s %12s\n", "goal", "trials", "planned", "random", "oracle", "planned|orc");
  for (const pipeline::PlanEvalRow& r : rows) {
    if (r.object != "all") continue;
    const auto rate = [](int k, int n) { return n ? static_cast<double>(k) / n : 0.0; };
    std::printf("%-14s %7d %9.3f %9.3f %9.3f %12.3f\n", r.goal.c_str(), r.trials, rate(r.planned, r.trials),
                rate(r.random, r.trials), rate(r.oracle, r.trials), rate(r.planned_when_oracle, r.oracle));
  }
  std::vector<double> plan, oracle;
  int failed = 0;
  for (const pipeline::PlanEvalTrial& t : result.trials) {
    failed += !t.failure.empty();
    if (!t.failure.empty()) continue;
    plan.push_back(t.plan_seconds);
    oracle.push_back(t.oracle_seconds);
  }
  std::fprintf(stderr,
               "agpush plan-eval: %zu trials (%d could not be planned on), seed %llu; per scene, median: planning "
               "%.3f s, oracle (every candidate executed) %.3f s\n",
               result.trials.size(), failed, static_cast<unsigned long long>(result.seed), Median(plan), Median(oracle));
}

}  // namespace

int RunPlanEval(const std::vector<std::string>& argv) {
  Command command("plan-eval", kHelp);
  CLI::App& app = command.app();
  std::string scenario_path, model_path, goal, out = "plan-eval";
  int candidates = 200;
  pipeline::PlanEvalOptions options;
  std::uint64_t seed = 0;
  app.add_option("scenario", scenario_path, "the scenario to draw scenes from")->required();
  const CLI::Option* model_option = app.add_option("--model", model_path, "a classification model from agpush train");
  const CLI::Option* goal_option = app.add_option("--goal", goal, "one of the model's classes, or all");
  command.AddInteger("--trials", &options.trials, "scenes (default 100); each is planned on for every goal", 1,
                     pipeline::kMaxPlanEvalTrials);
  const CLI::Option* seed_option = command.AddInteger("--seed", &seed, "the scenes' master seed, not the model's (default: the scenario's)");
  app.add_option("--object", options.objects, "only scenes of this object (repeatable)");
  app.add_flag("--allow-unseen", options.allow_unseen, "plan on objects the model was not trained on");
  command.AddInteger("--candidates", &candidates, "about this many candidate pushes (default 200)", 1,
                     pipeline::kMaxCandidates);
  command.AddInteger("--jobs", &options.jobs, "worker threads; 0 = all cores", 0);
  app.add_option("--out", out, "the output folder (default plan-eval)");
  if (!command.Parse(argv)) return 0;
  Command::Require(model_option);
  Command::Require(goal_option);
  RefuseOutputOverInputs("plan-eval", "--out", out, {{"SCENARIO", scenario_path}, {"--model", model_path}});
  if (seed_option->count()) options.seed = seed;
  if (goal != "all") options.goals = {goal};
  options.plan = pipeline::PlanOptions::ForCandidates(candidates);
  const pipeline::Scenario scenario = pipeline::LoadScenario(scenario_path);
  const pipeline::Model model = pipeline::LoadModel(model_path);
  std::unique_ptr<Progress> bar;
  const pipeline::PlanEvalResult result =
      pipeline::RunPlanEval(scenario, model, model_path, options, [&](std::size_t done, std::size_t total) {
        if (!bar) bar = std::make_unique<Progress>("plan-eval", "scenes", total);
        bar->Update(done);
      });
  if (bar) bar->Finish();
  const std::vector<pipeline::PlanEvalRow> rows = pipeline::SummarisePlanEval(result);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw std::runtime_error(out + ": cannot create: " + ec.message());
  base::WriteFileAtomically(out + "/plan-eval.csv", pipeline::FormatPlanEvalCsv(rows));
  base::WriteFileAtomically(out + "/plan-eval-trials.csv", pipeline::FormatPlanEvalTrialsCsv(result));
  pipeline::WritePlanEvalPng(out + "/plan-eval.png", result, rows);
  PrintSummary(result, rows);
  return 0;
}

}  // namespace agpush::cli
