#include "agpush/pipeline/dataset/inspect.h"

#include "agpush/base/files.h"
#include "pipeline/small_dataset.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

std::vector<test::SmallSample> Four() { return {{"topple"}, {"translate", 0.2}, {""}, {"rotate_left", -0.3}}; }

TEST(DatasetInspect, CountsObjectsLabelsAndReasons) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir, Four());
  InspectReport r = InspectDataset(dir);
  EXPECT_TRUE(r.ok()) << r.problems.front();
  EXPECT_EQ(r.rows, 4);
  EXPECT_EQ(r.valid, 3);
  EXPECT_EQ(r.invalid_reasons.at("no_effect"), 1);
  EXPECT_EQ(r.matrix.at("milk"), (std::vector<std::int64_t>{1, 1, 1, 0, 0}));  // ... rotate_right, roll
  const std::string text = FormatInspectReport(r);
  EXPECT_NE(text.find("milk                         1       1         1          0       3"), std::string::npos) << text;
  EXPECT_NE(text.find("  no_effect            1"), std::string::npos);
  EXPECT_NE(text.find("dataset OK"), std::string::npos);
  EXPECT_EQ(text.find("roll"), std::string::npos) << "no sample rolled: Table I's four columns only\n" << text;
  // A dataset with a roll shows its column.
  r.matrix.at("milk")[4] = 2;
  EXPECT_NE(FormatInspectReport(r).find("milk                         1       1         1          0       2       5"),
            std::string::npos)
      << FormatInspectReport(r);
}

TEST(DatasetInspect, ReportsEveryKindOfProblem) {
  const std::string dir = test::MakeScratchDir();
  const auto layout = test::WriteSmallDataset(dir, Four());
  std::filesystem::remove(layout.Cloud(1));
  std::filesystem::remove(layout.Poses(3));
  std::string csv = base::ReadTextFile(layout.SamplesCsv().string(), "s");
  csv.replace(csv.rfind(",13704"), 6, ",99");  // row 3 claims 99 points
  csv += csv.substr(csv.find("00000000"), csv.find('\n', csv.find("00000000")) - csv.find("00000000") + 1);
  base::WriteFileAtomically(layout.SamplesCsv().string(), csv);
  const InspectReport r = InspectDataset(dir);
  ASSERT_FALSE(r.ok());
  auto mentions = [&](const std::string& what) {
    for (const auto& p : r.problems)
      if (p.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(mentions(layout.Cloud(1).string() + ": missing (sample 00000001)"));
  EXPECT_TRUE(mentions(layout.Poses(3).string() + ": missing (sample 00000003)"));
  EXPECT_TRUE(mentions("13704 points, samples.csv says 99"));
  EXPECT_TRUE(mentions("sample 00000000 appears twice"));
  EXPECT_TRUE(mentions("not in id order"));
  EXPECT_THROW(InspectDataset(dir + "/nothing"), std::runtime_error);
}

}  // namespace
}  // namespace agpush::pipeline
