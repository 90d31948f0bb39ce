#include "agpush/pipeline/unseen_sweep.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/learning/metrics.h"
#include "agpush/learning/seeding.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/model/plan_evaluation.h"
#include "agpush/pipeline/model/training.h"
#include "agpush/pipeline/unseen_plan_eval.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

TEST(NestedTrainingRows, DealsEachObjectsRowsRoundRobinInTheSplitsOrder) {
  const std::vector<std::string> objects = {"a", "b", "a", "c", "b", "a", "x"};
  EXPECT_EQ(NestedTrainingRows(objects, {"a", "b"}, 3), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(NestedTrainingRows(objects, {"a", "b"}, 5), (std::vector<std::size_t>{0, 1, 2, 4, 5}));
  EXPECT_EQ(NestedTrainingRows(objects, {"b", "a"}, 3), (std::vector<std::size_t>{0, 1, 4}));
  EXPECT_EQ(NestedTrainingRows(objects, {"a", "b", "c"}, 3), (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(NestedTrainingRows(objects, {"a", "b"}, 6), std::nullopt);  // they hold 5
  EXPECT_EQ(NestedTrainingRows(objects, {"q"}, 1), std::nullopt);
}

const std::string kSmall = "scenarios/sweeps/unseen-objects-small.yaml";

std::string ErrorOf(const std::string& text) {
  try {
    ParseUnseenSweep(text, "u.yaml", test::SourcePath("scenarios/sweeps"));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(UnseenSweep, ParsesTheCommittedSweepsAndNamesWhatIsWrong) {
  const UnseenSweep full = LoadUnseenSweep(test::SourcePath("scenarios/sweeps/unseen-objects.yaml"));
  EXPECT_EQ(full.cells(), 4u * 4u * 6u);
  EXPECT_EQ(full.train.count, 130000);
  EXPECT_EQ(full.plan_trials, 200);
  EXPECT_EQ(full.train_objects.back(), std::nullopt);
  EXPECT_TRUE(IsUnseenSweepText(base::ReadTextFile(test::SourcePath(kSmall), "sweep")));
  EXPECT_FALSE(IsUnseenSweepText(base::ReadTextFile(test::SourcePath("scenarios/sweeps/noise.yaml"), "sweep")));

  const std::string head = "kind: unseen-objects\nname: u\nsplit: ../household-split.yaml\n";
  const std::string sides = "train: {scenario: ../household-train.yaml, count: 50}\n"
                            "test: {scenario: ../household-test.yaml, count: 20}\n";
  const std::string grid = "grid: {descriptors: [agsf], train_objects: [all], train_samples: [10]}\n";
  EXPECT_EQ(ErrorOf(head + sides + grid), "");
  // The sides swapped: the training scenario pushes test objects.
  EXPECT_EQ(ErrorOf(head + "train: {scenario: ../household-test.yaml}\ntest: {scenario: ../household-train.yaml}\n" + grid),
            "u.yaml:4: train: object 'book_5' of its scenario is a test object of the split");
  EXPECT_EQ(ErrorOf(head + "train: {scenario: ../paper.yaml}\n" + sides.substr(sides.find("test")) + grid),
            "u.yaml:4: train: scenario: must be a mixture (a list of objects to push)");
  EXPECT_THAT(ErrorOf(head + sides + "grid: {descriptors: [agsf], train_objects: [56], train_samples: [10]}\n"),
              HasSubstr("u.yaml:6: grid: train_objects: '56' is out of range [1, 55]"));
  EXPECT_THAT(ErrorOf(head + sides + "grid: {descriptors: [agsf], train_objects: [all], train_samples: [10], seed: [1]}\n"),
              HasSubstr("unknown key 'seed' in grid"));
  EXPECT_THAT(ErrorOf("kind: unseen\n" + head.substr(head.find("name")) + sides + grid), HasSubstr("kind must be unseen-objects"));
}

std::vector<std::vector<std::string>> CsvRows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : test::Lines(base::ReadTextFile(path, "csv")))
    if (!line.empty()) rows.push_back(base::SplitCsvLine(line));
  return rows;
}

// The small committed sweep end to end: 400 training pushes of the 55
// training objects, 120 test pushes of the 16 test objects.
TEST(UnseenSweep, TheSmallSweepTrainsOnNestedSubsetsOfTrainingObjectsOnlyAndLeavesOutWhatIsTooLarge) {
  const UnseenSweep s = LoadUnseenSweep(test::SourcePath(kSmall));
  const std::string out = test::MakeScratchDir() + "/sweep";
  const SweepSummary summary = RunUnseenSweep(s, out);
  EXPECT_EQ(summary.cells, 12u);
  EXPECT_EQ(summary.computed, 12u);
  const auto rows = CsvRows(out + "/sweep.csv");
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0][4], "status");

  // No test object in the training dataset, and the other way round.
  const Dataset train = ReadDataset(out + "/datasets/train"), test_set = ReadDataset(out + "/datasets/test");
  const auto train_names = s.split.Names(SplitSide::kTrain), test_names = s.split.Names(SplitSide::kTest);
  const std::set<std::string> train_objects(train_names.begin(), train_names.end());
  const std::set<std::string> test_objects(test_names.begin(), test_names.end());
  for (const auto& r : train.rows) ASSERT_TRUE(train_objects.count(r.object)) << r.object;
  for (const auto& r : test_set.rows) ASSERT_TRUE(test_objects.count(r.object)) << r.object;

  // Left out: the first 6 objects hold fewer than 60 describable samples
  // (valid, and every descriptor of the sweep computed), all 55 fewer than
  // 5 000; the row says how many they hold.
  const FeatureTable both = BuildFeatureTable(
      train, {features::ParseDescriptorName("agosf-3"), features::ParseDescriptorName("agsf")}, {});
  std::size_t of_six = 0;
  const std::set<std::string> six(train_names.begin(), train_names.begin() + 6);
  for (const std::size_t r : both.samples) of_six += six.count(train.rows[r].object);
  ASSERT_LT(of_six, 60u);
  ASSERT_GE(of_six, 20u);
  EXPECT_EQ(rows[3][1] + "," + rows[3][2] + "," + rows[3][3], "agosf-3,6,60");
  EXPECT_EQ(rows[3][4], "left out: its 6 objects hold " + std::to_string(of_six) + " describable samples");
  EXPECT_EQ(rows[11][4], "left out: its 55 objects hold " + std::to_string(both.samples.size()) + " describable samples");
  EXPECT_EQ(rows[11][7], "");

  // Cell 7 (agsf, all objects, 20 samples) by hand: the first 20 of the
  // round-robin, trained with the sweep's forest, tested on the test set.
  ASSERT_EQ(rows[8][1] + "," + rows[8][2] + "," + rows[8][3] + "," + rows[8][4], "agsf,all,20,ok");
  // The sweep's tables hold the samples every descriptor describes.
  const std::vector<features::DescriptorSpec> specs = {features::ParseDescriptorName("agosf-3"),
                                                       features::ParseDescriptorName("agsf")};
  FeatureTable a = BuildFeatureTable(train, specs, {}), b = BuildFeatureTable(test_set, specs, {});
  a.descriptors.erase(a.descriptors.begin());
  b.descriptors.erase(b.descriptors.begin());
  std::vector<std::string> row_objects;
  for (const std::size_t r : a.samples) row_objects.push_back(train.rows[r].object);
  const auto picked = NestedTrainingRows(row_objects, train_names, 20);
  ASSERT_TRUE(picked);
  const auto more = NestedTrainingRows(row_objects, train_names, 60);
  ASSERT_TRUE(more);
  EXPECT_TRUE(std::includes(more->begin(), more->end(), picked->begin(), picked->end()));  // nested
  FeatureTable sub = a;
  sub.samples.clear();
  sub.labels.clear();
  sub.descriptors[0].X.resize(20, a.descriptors[0].X.cols());
  for (std::size_t k = 0; k < picked->size(); ++k) {
    sub.samples.push_back(a.samples[(*picked)[k]]);
    sub.labels.push_back(a.labels[(*picked)[k]]);
    sub.descriptors[0].X.row(static_cast<Eigen::Index>(k)) = a.descriptors[0].X.row(static_cast<Eigen::Index>((*picked)[k]));
  }
  EvaluateOptions options = s.evaluate;
  options.descriptors = "agsf";
  const auto report = EvaluateTrainTest(sub, b, "", "", options);
  const auto& cv = report.results.front().cv;
  EXPECT_EQ(rows[8][5], "20");
  EXPECT_EQ(rows[8][6], std::to_string(b.samples.size()));
  EXPECT_EQ(rows[8][7], base::FormatG9(cv.pooled_f1.macro_f1));
  EXPECT_EQ(rows[8][10], base::FormatG9(cv.accuracy));
  const auto ci = learning::BootstrapMacroF1Interval(cv.per_fold, 1000, s.evaluate.cv.seed);
  EXPECT_EQ(rows[8][8], base::FormatG9(ci.lo));
  EXPECT_EQ(rows[8][9], base::FormatG9(ci.hi));
  // R² of forward_m: the same rows, a regression forest with the cell's seed.
  EXPECT_EQ(rows[0][13], "r2_forward_m");
  const double r2 = HeldOutR2(train, a, *picked, test_set, b, 0, "forward_m", s.evaluate.forest,
                              learning::FitSeed(s.evaluate.cv.seed, learning::FitKey("agsf/forward_m"), 0, 0));
  EXPECT_EQ(rows[8][13], base::FormatG9(r2));
  EXPECT_GT(r2, -1.0);
  EXPECT_LT(r2, 1.0);
  EXPECT_NE(rows[8][14], "");  // yaw
  EXPECT_TRUE(fs::exists(out + "/f1_vs_train_samples.png"));
  EXPECT_TRUE(fs::exists(out + "/planned_success_vs_train_samples.png"));

  // Its plan-eval columns by hand: the cell's forest (one trial) as a model
  // file would hold it, and agpush plan-eval's own loop on the test scenario
  // (scenes simulated and candidates described afresh, one descriptor).
  ASSERT_EQ(s.evaluate.cv.trials, 1);
  const std::vector<sim::Label> test_classes = [&] {
    auto c = b.classes;
    std::sort(c.begin(), c.end());
    return c;
  }();
  std::vector<int> y;
  for (const int l : sub.labels) {
    const sim::Label label = sub.classes[static_cast<std::size_t>(l)];
    y.push_back(static_cast<int>(std::find(report.classes.begin(), report.classes.end(), sim::ToString(label)) -
                                 report.classes.begin()));
  }
  Model model{ModelHeader{}, learning::TrainForest(sub.descriptors[0].X, y, static_cast<int>(report.classes.size()),
                                                   s.evaluate.forest,
                                                   learning::FitSeed(s.evaluate.cv.seed, learning::FitKey("agsf"), 0, 0))};
  model.header.descriptor = "agsf";
  model.header.descriptor_fingerprint = DescriptorFingerprint({});
  model.header.classes = report.classes;
  model.header.features = sub.descriptors[0].feature_names;
  model.header.seed = s.train.scenario.seed;
  PlanEvalOptions plan_options;
  plan_options.trials = s.plan_trials;
  plan_options.plan = PlanOptions::ForCandidates(s.plan_candidates);
  plan_options.allow_unseen = true;
  for (const sim::Label l : test_classes) plan_options.goals.push_back(sim::ToString(l));
  const PlanEvalResult by_hand = RunPlanEval(s.test.scenario, model, "cell 7", plan_options);
  int scenes = 0;
  for (const auto& t : by_hand.trials) scenes += t.failure.empty();
  ASSERT_GT(scenes, 5);
  EXPECT_EQ(rows[0][15], "plan_scenes");
  EXPECT_EQ(rows[8][15], std::to_string(scenes));
  const PlanEvalRow pooled = PooledPlanEvalRow(by_hand);
  EXPECT_EQ(pooled.trials, scenes * static_cast<int>(test_classes.size()));
  std::vector<std::string> expected;
  for (const auto& [k, n] : {std::pair{pooled.planned, pooled.trials}, {pooled.random, pooled.trials},
                             {pooled.oracle, pooled.trials}, {pooled.planned_when_oracle, pooled.oracle}}) {
    const auto w = learning::WilsonInterval(k, n);
    for (const double v : {static_cast<double>(k) / n, w.lo, w.hi}) expected.push_back(base::FormatG9(v));
  }
  EXPECT_EQ(std::vector<std::string>(rows[8].begin() + 16, rows[8].begin() + 28), expected);
  EXPECT_EQ(rows[0][25], "planned_given_oracle");
  EXPECT_EQ(base::ReadTextFile(out + "/plan-eval/cell-7.csv", "csv"), FormatPlanEvalCsv(SummarisePlanEval(by_hand)));
  EXPECT_EQ(rows[11][16], "");  // a left-out cell has no plan-eval

  // Its sim-to-real columns: the same model predicting the real dataset.
  EXPECT_EQ(rows[0][28], "real_samples");
  const Predictions real = PredictDataset(model, "cell 7", s.real, {});
  const auto real_score = ScorePredictions(model.header, real);
  ASSERT_TRUE(real_score);
  EXPECT_EQ(rows[8][28], std::to_string(real.truth.size()));
  EXPECT_EQ(rows[8][29], base::FormatG9(real_score->accuracy));
  EXPECT_EQ(rows[8][30], base::FormatG9(real_score->macro_f1));

  // A rerun reuses every cell and rewrites the same rows.
  const std::string before = base::ReadTextFile(out + "/sweep.csv", "csv");
  const SweepSummary again = RunUnseenSweep(s, out);
  EXPECT_EQ(again.reused, 12u);
  EXPECT_EQ(base::ReadTextFile(out + "/sweep.csv", "csv"), before);
}

}  // namespace
}  // namespace agpush::pipeline
