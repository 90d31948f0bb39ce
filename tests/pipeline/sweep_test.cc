#include "agpush/pipeline/sweep.h"

#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::pipeline {
namespace {

const std::string kScenario = "scenario: " + test::SourcePath("scenarios/smoke.yaml") + "\n";

std::string ErrorOf(const std::string& text) {
  try {
    ParseSweep(text, "s.yaml", "/");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, DescriptorRangesExpand) {
  EXPECT_EQ(ExpandDescriptorRange("agosf-1..3"), (std::vector<std::string>{"agosf-1", "agosf-2", "agosf-3"}));
  EXPECT_EQ(ExpandDescriptorRange("non-agosf-2..3+action"),
            (std::vector<std::string>{"non-agosf-2+action", "non-agosf-3+action"}));
  EXPECT_EQ(ExpandDescriptorRange("agvfh"), (std::vector<std::string>{"agvfh"}));
  EXPECT_THROW(ExpandDescriptorRange("agosf-3..1"), std::invalid_argument);
}

TEST(Sweep, ShippedSweepsLoad) {
  const Sweep depth = LoadSweep(test::SourcePath("scenarios/sweeps/octree-depth.yaml"));
  ASSERT_EQ(depth.axes.size(), 1u);
  EXPECT_EQ(depth.axes[0].values.size(), 15u);
  EXPECT_EQ(depth.axes[0].values[5].text, "non-agosf-1+action");
  EXPECT_EQ(depth.cells(), 15u);
  const Sweep noise = LoadSweep(test::SourcePath("scenarios/sweeps/noise.yaml"));
  EXPECT_EQ(noise.cells(), 27u);
  EXPECT_EQ(noise.axes[2].texts(), (std::vector<std::string>{"0.5", "1", "2"}));
  EXPECT_EQ(std::get<double>(noise.axes[2].values[0].value), 0.5);
  const Sweep curve = LoadSweep(test::SourcePath("scenarios/sweeps/learning-curve.yaml"));
  EXPECT_EQ(*curve.count, 2000);
}

TEST(Sweep, BadSweepFilesNameLineAndKey) {
  EXPECT_EQ(ErrorOf("name: s\n" + kScenario + "grid: {depth: [1, 2]}\n").rfind("s.yaml:3: unknown key 'depth' in grid", 0), 0u);
  EXPECT_EQ(ErrorOf("name: s\n" + kScenario + "grid: {}\n"), "s.yaml:3: grid: no axis: the sweep has no cell");
  EXPECT_EQ(ErrorOf("name: s\n" + kScenario + "grid: {labels.topple_tilt_deg: [40, 50]}\n"),
            std::string("s.yaml:3: grid: ") + kRetiredToppleTilt);
  EXPECT_EQ(ErrorOf("name: s\n" + kScenario + "grid: {noise.scale: []}\n"),
            "s.yaml:3: grid: noise.scale must be a non-empty list of values");
  EXPECT_NE(ErrorOf("name: s\n" + kScenario + "grid: {descriptors: [agosf-9]}\n").find("octree depth must be in 1..8"),
            std::string::npos);
  EXPECT_NE(ErrorOf("name: s\n" + kScenario + "grid: {objects: [[sofa]]}\n").find("unknown object 'sofa'"), std::string::npos);
  EXPECT_EQ(ErrorOf("name: s\nscenario: /nonexistent.yaml\ngrid: {trees: [1]}\n"),
            "s.yaml:2: scenario: /nonexistent.yaml: no such scenario file");
}

TEST(Sweep, ConfidenceIntervalOfTheMean) {
  // Mean 0.5, sd 0.1, n = 4: half-width t(3) · 0.1 / 2 = 3.182 · 0.05.
  const auto [lo, hi] = ConfidenceInterval95({0.4, 0.5, 0.5, 0.6 + 0.0});
  const double sd = std::sqrt((0.01 + 0 + 0 + 0.01) / 3.0);
  EXPECT_NEAR(lo, 0.5 - 3.182 * sd / 2, 1e-12);
  EXPECT_NEAR(hi, 0.5 + 3.182 * sd / 2, 1e-12);
}

}  // namespace
}  // namespace agpush::pipeline
