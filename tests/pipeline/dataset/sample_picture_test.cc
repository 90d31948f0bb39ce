#include "agpush/pipeline/dataset/sample_picture.h"

#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/generation/scenario.h"
#include "pipeline/pushed_box.h"
#include "pipeline/small_dataset.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace agpush::pipeline {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

using test::CloudOf;

// test::PushedBox: two cloud points whose x-y bounding box has its middle at
// (0, 0.75), a contact 2 cm in front of it and a push along +y; no depth image.
SampleContent PushAlongY() { return test::PushedBox(); }

// The default panel: 480 px across 0.40 m, 1200 px per metre; without a
// depth image or camera the depth panel is 480 * 4 / 3 = 640 px wide, so the
// top-down panel's centre (0, 0.75) is at column 640 + 240, row 64 + 240.
TEST(SamplePicture, TopDownMappingByHand) {
  const TopDownMapping m = SamplePictureTopDown(PushAlongY(), {});
  EXPECT_EQ(m.left, 640);
  EXPECT_EQ(m.top, 64);
  EXPECT_DOUBLE_EQ(m.centre_x, 0.0);
  EXPECT_NEAR(m.centre_y, 0.75, 1e-7);
  EXPECT_DOUBLE_EQ(m.metres_per_pixel, 0.40 / 480);
  EXPECT_EQ(m.Pixel(0, 0.73), Eigen::Vector2i(880, 328));
  EXPECT_EQ(m.Pixel(0.05, 0.80), Eigen::Vector2i(940, 244));
}

TEST(SamplePicture, ContactPointHasTheContactColourWhereTheMappingPutsIt) {
  const Picture p = DrawSamplePicture(PushAlongY());
  EXPECT_EQ(p.width, 640 + 480);
  EXPECT_EQ(p.height, 64 + 480);
  EXPECT_EQ(p.at(880, 328), ContactRgb());
  EXPECT_EQ(p.at(880 + 4, 328), ContactRgb());   // radius 5
  EXPECT_NE(p.at(880 + 7, 328), ContactRgb());
}

// The arrow ends at the contact: its shaft runs 0.08 m (96 px) back along -y
// (down the picture) and its head, at the contact end, opens downwards.
TEST(SamplePicture, PushArrowPointsAlongThePush) {
  const Picture p = DrawSamplePicture(PushAlongY());
  EXPECT_EQ(p.at(880, 328 + 48), PushArrowRgb());   // mid-shaft, y = 0.69
  EXPECT_EQ(p.at(880, 328 + 90), PushArrowRgb());   // near the tail, y = 0.655
  EXPECT_NE(p.at(880, 328 + 110), PushArrowRgb());  // past the tail
  EXPECT_NE(p.at(880, 328 - 48), PushArrowRgb());   // beyond the contact: no arrow
  // Head lines leave the tip at 45° backwards, 24 px (a quarter) long.
  EXPECT_EQ(p.at(880 - 12, 328 + 12), PushArrowRgb());
  EXPECT_EQ(p.at(880 + 12, 328 + 12), PushArrowRgb());
  EXPECT_NE(p.at(880 - 12, 328 - 12), PushArrowRgb());
}

// The object moved by (0.05, 0.05) without turning: the cloud point
// (-0.02, 0.74) is drawn again at (0.03, 0.79), i.e. 36 px right and 48 px up
// of the panel centre.
TEST(SamplePicture, FinalPoseMovesTheCloudByTheRecordedMotion) {
  const Picture p = DrawSamplePicture(PushAlongY());
  EXPECT_EQ(p.at(880 + 36, 304 - 48), FinalPoseRgb());
  EXPECT_NE(p.at(880 - 24, 304 + 12), FinalPoseRgb());  // the original point, drawn in the height ramp
}

