#include "agpush/pipeline/dataset/sample_view.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/convert.h"
#include "agpush/pipeline/dataset/embedded_view.h"
#include "agpush/pipeline/dataset/poses_csv.h"
#include "agpush/pipeline/generation/generator.h"
#include "agpush/pipeline/generation/scenario.h"
#include "pipeline/pushed_box.h"
#include "pipeline/small_dataset.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace agpush::pipeline {
namespace {

using ::testing::HasSubstr;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A reference decoder, written apart from the page writer's encoder.
std::string DecodeBase64(const std::string& text) {
  static const std::string kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  EXPECT_EQ(text.size() % 4, 0u);
  std::string bytes;
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    const std::size_t digit = kDigits.find(c);
    EXPECT_NE(digit, std::string::npos) << c;
    bits = bits << 6 | static_cast<std::uint32_t>(digit);
    count += 6;
    if (count >= 8) {
      count -= 8;
      bytes.push_back(static_cast<char>(bits >> count & 0xff));
    }
  }
  return bytes;
}

// The little-endian numbers of a B64 field (the test host is little-endian,
// checked by HostIsLittleEndian).
template <typename T>
std::vector<T> Numbers(const YAML::Node& field) {
  const std::string bytes = DecodeBase64(field.as<std::string>());
  EXPECT_EQ(bytes.size() % sizeof(T), 0u);
  std::vector<T> values(bytes.size() / sizeof(T));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

// The poses' numbers row by row, in the poses CSV's column order.
std::vector<double> PoseRows(const std::vector<sim::PoseSample>& poses) {
  std::vector<double> rows;
  for (const auto& p : poses) {
    rows.insert(rows.end(), {p.t, p.p_WO.x(), p.p_WO.y(), p.p_WO.z(), p.q_WO.w(), p.q_WO.x(), p.q_WO.y(), p.q_WO.z()});
  }
  return rows;
}

std::uint32_t Bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The page's data: the JSON of #agpush-data, read by yaml-cpp (JSON is YAML).
YAML::Node PageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"agpush-data\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return YAML::Load(html.substr(begin + open.size(), end - begin - open.size()));
}

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// test::PushedBox with numbers no short decimal holds, so that only exact
// copies compare equal, and a trajectory.
SampleContent Pushed() {
  SampleContent c = test::PushedBox();
  c.missing.clear();
  c.row.contact_true_x = 0.1 / 3;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation() = Eigen::Vector3d(0, -0.1, 0.9);
  c.cloud = test::CloudOf({{-0.02f, 0.74f, 0.01f}, {0.02f / 3, 0.76f, 0.1f}, {1e-7f, 0.75f, 0.07f}}, X_WC);
  c.poses.clear();
  for (int i = 0; i < 3; ++i) {
    sim::PoseSample p;
    p.t = i / 60.0;
    p.p_WO = {0.01 * i / 7, 0.75 + 0.02 * i / 3, 0.05};
    p.q_WO = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i / 3, Eigen::Vector3d::UnitZ()));
    c.poses.push_back(p);
    c.trajectory.push_back({i / 60.0, {0.1 / 7, 0.6 + 0.01 * i / 3, 0.05}});
  }
  return c;
}

TEST(SampleView, HostIsLittleEndian) {
  const std::uint16_t one = 1;
  EXPECT_EQ(*reinterpret_cast<const unsigned char*>(&one), 1);
}

TEST(SampleView, CloudDecodesToTheCloudsCoordinatesBitForBit) {
  const SampleContent c = Pushed();
  const YAML::Node sample = PageData(SampleViewHtml(c))["samples"][0];
  const auto xyz = Numbers<float>(sample["cloud"]);
  ASSERT_EQ(xyz.size(), 9u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& p = c.cloud->points->points[i];
    EXPECT_EQ(Bits(xyz[3 * i]), Bits(p.x));
    EXPECT_EQ(Bits(xyz[3 * i + 1]), Bits(p.y));
    EXPECT_EQ(Bits(xyz[3 * i + 2]), Bits(p.z));
  }
  EXPECT_EQ(sample["height_range"].as<std::vector<double>>(), std::vector<double>({0.01f, 0.1f}));
  EXPECT_EQ(sample["sensor"].as<std::vector<double>>(), std::vector<double>({0, -0.1, 0.9}));
}

