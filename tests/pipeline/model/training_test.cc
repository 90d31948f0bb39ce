#include "agpush/pipeline/model/training.h"

#include "agpush/base/files.h"
#include "pipeline/small_dataset.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::pipeline {
namespace {

TrainOptions Quick() {
  TrainOptions o;
  o.descriptor = "agsf";
  o.forest.trees = 25;
  o.seed = 4;
  return o;
}

// The model is TrainForest on the dataset's feature table with the given
// seed, and predicting the training set gives that forest's votes; one
// sample's cloud and trajectory give the same row bit for bit.
TEST(TrainModel, IsTheForestOnTheFeatureTableAndPredictsWhatItLearned) {
  const std::string dir = test::MakeScratchDir() + "/data";
  const DatasetLayout layout = test::WriteSmallDataset(dir, test::FourClassSamples(12));
  const Model model = TrainModel(dir, Quick());
  EXPECT_EQ(model.header.descriptor, "agsf");
  EXPECT_EQ(model.header.classes, (std::vector<std::string>{"topple", "translate", "rotate_left", "rotate_right"}));
  EXPECT_EQ(model.header.samples, 12);
  EXPECT_EQ(model.header.features.size(), 35u);
  EXPECT_EQ(model.header.descriptor_fingerprint, DescriptorFingerprint({}));

  const FeatureTable table = BuildFeatureTable(ReadDataset(dir), {features::ParseDescriptorName("agsf")}, {});
  const learning::TrainedForest direct = learning::TrainForest(table.descriptors[0].X, table.labels, 4, Quick().forest, 4);
  const Predictions p = PredictDataset(model, "m", dir, {});
  ASSERT_EQ(p.ids.size(), 12u);
  EXPECT_EQ(p.ids[3], "00000003");
  EXPECT_EQ(p.truth[3], "rotate_right");
  EXPECT_EQ(p.probabilities, direct.PredictProba(table.descriptors[0].X));
  const auto score = ScorePredictions(model.header, p);
  ASSERT_TRUE(score);
  EXPECT_EQ(score->scored, 12u);
  EXPECT_EQ(score->accuracy, 1.0);  // 12 well separated samples, predicted by the forest that saw them

  const features::DescriptorOptions options;
  const features::DescriptorInput input = features::PrepareDescriptorInput(
      features::LoadObjectCloud(layout.Cloud(5).string()), features::LoadTrajectoryCsv(layout.Trajectory(5).string()),
      std::nullopt, options.normals, options.push);
  const Predictions one = PredictInput(model, "m", input, "five");
  EXPECT_EQ(one.probabilities.row(0), p.probabilities.row(5));
  const std::string csv = FormatPredictionsCsv(model, one);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "id,predicted,p_topple,p_translate,p_rotate_left,p_rotate_right");
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, 16), "five,translate,0");
}

// Samples of a class the model lacks are scored, as errors: 4 samples, 2
// right of the model's 2 classes (topple F1 = 2/3 from 1 TP, 1 FP; translate
// F1 = 1; rotate_left F1 = 0 with 1 sample predicted topple).
TEST(ScorePredictions, ClassesTheModelNeverSawCountAsErrors) {
  ModelHeader header;
  header.classes = {"topple", "translate"};
  Predictions p;
  p.truth = {"topple", "translate", "rotate_left", "rotate_left"};
  p.predicted = {0, 1, 0, 1};
  const auto score = ScorePredictions(header, p);
  ASSERT_TRUE(score);
  EXPECT_EQ(score->scored, 4u);
  EXPECT_EQ(score->unknown_class, 2u);
  EXPECT_DOUBLE_EQ(score->accuracy, 0.5);
  // topple: TP 1, FP 1, FN 0 -> 2/3; translate: TP 1, FP 1 -> 2/3; rotate_left: 0.
  EXPECT_NEAR(score->macro_f1, (2.0 / 3 + 2.0 / 3 + 0) / 3, 1e-12);
}

// Leaving an object out trains on the other rows only, and the header
// records the objects trained on.
TEST(TrainModel, ExcludedObjectsAreLeftOutAndTheHeaderNamesTheRest) {
  const std::string dir = test::MakeScratchDir() + "/data";
  std::vector<test::SmallSample> samples = test::FourClassSamples(12);
  for (std::size_t i = 8; i < samples.size(); ++i) samples[i].object = "juice";
  test::WriteSmallDataset(dir, samples);
  EXPECT_EQ(TrainModel(dir, Quick()).header.objects, (std::vector<std::string>{"juice", "milk"}));
  TrainOptions o = Quick();
  o.exclude_objects = {"juice"};
  const Model model = TrainModel(dir, o);
  EXPECT_EQ(model.header.samples, 8);
  EXPECT_EQ(model.header.objects, (std::vector<std::string>{"milk"}));
  // The forest is the one on the first eight rows.
  const FeatureTable table = BuildFeatureTable(ReadDataset(dir), {features::ParseDescriptorName("agsf")}, {});
  const Eigen::MatrixXf X8 = table.descriptors[0].X.topRows(8);
  const std::vector<int> y8(table.labels.begin(), table.labels.begin() + 8);
  EXPECT_EQ(model.forest.PredictProba(table.descriptors[0].X),
            learning::TrainForest(X8, y8, 4, Quick().forest, 4).PredictProba(table.descriptors[0].X));
  o.exclude_objects = {"jiuce"};
  EXPECT_THROW_MESSAGE(TrainModel(dir, o), std::invalid_argument,
                       testing::HasSubstr("--exclude-object 'jiuce' is not an object of"));
  o.exclude_objects = {"juice", "milk"};
  EXPECT_THROW_MESSAGE(TrainModel(dir, o), std::invalid_argument,
                       testing::HasSubstr("no sample is left after --exclude-object"));
}

TEST(TrainModel, BadInputNamesTheProblem) {
  const std::string dir = test::MakeScratchDir() + "/data";
  test::WriteSmallDataset(dir, test::FourClassSamples(12));
  TrainOptions o = Quick();
  o.descriptor = "bogus";
  EXPECT_THROW_MESSAGE(TrainModel(dir, o), std::invalid_argument, testing::HasSubstr("bogus"));
  o = Quick();
  o.target = "forward_m";  // the small dataset records no outcome
  EXPECT_THROW_MESSAGE(TrainModel(dir, o), std::invalid_argument, testing::HasSubstr("sample 00000000 has no forward_m"));
  o.target = "speed";
  EXPECT_THROW_MESSAGE(TrainModel(dir, o), std::invalid_argument, testing::HasSubstr("unknown regression target 'speed'"));
  Model model = TrainModel(dir, Quick());
  model.header.descriptor_fingerprint = "v0-x";
  EXPECT_THROW_MESSAGE(PredictDataset(model, "old.agmodel", dir, {}), std::invalid_argument,
                       testing::HasSubstr("old.agmodel: its agsf features were computed with descriptor fingerprint v0-x"));
}

}  // namespace
}  // namespace agpush::pipeline