// Camera at the origin of W looking along +z: the point (0.1, 0.05, 1) is at
// u = 570.3 * 0.1 + 319.5 = 376.53, v = 570.3 * 0.05 + 239.5 = 268.015.
TEST(SamplePicture, CloudIsProjectedIntoTheDepthImageThroughTheRecordedCamera) {
  const DatasetMeta::Pinhole camera{640, 480, 570.3, 570.3, 319.5, 239.5};
  const auto uv = ProjectToImage({0.1, 0.05, 1.0}, Eigen::Isometry3d::Identity(), camera);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), 376.53, 1e-9);
  EXPECT_NEAR(uv->y(), 268.015, 1e-9);
  EXPECT_FALSE(ProjectToImage({0.1, 0.05, -1.0}, Eigen::Isometry3d::Identity(), camera).has_value());

  SampleContent c = PushAlongY();
  c.cloud = CloudOf({{0.1f, 0.05f, 1.0f}});
  c.camera = camera;
  c.depth = sim::DepthImage{640, 480, std::vector<float>(640 * 480, 1.0f)};
  c.depth->z[10 * 640 + 10] = NAN;
  c.missing.clear();
  const Picture p = DrawSamplePicture(c);
  EXPECT_EQ(p.width, 640 + 480);
  EXPECT_EQ(p.at(377, 64 + 268), OverlayRgb());
  EXPECT_EQ(p.at(100, 64 + 100), std::vector<int>({230, 230, 230}));  // one depth: the nearest grey
  EXPECT_EQ(p.at(10, 64 + 10), std::vector<int>({0, 0, 0}));         // invalid
}

TEST(SamplePicture, TitleNamesIdObjectPosePushAndLabel) {
  EXPECT_EQ(SampleTitle(PushAlongY().row), "00000003  box upright  push bottom  label translate");
  SampleRow invalid = PushAlongY().row;
  invalid.status = sim::SampleStatus::kInvalid;
  invalid.label = sim::Label::kUnknown;
  invalid.reason = sim::InvalidReason::kNoContact;
  EXPECT_EQ(SampleTitle(invalid), "00000003  box upright  push bottom  invalid: no_contact");
}

TEST(SamplePicture, SubtitleGivesTheReasonAndWhatIsMissing) {
  SampleContent c = PushAlongY();
  EXPECT_EQ(SampleSubtitle(c), "not in the dataset: depth image");
  c.missing.clear();
  EXPECT_EQ(SampleSubtitle(c), "");
  c.row.status = sim::SampleStatus::kInvalid;
  c.row.reason = sim::InvalidReason::kLeftTable;
  EXPECT_EQ(SampleSubtitle(c), "invalid sample (left_table)");
  c.missing = {"cloud", "object poses"};
  EXPECT_EQ(SampleSubtitle(c), "invalid sample (left_table); not in the dataset: cloud, object poses");
  EXPECT_EQ(SheetCaption(c.row), "3 box upright");
}

// plots.h's white-to-navy heatmap, (247, 251, 255) + f (8 - 247, 48 - 251,
// 107 - 255), from f = 0.3 (light blue, the lowest point) to 1 (navy).
TEST(SamplePicture, HeightRampIsTheHeatmapFromLightBlueToNavy) {
  EXPECT_EQ(HeightRgb(0), std::vector<int>({175, 190, 211}));
  EXPECT_EQ(HeightRgb(0.5), std::vector<int>({92, 119, 159}));  // f = 0.65
  EXPECT_EQ(HeightRgb(1), std::vector<int>({8, 48, 107}));
  EXPECT_EQ(HeightRgb(2), HeightRgb(1));
}

// An invalid sample without a cloud still draws, with its reason in red in
// the second title line.
TEST(SamplePicture, InvalidSampleWithoutCloudIsDrawnWithItsReason) {
  SampleContent c = PushAlongY();
  c.row.status = sim::SampleStatus::kInvalid;
  c.row.reason = sim::InvalidReason::kNoContact;
  c.row.contact_true_x = c.row.contact_true_y = c.row.contact_true_z = SampleRow::kMissing;
  c.cloud.reset();
  c.poses.clear();
  const Picture p = DrawSamplePicture(c);
  int red = 0;
  for (int v = 36; v < 56; ++v) {
    for (int u = 0; u < p.width; ++u) red += p.at(u, v)[0] > 150 && p.at(u, v)[2] < 100;
  }
  EXPECT_GT(red, 50);
  EXPECT_NE(p.at(880, 328), ContactRgb());
}

TEST(SamplePicture, OptionsNameTheBadField) {
  SamplePictureOptions o;
  o.panel_size = 10;
  EXPECT_THROW_MESSAGE(o.Validate(), std::invalid_argument,
                       HasSubstr("SamplePictureOptions::panel_size must be >= 64, got 10"));
  SheetOptions s;
  s.per_label = 0;
  EXPECT_THROW_MESSAGE(s.Validate(), std::invalid_argument, HasSubstr("SheetOptions::per_label must be in [1, 200], got 0"));
  s.per_label = 1;
  s.top_down_width_m = -1;
  EXPECT_THROW_MESSAGE(s.Validate(), std::invalid_argument, HasSubstr("SheetOptions::top_down_width_m must be > 0"));
}

