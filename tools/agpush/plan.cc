#include "agpush/cloud_file.h"
#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/model/planning.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace agpush::cli {
namespace {

const char* kHelp =
    "Chooses the push of a segmented object cloud (PCD, table frame) most likely to produce\n"
    "--goal, by a classification model from `agpush train`: candidate directions within +/-45\n"
    "degrees of +y, lateral offsets across the object's silhouette and several heights, each\n"
    "contact the first cloud point the push line meets. Writes OUT/plan.csv (every candidate,\n"
    "ranked) and OUT/plan.png (the best ones as arrows coloured by predicted outcome).\n";

}  // namespace

int RunPlan(const std::vector<std::string>& argv) {
  Command command("plan", kHelp);
  CLI::App& app = command.app();
  std::string model_path, cloud_path, goal, out = "plan";
  int candidates = 200;
  const CLI::Option* model_option = app.add_option("--model", model_path, "a classification model from agpush train");
  const CLI::Option* cloud_option = app.add_option("--cloud", cloud_path, "the segmented object cloud");
  const CLI::Option* goal_option = app.add_option("--goal", goal, "the outcome wanted, one of the model's classes");
  command.AddInteger("--candidates", &candidates, "about this many candidate pushes (default 200)", 1,
                     pipeline::kMaxCandidates);
  app.add_option("--out", out, "the output folder (default plan)");
  if (!command.Parse(argv)) return 0;
  Command::Require(model_option);
  Command::Require(cloud_option);
  Command::Require(goal_option);
  RefuseOutputOverInputs("plan", "--out", out, {{"--model", model_path}, {"--cloud", cloud_path}});
  const pipeline::PlanOptions options = pipeline::PlanOptions::ForCandidates(candidates);
  const pipeline::Model model = pipeline::LoadModel(model_path);
  const features::ObjectCloud cloud = LoadCloudToDescribe(cloud_path);
  const pipeline::Plan plan = pipeline::PlanPush(model, model_path, cloud, goal, options);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw std::runtime_error(out + ": cannot create: " + ec.message());
  base::WriteFileAtomically(out + "/plan.csv", pipeline::FormatPlanCsv(model, plan));
  pipeline::WritePlanPng(out + "/plan.png", model, cloud, plan);
  const pipeline::PushCandidate& best = plan.ranked.front();
  std::printf("best push for %s: contact (%.4f, %.4f, %.4f), direction (%.4f, %.4f), p = %.3f\n", goal.c_str(),
              best.contact_W.x(), best.contact_W.y(), best.contact_W.z(), best.direction_xy.x(), best.direction_xy.y(),
              best.probabilities[plan.goal]);
  std::fprintf(stderr, "agpush plan: %zu candidates scored (normals %.3f s, candidates %.3f s) -> %s/plan.csv\n",
               plan.ranked.size(), plan.normals_seconds, plan.scoring_seconds, out.c_str());
  return 0;
}

}  // namespace agpush::cli
