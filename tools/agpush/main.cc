#include "agpush/subcommands.h"

#include "agpush/pipeline/version.h"

#include <malloc.h>

#include <csignal>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <utility>

namespace {

const char* kUsage =
    "usage: agpush <subcommand> [options]\n"
    "\n"
    "subcommands:\n"
    "  paper      the main job: the paper's Table II in simulation, side by side\n"
    "  generate   simulate a scenario into a dataset folder\n"
    "  merge      join the shards of a dataset\n"
    "  convert    rewrite a dataset in the other storage layout (files or tar packs)\n"
    "  inspect    validate a dataset and print its object x label matrix\n"
    "  show       draw one sample (depth, cloud, push, path) or a sheet of samples per label\n"
    "  import-real  bring recorded Kinect pushes into the dataset layout\n"
    "  catalogue  import URDF objects as catalogue entries (mass, resting poses by physics)\n"
    "  describe   compute descriptors of an object cloud and a push\n"
    "  evaluate   random-forest evaluation of descriptors on a dataset\n"
    "  sweep      a grid of evaluations (octree depth, noise, dataset size, ...)\n"
    "  compare    simulated against real data: distributions, cloud statistics, sim<->real F1\n"
    "  train      train one descriptor's forest on a dataset and save it as a model file\n"
    "  predict    apply a model to a dataset, a cloud and trajectory, or a planned push\n"
    "  plan       choose the push of a cloud most likely to give an outcome, by a model\n"
    "  plan-eval  the planner's closed loop in the simulator, against random and oracle pushes\n"
    "\n"
    "  version    print the version and the git describe it was built from (also --version, -V)\n"
    "\n"
    "Run `agpush <subcommand> --help` (or -h) for its options and their defaults.\n";

// Library errors name options fields; the user typed flags.
std::string InFlagTerms(std::string message) {
  static const std::pair<const char*, const char*> kFields[] = {
      {"GenerateOptions::out_dir is empty", "--out is required"},
      {"ImportOptions::out_dir is empty", "--out is required"},
      {"GenerateOptions::jobs", "--jobs"},
      {"GenerateOptions::count", "--count"},
      {"GenerateOptions::png_compression", "--png-compression"},
      {"FeatureTableOptions::jobs", "--jobs"},
      {"EvaluateOptions::group_by", "--group-by"},
      {"CvOptions::importance_kind impurity", "--importance-kind impurity"},
      {"RunSweep's only_cell", "--cell"},
      {"SheetOptions::per_label", "--per-label"},
  };
  for (const auto& [field, flag] : kFields) {
    for (auto at = message.find(field); at != std::string::npos; at = message.find(field, at)) {
      message.replace(at, std::string(field).size(), flag);
    }
  }
  return message;
}

}  // namespace

namespace {

// glibc serves blocks above its mmap threshold with fresh mappings and hands
// freed memory back to the kernel, so a block allocated and freed again and
// again is page-faulted in again each time. Both are per sample here (depth
// images and clouds of 1–5 MB) and per mesh: assimp's OBJ reader allocates
// and fills a 16 MB stream buffer for every file. Keeping blocks up to 32 MB
// in the heap and 64 MB of free memory before trimming cut mesh loading on
// scenarios/random.yaml from 0.44 to 0.33 s; the heap stays bounded by the
// largest working set, whatever the sample count.
void KeepLargeBlocks() {
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 64 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  KeepLargeBlocks();
  const std::map<std::string, std::function<int(const std::vector<std::string>&)>> commands = {
      {"catalogue", agpush::cli::RunCatalogue},
      {"compare", agpush::cli::RunCompare},
      {"describe", agpush::cli::RunDescribe},
      {"evaluate", agpush::cli::RunEvaluate},
      {"paper", agpush::cli::RunPaper},
      {"show", agpush::cli::RunShow},
      {"sweep", agpush::cli::RunSweep},
      {"generate", agpush::cli::RunGenerate},
      {"import-real", agpush::cli::RunImportReal},
      {"inspect", agpush::cli::RunInspect},
      {"merge", agpush::cli::RunMerge},
      {"convert", agpush::cli::RunConvert},
      {"train", agpush::cli::RunTrain},
      {"predict", agpush::cli::RunPredict},
      {"plan", agpush::cli::RunPlan},
      {"plan-eval", agpush::cli::RunPlanEval},
  };
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << kUsage;
    return argc < 2 ? 1 : 0;
  }
  const std::string first = argv[1];
  if (first == "version" || first == "--version" || first == "-V") {
    std::cout << "agpush " << agpush::pipeline::AgpushVersion() << " (" << agpush::pipeline::AgpushGitDescribe()
              << ")\n";
    return 0;
  }
  const auto it = commands.find(argv[1]);
  if (it == commands.end()) {
    std::cerr << "agpush: error: unknown subcommand '" << argv[1] << "'\n" << kUsage;
    return 1;
  }
  // A file-size limit (ulimit -f, a full quota) must surface as a write error
  // naming the file, not kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    return it->second(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "agpush: error: " << InFlagTerms(e.what()) << "\n";
    return 1;
  }
}
