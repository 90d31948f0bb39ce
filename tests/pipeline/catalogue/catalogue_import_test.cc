#include "agpush/pipeline/catalogue/catalogue_import.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr double kRadToDeg = 180 / 3.14159265358979323846;

// The table normal of a pose in the object's frame.
Eigen::Vector3d Up(const sim::RestingPose& p) { return p.q_OP.conjugate() * Eigen::Vector3d::UnitZ(); }

// The angle [deg] between v and the nearest axis of the box: the principal
// axes of its solid (a scan need not be aligned with its frame).
double DegFromABoxAxis(const Eigen::Vector3d& v, const sim::SolidProperties& solid) {
  const Eigen::Matrix3d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(solid.inertia_per_kg).eigenvectors();
  return std::acos(std::min(1.0, (axes.transpose() * v).cwiseAbs().maxCoeff())) * kRadToDeg;
}

const CatalogueImport& Boxes() {
  static const CatalogueImport imported = ImportUrdfObjects(
      {test::SharedDataPath("household/sugar_box/model.urdf"), test::SharedDataPath("ycb/YcbCrackerBox/model.urdf"),
       test::SharedDataPath("ycb/YcbGelatinBox/model.urdf")},
      {});
  return imported;
}

TEST(CatalogueImport, BoxesRestOnTheirFaces) {
  const CatalogueImport& imported = Boxes();
  ASSERT_EQ(imported.objects.size(), 3u) << (imported.skipped.empty() ? "" : imported.skipped[0].second);
  for (const ImportedObject& o : imported.objects) {
    SCOPED_TRACE(o.spec.name);
    ASSERT_GE(o.spec.poses.size(), 3u);
    double sum = 0;
    for (const auto& p : o.spec.poses) {
      EXPECT_LT(DegFromABoxAxis(Up(p), *o.spec.solid), 5) << p.name;
      EXPECT_GE(p.probability, 0.05);
      EXPECT_EQ(p.probability, p.drops / 200.0);
      sum += p.probability;
    }
    EXPECT_GE(sum, 0.9);
    EXPECT_EQ(o.spec.kind, "box");
    EXPECT_EQ(o.spec.solid->from, "visual_mesh");
    // Mass: 500 kg/m^3 times the closed scan's volume.
    EXPECT_DOUBLE_EQ(o.spec.mass, 500 * o.spec.solid->volume);
  }
  // The sugar box (YCB 004, 8.9 x 3.8 x 17.5 cm) scans at 0.64 l.
  EXPECT_NEAR(imported.objects[0].spec.solid->volume, 0.089 * 0.038 * 0.175, 0.1 * 0.089 * 0.038 * 0.175);
}

TEST(CatalogueImport, AGreenCupStandsAndLies) {
  const CatalogueImport imported = ImportUrdfObjects({test::SharedDataPath("household/green_cup/model.urdf")}, {});
  ASSERT_EQ(imported.objects.size(), 1u);
  const sim::ObjectSpec& cup = imported.objects[0].spec;
  EXPECT_EQ(cup.kind, "cup");
  bool upright = false, side = false;
  for (const auto& p : cup.poses) {
    const double from_up = std::acos(std::clamp(Up(p).z(), -1.0, 1.0)) * kRadToDeg;
    if (from_up < 5) upright = true;
    if (from_up > 45 && from_up < 135) side = true;
  }
  EXPECT_TRUE(upright);
  EXPECT_TRUE(side);
}

TEST(CatalogueImport, TheSameInputsGiveTheSameYaml) {
  const std::vector<std::string> urdfs = {test::SharedDataPath("household/sugar_box/model.urdf")};
  const std::string a = FormatCatalogueYaml(ImportUrdfObjects(urdfs, {}), "/", "agpush catalogue import x");
  const std::string b = FormatCatalogueYaml(ImportUrdfObjects(urdfs, {}), "/", "agpush catalogue import x");
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("  - name: sugar_box\n    kind: box\n"), std::string::npos) << a;
}

// An OBJ box of sides (x, y, z) [m] centred at `centre`, as one group;
// `open` leaves its top off.
std::string BoxObj(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, int first_index, bool open = false) {
  std::string obj = "o box" + std::to_string(first_index) + "\n";
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d v = centre + 0.5 * Eigen::Vector3d((k & 1 ? 1 : -1) * size.x(), (k & 2 ? 1 : -1) * size.y(),
                                                             (k & 4 ? 1 : -1) * size.z());
    obj += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  }
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (int f = 0; f < 12; ++f) {
    if (open && f == 2) f = 4;  // no top
    obj += "f " + std::to_string(faces[f][0] + first_index) + " " + std::to_string(faces[f][1] + first_index) + " " +
           std::to_string(faces[f][2] + first_index) + "\n";
  }
  return obj;
}

