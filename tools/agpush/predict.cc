#include "agpush/cloud_file.h"
#include "agpush/command.h"
#include "agpush/evaluation_args.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/features/push_action.h"
#include "agpush/pipeline/model/training.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace agpush::cli {
namespace {

const char* kHelp =
    "Applies a model from `agpush train` to every valid sample of --dataset, to one object\n"
    "cloud with its fingertip --trajectory, or to one cloud and a planned --push x,y,z,dx,dy\n"
    "(contact point and horizontal direction in the table frame; the point is snapped to the\n"
    "nearest cloud point, more than 2 cm away is an error). CSV to --out or stdout: id, the\n"
    "predicted label and one probability per class (regression: the value). On a labelled\n"
    "dataset it also prints accuracy and F1.\n";

// x,y,z,dx,dy.
std::pair<Eigen::Vector3d, Eigen::Vector2d> ParsePush(const std::string& text) {
  const auto f = base::SplitCsvLine(text);
  if (f.size() != 5) throw std::invalid_argument("--push: expected x,y,z,dx,dy, got '" + text + "'");
  double v[5];
  for (int i = 0; i < 5; ++i) v[i] = base::ParseDouble(f[static_cast<std::size_t>(i)], "--push");
  return {Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector2d(v[3], v[4])};
}

}  // namespace

int RunPredict(const std::vector<std::string>& argv) {
  Command command("predict", kHelp);
  CLI::App& app = command.app();
  std::string model_path, dataset, cloud_path, trajectory_path, push_text, out, cache;
  bool no_cache = false;
  const CLI::Option* model_option = app.add_option("--model", model_path, "a model file from agpush train");
  const CLI::Option* dataset_option = app.add_option("--dataset", dataset, "predict every valid sample");
  const CLI::Option* cloud_option = app.add_option("--cloud", cloud_path, "one segmented object cloud (PCD, table frame)");
  const CLI::Option* trajectory_option = app.add_option("--trajectory", trajectory_path, "its fingertip trajectory (CSV t,x,y,z)");
  const CLI::Option* push_option = app.add_option("--push", push_text, "or a planned push x,y,z,dx,dy");
  const CLI::Option* out_option = app.add_option("--out", out, "CSV file (written atomically); default stdout");
  const CLI::Option* cache_option = app.add_option("--cache", cache, "feature cache folder (as evaluate)");
  app.add_flag("--no-cache", no_cache, "compute every feature, read and write no cache");
  if (!command.Parse(argv)) return 0;
  Command::Require(model_option);
  const int inputs = (dataset_option->count() ? 1 : 0) + (cloud_option->count() ? 1 : 0);
  if (inputs != 1) throw std::invalid_argument("predict: give --dataset, or --cloud with --trajectory or --push");
  if (dataset_option->count() && (trajectory_option->count() || push_option->count())) {
    throw std::invalid_argument("predict: --trajectory and --push go with --cloud, not --dataset");
  }
  if (cloud_option->count() && trajectory_option->count() == push_option->count()) {
    throw std::invalid_argument("predict: --cloud needs exactly one of --trajectory and --push");
  }
  RefuseOutputOverInputs("predict", "--out", out,
                         {{"--model", model_path},
                          {"--dataset", dataset, InputPath::Kind::kDataset},
                          {"--cloud", cloud_path},
                          {"--trajectory", trajectory_path}});
  const pipeline::Model model = pipeline::LoadModel(model_path);
  pipeline::Predictions p;
  if (dataset_option->count()) {
    pipeline::FeatureTableOptions features;
    features.cache_dir = no_cache ? "" : cache_option->count() ? cache : DefaultCacheDir();
    p = pipeline::PredictDataset(model, model_path, dataset, features);
  } else {
    const features::ObjectCloud cloud = LoadCloudToDescribe(cloud_path);
    const features::DescriptorOptions options;
    features::DescriptorInput input;
    if (trajectory_option->count()) {
      input = features::PrepareDescriptorInput(cloud, features::LoadTrajectoryCsv(trajectory_path), std::nullopt,
                                               options.normals, options.push);
    } else {
      const auto [contact, direction] = ParsePush(push_text);
      input = features::PrepareCloudInput(cloud, options.normals);
      features::SetPush(features::PlannedPushAction(cloud, *input.tree, contact, direction, options.push), &input);
    }
    p = pipeline::PredictInput(model, model_path, input, std::filesystem::path(cloud_path).filename().string(), options);
  }
  const std::string csv = pipeline::FormatPredictionsCsv(model, p);
  if (out_option->count()) {
    base::WriteFileAtomically(out, csv);
    std::cerr << "agpush predict: " << p.ids.size() << " predictions -> " << out << "\n";
  } else {
    std::cout << csv;
  }
  for (const auto& s : p.skipped) std::cerr << "agpush predict: sample " << s.index << " skipped: " << s.reason << "\n";
  if (const auto score = pipeline::ScorePredictions(model.header, p)) {
    std::fprintf(stderr, "agpush predict: accuracy %.4f, F1 %.4f over %zu labelled samples", score->accuracy,
                 score->macro_f1, score->scored);
    if (score->unknown_class) {
      std::fprintf(stderr, ", of which %zu are of classes the model never saw (counted as errors)", score->unknown_class);
    }
    std::fprintf(stderr, "\n");
  }
  return 0;
}

}  // namespace agpush::cli
