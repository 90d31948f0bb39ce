#include "agpush/pipeline/generation/assets.h"

#include "agpush/pipeline/generation/scenario.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(AssetsDir, IsTheSourceTreesUnlessSetAndAScenarioWithoutCatalogueUsesIt) {
  const std::string built = AssetsDir();
  EXPECT_EQ(fs::path(built), fs::path(test::SourcePath("assets")));
  const std::string dir = test::MakeScratchDir();
  EXPECT_THROW_MESSAGE(SetAssetsDir(dir), std::invalid_argument, dir + ": not an agpush assets folder (no objects.yaml)");
  EXPECT_EQ(AssetsDir(), built);  // unchanged by the refusal

  // A copy elsewhere (as an installed Python package holds one).
  const fs::path copy = fs::path(dir) / "assets";
  fs::create_directories(copy);
  fs::copy_file(fs::path(built) / "objects.yaml", copy / "objects.yaml");
  fs::copy(fs::path(built) / "meshes", copy / "meshes", fs::copy_options::recursive);
  if (fs::exists(fs::path(built) / "ycb")) fs::copy(fs::path(built) / "ycb", copy / "ycb", fs::copy_options::recursive);
  SetAssetsDir(copy.string());
  const Scenario s = ParseScenario("name: no_catalogue\nsamples:\n  - {object: book, pose: flat, pushes: {centre: 1}}\n",
                                   "inline", dir);
  EXPECT_EQ(s.catalogue, (copy / "objects.yaml").string());
  SetAssetsDir(built);
  EXPECT_EQ(AssetsDir(), built);
}

}  // namespace
}  // namespace agpush::pipeline
