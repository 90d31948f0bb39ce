// TrainedForest::Save / Load (learning/src/forest_file.h): round trips of both
// backends and tasks, the byte layout, and every way a file can be wrong.

#include "forest_file.h"

#include "agpush/learning/forest.h"
#include "agpush/learning/seeding.h"
#include "learning/synthetic_data.h"
#include "support/test_data.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <stdexcept>

namespace agpush::learning {
namespace {

namespace fs = std::filesystem;

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::uint32_t U32At(const std::string& bytes, std::size_t offset) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[offset + i])) << (8 * i);
  return v;
}

void SetU32(std::string* bytes, std::size_t offset, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*bytes)[offset + i] = static_cast<char>((v >> (8 * i)) & 0xff);
}

// Rewrites the trailing checksum, so that a test can reach the checks after it.
void FixChecksum(std::string* bytes) {
  const std::uint64_t sum = FitKey(bytes->substr(0, bytes->size() - 8));
  for (int i = 0; i < 8; ++i) (*bytes)[bytes->size() - 8 + i] = static_cast<char>((sum >> (8 * i)) & 0xff);
}

std::string LoadError(const std::string& path) {
  try {
    TrainedForest::Load(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

ForestOptions Options(ForestBackend backend, int trees, bool importance) {
  ForestOptions options;
  options.backend = backend;
  options.trees = trees;
  options.compute_importance = importance;
  options.max_depth = 20;
  options.mtry = 3;
  return options;
}

class ForestFileBackends : public ::testing::TestWithParam<ForestBackend> {};

INSTANTIATE_TEST_SUITE_P(Both, ForestFileBackends,
                         ::testing::Values(ForestBackend::kAgpush, ForestBackend::kOpenCvRTrees),
                         [](const ::testing::TestParamInfo<ForestBackend>& info) {
                           return info.param == ForestBackend::kAgpush ? "agpush" : "rtrees";
                         });

TEST_P(ForestFileBackends, ClassificationRoundTripIsBitIdentical) {
  const std::string dir = agpush::test::MakeScratchDir();
  const test::Labelled train = test::Noise({30, 25, 35}, 8, 1);
  const test::Labelled probe = test::Noise({50, 50, 50}, 8, 2);
  for (bool importance : {false, true}) {
    const ForestOptions options = Options(GetParam(), 25, importance);
    const TrainedForest forest = TrainForest(train.X, train.y, 3, options, 4);
    const std::string path = dir + "/forest.agrf";
    forest.Save(path);
    const TrainedForest loaded = TrainedForest::Load(path);
    EXPECT_EQ(loaded.backend(), GetParam());
    EXPECT_EQ(loaded.task(), ForestTask::kClassification);
    EXPECT_EQ(loaded.n_features(), 8);
    EXPECT_EQ(loaded.n_classes(), 3);
    EXPECT_EQ(loaded.options().trees, 25);
    EXPECT_EQ(loaded.options().max_depth, 20);
    EXPECT_EQ(loaded.options().mtry, 3);
    EXPECT_EQ(loaded.options().min_samples_per_node, 1);
    EXPECT_EQ(loaded.options().compute_importance, importance);
    EXPECT_EQ(loaded.Predict(probe.X), forest.Predict(probe.X));
    EXPECT_EQ(loaded.PredictProba(probe.X), forest.PredictProba(probe.X));
    EXPECT_EQ(loaded.Stats().nodes, forest.Stats().nodes);
    EXPECT_EQ(loaded.Stats().max_depth, forest.Stats().max_depth);
    if (importance) {
      EXPECT_EQ(loaded.VariableImportance(ImportanceKind::kPermutation),
                forest.VariableImportance(ImportanceKind::kPermutation));
      if (GetParam() == ForestBackend::kAgpush) {
        EXPECT_EQ(loaded.VariableImportance(ImportanceKind::kImpurity),
                  forest.VariableImportance(ImportanceKind::kImpurity));
      }
    } else {
      EXPECT_THROW(loaded.VariableImportance(ImportanceKind::kPermutation), std::logic_error);
    }
    // Saving the loaded forest gives the same bytes.
    loaded.Save(dir + "/again.agrf");
    EXPECT_EQ(ReadBytes(dir + "/again.agrf"), ReadBytes(path));
    EXPECT_FALSE(fs::exists(path + ".tmp." + std::to_string(::getpid())));
  }
}

TEST_P(ForestFileBackends, RegressionRoundTripIsBitIdentical) {
  const std::string dir = agpush::test::MakeScratchDir();
  std::mt19937_64 rng(3);
  Eigen::MatrixXf X(120, 4);
  Eigen::VectorXd y(120);
  for (int i = 0; i < 120; ++i) {
    for (int j = 0; j < 4; ++j) X(i, j) = static_cast<float>(rng() % 1000) / 100.0f;
    y[i] = X(i, 0) * X(i, 0) - 3.0 * X(i, 2) + static_cast<double>(rng() % 100) / 1000.0;
  }
  const TrainedForest forest = TrainRegressionForest(X, y, Options(GetParam(), 20, true), 5);
  forest.Save(dir + "/regression.agrf");
  const TrainedForest loaded = TrainedForest::Load(dir + "/regression.agrf");
  EXPECT_EQ(loaded.task(), ForestTask::kRegression);
  EXPECT_EQ(loaded.n_classes(), 0);
  EXPECT_EQ(loaded.PredictValue(X), forest.PredictValue(X));
  EXPECT_EQ(loaded.VariableImportance(ImportanceKind::kPermutation),
            forest.VariableImportance(ImportanceKind::kPermutation));
}

TEST_P(ForestFileBackends, LoadedForestNamesItsFileWhenTheFeaturesDoNotMatch) {
  const std::string dir = agpush::test::MakeScratchDir();
  const test::Labelled train = test::Separable({10, 10}, 3, 1);
  TrainForest(train.X, train.y, 2, Options(GetParam(), 5, false), 1).Save(dir + "/f.agrf");
  const TrainedForest loaded = TrainedForest::Load(dir + "/f.agrf");
  try {
    loaded.Predict(Eigen::MatrixXf::Zero(2, 4));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "predict: the forest loaded from " + dir +
                                         "/f.agrf was trained on 3 features, got a matrix with 4 columns");
  }
}

TEST(ForestFile, HasTheDocumentedLayout) {
  const std::string dir = agpush::test::MakeScratchDir();
  const test::Labelled train = test::Separable({10, 12}, 5, 1);
  ForestOptions options = Options(ForestBackend::kAgpush, 7, false);
  options.min_samples_per_node = 2;
  TrainForest(train.X, train.y, 2, options, 1).Save(dir + "/f.agrf");
  const std::string bytes = ReadBytes(dir + "/f.agrf");
  ASSERT_GE(bytes.size(), internal::kForestFileHeaderBytes + 8);
  EXPECT_EQ(bytes.substr(0, 8), "AGPUSHRF");
  EXPECT_EQ(U32At(bytes, 8), 1u);    // version
  EXPECT_EQ(U32At(bytes, 12), 0u);   // backend: agpush
  EXPECT_EQ(U32At(bytes, 16), 0u);   // task: classification
  EXPECT_EQ(U32At(bytes, 20), 5u);   // features
  EXPECT_EQ(U32At(bytes, 24), 2u);   // classes
  EXPECT_EQ(U32At(bytes, 28), 7u);   // trees
  EXPECT_EQ(U32At(bytes, 32), 20u);  // max_depth
  EXPECT_EQ(U32At(bytes, 36), 2u);   // min_samples_per_node
  EXPECT_EQ(U32At(bytes, 40), 3u);   // mtry
  EXPECT_EQ(U32At(bytes, 44), 0u);   // compute_importance
  const std::uint64_t payload = U32At(bytes, 48) | static_cast<std::uint64_t>(U32At(bytes, 52)) << 32;
  EXPECT_EQ(payload, bytes.size() - internal::kForestFileHeaderBytes - 8);
  EXPECT_EQ(U32At(bytes, 56), 7u);  // the agpush payload starts with its tree count
  const std::uint64_t checksum =
      U32At(bytes, bytes.size() - 8) | static_cast<std::uint64_t>(U32At(bytes, bytes.size() - 4)) << 32;
  EXPECT_EQ(checksum, FitKey(bytes.substr(0, bytes.size() - 8)));  // FNV-1a 64
}

TEST(ForestFile, IsByteIdenticalForAnyThreadCount) {
  const std::string dir = agpush::test::MakeScratchDir();
  const test::Labelled train = test::Noise({40, 40}, 12, 2);
  ForestOptions options = Options(ForestBackend::kAgpush, 30, true);
  options.threads = 1;
  TrainForest(train.X, train.y, 2, options, 9).Save(dir + "/one.agrf");
  options.threads = 3;
  TrainForest(train.X, train.y, 2, options, 9).Save(dir + "/three.agrf");
  EXPECT_EQ(ReadBytes(dir + "/one.agrf"), ReadBytes(dir + "/three.agrf"));
}

TEST(ForestFile, ReportsEveryKindOfBadFileNamingIt) {
  const std::string dir = agpush::test::MakeScratchDir();
  const test::Labelled train = test::Separable({10, 10}, 3, 1);
  const std::string good = dir + "/good.agrf";
  TrainForest(train.X, train.y, 2, Options(ForestBackend::kAgpush, 5, false), 1).Save(good);
  const std::string bytes = ReadBytes(good);
  const std::string bad = dir + "/bad.agrf";

  EXPECT_EQ(LoadError(dir + "/missing.agrf"), dir + "/missing.agrf: cannot read: No such file or directory");
  WriteBytes(bad, "");
  EXPECT_EQ(LoadError(bad), bad + ": truncated: 0 bytes, not even the magic");
  WriteBytes(bad, "label,f0\n1,2\n");
  EXPECT_EQ(LoadError(bad), bad + ": not an agpush forest file (no 'AGPUSHRF' magic)");
  WriteBytes(bad, bytes.substr(0, 30));
  EXPECT_EQ(LoadError(bad), bad + ": truncated: 30 bytes, the header and checksum alone take 64");
  WriteBytes(bad, bytes.substr(0, bytes.size() - 9));
  EXPECT_EQ(LoadError(bad), bad + ": truncated: " + std::to_string(bytes.size() - 9) + " bytes, the header announces " +
                                std::to_string(bytes.size()));
  WriteBytes(bad, bytes + "extra");
  EXPECT_EQ(LoadError(bad), bad + ": corrupt: 5 bytes after the checksum");

  std::string flipped = bytes;
  flipped[internal::kForestFileHeaderBytes + 20] ^= 0x10;  // a byte of the first tree
  WriteBytes(bad, flipped);
  EXPECT_EQ(LoadError(bad).rfind(bad + ": corrupt: checksum mismatch (stored 0x", 0), 0u) << LoadError(bad);

  std::string newer = bytes;
  SetU32(&newer, 8, 2);
  WriteBytes(bad, newer);  // checked before the checksum: a newer layout may differ
  EXPECT_EQ(LoadError(bad), bad + ": format version 2 is newer than this build reads (1)");

  std::string unknown = bytes;
  SetU32(&unknown, 12, 7);
  FixChecksum(&unknown);
  WriteBytes(bad, unknown);
  EXPECT_EQ(LoadError(bad), bad + ": unknown backend code 7 (known: 0 = agpush, 1 = opencv-rtrees)");

  std::string options = bytes;
  SetU32(&options, 28, 0);  // trees
  FixChecksum(&options);
  WriteBytes(bad, options);
  EXPECT_EQ(LoadError(bad), bad + ": corrupt options: forest: trees must be in [1, 100000], got 0");

  std::string wrong_node = bytes;
  SetU32(&wrong_node, internal::kForestFileHeaderBytes + 4 + 4 + 4, 99);  // tree 0, node 0: feature 99
  FixChecksum(&wrong_node);
  WriteBytes(bad, wrong_node);
  EXPECT_EQ(LoadError(bad), bad + ": agpush forest: tree 0 node 0: feature 99 out of range");

  try {
    TrainedForest::Load(good, ForestBackend::kOpenCvRTrees);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), good + ": holds an agpush forest, expected opencv-rtrees");
  }
  EXPECT_EQ(TrainedForest::Load(good, ForestBackend::kAgpush).backend(), ForestBackend::kAgpush);
}

