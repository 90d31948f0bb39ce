#include "agpush/pipeline/dataset/samples_csv.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agpush::pipeline {
namespace {

SampleRow Valid() {
  SampleRow r;
  r.index = 42;
  r.object = "book";
  r.pose = "flat";
  r.push_category = sim::PushCategory::kLeft;
  r.label = sim::Label::kRotateRight;
  r.status = sim::SampleStatus::kValid;
  r.seed = 18446744073709551615ull;
  r.start_x = 0.1;
  r.start_y = 0.75;
  r.start_yaw_deg = -12.5;
  r.scale = 1;
  r.mass = 0.5;
  r.friction = 0.4;
  r.contact_true_x = -0.05;
  r.contact_true_y = 0.665;
  r.contact_true_z = 0.015;
  r.push_dx = 0;
  r.push_dy = 1;
  r.push_dz = 0;
  r.disp_x = 0.01;
  r.disp_y = 0.08;
  r.disp_z = 0;
  r.yaw_change_deg = -31.25;
  r.tilt_deg = 0.5;
  r.travel_m = 0.0812;
  r.points = 2048;
  r.distractors = 2;
  return r;
}

TEST(SamplesCsv, FormatsTheDocumentedColumns) {
  EXPECT_EQ(FormatSampleRow(Valid()),
            "00000042,book,flat,left,rotate_right,valid,\"\",18446744073709551615,0.1,0.75,-12.5,1,0.5,0.4,-0.05,0.665,"
            "0.015,0,1,0,0.01,0.08,0,-31.25,0.5,0.0812,2048,2");
  SampleRow invalid;
  invalid.index = 7;
  invalid.object = "cup";
  invalid.pose = "upright";
  invalid.push_category = sim::PushCategory::kTop;
  invalid.reason = sim::InvalidReason::kNoContact;
  invalid.seed = 3;
  // distractors unknown (imported real data): an empty field.
  EXPECT_EQ(FormatSampleRow(invalid), "00000007,cup,upright,top,unknown,invalid,\"no_contact\",3,,,,,,,,,,,,,,,,,,,0,");
}

TEST(SamplesCsv, RoundTrips) {
  const SampleRow r = ParseSampleRow(FormatSampleRow(Valid()), "mem");
  EXPECT_EQ(FormatSampleRow(r), FormatSampleRow(Valid()));
  EXPECT_EQ(r.seed, 18446744073709551615ull);
  SampleRow invalid;
  invalid.reason = sim::InvalidReason::kNoContact;
  EXPECT_TRUE(std::isnan(ParseSampleRow(FormatSampleRow(invalid), "m").start_x));
  EXPECT_EQ(ParseSampleRow(FormatSampleRow(invalid), "m").distractors, -1);
  // A row written before the distractors column existed still reads, unknown.
  const std::string old = FormatSampleRow(Valid()).substr(0, FormatSampleRow(Valid()).rfind(','));
  EXPECT_EQ(ParseSampleRow(old, "old").points, 2048);
  EXPECT_EQ(ParseSampleRow(old, "old").distractors, -1);
}

TEST(SamplesCsv, BadRowsNameTheColumn) {
  auto error = [](std::string line) {
    try {
      ParseSampleRow(line, "samples.csv:3");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string good = FormatSampleRow(Valid());
  EXPECT_EQ(error("1,2,3"), "samples.csv:3: expected 28 (or 31 with dimensions) columns, got 3");
  std::string bad_mass = good;
  bad_mass.replace(bad_mass.find(",0.5,0.4,"), 9, ",heavy,0.4,");
  EXPECT_EQ(error(bad_mass), "samples.csv:3: mass: 'heavy' is not a finite number");
  std::string bad_label = good;
  bad_label.replace(bad_label.find("rotate_right"), 12, "spin");
  EXPECT_EQ(error(bad_label), "samples.csv:3: label: 'spin' is not a label");
  std::string no_reason = FormatSampleRow(SampleRow{});
  EXPECT_EQ(error(no_reason), "samples.csv:3: reason: an invalid row needs a reason");
}

// Datasets of procedural objects add the drawn size; the columns round-trip
// and a cylinder's empty third stays empty.
TEST(SamplesCsv, DimensionColumnsRoundTrip) {
  EXPECT_EQ(SamplesCsvHeader(true), SamplesCsvHeader() + ",dim_x,dim_y,dim_z");
  SampleRow row;
  row.index = 4;
  row.object = "random_cylinder";
  row.pose = "upright";
  row.reason = sim::InvalidReason::kNoEffect;
  row.dim_x = 0.031;
  row.dim_y = 0.125;
  const std::string line = FormatSampleRow(row, true);
  EXPECT_EQ(line.substr(line.size() - 13), ",0.031,0.125,");
  EXPECT_EQ(FormatSampleRow(row).find("0.031"), std::string::npos);  // no columns without the flag
  const SampleRow back = ParseSampleRow(line, "samples.csv:2");
  EXPECT_EQ(back.dim_x, 0.031);
  EXPECT_EQ(back.dim_y, 0.125);
  EXPECT_TRUE(std::isnan(back.dim_z));
  EXPECT_TRUE(std::isnan(ParseSampleRow(FormatSampleRow(row), "samples.csv:2").dim_x));
}

}  // namespace
}  // namespace agpush::pipeline
