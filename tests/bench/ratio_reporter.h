#pragma once
/// @file
/// A Google Benchmark console reporter that also prints, after the usual
/// table, the ratios the issues set goals for (absolute times are noisy on
/// shared machines; ratios of runs in the same process are not).

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace agpush::bench {

struct Ratio {
  std::string label;        ///< e.g. "agvfh / pcl::VFHEstimation (milk)"
  std::string numerator;    ///< benchmark names, as printed
  std::string denominator;
  double goal = 0;          ///< <= goal passes; 0 = informational
};

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(std::vector<Ratio> ratios) : ratios_(std::move(ratios)) {}
  void ReportRuns(const std::vector<Run>& runs) override;
  /// Prints the ratio table; returns the number of missed goals.
  int PrintRatios() const;

 private:
  std::vector<Ratio> ratios_;
  std::map<std::string, double> seconds_;  ///< per-iteration real time by name
};

/// Runs every registered benchmark with the reporter and prints the ratios.
/// The exit code is 0 whether or not goals are met: a benchmark reports.
int RunWithRatios(int argc, char** argv, std::vector<Ratio> ratios);

}  // namespace agpush::bench