TEST(SampleView, PosesTrajectoryContactAndPushAreTheSamplesValues) {
  const SampleContent c = Pushed();
  const YAML::Node sample = PageData(SampleViewHtml(c))["samples"][0];
  std::vector<double> trajectory;
  for (const auto& s : c.trajectory) trajectory.insert(trajectory.end(), {s.t, s.p_WF.x(), s.p_WF.y(), s.p_WF.z()});
  EXPECT_EQ(Numbers<double>(sample["poses"]), PoseRows(c.poses));
  EXPECT_EQ(Numbers<double>(sample["trajectory"]), trajectory);
  EXPECT_EQ(sample["contact"].as<std::vector<double>>(), std::vector<double>({0.1 / 3, 0.73, 0.05}));
  EXPECT_EQ(sample["push"].as<std::vector<double>>(), std::vector<double>({0, 1}));
  EXPECT_EQ(sample["id"].as<int>(), 3);
}

TEST(SampleView, TitleIsThePicturesAndTheLegendGivesTheHeights) {
  const std::string html = SampleViewHtml(Pushed());
  const YAML::Node data = PageData(html);
  EXPECT_EQ(data["kind"].as<std::string>(), "sample");
  EXPECT_EQ(data["samples"][0]["title"].as<std::string>(), "00000003  box upright  push bottom  label translate");
  EXPECT_EQ(data["samples"][0]["caption"].as<std::string>(), "3 box upright");
  EXPECT_THAT(html, HasSubstr("<title>agpush show: 00000003  box upright  push bottom  label translate</title>"));
  EXPECT_THAT(html, HasSubstr("<h1 id=\"title\">00000003  box upright  push bottom  label translate</h1>"));
  EXPECT_EQ(Count(html, "id=\"subtitle\""), 0u);  // a valid sample with every file: no second line
  EXPECT_THAT(html, HasSubstr("<span id=\"height-high\">0.100 m</span><span id=\"height-low\">0.010 m</span>"));
  // The scale's colours are the PNG's height ramp, HeightRgb(0) and (1).
  EXPECT_EQ(data["ramp"].as<std::vector<std::vector<int>>>(),
            std::vector<std::vector<int>>({{175, 190, 211}, {8, 48, 107}}));
  EXPECT_THAT(html, HasSubstr("linear-gradient(to top, rgb(175, 190, 211), rgb(8, 48, 107))"));
  // The view's other colours are the PNG's, as the legend gives them.
  EXPECT_EQ(data["colours"]["moved"].as<std::vector<int>>(), FinalPoseRgb());
  EXPECT_EQ(data["colours"]["trajectory"].as<std::vector<int>>(), TrajectoryRgb());
  EXPECT_EQ(data["colours"]["push"].as<std::vector<int>>(), PushArrowRgb());
  EXPECT_EQ(data["colours"]["contact"].as<std::vector<int>>(), ContactRgb());
  EXPECT_THAT(html, HasSubstr("<li><span class=\"swatch\" style=\"background: rgb(220, 20, 60)\"></span>the contact</li>"));
}

TEST(SampleView, InvalidSampleWithoutCloudGivesItsReason) {
  SampleContent c = Pushed();
  c.row.status = sim::SampleStatus::kInvalid;
  c.row.label = sim::Label::kUnknown;
  c.row.reason = sim::InvalidReason::kNoContact;
  c.row.contact_true_x = c.row.contact_true_y = c.row.contact_true_z = SampleRow::kMissing;
  c.cloud.reset();
  c.poses.clear();
  c.missing = {"cloud", "object poses", "contact point"};
  const std::string html = SampleViewHtml(c);
  EXPECT_THAT(html, HasSubstr("<h1 id=\"title\">00000003  box upright  push bottom  invalid: no_contact</h1>"));
  EXPECT_THAT(html, HasSubstr("<p id=\"subtitle\" class=\"invalid\">invalid sample (no_contact); not in the dataset: "
                              "cloud, object poses, contact point</p>"));
  const YAML::Node sample = PageData(html)["samples"][0];
  EXPECT_TRUE(sample["cloud"].IsNull());
  EXPECT_TRUE(sample["contact"].IsNull());
  EXPECT_EQ(sample["poses"].as<std::string>(), "");
  EXPECT_THAT(html, HasSubstr("<span id=\"height-high\">highest point</span>"));
}

