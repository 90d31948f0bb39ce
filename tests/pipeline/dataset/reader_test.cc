#include "agpush/pipeline/dataset/reader.h"

#include "pipeline/small_dataset.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

TEST(DatasetReader, ReadsRowsAndValidSamples) {
  const std::string dir = test::MakeScratchDir();
  test::WriteSmallDataset(dir, {{"translate"}, {""}, {"topple", 0.3}});
  const Dataset d = ReadDataset(dir);
  ASSERT_EQ(d.rows.size(), 3u);
  EXPECT_EQ(d.valid, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(sim::ToString(d.rows[1].reason), "no_effect");
  // The classes are the valid rows' labels, in sim::ClassLabels() order
  // (topple before translate, whatever the row order).
  EXPECT_EQ(d.classes, (std::vector<sim::Label>{sim::Label::kTopple, sim::Label::kTranslate}));
  EXPECT_EQ(d.ClassNames(), (std::vector<std::string>{"topple", "translate"}));
  EXPECT_EQ(d.ClassIndex(sim::Label::kTranslate), 1);
  EXPECT_EQ(d.ClassIndex(sim::Label::kRotateRight), -1);
  EXPECT_EQ(d.ClassIndex(sim::Label::kUnknown), -1);
}

TEST(DatasetReader, UnionOfClassesKeepsTheCanonicalOrder) {
  using sim::Label;
  EXPECT_EQ(UnionOfClasses({Label::kRotateRight, Label::kTranslate}, {Label::kTopple}),
            (std::vector<Label>{Label::kTopple, Label::kTranslate, Label::kRotateRight}));
  EXPECT_EQ(ClassNamesOf({Label::kRotateLeft}), std::vector<std::string>{"rotate_left"});
}

TEST(DatasetReader, MissingPiecesAreErrorsNamingThem) {
  EXPECT_THROW(ReadDataset("/nonexistent/dataset"), std::runtime_error);
  const std::string dir = test::MakeScratchDir();
  const auto layout = test::WriteSmallDataset(dir, {{"translate"}, {"topple"}});
  std::filesystem::remove(layout.Cloud(1));
  EXPECT_THROW_MESSAGE(ReadDataset(dir), std::runtime_error, layout.Cloud(1).string() + ": missing (sample 00000001)");
  std::filesystem::remove(layout.SamplesCsv());
  EXPECT_THROW(ReadDataset(dir), std::runtime_error);
}

TEST(DatasetReader, CamerasCsvGivesEachSamplesPinhole) {
  const auto cams = ParseCamerasCsv(
      "id,width,height,fx,fy,cx,cy\n00000000,640,480,525,524.5,319.5,239.5\n00000003,320,240,262.5,262.5,159.5,119.5\n",
      "c.csv");
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_EQ(cams.at(0).width, 640);
  EXPECT_EQ(cams.at(0).fy, 524.5);
  EXPECT_EQ(cams.at(3).height, 240);
  EXPECT_EQ(cams.at(3).cx, 159.5);
}

TEST(DatasetReader, MalformedCamerasCsvNamesTheLineAndField) {
  const std::string head = "id,width,height,fx,fy,cx,cy\n";
  EXPECT_THROW_MESSAGE(ParseCamerasCsv("id,w\n", "c.csv"), std::invalid_argument,
                       "c.csv:1: not a cameras.csv header (expected 'id,width,height,fx,fy,cx,cy')");
  EXPECT_THROW_MESSAGE(ParseCamerasCsv(head + "1,640,480,525\n", "c.csv"), std::invalid_argument,
                       "c.csv:2: expected 7 fields, got 4");
  EXPECT_THROW_MESSAGE(ParseCamerasCsv(head + "1,99999999999999999999,480,525,525,1,1\n", "c.csv"),
                       std::invalid_argument, "c.csv:2: width: '99999999999999999999' is out of range [1, 100000]");
  EXPECT_THROW_MESSAGE(ParseCamerasCsv(head + "1,640,0,525,525,1,1\n", "c.csv"), std::invalid_argument,
                       "c.csv:2: height: '0' is out of range [1, 100000]");
  EXPECT_THROW_MESSAGE(ParseCamerasCsv(head + "1,640,480,nan,525,1,1\n", "c.csv"), std::invalid_argument,
                       "c.csv:2: fx: 'nan' is not a finite number");
  EXPECT_THROW_MESSAGE(ParseCamerasCsv(head + "1,640,480,-5,525,1,1\n", "c.csv"), std::invalid_argument,
                       "c.csv:2: focal lengths must be positive");
  EXPECT_THROW_MESSAGE(ParseCamerasCsv(head + "1,640,480,5,5,1,1\n1,640,480,5,5,1,1\n", "c.csv"),
                       std::invalid_argument, "c.csv:3: sample 1 appears twice");
}

}  // namespace
}  // namespace agpush::pipeline
