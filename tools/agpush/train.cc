#include "agpush/command.h"
#include "agpush/evaluation_args.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/learning/forest.h"
#include "agpush/pipeline/model/training.h"
#include "agpush/progress.h"

#include <iostream>

namespace agpush::cli {
namespace {

const char* kHelp =
    "Trains one descriptor's random forest on a whole dataset and saves it with what it was\n"
    "trained on (README, \"Model files\"): the label classifier by default, or a regression of\n"
    "--target forward_m|lateral_m|yaw_change_deg|tilt_deg|travel_m. Use it with predict and plan.\n";

}  // namespace

int RunTrain(const std::vector<std::string>& argv) {
  Command command("train", kHelp);
  CLI::App& app = command.app();
  pipeline::TrainOptions options;
  std::string dataset, out, forest = learning::ToString(options.forest.backend), cache;
  bool no_cache = false;
  int jobs = 0;
  const CLI::Option* dataset_option = app.add_option("--dataset", dataset, "the training dataset folder");
  const CLI::Option* descriptor_option = app.add_option("--descriptor", options.descriptor, "one descriptor name");
  app.add_option("--target", options.target, "label (default) or a regression target");
  const CLI::Option* out_option = app.add_option("--out", out, "the model file to write");
  command.AddInteger("--trees", &options.forest.trees, "trees (default 500)", 1, learning::kMaxTrees);
  app.add_option("--forest", forest, "agpush (default) or opencv-rtrees");
  command.AddInteger("--seed", &options.seed, "the forest's seed (default 1)");
  app.add_option("--exclude-object", options.exclude_objects, "leave this object's samples out (repeatable)");
  command.AddInteger("--jobs", &jobs, "worker threads; 0 = all cores", 0);
  const CLI::Option* cache_option = app.add_option("--cache", cache, "feature cache folder (as evaluate)");
  app.add_flag("--no-cache", no_cache, "compute every feature, read and write no cache");
  if (!command.Parse(argv)) return 0;
  Command::Require(dataset_option);
  Command::Require(descriptor_option);
  Command::Require(out_option);
  RefuseOutputOverInputs("train", "--out", out, {{"--dataset", dataset, InputPath::Kind::kDataset}});
  options.forest.backend = learning::ForestBackendFromString(forest);
  options.forest.threads = jobs;
  options.features.jobs = jobs;
  options.features.cache_dir = no_cache ? "" : cache_option->count() ? cache : DefaultCacheDir();
  ProgressReporters progress("train");
  const pipeline::Model model = pipeline::TrainModel(dataset, options, progress.features());
  pipeline::SaveModel(out, model);
  std::cerr << "agpush train: " << model.header.descriptor << " " << model.header.target << " model on "
            << model.header.samples << " samples -> " << out << "\n";
  return 0;
}

}  // namespace agpush::cli
