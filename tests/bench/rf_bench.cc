// The agpush side of tools/bench/rf_compare.sh, which runs scikit-learn and
// ranger on the same CSV files and prints the table.
//
//   rf_bench write DIR           writes DIR/rf_134x584.csv and DIR/rf_10000x584.csv
//   rf_bench time FILE.csv TREES REPEATS [importance]
//                                prints the median seconds of TrainForest
//
// The matrices mimic a descriptor dataset: four classes in the paper's
// proportions (Table I: 33, 42, 32, 27), 584 features in [0, 1) of which
// the first 64 shift by 0.5 for one class each (overlapping classes, so
// trees grow deep) and the rest are noise.

#include "agpush/learning/forest.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr int kFeatures = 584;
constexpr int kClasses = 4;

void WriteMatrix(const std::string& path, int rows, std::uint64_t seed) {
  const int weights[kClasses] = {33, 42, 32, 27};
  std::mt19937_64 rng(seed);
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write");
  std::fprintf(f, "label");
  for (int j = 0; j < kFeatures; ++j) std::fprintf(f, ",f%d", j);
  std::fprintf(f, "\n");
  for (int i = 0; i < rows; ++i) {
    // Class by cumulative weight of i mod 134: the paper's proportions.
    int slot = i % 134, label = 0;
    while (slot >= weights[label]) slot -= weights[label++];
    std::fprintf(f, "%d", label);
    for (int j = 0; j < kFeatures; ++j) {
      float v = static_cast<float>(rng() >> 40) / static_cast<float>(1 << 24);
      if (j < 64 && j % kClasses == label) v += 0.5f;
      std::fprintf(f, ",%.9g", v);
    }
    std::fprintf(f, "\n");
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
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

double TimeTraining(const std::string& path, int trees, int repeats, bool importance) {
  Eigen::MatrixXf X;
  std::vector<int> y;
  ReadMatrix(path, &X, &y);
  agpush::learning::ForestOptions options;
  options.trees = trees;
  options.compute_importance = importance;
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const agpush::learning::TrainedForest forest =
        agpush::learning::TrainForest(X, y, kClasses, options, static_cast<std::uint64_t>(r + 1));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (forest.Stats().trees != trees) throw std::runtime_error("wrong tree count");
  }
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
    if (mode == "time" && (argc == 5 || argc == 6)) {
      const bool importance = argc == 6 && std::string(argv[5]) == "importance";
      std::printf("%.4f\n", TimeTraining(argv[2], std::atoi(argv[3]), std::atoi(argv[4]), importance));
      return 0;
    }
    std::fprintf(stderr, "usage: rf_bench write DIR | rf_bench time FILE.csv TREES REPEATS [importance]\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rf_bench: error: %s\n", e.what());
    return 1;
  }
}