// Real data (tests/data/real): organised Kinect clouds gave depth images
// and fitted pinholes, but there are no object poses and no Bullet contact.
TEST(SamplePicture, RealFixtureSampleHasDepthButNoPosesOrContactAndSaysSo) {
  const Dataset d = ReadDataset(test::TestDataPath("real/dataset"));
  const DatasetMeta meta = ReadDatasetMeta(d.layout.DatasetYaml().string());
  const SampleContent c = ReadSampleContent(d, meta, 0);
  EXPECT_THAT(c.missing, ElementsAre("object poses", "contact point"));
  ASSERT_TRUE(c.depth && c.camera && c.cloud);
  EXPECT_NEAR(c.camera->fx, 524.999993, 1e-9);  // cameras.csv, not dataset.yaml
  EXPECT_TRUE(c.poses.empty());
  const Picture p = DrawSamplePicture(c);
  EXPECT_EQ(p.width, 640 + 480);
  EXPECT_EQ(p.height, 64 + 480);
  // The overlay lands on the depth pixels the cloud came from: the point's
  // z in the camera frame equals the image's depth there (mm rounding).
  int checked = 0, agree = 0;
  const Eigen::Isometry3d X_CW = c.cloud->X_WC.inverse();
  for (const auto& q : c.cloud->points->points) {
    const Eigen::Vector3d p_W = q.getVector3fMap().cast<double>();
    const auto uv = ProjectToImage(p_W, c.cloud->X_WC, *c.camera);
    ASSERT_TRUE(uv.has_value());
    const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
    ASSERT_TRUE(u >= 0 && v >= 0 && u < 640 && v < 480);
    ++checked;
    agree += std::abs(c.depth->at(u, v) - (X_CW * p_W).z()) < 0.002;
    if (checked <= 200) {
      EXPECT_EQ(p.at(u, 64 + v), OverlayRgb()) << u << "," << v;
    }
  }
  EXPECT_GT(agree, checked * 99 / 100) << agree << " of " << checked;
}

TEST(SamplePicture, UnknownIdIsAnErrorNamingIt) {
  const Dataset d = ReadDataset(test::TestDataPath("real/dataset"));
  const DatasetMeta meta = ReadDatasetMeta(d.layout.DatasetYaml().string());
  EXPECT_THROW_MESSAGE(ReadSampleContent(d, meta, 99), std::invalid_argument,
                       HasSubstr("no sample with id 99 (its ids run from 0 to 11)"));
}

// Labels by id: 0 topple, 1 translate, 2 invalid, 3 topple, 4 rotate_left,
// 5 topple. Two per label: topple 0, 3 (not 5); translate 1; rotate_left 4.
TEST(SamplePicture, SheetTakesTheFirstValidIdsOfEachLabelInClassOrder) {
  const std::string dir = test::MakeScratchDir() + "/small";
  test::WriteSmallDataset(dir, {{"topple"}, {"translate"}, {""}, {"topple"}, {"rotate_left"}, {"topple"}});
  const Dataset d = ReadDataset(dir);
  const auto ids = SheetIds(d, 2);
  ASSERT_EQ(d.ClassNames(), std::vector<std::string>({"topple", "translate", "rotate_left"}));
  EXPECT_EQ(ids, std::vector<std::vector<std::int64_t>>({{0, 3}, {1}, {4}}));
  SheetOptions o;
  o.per_label = 2;
  const Picture p = DrawLabelSheet(d, ReadDatasetMeta(d.layout.DatasetYaml().string()), o);
  EXPECT_EQ(p.width, 150 + 2 * (160 + 6) + 6);
  EXPECT_EQ(p.height, 44 + 3 * (160 + 22) + 6);
  const auto contents = ReadSheetContent(d, ReadDatasetMeta(d.layout.DatasetYaml().string()), 2);
  ASSERT_EQ(contents.size(), 3u);
  EXPECT_EQ(contents[0].size(), 2u);
  EXPECT_EQ(contents[0][1].row.index, 3);
  EXPECT_EQ(contents[2][0].row.label, sim::Label::kRotateLeft);
  EXPECT_EQ(contents[2][0].cloud->points->size(), features::LoadObjectCloud(d.layout.Cloud(4).string()).points->size());
  EXPECT_FALSE(contents[2][0].depth.has_value());
  // The translate row has one sample: its second cell stays blank.
  EXPECT_EQ(p.at(150 + 166 + 80, 44 + 182 + 80), std::vector<int>({255, 255, 255}));
}

