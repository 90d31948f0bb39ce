// The agpush side of tools/scripts/bench/rf_compare.sh, which runs scikit-learn and
// ranger on the same CSV files and prints the table.
//
//   rf_bench write DIR           writes DIR/rf_134x584.csv and DIR/rf_10000x584.csv
//   rf_bench time FILE.csv TREES REPEATS [OPTIONS]
//                                prints the median seconds of TrainForest
//   rf_bench synthetic ROWS TREES [OPTIONS]
//                                the same distribution, ROWS rows generated in
//                                memory (no CSV); prints the seconds of one fit
// OPTIONS: --backend agpush|opencv-rtrees (default agpush), --threads N
// (default 1), --importance (compute_importance), --noise (synthetic only:
// undo the class shift, so the labels are noise and trees grow to single
// rows: the worst case for time and memory).
//
// The matrices mimic a descriptor dataset: four classes in the paper's
// proportions (Table I: 33, 42, 32, 27), 584 features in [0, 1) of which
// the first 64 shift by 0.5 for one class each (overlapping classes, so
// trees grow deep) and the rest are noise.

#include "agpush/learning/forest.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr int kFeatures = 584;
constexpr int kClasses = 4;

// Calls row(label, values) for each generated row.
template <typename RowFn>
void GenerateRows(int rows, std::uint64_t seed, const RowFn& row) {
  const int weights[kClasses] = {33, 42, 32, 27};
  std::mt19937_64 rng(seed);
  std::vector<float> values(kFeatures);
  for (int i = 0; i < rows; ++i) {
    // Class by cumulative weight of i mod 134: the paper's proportions.
    int slot = i % 134, label = 0;
    while (slot >= weights[label]) slot -= weights[label++];
    for (int j = 0; j < kFeatures; ++j) {
      float v = static_cast<float>(rng() >> 40) / static_cast<float>(1 << 24);
      if (j < 64 && j % kClasses == label) v += 0.5f;
      values[j] = v;
    }
    row(label, values);
  }
}

void WriteMatrix(const std::string& path, int rows, std::uint64_t seed) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write");
  std::fprintf(f, "label");
  for (int j = 0; j < kFeatures; ++j) std::fprintf(f, ",f%d", j);
  std::fprintf(f, "\n");
  GenerateRows(rows, seed, [&](int label, const std::vector<float>& values) {
    std::fprintf(f, "%d", label);
    for (float v : values) std::fprintf(f, ",%.9g", v);
    std::fprintf(f, "\n");
  });
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

struct BenchOptions {
  agpush::learning::ForestOptions forest;
  bool noise = false;  ///< synthetic: no feature carries the label (trees grow to single rows)
};

// Parses the OPTIONS after the positional arguments.
BenchOptions ParseOptions(int argc, char** argv, int first, int trees) {
  BenchOptions o;
  o.forest.trees = trees;
  o.forest.threads = 1;
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--importance") {
      o.forest.compute_importance = true;
    } else if (a == "--backend" && i + 1 < argc) {
      o.forest.backend = agpush::learning::ForestBackendFromString(argv[++i]);
    } else if (a == "--noise") {
      o.noise = true;
    } else if (a == "--threads" && i + 1 < argc) {
      o.forest.threads = std::atoi(argv[++i]);
    } else {
      throw std::invalid_argument("unknown option '" + a + "'");
    }
  }
  o.forest.Validate();
  return o;
}

void ReadMatrix(const std::string& path, Eigen::MatrixXf* X, std::vector<int>* y) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<float>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<float> row;
    const char* p = line.c_str();
    char* end = nullptr;
    y->push_back(static_cast<int>(std::strtol(p, &end, 10)));
    while (*end == ',') {
      p = end + 1;
      row.push_back(std::strtof(p, &end));
    }
    if (static_cast<int>(row.size()) != kFeatures) throw std::runtime_error(path + ": bad row");
    rows.push_back(std::move(row));
  }
  X->resize(static_cast<Eigen::Index>(rows.size()), kFeatures);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int j = 0; j < kFeatures; ++j) (*X)(static_cast<Eigen::Index>(i), j) = rows[i][j];
  }
}

// CPU seconds of this process, and busy CPU seconds of the whole machine
// (from /proc/stat), so that a fit can say how many cores it had and how many
// other processes took: the machine is shared.
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double MachineBusySeconds() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  in >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
  return (user + nice + system + irq + softirq + steal) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double TimeTraining(const Eigen::MatrixXf& X, const std::vector<int>& y, int repeats,
                    const agpush::learning::ForestOptions& options) {
  const int trees = options.trees;
  std::vector<double> seconds;
  double wall = 0, own = 0, busy = 0;
  for (int r = 0; r < repeats; ++r) {
    const double own_start = ProcessCpuSeconds(), busy_start = MachineBusySeconds();
    const auto start = std::chrono::steady_clock::now();
    const agpush::learning::TrainedForest forest =
        agpush::learning::TrainForest(X, y, kClasses, options, static_cast<std::uint64_t>(r + 1));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    wall += seconds.back();
    own += ProcessCpuSeconds() - own_start;
    busy += MachineBusySeconds() - busy_start;
    const agpush::learning::ForestStats stats = forest.Stats();
    if (stats.trees != trees) throw std::runtime_error("wrong tree count");
    if (r == 0) {
      std::fprintf(stderr, "rf_bench: %lld nodes (%.0f per tree, %.1f MiB at 12 bytes each), deepest leaf %d\n",
                   stats.nodes, static_cast<double>(stats.nodes) / trees, stats.nodes * 12.0 / (1 << 20),
                   stats.max_depth);
    }
  }
  std::fprintf(stderr, "rf_bench: the fits used %.2f cores; other processes %.2f cores\n", own / wall,
               std::max(0.0, (busy - own) / wall));
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "write" && argc == 3) {
      const std::string dir = argv[2];
      WriteMatrix(dir + "/rf_134x584.csv", 134, 1);
      WriteMatrix(dir + "/rf_10000x584.csv", 10000, 2);
      return 0;
    }
    if (mode == "time" && argc >= 5) {
      const BenchOptions o = ParseOptions(argc, argv, 5, std::atoi(argv[3]));
      Eigen::MatrixXf X;
      std::vector<int> y;
      ReadMatrix(argv[2], &X, &y);
      std::printf("%.4f\n", TimeTraining(X, y, std::atoi(argv[4]), o.forest));
      return 0;
    }
    if (mode == "synthetic" && argc >= 4) {
      const int rows = std::atoi(argv[2]);
      const BenchOptions o = ParseOptions(argc, argv, 4, std::atoi(argv[3]));
      Eigen::MatrixXf X(rows, kFeatures);
      std::vector<int> y;
      y.reserve(static_cast<std::size_t>(rows));
      GenerateRows(rows, 3, [&](int label, const std::vector<float>& values) {
        const Eigen::Index i = static_cast<Eigen::Index>(y.size());
        for (int j = 0; j < kFeatures; ++j) X(i, j) = values[j] - (o.noise && j < 64 && j % kClasses == label ? 0.5f : 0.0f);
        y.push_back(label);
      });
      std::printf("%.4f\n", TimeTraining(X, y, 1, o.forest));
      return 0;
    }
    std::fprintf(stderr,
                 "usage: rf_bench write DIR | rf_bench time FILE.csv TREES REPEATS [OPTIONS] |\n"
                 "       rf_bench synthetic ROWS TREES [OPTIONS]\n"
                 "OPTIONS: --backend agpush|opencv-rtrees, --threads N (default 1), --importance, --noise\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rf_bench: error: %s\n", e.what());
    return 1;
  }
}
