// `agpush sweep` and `agpush compare` end to end, on small scenarios and the
// committed real-format fixture, with short protocols.

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace agpush {
namespace {

namespace fs = std::filesystem;
using test::RunCommand;

std::vector<std::vector<std::string>> Csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : test::Lines(base::ReadTextFile(path, "csv")))
    if (!line.empty()) rows.push_back(base::SplitCsvLine(line));
  return rows;
}

// 48 pushes of a tall box and a book: every class has more than 2 samples.
std::string TinyScenario(const std::string& dir) {
  const std::string path = dir + "/tiny.yaml";
  std::ofstream(path) << "name: tiny\nseed: 5\ncatalogue: " << test::SourcePath("assets/objects.yaml") << "\n"
                      << "samples:\n"
                         "  - {object: marshmallow_box, pose: upright, pushes: {top: 6, bottom: 6, left: 6, right: 6}}\n"
                         "  - {object: book, pose: flat, pushes: {centre: 8, left: 8, right: 8}}\n";
  return path;
}

// A sweep of kind unseen-objects goes to its own runner
// (tests/pipeline/unseen_sweep_test.cc runs one); here only the dispatch.
TEST(SweepCli, AnUnseenObjectsSweepCountsItsCellsAndRefusesOneCellAtATime) {
  const std::string sweep = test::SourcePath("scenarios/sweeps/unseen-objects-small.yaml");
  const auto cells = RunCommand(test::AgpushExecutable() + " sweep " + sweep + " --cells");
  EXPECT_EQ(cells.exit_code, 0) << cells.err;
  EXPECT_EQ(cells.out, "12\n");
  const std::string dir = test::MakeScratchDir();
  const auto one = RunCommand(test::AgpushExecutable() + " sweep " + sweep + " --cell 0 --out " + dir + "/out");
  EXPECT_EQ(one.exit_code, 1);
  EXPECT_NE(one.err.find("--cell: a sweep of kind unseen-objects runs its cells together"), std::string::npos) << one.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(SweepCli, ACellGivesTheNumbersOfASingleEvaluate) {
  const std::string dir = test::MakeScratchDir();
  const std::string sweep = dir + "/sweep.yaml";
  std::ofstream(sweep) << "name: cells\nscenario: " << TinyScenario(dir) << "\n"
                       << "evaluate: {trials: 2, folds: 2, trees: 20, seed: 3, importance: none}\n"
                          "grid:\n  descriptors: [agsf, agosf-1..2]\n";
  const auto r = RunCommand(test::AgpushExecutable() + " sweep " + sweep + " --out " + dir + "/out --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = Csv(dir + "/out/sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"cell", "descriptor", "forest", "importance_kind", "dims", "f1",
                                               "f1_trial_mean", "f1_ci95_low", "f1_ci95_high", "accuracy", "seconds"}));
  EXPECT_EQ(rows[1][1], "agsf");
  EXPECT_EQ(rows[1][2], "agpush");
  EXPECT_EQ(rows[1][3], "permutation");
  EXPECT_EQ(rows[3][1], "agosf-2");
  EXPECT_TRUE(fs::is_regular_file(dir + "/out/f1_vs_octree_depth.png"));
  EXPECT_LE(std::stod(rows[1][7]), std::stod(rows[1][6]));
  EXPECT_GE(std::stod(rows[1][8]), std::stod(rows[1][6]));

  std::string dataset;
  for (const auto& e : fs::directory_iterator(dir + "/out/datasets")) dataset = e.path().string();
  const auto eval = RunCommand(test::AgpushExecutable() + " evaluate --dataset " + dataset +
                               " --descriptors agsf --trials 2 --folds 2 --trees 20 --seed 3 --importance none --no-cache "
                               "--out " + dir + "/eval");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const auto results = Csv(dir + "/eval/results.csv");
  EXPECT_EQ(results[1][2], rows[1][5]);  // f1
  EXPECT_EQ(results[1][4], rows[1][9]);  // accuracy

  // A rerun reuses every cell.
  const auto again = RunCommand(test::AgpushExecutable() + " sweep " + sweep + " --out " + dir + "/out");
  EXPECT_NE(again.err.find("3 cells (0 computed, 3 already in"), std::string::npos) << again.err;

  // With the other backend, none: the cells are recomputed with RTrees, and
  // its F1 is what evaluate --forest opencv-rtrees gives.
  std::ofstream(sweep) << "name: cells\nscenario: " << TinyScenario(dir) << "\n"
                       << "evaluate: {trials: 2, folds: 2, trees: 20, seed: 3, importance: none, forest: opencv-rtrees}\n"
                          "grid:\n  descriptors: [agsf, agosf-1..2]\n";
  const auto rtrees = RunCommand(test::AgpushExecutable() + " sweep " + sweep + " --out " + dir + "/out");
  EXPECT_NE(rtrees.err.find("3 cells (3 computed, 0 already in"), std::string::npos) << rtrees.err;
  const auto rows_rtrees = Csv(dir + "/out/sweep.csv");
  ASSERT_EQ(rows_rtrees.size(), 4u);
  EXPECT_EQ(rows_rtrees[1][2], "opencv-rtrees");
  const auto eval_rtrees = RunCommand(test::AgpushExecutable() + " evaluate --dataset " + dataset +
                                      " --descriptors agsf --trials 2 --folds 2 --trees 20 --seed 3 --importance none "
                                      "--forest opencv-rtrees --no-cache --out " + dir + "/eval-rtrees");
  ASSERT_EQ(eval_rtrees.exit_code, 0) << eval_rtrees.err;
  EXPECT_EQ(Csv(dir + "/eval-rtrees/results.csv")[1][2], rows_rtrees[1][5]);
}

TEST(CompareCli, ReportsOnTheRealFixture) {
  const std::string dir = test::MakeScratchDir();
  const auto gen = RunCommand(test::AgpushExecutable() + " generate " + test::SourcePath("scenarios/smoke.yaml") + " --out " +
                              dir + "/sim");
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const auto r = RunCommand(test::AgpushExecutable() + " compare --sim " + dir + "/sim --real " +
                            test::TestDataPath("real/dataset") + " --descriptors agsf,vfh-origin --trials 2 --trees 20 "
                            "--no-cache --out " + dir + "/cmp");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = base::ReadTextFile(dir + "/cmp/report.md", "report");
  EXPECT_NE(report.find("imported by `agpush import-real`"), std::string::npos);
  EXPECT_NE(report.find("not an observed human push dataset"), std::string::npos);
  EXPECT_NE(report.find("The paper's human push dataset (Table I) is not public"), std::string::npos);
  EXPECT_NE(report.find("| real | milk | 4 | 13648 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| `vfh-origin` | 308 |"), std::string::npos);
  EXPECT_NE(report.find("mug                          0       2         1          1       4"), std::string::npos);
  for (const char* png : {"cloud_points.png", "missing_data.png", "f1_sim_to_real.png"}) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/cmp/" + png)) << png;
  }
}

}  // namespace
}  // namespace agpush
