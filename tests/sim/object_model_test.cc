#include "agpush/sim/object_model.h"

#include "agpush/base/files.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

namespace agpush::sim {
namespace {

const Catalogue& Repo() {
  static const Catalogue c = LoadCatalogue(test::SourcePath("assets/objects.yaml"));
  return c;
}

std::string ErrorOf(const ObjectSpec& spec, double scale, double mass) {
  try {
    BuildObjectModel(spec, scale, mass);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// assimp reads vertices as float: the generated meshes' 6-decimal values
// come back rounded to ~1e-7 relative, hence the tolerances.
TEST(ObjectModel, BookMassPropertiesAndFrames) {
  const ObjectModel m = BuildObjectModel(Repo().Find("book"));
  EXPECT_EQ(m.mass, 0.5);
  EXPECT_NEAR(m.mass_properties.volume, 0.24 * 0.17 * 0.03, 1e-9);
  // The mesh has its origin at the centre of the base: the centre of mass is 15 mm up.
  EXPECT_TRUE(m.mass_properties.center_of_mass.isApprox(Eigen::Vector3d(0, 0, 0.015), 1e-6));
  EXPECT_NEAR(m.principal_inertia.x(), 0.5 * (0.17 * 0.17 + 0.03 * 0.03) / 12, 1e-9);
  EXPECT_NEAR(m.principal_inertia.y(), 0.5 * (0.24 * 0.24 + 0.03 * 0.03) / 12, 1e-9);
  EXPECT_NEAR(m.principal_inertia.z(), 0.5 * (0.24 * 0.24 + 0.17 * 0.17) / 12, 1e-9);
  EXPECT_TRUE(m.R_OB.isIdentity());
  ASSERT_EQ(m.pieces.size(), 1u);
  EXPECT_EQ(m.pieces[0].hull_O.size(), 8u);
  EXPECT_EQ(m.pieces[0].margin, 0.001);
  // In O the visual mesh spans z in [−0.015, 0.015].
  EXPECT_NEAR(m.visual.Min().z(), -0.015, 1e-8);
  EXPECT_NEAR(m.visual.Max().z(), 0.015, 1e-8);
  const PoseGeometry& flat = m.FindPose("flat");
  EXPECT_TRUE(flat.box_min.isApprox(Eigen::Vector3d(-0.12, -0.085, -0.015), 1e-6));
  EXPECT_TRUE(flat.box_max.isApprox(Eigen::Vector3d(0.12, 0.085, 0.015), 1e-6));
  EXPECT_THROW(m.FindPose("upright"), std::invalid_argument);
}

TEST(ObjectModel, ScaleAndMassOverrideTheCatalogue) {
  const ObjectModel m = BuildObjectModel(Repo().Find("biscuit_box"), 0.5, 2.0);
  EXPECT_NEAR(m.mass_properties.volume, 0.16 * 0.07 * 0.19 / 8, 1e-9);
  EXPECT_NEAR(m.principal_inertia.z(), 2.0 * (0.08 * 0.08 + 0.035 * 0.035) / 12, 1e-9);
  // Side pose (rpy_deg [0, 90, 0]): the 0.08 m width stands vertical.
  const PoseGeometry& side = m.FindPose("side");
  EXPECT_NEAR(side.box_max.z() - side.box_min.z(), 0.08, 1e-7);
  EXPECT_NEAR(-side.box_min.z(), 0.04, 1e-7);
}

// Meshes loaded once and reused give the same model as loading them again.
TEST(ObjectModel, PreloadedMeshesGiveTheSameModel) {
  const ObjectSpec& spec = Repo().Find("ycb_mustard_bottle");
  const ObjectMeshes meshes = LoadObjectMeshes(spec);
  for (double scale : {0.9, 1.15}) {
    const ObjectModel a = BuildObjectModel(spec, scale, 0.7);
    const ObjectModel b = BuildObjectModel(spec, meshes, scale, 0.7);
    EXPECT_EQ(a.mass_properties.center_of_mass, b.mass_properties.center_of_mass);
    EXPECT_EQ(a.principal_inertia, b.principal_inertia);
    ASSERT_EQ(a.pieces.size(), b.pieces.size());
    for (std::size_t i = 0; i < a.pieces.size(); ++i) EXPECT_EQ(a.pieces[i].core_O, b.pieces[i].core_O);
    EXPECT_EQ(a.visual.vertices, b.visual.vertices);
    EXPECT_EQ(a.poses[0].box_min, b.poses[0].box_min);
  }
}

TEST(ObjectModel, ConcaveCupIsACompoundWithItsMassTowardsTheHandle) {
  const ObjectModel m = BuildObjectModel(Repo().Find("coffee_cup"));
  EXPECT_EQ(m.pieces.size(), 17u);
  // Hollow: far less than the solid cylinder of the same outer size.
  const double solid = 3.14159265358979 * 0.041 * 0.041 * 0.095;
  EXPECT_LT(m.mass_properties.volume, 0.4 * solid);
  EXPECT_GT(m.mass_properties.volume, 0.2 * solid);
  // The handle is on +x and the base is thicker than the wall: the centre of
  // mass is on +x, below half height, on the symmetry plane y = 0.
  const Eigen::Vector3d c = m.mass_properties.center_of_mass;
  EXPECT_GT(c.x(), 0.002);
  EXPECT_LT(c.z(), 0.095 / 2);
  EXPECT_NEAR(c.y(), 0, 1e-9);
  // Every piece is a small convex hull whose shrunk core sits inside it.
  for (const auto& p : m.pieces) {
    EXPECT_GE(p.hull_O.size(), 8u);
    EXPECT_GT(p.margin, 0);
    EXPECT_LE(p.margin, 0.001);
  }
  // The mug's cavity is empty: the centre of the mouth, 1 cm below the rim,
  // lies in no piece (all of each piece's hull vertices on one side of some plane).
  const Eigen::Vector3d inside = Eigen::Vector3d(0, 0, 0.085) - c;
  for (const auto& p : m.pieces) {
    Eigen::Vector3d lo = p.hull_O.front(), hi = p.hull_O.front();
    for (const auto& v : p.hull_O) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const bool contains = (inside.array() >= lo.array()).all() && (inside.array() <= hi.array()).all();
    EXPECT_FALSE(contains);
  }
}

TEST(ObjectModel, YcbMustardBottleUsesItsConvexPiecesAndUrdfOrigin) {
  const ObjectSpec& spec = Repo().Find("ycb_mustard_bottle");
  const ObjectModel m = BuildObjectModel(spec);
  EXPECT_EQ(m.mass, 0.603);
  EXPECT_EQ(m.pieces.size(), 4u);
  EXPECT_EQ(m.visual.triangles.size(), 15728u);
  // The collision origin turns the mesh 1.57 rad about z: its 0.099 m long x
  // extent (−0.0436 .. 0.0550) becomes the y extent.
  const PoseGeometry& up = m.FindPose("upright");
  EXPECT_NEAR(up.box_max.y() - up.box_min.y(), 0.055014 + 0.043609, 1e-3);
  EXPECT_NEAR(up.box_max.z() - up.box_min.z(), 0.107851 + 0.082691, 1e-6);
  // A real inertia, not the URDF's 1e-3 placeholder: a 0.6 kg bottle 19 cm
  // tall has about m h²/12 ≈ 1.8e-3 about a horizontal axis and far less about its own.
  EXPECT_GT(m.principal_inertia.maxCoeff(), 1e-3);
  EXPECT_LT(m.principal_inertia.minCoeff(), 6e-4);
  EXPECT_NEAR(m.R_OB.determinant(), 1.0, 1e-12);
  const Eigen::Matrix3d I_O = m.R_OB * m.principal_inertia.asDiagonal() * m.R_OB.transpose();
  EXPECT_TRUE(I_O.isApprox(m.mass_properties.inertia, 1e-9));
}

TEST(ObjectModel, BadMeshesAndValuesNameTheFileOrField) {
  const std::string dir = test::MakeScratchDir();
  ObjectSpec spec = Repo().Find("book");
  spec.visual_mesh = spec.collision_mesh = dir + "/missing.obj";
  EXPECT_EQ(ErrorOf(spec, 1, 1), dir + "/missing.obj: no such mesh file");
  base::WriteFileAtomically(dir + "/corrupt.stl", "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n");
  spec.visual_mesh = spec.collision_mesh = dir + "/corrupt.stl";
  EXPECT_EQ(ErrorOf(spec, 1, 1).rfind(dir + "/corrupt.stl: cannot read mesh", 0), 0u) << ErrorOf(spec, 1, 1);
  base::WriteFileAtomically(dir + "/plane.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  spec.visual_mesh = spec.collision_mesh = dir + "/plane.obj";
  EXPECT_EQ(ErrorOf(spec, 1, 1).rfind(dir + "/plane.obj: the mesh has zero volume", 0), 0u) << ErrorOf(spec, 1, 1);
  spec = Repo().Find("book");
  EXPECT_EQ(ErrorOf(spec, 1, -1), "object 'book': mass must be > 0, got -1");
  EXPECT_EQ(ErrorOf(spec, 0, 1), "object 'book': scale must be > 0, got 0");
  ObjectModelOptions options;
  options.collision_margin = -0.001;
  EXPECT_THROW(BuildObjectModel(spec, 1, 1, options), std::invalid_argument);
}

TEST(ObjectModel, AnyAssimpFormatWorksTheSame) {
  // The book as ASCII STL instead of OBJ: the same hull, mass properties and box.
  const std::string dir = test::MakeScratchDir();
  const TriangleMesh obj = LoadMesh(Repo().Find("book").visual_mesh);
  std::string stl = "solid book\n";
  for (const auto& t : obj.triangles) {
    stl += "facet normal 0 0 0\n outer loop\n";
    for (int i : t) {
      const auto& v = obj.vertices[i];
      stl += "  vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    }
    stl += " endloop\nendfacet\n";
  }
  stl += "endsolid book\n";
  base::WriteFileAtomically(dir + "/book.stl", stl);
  ObjectSpec spec = Repo().Find("book");
  spec.visual_mesh = spec.collision_mesh = dir + "/book.stl";
  const ObjectModel from_stl = BuildObjectModel(spec);
  const ObjectModel from_obj = BuildObjectModel(Repo().Find("book"));
  EXPECT_NEAR(from_stl.mass_properties.volume, from_obj.mass_properties.volume, 1e-12);
  EXPECT_TRUE(from_stl.mass_properties.center_of_mass.isApprox(from_obj.mass_properties.center_of_mass, 1e-9));
  EXPECT_TRUE(from_stl.principal_inertia.isApprox(from_obj.principal_inertia, 1e-9));
}

// A measured solid replaces the hulls' mass properties, scaled like them.
TEST(ObjectModel, AMeasuredSolidGivesTheMassProperties) {
  ObjectSpec spec = Repo().Find("book");
  SolidProperties solid;
  solid.from = "collision_union";
  solid.volume = 0.001;
  solid.center_of_mass = Eigen::Vector3d(0.01, 0, 0.02);
  solid.inertia_per_kg = Eigen::Vector3d(0.003, 0.002, 0.004).asDiagonal();
  spec.solid = solid;
  const ObjectModel m = BuildObjectModel(spec, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(m.mass_properties.volume, 0.001 / 8);
  EXPECT_TRUE(m.mass_properties.center_of_mass.isApprox(Eigen::Vector3d(0.005, 0, 0.01)));
  // Inertia scales with mass and the square of the scale.
  EXPECT_DOUBLE_EQ(m.principal_inertia.x(), 2.0 * 0.25 * 0.003);
  EXPECT_DOUBLE_EQ(m.principal_inertia.z(), 2.0 * 0.25 * 0.004);
  // Frame O sits at that centre of mass.
  EXPECT_NEAR(m.visual.Min().z(), -0.01, 1e-8);
}

}  // namespace
}  // namespace agpush::sim
