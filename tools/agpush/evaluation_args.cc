#include "agpush/evaluation_args.h"

#include <cstdlib>

namespace agpush::cli {

std::string DefaultCacheDir() {
  if (const char* d = std::getenv("AGPUSH_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/agpush";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/agpush";
  return "";
}

EvaluationFlags::EvaluationFlags(Command* command, bool cross_validation)
    : descriptors_(defaults_.descriptors),
      importance_(learning::ToString(defaults_.cv.importance)),
      importance_kind_(learning::ToString(defaults_.cv.importance_kind)),
      forest_(learning::ToString(defaults_.forest.backend)),
      trials_(defaults_.cv.trials),
      folds_(defaults_.cv.folds),
      trees_(defaults_.forest.trees),
      seed_(defaults_.cv.seed) {
  CLI::App& app = command->app();
  app.add_option("--descriptors", descriptors_, "paper (Table II's 17 rows) or NAME,... (agpush describe --list)");
  command->AddInteger("--trials", &trials_, "CV repetitions with fresh folds and forests", 1, learning::kMaxTrials);
  if (cross_validation) command->AddInteger("--folds", &folds_, "k of the stratified k-fold CV", 2, learning::kMaxFolds);
  command->AddInteger("--trees", &trees_, "trees per forest", 1, learning::kMaxTrees);
  app.add_option("--forest", forest_, "agpush (default) or opencv-rtrees");
  command->AddInteger("--seed", &seed_, "master seed of folds and forests");
  command->AddInteger("--jobs", &jobs_, "worker threads; 0 = all cores", 0);
  if (cross_validation) {
    app.add_option("--importance", importance_,
                   "full: one extra fit on the whole dataset; all: averaged over every CV fit; none");
    app.add_option("--importance-kind", importance_kind_,
                   "permutation (out-of-bag, raw accuracy decrease) or impurity (MDI, sums to 1; agpush forest "
                   "only): which one ranks and is plotted; the CSV has both");
  }
  cache_option_ = app.add_option("--cache", cache_, "feature cache folder (default: $AGPUSH_CACHE_DIR, "
                                                    "$XDG_CACHE_HOME/agpush or ~/.cache/agpush)");
  app.add_flag("--no-cache", no_cache_, "compute every feature, read and write no cache");
  app.add_flag("--no-figures", no_figures_, "CSV and markdown only, no PNG");
}

bool EvaluationFlags::cache_chosen() const { return no_cache_ || cache_option_->count() > 0; }

pipeline::EvaluateOptions EvaluationFlags::Options() const {
  pipeline::EvaluateOptions o = defaults_;
  o.descriptors = descriptors_;
  o.cv.trials = trials_;
  o.cv.folds = folds_;
  o.forest.trees = trees_;
  o.cv.seed = seed_;
  o.cv.jobs = jobs_;
  o.features.jobs = jobs_;
  o.cv.importance = learning::ImportanceModeFromString(importance_);
  o.cv.importance_kind = learning::ImportanceKindFromString(importance_kind_);
  o.forest.backend = learning::ForestBackendFromString(forest_);
  o.features.cache_dir = no_cache_ ? "" : cache_option_->count() ? cache_ : DefaultCacheDir();
  o.Validate();
  return o;
}

pipeline::ProgressFn ProgressReporters::features() {
  return [this](std::size_t done, std::size_t total) {
    if (!features_) features_ = std::make_unique<Progress>(what_ + " features", "samples", total);
    if (done >= total) features_->Finish();
    else features_->Update(done);
  };
}

pipeline::DescriptorProgressFn ProgressReporters::descriptors() {
  return [this](std::size_t done, std::size_t total, const std::string& name) {
    if (!descriptors_ || done == 0) descriptors_ = std::make_unique<Progress>(what_ + " CV", "descriptors", total);
    if (done >= total) descriptors_->Finish();
    else descriptors_->Update(done, name);
  };
}

}  // namespace agpush::cli
