#include "ratio_reporter.h"

#include <cstdio>

namespace agpush::bench {

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const auto& r : runs) {
    if (r.error_occurred || r.iterations == 0) continue;
    seconds_[r.benchmark_name()] = r.real_accumulated_time / static_cast<double>(r.iterations);
  }
  ConsoleReporter::ReportRuns(runs);
}

int RatioReporter::PrintRatios() const {
  int missed = 0;
  std::printf("\n%-58s %12s %12s %8s %8s\n", "ratio", "numerator", "denominator", "ratio", "goal");
  for (const auto& q : ratios_) {
    const auto n = seconds_.find(q.numerator), d = seconds_.find(q.denominator);
    if (n == seconds_.end() || d == seconds_.end()) continue;  // filtered out
    const double ratio = n->second / d->second;
    const bool ok = q.goal <= 0 || ratio <= q.goal;
    missed += ok ? 0 : 1;
    char goal[32] = "-";
    if (q.goal > 0) std::snprintf(goal, sizeof(goal), "<= %.2f", q.goal);
    std::printf("%-58s %10.3fms %10.3fms %8.3f %8s %s\n", q.label.c_str(), n->second * 1e3, d->second * 1e3, ratio,
                goal, q.goal > 0 ? (ok ? "met" : "MISSED") : "");
  }
  return missed;
}

int RunWithRatios(int argc, char** argv, std::vector<Ratio> ratios) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter(std::move(ratios));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}

}  // namespace agpush::bench
