#include "agpush/pipeline/catalogue/urdf_object.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

std::string Household(const std::string& object) {
  return fs::path(test::SharedDataPath("household/" + object + "/model.urdf")).lexically_normal().string();
}

// A URDF of one link with the given meshes, in a folder named `name`.
std::string WriteUrdf(const std::string& dir, const std::string& name, const std::string& link_body) {
  fs::create_directories(dir + "/" + name);
  const std::string path = dir + "/" + name + "/model.urdf";
  base::WriteFileAtomically(path, "<?xml version=\"1.0\"?>\n<robot name=\"model.urdf\">\n  <link name=\"base\">\n" +
                                      link_body + "  </link>\n</robot>\n");
  return path;
}

std::string Mesh(const std::string& kind, const std::string& file, const std::string& extra = "") {
  return "    <" + kind + ">" + extra + "<geometry><mesh filename=\"" + file + "\" scale=\"1 1 1\"/></geometry></" + kind +
         ">\n";
}

TEST(UrdfObject, ReadsAHouseholdObject) {
  const UrdfObject o = ReadUrdfObject(Household("sugar_box"));
  EXPECT_EQ(o.name, "sugar_box");
  EXPECT_EQ(o.visual.path, fs::path(Household("sugar_box")).parent_path().string() + "/textured.obj");
  EXPECT_EQ(o.collision.path, fs::path(Household("sugar_box")).parent_path().string() + "/collision.obj");
  EXPECT_EQ(o.visual.scale, 1);
  EXPECT_TRUE(o.visual.origin.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(o.urdf_mass, 0.1);  // the collection's placeholder
  EXPECT_TRUE(o.notes.empty());
}

TEST(UrdfObject, AMissingVisualMeshFallsBackToTheFolders) {
  // clear_box names textured.obj but ships visual.ply.
  const UrdfObject o = ReadUrdfObject(Household("clear_box"));
  EXPECT_EQ(fs::path(o.visual.path).filename(), "visual.ply");
  ASSERT_EQ(o.notes.size(), 1u);
  EXPECT_EQ(o.notes[0], "visual mesh textured.obj is missing; using visual.ply");
}

TEST(UrdfObject, OriginsAndScale) {
  const std::string dir = test::MakeScratchDir();
  const std::string path =
      WriteUrdf(dir, "mug",
                "    <visual><origin xyz=\"0.1 0 0\" rpy=\"0 0 1.5707963267948966\"/><geometry><mesh filename=\"v.obj\" "
                "scale=\"0.001 0.001 0.001\"/></geometry></visual>\n"
                "    <collision><geometry><mesh filename=\"c.obj\" scale=\"0.001 0.001 0.001\"/></geometry></collision>\n");
  base::WriteFileAtomically(dir + "/mug/v.obj", "");
  base::WriteFileAtomically(dir + "/mug/c.obj", "");
  const UrdfObject o = ReadUrdfObject(path);
  EXPECT_EQ(o.name, "mug");
  EXPECT_EQ(o.visual.scale, 0.001);
  EXPECT_TRUE(o.visual.origin.translation().isApprox(Eigen::Vector3d(0.1, 0, 0)));
  EXPECT_TRUE((o.visual.origin.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(o.collision.origin.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(UrdfObject, BadUrdfsNameTheFile) {
  const std::string dir = test::MakeScratchDir();
  fs::create_directories(dir + "/junk");
  base::WriteFileAtomically(dir + "/junk/model.urdf", "this is not XML <");
  EXPECT_THROW_MESSAGE(ReadUrdfObject(dir + "/junk/model.urdf"), std::invalid_argument,
                       testing::StartsWith(dir + "/junk/model.urdf: not a URDF (urdfdom: "));
  const std::string no_link = dir + "/nolink.urdf";
  base::WriteFileAtomically(no_link, "<?xml version=\"1.0\"?>\n<robot name=\"r\"></robot>\n");
  EXPECT_THROW_MESSAGE(ReadUrdfObject(no_link), std::invalid_argument, testing::StartsWith(no_link + ": not a URDF"));
  const std::string empty_link = WriteUrdf(dir, "bare", "");
  EXPECT_THROW_MESSAGE(ReadUrdfObject(empty_link), std::invalid_argument, empty_link + ": no link with a mesh (1 links)");
  const std::string missing = WriteUrdf(dir, "ghost", Mesh("visual", "gone.obj") + Mesh("collision", "gone_too.obj"));
  EXPECT_THROW_MESSAGE(ReadUrdfObject(missing), std::invalid_argument,
                       missing + ": no usable mesh: gone.obj is missing and the folder holds no other mesh");
  const std::string skew =
      WriteUrdf(dir, "skew", "    <visual><geometry><mesh filename=\"m.obj\" scale=\"1 2 1\"/></geometry></visual>\n");
  base::WriteFileAtomically(dir + "/skew/m.obj", "");
  EXPECT_THROW_MESSAGE(ReadUrdfObject(skew), std::invalid_argument,
                       skew + ": visual: mesh scale 1 2 1 is not uniform; agpush catalogues scale both meshes by one "
                              "mesh_scale");
}

TEST(FindUrdfs, AFileAFolderOrNothing) {
  const std::string household = fs::path(test::SharedDataPath("household")).lexically_normal().string();
  const std::vector<std::string> all = FindUrdfs(household);
  EXPECT_EQ(all.size(), 75u);
  EXPECT_EQ(all.front(), household + "/black_marker/model.urdf");
  EXPECT_EQ(FindUrdfs(Household("bowl")), std::vector<std::string>{Household("bowl")});
  // Every one reads; only the two clear boxes lack the visual mesh they name.
  std::vector<std::string> noted;
  for (const std::string& urdf : all) {
    const UrdfObject o = ReadUrdfObject(urdf);
    EXPECT_EQ(o.name, fs::path(urdf).parent_path().filename().string());
    if (!o.notes.empty()) noted.push_back(o.name);
  }
  EXPECT_EQ(noted, (std::vector<std::string>{"clear_box", "clear_box_1"}));
  const std::string dir = test::MakeScratchDir();
  EXPECT_THROW_MESSAGE(FindUrdfs(dir), std::invalid_argument, dir + ": no *.urdf file in the folder or its subfolders");
  EXPECT_THROW_MESSAGE(FindUrdfs(dir + "/none"), std::invalid_argument, dir + "/none: no such URDF file or folder");
}

}  // namespace
}  // namespace agpush::pipeline
