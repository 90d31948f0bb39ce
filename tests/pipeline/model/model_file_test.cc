#include "agpush/pipeline/model/model_file.h"

#include "agpush/base/files.h"
#include "agpush/base/hash.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <fstream>

namespace agpush::pipeline {
namespace {

Model SmallModel() {
  Eigen::MatrixXf X(8, 2);
  std::vector<int> y;
  for (int i = 0; i < 8; ++i) {
    X(i, 0) = static_cast<float>(i);
    X(i, 1) = static_cast<float>(i % 3);
    y.push_back(i < 4 ? 0 : 1);
  }
  learning::ForestOptions o;
  o.trees = 7;
  ModelHeader h;
  h.agpush_version = "0.1.0";
  h.descriptor = "agsf";
  h.descriptor_fingerprint = DescriptorFingerprint({});
  h.classes = {"topple", "rotate_left"};
  h.features = {"a.x", "a.y"};
  h.scenario_hash = "abc123";
  h.seed = 5;
  h.samples = 8;
  h.objects = {"book", "coffee_cup"};
  return Model{h, learning::TrainForest(X, y, 2, o, 3)};
}

TEST(ModelFile, RoundTripsTheHeaderAndTheForestExactly) {
  const std::string path = test::MakeScratchDir() + "/m.agmodel";
  const Model model = SmallModel();
  SaveModel(path, model);
  const Model back = LoadModel(path);
  EXPECT_EQ(back.header.descriptor, "agsf");
  EXPECT_EQ(back.header.descriptor_fingerprint, model.header.descriptor_fingerprint);
  EXPECT_EQ(back.header.target, "label");
  EXPECT_EQ(back.header.classes, model.header.classes);
  EXPECT_EQ(back.header.features, model.header.features);
  EXPECT_EQ(back.header.scenario_hash, "abc123");
  EXPECT_EQ(back.header.seed, 5u);
  EXPECT_EQ(back.header.samples, 8);
  EXPECT_EQ(back.header.objects, (std::vector<std::string>{"book", "coffee_cup"}));
  Eigen::MatrixXf Q(3, 2);
  Q << 0.5f, 1, 3.5f, 2, 6.5f, 0;
  EXPECT_EQ(back.forest.PredictProba(Q), model.forest.PredictProba(Q));
  // The file is the documented header, an empty line, then the forest bytes.
  const std::string bytes = base::ReadTextFile(path, "model");
  const std::string forest = model.forest.ToBytes();
  EXPECT_EQ(bytes.substr(0, 32), "agpush-model: 3\nagpush_version: ");
  const std::string tail = "\nsamples: 8\nobjects: book,coffee_cup\nfeatures: 2\na.x\na.y\nforest_bytes: " +
                           std::to_string(forest.size()) + "\n";
  const std::size_t covered = bytes.find(tail) + tail.size();
  ASSERT_NE(bytes.find(tail), std::string::npos);
  // The checksum covers every byte before its line.
  EXPECT_EQ(bytes.substr(covered, 17 + 16 + 2), "header_checksum: " + base::ContentHash(bytes.substr(0, covered)) + "\n\n");
  EXPECT_EQ(bytes.substr(bytes.size() - forest.size()), forest);
  // The fingerprint is the descriptor version and a 16-hex-digit hash.
  EXPECT_EQ(model.header.descriptor_fingerprint.substr(0, 3), "v1-");
  EXPECT_EQ(model.header.descriptor_fingerprint.size(), 19u);
  features::DescriptorOptions other;
  other.normals.k += 1;
  EXPECT_NE(DescriptorFingerprint(other), model.header.descriptor_fingerprint);
}

TEST(ModelFile, BadFilesAreErrorsNamingTheFileAndTheProblem) {
  const std::string dir = test::MakeScratchDir();
  const Model model = SmallModel();
  SaveModel(dir + "/m", model);
  const std::string bytes = base::ReadTextFile(dir + "/m", "model");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name, std::ios::binary) << text;
    return dir + "/" + name;
  };
  EXPECT_THROW_MESSAGE(LoadModel(dir + "/none"), std::runtime_error, testing::HasSubstr("none: cannot read"));
  const std::string bare = dir + "/bare";
  model.forest.Save(bare);
  EXPECT_THROW_MESSAGE(LoadModel(bare), std::runtime_error, testing::HasSubstr("bare: not an agpush model file"));
  EXPECT_THROW_MESSAGE(LoadModel(write("newer", "agpush-model: 4" + bytes.substr(15))), std::runtime_error,
                       testing::HasSubstr("newer: model header version 4 is newer than this build reads (3)"));
  // Version 1 had no objects line and no checksum: it still loads, with no
  // objects known and a warning.
  std::string v1 = "agpush-model: 1" + bytes.substr(15);
  v1.erase(v1.find("objects: book,coffee_cup\n"), 25);
  v1.erase(v1.find("header_checksum: "), 17 + 16 + 1);
  testing::internal::CaptureStderr();
  const Model old = LoadModel(write("v1", v1));
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "agpush: warning: " + dir + "/v1: model header version 1 has no checksum, so a damaged class name or class "
            "order would go unnoticed; save it again (agpush.load_model(path).save(path)) or retrain to protect it\n");
  EXPECT_TRUE(old.header.objects.empty());
  EXPECT_EQ(old.header.samples, 8);
  EXPECT_THROW_MESSAGE(LoadModel(write("cut", bytes.substr(0, bytes.size() - 10))), std::runtime_error,
                       testing::HasSubstr("cut: truncated or corrupt: the header announces a forest of"));
  std::string flipped = bytes;
  flipped[flipped.size() - 20] ^= 0x10;
  EXPECT_THROW_MESSAGE(LoadModel(write("flipped", flipped)), std::runtime_error,
                       testing::HasSubstr("flipped: corrupt: checksum mismatch"));
  std::string renamed = bytes;
  renamed.replace(renamed.find("descriptor: "), 12, "descriptoR: ");
  EXPECT_THROW_MESSAGE(LoadModel(write("renamed", renamed)), std::runtime_error,
                       testing::HasSubstr("renamed: model header: expected 'descriptor:'"));

  ModelHeader h = model.header;
  h.descriptor_fingerprint = "v1-0000000000000000";
  EXPECT_THROW_MESSAGE(CheckModelMatchesBuild(h, "m.agmodel", {}), std::invalid_argument,
                       testing::HasSubstr("m.agmodel: its agsf features were computed with descriptor fingerprint "
                                          "v1-0000000000000000, this build computes " + model.header.descriptor_fingerprint));
}

}  // namespace
}  // namespace agpush::pipeline
