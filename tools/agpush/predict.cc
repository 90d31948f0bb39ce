#include "agpush/cloud_file.h"
#include "agpush/command.h"
#include "agpush/evaluation_args.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/pipeline/model/push_input.h"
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
pipeline::PlannedPush ParsePush(const std::string& text) {
  const auto f = base::SplitCsvLine(text);
  if (f.size() != 5) throw std::invalid_argument("--push: expected x,y,z,dx,dy, got '" + text + "'");
  double v[5];
  for (int i = 0; i < 5; ++i) v[i] = base::ParseDouble(f[static_cast<std::size_t>(i)], "--push");
  return {Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector2d(v[3], v[4])};
}

// The flags' values, and their options (to ask whether each was given).
struct PredictFlags {
  std::string model_path, dataset, cloud_path, trajectory_path, push_text, out, cache;
  bool no_cache = false;
  const CLI::Option* model_option = nullptr;
  const CLI::Option* dataset_option = nullptr;
  const CLI::Option* cloud_option = nullptr;
  const CLI::Option* trajectory_option = nullptr;
  const CLI::Option* push_option = nullptr;
  const CLI::Option* out_option = nullptr;
  const CLI::Option* cache_option = nullptr;
};

void AddPredictFlags(CLI::App& app, PredictFlags* f) {
  f->model_option = app.add_option("--model", f->model_path, "a model file from agpush train");
  f->dataset_option = app.add_option("--dataset", f->dataset, "predict every valid sample");
  f->cloud_option = app.add_option("--cloud", f->cloud_path, "one segmented object cloud (PCD, table frame)");
  f->trajectory_option = app.add_option("--trajectory", f->trajectory_path, "its fingertip trajectory (CSV t,x,y,z)");
  f->push_option = app.add_option("--push", f->push_text, "or a planned push x,y,z,dx,dy");
  f->out_option = app.add_option("--out", f->out, "CSV file (written atomically); default stdout");
  f->cache_option = app.add_option("--cache", f->cache, "feature cache folder (as evaluate)");
  app.add_flag("--no-cache", f->no_cache, "compute every feature, read and write no cache");
}

// One input, --dataset or --cloud with one push, and no output over it.
void CheckPredictFlags(const PredictFlags& f) {
  Command::Require(f.model_option);
  const int inputs = (f.dataset_option->count() ? 1 : 0) + (f.cloud_option->count() ? 1 : 0);
  if (inputs != 1) throw std::invalid_argument("predict: give --dataset, or --cloud with --trajectory or --push");
  if (f.dataset_option->count() && (f.trajectory_option->count() || f.push_option->count())) {
    throw std::invalid_argument("predict: --trajectory and --push go with --cloud, not --dataset");
  }
  if (f.cloud_option->count() && f.trajectory_option->count() == f.push_option->count()) {
    throw std::invalid_argument("predict: --cloud needs exactly one of --trajectory and --push");
  }
  RefuseOutputOverInputs("predict", "--out", f.out,
                         {{"--model", f.model_path},
                          {"--dataset", f.dataset, InputPath::Kind::kDataset},
                          {"--cloud", f.cloud_path},
                          {"--trajectory", f.trajectory_path}});
}

// --cloud with its --trajectory or planned --push, named after the cloud file.
pipeline::Predictions PredictCloud(const pipeline::Model& model, const PredictFlags& f) {
  const features::ObjectCloud cloud = LoadCloudToDescribe(f.cloud_path);
  const features::DescriptorOptions options;
  const features::DescriptorInput input =
      f.trajectory_option->count()
          ? pipeline::PreparePushInput(cloud, features::LoadTrajectoryCsv(f.trajectory_path), std::nullopt, options)
          : pipeline::PreparePushInput(cloud, ParsePush(f.push_text), options);
  const std::string id = std::filesystem::path(f.cloud_path).filename().string();
  return pipeline::PredictInput(model, f.model_path, input, id, options);
}

pipeline::Predictions Predict(const pipeline::Model& model, const PredictFlags& f) {
  if (!f.dataset_option->count()) return PredictCloud(model, f);
  pipeline::FeatureTableOptions features;
  features.cache_dir = f.no_cache ? "" : f.cache_option->count() ? f.cache : DefaultCacheDir();
  return pipeline::PredictDataset(model, f.model_path, f.dataset, features);
}

void WritePredictions(const pipeline::Model& model, const pipeline::Predictions& p, const PredictFlags& f) {
  const std::string csv = pipeline::FormatPredictionsCsv(model, p);
  if (f.out_option->count()) {
    base::WriteFileAtomically(f.out, csv);
    std::cerr << "agpush predict: " << p.ids.size() << " predictions -> " << f.out << "\n";
  } else {
    std::cout << csv;
  }
}

// On a labelled dataset only (ScorePredictions says when).
void PrintScore(const pipeline::ModelHeader& header, const pipeline::Predictions& p) {
  const auto score = pipeline::ScorePredictions(header, p);
  if (!score) return;
  std::fprintf(stderr, "agpush predict: accuracy %.4f, F1 %.4f over %zu labelled samples", score->accuracy,
               score->macro_f1, score->scored);
  if (score->unknown_class) {
    std::fprintf(stderr, ", of which %zu are of classes the model never saw (counted as errors)", score->unknown_class);
  }
  std::fprintf(stderr, "\n");
}

}  // namespace

int RunPredict(const std::vector<std::string>& argv) {
  Command command("predict", kHelp);
  PredictFlags flags;
  AddPredictFlags(command.app(), &flags);
  if (!command.Parse(argv)) return 0;
  CheckPredictFlags(flags);
  const pipeline::Model model = pipeline::LoadModel(flags.model_path);
  const pipeline::Predictions p = Predict(model, flags);
  WritePredictions(model, p, flags);
  for (const auto& s : p.skipped) std::cerr << "agpush predict: sample " << s.index << " skipped: " << s.reason << "\n";
  PrintScore(model.header, p);
  return 0;
}

}  // namespace agpush::cli