// A name with markup stays text: escaped in the HTML, \u-escaped in the JSON,
// so that nothing ends a <script> element early.
TEST(SampleView, TextIsEscapedForHtmlAndScript) {
  SampleContent c = Pushed();
  c.row.object = "a<b>&\"c</script>";
  const std::string html = SampleViewHtml(c);
  EXPECT_THAT(html, HasSubstr("<h1 id=\"title\">00000003  a&lt;b&gt;&amp;&quot;c&lt;/script&gt; upright"));
  EXPECT_THAT(html, HasSubstr("\"caption\": \"3 a\\u003cb\\u003e\\u0026\\\"c\\u003c/script\\u003e upright\""));
  EXPECT_EQ(PageData(html)["samples"][0]["caption"].as<std::string>(), "3 a<b>&\"c</script> upright");
  EXPECT_EQ(Count(html, "</script"), 4u);  // data, three.js, OrbitControls, the view
}

TEST(SampleView, InlinesTheVendoredThreeJsWithItsLicence) {
  const std::string html = SampleViewHtml(Pushed());
  const std::string three = ReadText(test::SourcePath("third_party/three/three.module.min.js"));
  EXPECT_EQ(std::string(ThreeModuleText()), three);
  EXPECT_EQ(std::string(ThreeOrbitControlsText()), ReadText(test::SourcePath("third_party/three/OrbitControls.js")));
  EXPECT_EQ(std::string(ViewScriptText()), ReadText(test::SourcePath("tools/pipeline/src/dataset/sample_view.js")));
  EXPECT_EQ(Count(html, "<script type=\"text/plain\" id=\"three-module\">\n" + three + "\n</script>"), 1u);
  EXPECT_THAT(three, HasSubstr("const t=\"170\""));  // REVISION
  EXPECT_THAT(html, HasSubstr("Copyright © 2010-2024 three.js authors"));
  EXPECT_THAT(html, HasSubstr("THE SOFTWARE IS PROVIDED &quot;AS IS&quot;, WITHOUT WARRANTY OF ANY KIND"));
  // All but three.js is small: the page is three.js, its controls and a few kB.
  EXPECT_LT(html.size() - three.size() - std::strlen(ThreeOrbitControlsText()), 40000u);
}

// Labels by id: 0 topple, 1 translate, 2 invalid, 3 topple, 4 rotate_left,
// 5 topple: two per label are topple 0, 3; translate 1; rotate_left 4.
TEST(SheetView, RowsAreTheSheetsSelectionWithEachSamplesCloud) {
  const std::string dir = test::MakeScratchDir() + "/small";
  test::WriteSmallDataset(dir, {{"topple"}, {"translate"}, {""}, {"topple"}, {"rotate_left"}, {"topple"}});
  const Dataset d = ReadDataset(dir);
  SheetOptions o;
  o.per_label = 2;
  const std::string html = LabelSheetViewHtml(d, ReadDatasetMeta(d.layout.DatasetYaml().string()), o);
  const YAML::Node data = PageData(html);
  EXPECT_EQ(data["kind"].as<std::string>(), "sheet");
  EXPECT_EQ(data["title"].as<std::string>(), "small: the first 2 valid samples of each label");
  std::vector<std::string> labels;
  std::vector<std::vector<std::int64_t>> ids;
  for (const auto& row : data["rows"]) {
    labels.push_back(row["label"].as<std::string>());
    ids.emplace_back();
    for (const auto& k : row["samples"]) ids.back().push_back(data["samples"][k.as<int>()]["id"].as<std::int64_t>());
  }
  EXPECT_EQ(labels, std::vector<std::string>({"topple", "translate", "rotate_left"}));
  EXPECT_EQ(ids, SheetIds(d, 2));
  EXPECT_EQ(Count(html, "class=\"cell-view\""), 4u);
  EXPECT_THAT(html, HasSubstr("<div class=\"cell-view\" data-sample=\"1\" title=\"00000003  milk"));
  for (const auto& sample : data["samples"]) {
    const auto cloud = features::LoadObjectCloud(d.layout.Cloud(sample["id"].as<std::int64_t>()).string());
    const auto xyz = Numbers<float>(sample["cloud"]);
    ASSERT_EQ(xyz.size(), 3 * cloud.points->size());
    for (std::size_t i = 0; i < cloud.points->size(); ++i) {
      ASSERT_EQ(Bits(xyz[3 * i + 2]), Bits(cloud.points->points[i].z)) << i;
    }
  }
}

