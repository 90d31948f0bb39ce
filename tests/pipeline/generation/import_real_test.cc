#include "agpush/pipeline/generation/import_real.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/samples_csv.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& manifest) {
  const std::string dir = test::MakeScratchDir();
  base::WriteFileAtomically(dir + "/m.yaml", manifest);
  ImportOptions o;
  o.out_dir = dir + "/out";
  try {
    ImportReal(dir + "/m.yaml", o);
  } catch (const std::exception& e) {
    return std::string(e.what()).substr(dir.size() + 1);
  }
  return "";
}

// The committed fixture is what importing the manifest gives, byte for byte.
TEST(ImportReal, RebuildsTheCommittedFixture) {
  const std::string out = test::MakeScratchDir() + "/real";
  ImportOptions o;
  o.out_dir = out;
  const ImportSummary s = ImportReal(test::TestDataPath("real/manifest.yaml"), o);
  EXPECT_EQ(s.samples, 12);
  EXPECT_EQ(s.valid, 12);
  const std::string fixture = test::TestDataPath("real/dataset");
  for (const auto& e : fs::recursive_directory_iterator(fixture)) {
    if (!e.is_regular_file() || e.path().filename() == "dataset.yaml") continue;
    const std::string rel = fs::relative(e.path(), fixture).string();
    ASSERT_TRUE(fs::exists(out + "/" + rel)) << rel;
    EXPECT_EQ(base::ReadTextFile(out + "/" + rel, "f"), base::ReadTextFile(e.path().string(), "f")) << rel;
  }
  const DatasetMeta meta = ReadDatasetMeta(out + "/dataset.yaml");
  EXPECT_EQ(meta.source, "imported");
  EXPECT_EQ(meta.count, 12);
  const auto rows = ReadSamplesCsv(out + "/samples.csv");
  EXPECT_EQ(rows[0].object, "milk");
  EXPECT_EQ(rows[0].points, 13648);  // the carton of milk.pcd (13 704 points) less 56 within 5 mm of the table
  EXPECT_EQ(rows[4].object, "clorox");
  EXPECT_EQ(rows[4].points, 13446);  // the bottle (12 464 points) with its handle (978), which floats 2.15 cm from it
  EXPECT_EQ(rows[8].object, "mug");
  EXPECT_NEAR(rows[0].push_dy, 1.0, 1e-5);  // the camera-frame push carried into the table frame
}

TEST(ImportReal, BadManifestsNameLineAndKey) {
  const std::string head = "name: t\nsamples:\n";
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: spin}\n"),
            "m.yaml:3: samples[0]: label must be topple, translate, rotate_left, rotate_right or roll, got 'spin'");
  // `random` is how simulated pushes are drawn, not a category of a recorded one.
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple, push_category: random}\n"),
            "m.yaml:3: samples[0]: push_category must be top, bottom, left, right or centre, got 'random'");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple, colour: red}\n"),
            "m.yaml:3: unknown key 'colour' in samples[0] (allowed: cloud, segmented, trajectory, label, object, pose, "
            "push_category, camera)");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple, segmented: true}\n"),
            "m.yaml:3: samples[0]: a segmented cloud shows no table to fit: give the camera pose");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, label: topple}\n"), "m.yaml:3: samples[0]: missing key 'object'");
  EXPECT_EQ(ErrorOf("name: t\ntracker: hand\nsamples: []\n"),
            "m.yaml:2: tracker must be camera, table or {xyz, rpy} (the tracker-to-table transform)");
  EXPECT_EQ(ErrorOf(head + "  - {cloud: c.pcd, trajectory: t.csv, object: o, label: topple}\n"), "c.pcd: no such PCD file");
}

}  // namespace
}  // namespace agpush::pipeline
