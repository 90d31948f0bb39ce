#include "agpush/pipeline/evaluation/evaluation.h"

#include "agpush/learning/seeding.h"
#include "pipeline/small_dataset.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::pipeline {
namespace {

EvaluateOptions Quick() {
  EvaluateOptions o;
  o.descriptors = "agsf,action";
  o.cv.trials = 2;
  o.cv.folds = 3;
  o.forest.trees = 15;
  o.cv.importance = learning::ImportanceMode::kNone;
  return o;
}

// EvaluateDataset is the learner on the feature table, nothing more.
TEST(Evaluation, RepeatedCvIsTheLearnerOnTheFeatureTable) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir, test::FourClassSamples(12));
  const EvaluationReport r = EvaluateDataset(dir, Quick());
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_EQ(r.samples, 12u);
  EXPECT_EQ(r.class_counts, (std::vector<int>{3, 3, 3, 3}));
  const FeatureTable table = BuildFeatureTable(ReadDataset(dir), features::ParseDescriptorList("agsf,action"), {});
  for (std::size_t s = 0; s < 2; ++s) {
    const auto direct = learning::RunRepeatedCv(table.descriptors[s].X, table.labels, 4, Quick().forest, Quick().cv,
                                                learning::FitKey(table.descriptors[s].spec.name));
    EXPECT_EQ(r.results[s].cv.pooled, direct.pooled) << s;
    EXPECT_EQ(r.results[s].cv.pooled_f1.macro_f1, direct.pooled_f1.macro_f1);
  }
}

TEST(Evaluation, GroupsAndProtocolsAreChecked) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir, test::FourClassSamples(12));
  EvaluateOptions o = Quick();
  o.protocol = Protocol::kGroupedCv;
  o.group_by = "colour";
  EXPECT_THROW_MESSAGE(EvaluateDataset(dir, o), std::invalid_argument,
                       "EvaluateOptions::group_by must be object, pose or push_category, got 'colour'");
  o.protocol = Protocol::kTrainTest;
  EXPECT_THROW(EvaluateDataset(dir, o), std::invalid_argument);
  EXPECT_EQ(ToString(Protocol::kGroupedCv), "grouped-cv");
  EXPECT_THROW_MESSAGE(ToString(static_cast<Protocol>(9)), std::invalid_argument, "enum value 9 has no name");
  const EvaluationReport tt = EvaluateTrainTest(dir, dir, Quick());
  EXPECT_EQ(tt.protocol, Protocol::kTrainTest);
  EXPECT_EQ(tt.test_samples, 12u);
}

}  // namespace
}  // namespace agpush::pipeline