TEST(ForestFile, RejectsAnotherBackendsPayloadUnderThisBackendsHeader) {
  const std::string dir = agpush::test::MakeScratchDir();
  const test::Labelled train = test::Separable({10, 10}, 3, 1);
  TrainForest(train.X, train.y, 2, Options(ForestBackend::kOpenCvRTrees, 5, false), 1).Save(dir + "/rtrees.agrf");
  TrainForest(train.X, train.y, 2, Options(ForestBackend::kAgpush, 5, false), 1).Save(dir + "/agpush.agrf");
  std::string as_agpush = ReadBytes(dir + "/rtrees.agrf");
  SetU32(&as_agpush, 12, 0);
  FixChecksum(&as_agpush);
  WriteBytes(dir + "/a.agrf", as_agpush);
  EXPECT_EQ(LoadError(dir + "/a.agrf").rfind(dir + "/a.agrf: agpush forest: ", 0), 0u) << LoadError(dir + "/a.agrf");
  std::string as_rtrees = ReadBytes(dir + "/agpush.agrf");
  SetU32(&as_rtrees, 12, 1);
  FixChecksum(&as_rtrees);
  WriteBytes(dir + "/b.agrf", as_rtrees);
  EXPECT_EQ(LoadError(dir + "/b.agrf").rfind(dir + "/b.agrf: opencv-rtrees forest: ", 0), 0u)
      << LoadError(dir + "/b.agrf");
}

TEST(ForestFile, SaveNamesAPathItCannotWriteAndKeepsAnOldFile) {
  const std::string dir = agpush::test::MakeScratchDir();
  const test::Labelled train = test::Separable({10, 10}, 3, 1);
  const TrainedForest forest = TrainForest(train.X, train.y, 2, Options(ForestBackend::kAgpush, 3, false), 1);
  try {
    forest.Save(dir + "/no/such/dir/f.agrf");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/no/such/dir/f.agrf: cannot write: No such file or directory");
  }
  // Overwriting goes through a rename: a reader sees the old or the new file.
  WriteBytes(dir + "/f.agrf", "old");
  forest.Save(dir + "/f.agrf");
  EXPECT_EQ(TrainedForest::Load(dir + "/f.agrf").Predict(train.X), forest.Predict(train.X));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace agpush::learning