TEST(SheetView, OptionsAreValidated) {
  const Dataset d = ReadDataset(test::TestDataPath("real/dataset"));
  SheetOptions o;
  o.per_label = 0;
  EXPECT_THROW_MESSAGE(LabelSheetViewHtml(d, ReadDatasetMeta(d.layout.DatasetYaml().string()), o),
                       std::invalid_argument, HasSubstr("SheetOptions::per_label must be in [1, 200], got 0"));
}

TEST(WriteViewHtml, WritesThePageAndRefusesAnotherExtension) {
  const std::string dir = test::MakeScratchDir();
  WriteViewHtml(dir + "/v.html", "<!DOCTYPE html>\n");
  EXPECT_EQ(ReadText(dir + "/v.html"), "<!DOCTYPE html>\n");
  EXPECT_THROW_MESSAGE(WriteViewHtml(dir + "/v.png", "x"), std::invalid_argument,
                       HasSubstr("v.png: a 3-D view's path must end in .html"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/v.png"));
}

// A generated dataset, in both storage layouts: the page holds the poses
// and trajectory the CSV files hold, and the cloud the PCD holds, and the
// two layouts give the same page byte for byte.
TEST(SmokeView, PosesAndCloudAreTheFilesInBothLayouts) {
  GenerateOptions g;
  const std::string scratch = test::MakeScratchDir();
  g.out_dir = scratch + "/files/smoke";
  g.jobs = 2;
  g.count = 3;
  g.write_depth = false;
  GenerateDataset(LoadScenario(test::SourcePath("scenarios/smoke.yaml")), g);
  const Dataset files = ReadDataset(g.out_dir);
  ASSERT_FALSE(files.valid.empty());
  const std::int64_t id = files.rows[files.valid.front()].index;
  const DatasetMeta meta = ReadDatasetMeta(files.layout.DatasetYaml().string());
  const std::string html = SampleViewHtml(ReadSampleContent(files, meta, id, false));
  const YAML::Node sample = PageData(html)["samples"][0];

  const std::vector<double> csv = PoseRows(ParsePosesCsv(ReadText(files.layout.Poses(id).string()), "poses"));
  ASSERT_GE(csv.size(), 16u);
  EXPECT_EQ(Numbers<double>(sample["poses"]), csv);
  const auto cloud = features::LoadObjectCloud(files.layout.Cloud(id).string());
  const auto xyz = Numbers<float>(sample["cloud"]);
  ASSERT_EQ(xyz.size(), 3 * cloud.points->size());
  for (std::size_t i = 0; i < cloud.points->size(); ++i) {
    ASSERT_EQ(Bits(xyz[3 * i]), Bits(cloud.points->points[i].x)) << i;
  }

  const std::string tar = scratch + "/tar/smoke";  // the same folder name: the sheet's title has it
  ConvertDataset(g.out_dir, StorageLayout::kTar, tar);
  const Dataset packed = ReadDataset(tar);
  EXPECT_EQ(SampleViewHtml(ReadSampleContent(packed, meta, id, false)), html);
  EXPECT_EQ(LabelSheetViewHtml(packed, meta), LabelSheetViewHtml(files, meta));
}

}  // namespace
}  // namespace agpush::pipeline