// A generated dataset with depth images: the sample has everything, and the
// cloud projects onto its own depth pixels through dataset.yaml's camera.
// Each test generates its own (ctest runs the tests of a binary in parallel
// processes, so a shared folder would race).
std::string GenerateSmoke() {
  GenerateOptions o;
  o.out_dir = test::MakeScratchDir() + "/smoke";
  o.jobs = 2;
  o.count = 3;
  GenerateDataset(LoadScenario(test::SourcePath("scenarios/smoke.yaml")), o);
  return o.out_dir;
}

TEST(SmokePicture, ValidSampleHasEveryPanelAndItsContactWhereTheMappingPutsIt) {
  const Dataset d = ReadDataset(GenerateSmoke());
  ASSERT_FALSE(d.valid.empty());
  const SampleRow& row = d.rows[d.valid.front()];
  const SampleContent c = ReadSampleContent(d, ReadDatasetMeta(d.layout.DatasetYaml().string()), row.index);
  EXPECT_TRUE(c.missing.empty()) << c.missing.front();
  ASSERT_TRUE(c.depth && c.camera && c.cloud);
  EXPECT_GE(c.poses.size(), 2u);
  const Picture p = DrawSamplePicture(c);
  const TopDownMapping m = SamplePictureTopDown(c, {});
  const Eigen::Vector2i contact = m.Pixel(row.contact_true_x, row.contact_true_y);
  EXPECT_EQ(p.at(contact.x(), contact.y()), ContactRgb());

  const Eigen::Isometry3d X_CW = c.cloud->X_WC.inverse();
  int agree = 0;
  for (const auto& q : c.cloud->points->points) {
    const Eigen::Vector3d p_W = q.getVector3fMap().cast<double>();
    const auto uv = ProjectToImage(p_W, c.cloud->X_WC, *c.camera);
    ASSERT_TRUE(uv.has_value());
    const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
    agree += std::abs(uv->x() - u) < 0.05 && std::abs(uv->y() - v) < 0.05 &&
             std::abs(c.depth->at(u, v) - (X_CW * p_W).z()) < 0.002;
    EXPECT_EQ(p.at(u, kTitleHeight + v), OverlayRgb());
  }
  EXPECT_GT(agree, static_cast<int>(c.cloud->points->size()) * 99 / 100);
}

// A toppled object's cloud at its final pose stays inside the top-down panel.
TEST(SmokePicture, ToppledCloudAtItsFinalPoseFitsThePanel) {
  const Dataset d = ReadDataset(GenerateSmoke());
  const DatasetMeta meta = ReadDatasetMeta(d.layout.DatasetYaml().string());
  int toppled = 0;
  for (std::size_t k : d.valid) {
    if (d.rows[k].label != sim::Label::kTopple) continue;
    const SampleContent c = ReadSampleContent(d, meta, d.rows[k].index);
    ASSERT_TRUE(c.cloud && c.poses.size() >= 2);
    ++toppled;
    auto pose = [](const sim::PoseSample& p) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = p.q_WO.normalized().toRotationMatrix();
      X.translation() = p.p_WO;
      return X;
    };
    const Eigen::Isometry3d motion = pose(c.poses.back()) * pose(c.poses.front()).inverse();
    const TopDownMapping m = SamplePictureTopDown(c, {});
    for (const auto& q : c.cloud->points->points) {
      const Eigen::Vector3d f = motion * q.getVector3fMap().cast<double>();
      const Eigen::Vector2i px = m.Pixel(f.x(), f.y());
      ASSERT_GE(px.x(), m.left);
      ASSERT_LT(px.x(), m.left + m.size);
      ASSERT_GE(px.y(), m.top);
      ASSERT_LT(px.y(), m.top + m.size);
    }
  }
  EXPECT_GE(toppled, 1);
}

TEST(SmokePicture, NoDepthDatasetSaysTheDepthImageIsMissing) {
  const std::string source = GenerateSmoke();
  const std::string copy = std::filesystem::path(source).parent_path().string() + "/nodepth";
  std::filesystem::copy(source, copy, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(copy + "/depth");
  const Dataset d = ReadDataset(copy);
  const SampleContent c = ReadSampleContent(d, ReadDatasetMeta(d.layout.DatasetYaml().string()), d.rows[d.valid.front()].index);
  EXPECT_THAT(c.missing, ElementsAre("depth image"));
  const Picture p = DrawSamplePicture(c);
  EXPECT_EQ(p.width, 640 + 480);  // the camera's 640 × 480 frame, drawn without an image
}

}  // namespace
}  // namespace agpush::pipeline