std::string WriteObject(const std::string& dir, const std::string& name, const std::string& visual,
                        const std::string& collision) {
  fs::create_directories(dir + "/" + name);
  base::WriteFileAtomically(dir + "/" + name + "/visual.obj", visual);
  base::WriteFileAtomically(dir + "/" + name + "/collision.obj", collision);
  const std::string urdf = dir + "/" + name + "/model.urdf";
  base::WriteFileAtomically(urdf, "<robot name=\"model.urdf\"><link name=\"l\">"
                                  "<visual><geometry><mesh filename=\"visual.obj\"/></geometry></visual>"
                                  "<collision><geometry><mesh filename=\"collision.obj\"/></geometry></collision>"
                                  "</link></robot>\n");
  return urdf;
}

TEST(CatalogueImport, MassIsTheSolidsVolumeTimesTheDensity) {
  const std::string dir = test::MakeScratchDir();
  const std::string box = BoxObj({0.1, 0.2, 0.05}, {0, 0, 0}, 1);
  CatalogueImportOptions o;
  o.density = 700;
  o.poses.drops = 20;
  const CatalogueImport closed = ImportUrdfObjects({WriteObject(dir, "slab", box, box)}, o);
  ASSERT_EQ(closed.objects.size(), 1u) << closed.skipped.at(0).second;
  EXPECT_EQ(closed.objects[0].spec.solid->from, "visual_mesh");
  EXPECT_NEAR(closed.objects[0].spec.mass, 700 * 0.1 * 0.2 * 0.05, 0.01 * 0.7);
  // An open visual mesh: the union of two collision pieces that overlap by
  // half, counted once (3 x 0.1 x 0.1 x 0.05 halves, not 4).
  const std::string pieces = BoxObj({0.2, 0.1, 0.05}, {-0.05, 0, 0}, 1) + BoxObj({0.2, 0.1, 0.05}, {0.05, 0, 0}, 9);
  const CatalogueImport open =
      ImportUrdfObjects({WriteObject(dir, "bar", BoxObj({0.3, 0.1, 0.05}, {0, 0, 0}, 1, true), pieces)}, o);
  ASSERT_EQ(open.objects.size(), 1u) << open.skipped.at(0).second;
  EXPECT_EQ(open.objects[0].spec.solid->from, "collision_union");
  EXPECT_NEAR(open.objects[0].spec.mass, 700 * 0.3 * 0.1 * 0.05, 0.01 * 700 * 0.3 * 0.1 * 0.05);
}

TEST(CatalogueImport, BadObjectsAreSkippedWithTheirReason) {
  const std::string dir = test::MakeScratchDir();
  const std::string mm = BoxObj({100, 200, 50}, {0, 0, 0}, 1);
  fs::create_directories(dir + "/junk");
  base::WriteFileAtomically(dir + "/junk/model.urdf", "not XML");
  const CatalogueImport imported =
      ImportUrdfObjects({WriteObject(dir, "huge", mm, mm), dir + "/junk/model.urdf"}, CatalogueImportOptions{});
  EXPECT_TRUE(imported.objects.empty());
  ASSERT_EQ(imported.skipped.size(), 2u);
  EXPECT_EQ(imported.skipped[0].first, "huge");
  EXPECT_NE(imported.skipped[0].second.find(dir + "/huge/visual.obj: the mesh is 200 m across"), std::string::npos)
      << imported.skipped[0].second;
  EXPECT_NE(imported.skipped[0].second.find("that looks like millimetres"), std::string::npos);
  EXPECT_EQ(imported.skipped[1].second.rfind(dir + "/junk/model.urdf: not a URDF", 0), 0u) << imported.skipped[1].second;
}

TEST(ProposeKind, ByNameThenShape) {
  EXPECT_EQ(ProposeKind("green_cup", 0.3), "cup");
  EXPECT_EQ(ProposeKind("plate_holder", 0.3), "other");
  EXPECT_EQ(ProposeKind("round_plate_2", 0.3), "plate");
  EXPECT_EQ(ProposeKind("plastic_banana", 0.3), "fruit");
  EXPECT_EQ(ProposeKind("thing", 0.95), "box");
  EXPECT_EQ(ProposeKind("thing", 0.5), "other");
}

}  // namespace
}  // namespace agpush::pipeline
