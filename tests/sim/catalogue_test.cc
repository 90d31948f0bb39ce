#include "agpush/sim/catalogue.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

namespace agpush::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kCube = "o cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

// Writes a catalogue beside a cube mesh and returns its path.
std::string WriteCatalogue(const std::string& yaml) {
  const std::string dir = test::MakeScratchDir();
  std::filesystem::create_directories(dir + "/meshes");
  base::WriteFileAtomically(dir + "/meshes/cube.obj", kCube);
  base::WriteFileAtomically(dir + "/objects.yaml", yaml);
  return dir + "/objects.yaml";
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadCatalogue(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(Catalogue, LoadsTheRepositoryCatalogue) {
  const Catalogue c = LoadCatalogue(test::SourcePath("assets/objects.yaml"));
  std::vector<std::string> names;
  for (const auto& o : c.objects) names.push_back(o.name);
  EXPECT_EQ(names, (std::vector<std::string>{"book", "marshmallow_box", "cookie_pack", "biscuit_box", "yoghurt_bottle",
                                             "coffee_cup", "ycb_cracker_box", "ycb_gelatin_box", "ycb_mustard_bottle",
                                             "ycb_tomato_soup_can", "cylinder", "ball"}));
  const ObjectSpec& book = c.Find("book");
  EXPECT_EQ(book.mass, 0.5);
  EXPECT_EQ(book.friction, 0.35);
  EXPECT_FALSE(book.convex_pieces);
  EXPECT_EQ(book.visual_mesh, test::SourcePath("assets/meshes/book.obj"));
  EXPECT_EQ(book.collision_mesh, book.visual_mesh);
  ASSERT_EQ(book.poses.size(), 1u);
  EXPECT_EQ(book.poses[0].name, "flat");
  EXPECT_FALSE(book.poses[0].can_topple);
  const ObjectSpec& cup = c.Find("coffee_cup");
  EXPECT_TRUE(cup.convex_pieces);
  EXPECT_EQ(cup.collision_mesh, test::SourcePath("assets/meshes/coffee_cup_collision.obj"));
  const RestingPose& side = c.Find("biscuit_box").FindPose("side");
  EXPECT_TRUE(side.can_topple);
  // rpy_deg [0, 90, 0]: the mesh's +x turns to −z.
  EXPECT_TRUE((side.q_OP * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  for (const auto& o : c.objects) {
    EXPECT_TRUE(std::filesystem::path(o.visual_mesh).is_absolute()) << o.name;
    EXPECT_TRUE(std::filesystem::exists(o.collision_mesh)) << o.name;
  }
}

// The URDF mass, friction and visual/collision origins win; the catalogue
// copies them, and this keeps the copy honest.
TEST(Catalogue, YcbEntriesCopyTheirUrdf) {
  const Catalogue c = LoadCatalogue(test::SourcePath("assets/objects.yaml"));
  const std::vector<std::pair<std::string, std::string>> ycb = {{"ycb_cracker_box", "YcbCrackerBox"},
                                                                {"ycb_gelatin_box", "YcbGelatinBox"},
                                                                {"ycb_mustard_bottle", "YcbMustardBottle"},
                                                                {"ycb_tomato_soup_can", "YcbTomatoSoupCan"}};
  for (const auto& [name, dir] : ycb) {
    const std::string urdf = base::ReadTextFile(test::SourcePath("assets/ycb/" + dir + "/model.urdf"), "urdf");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(urdf, match, std::regex("<mass value=\"([^\"]+)\"")));
    const ObjectSpec& spec = c.Find(name);
    EXPECT_EQ(spec.mass, std::stod(match[1])) << name;
    ASSERT_TRUE(std::regex_search(urdf, match, std::regex("<lateral_friction value=\"([^\"]+)\"")));
    EXPECT_EQ(spec.friction, std::stod(match[1])) << name;
    EXPECT_EQ(spec.collision_mesh, test::SourcePath("assets/ycb/" + dir + "/collision_vhacd.obj"));
    EXPECT_TRUE(spec.convex_pieces);
    // The collision origin, when the URDF has one.
    const auto collision = urdf.find("<collision>");
    ASSERT_NE(collision, std::string::npos);
    Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();
    if (std::regex_search(urdf.cbegin() + collision, urdf.cend(), match,
                          std::regex("<origin rpy=\"(\\S+) (\\S+) (\\S+)\" xyz=\"(\\S+) (\\S+) (\\S+)\"")) &&
        match.position(0) < 200) {
      X_OC.linear() = QuaternionFromRpy({std::stod(match[1]), std::stod(match[2]), std::stod(match[3])}).toRotationMatrix();
      X_OC.translation() = Eigen::Vector3d(std::stod(match[4]), std::stod(match[5]), std::stod(match[6]));
    }
    EXPECT_TRUE(spec.X_OC.isApprox(X_OC, 1e-12)) << name;
    EXPECT_TRUE(spec.X_OV.isApprox(X_OC, 1e-12)) << name;  // the same origin for both in every YCB URDF here
  }
  EXPECT_FALSE(c.Find("ycb_mustard_bottle").X_OC.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(Catalogue, RpyFollowsUrdf) {
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Quaterniond q = QuaternionFromRpy({kPi / 2, 0, kPi / 2});
  EXPECT_TRUE((q * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));  // roll first: y → z
  EXPECT_TRUE((q * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));  // then yaw: x → y
}

TEST(Catalogue, UnknownObjectAndPoseNamesListTheKnownOnes) {
  const Catalogue c = LoadCatalogue(test::SourcePath("assets/objects.yaml"));
  EXPECT_THROW_MESSAGE(c.Find("mug"), std::invalid_argument,
                       ::testing::StartsWith("unknown object 'mug' (known: book, marshmallow_box, cookie_pack,"));
  EXPECT_THROW_MESSAGE(c.Find("book").FindPose("upright"), std::invalid_argument,
                       "object 'book': unknown pose 'upright' (known: flat)");
}

TEST(Catalogue, UnknownKeyNamesFileLineAndKey) {
  const std::string path = WriteCatalogue(
      "objects:\n"
      "  - name: cube\n"
      "    visual_mesh: meshes/cube.obj\n"
      "    mass: 0.2\n"
      "    frction: 0.4\n"
      "    poses:\n"
      "      - {name: flat, rpy_deg: [0, 0, 0], can_topple: false}\n");
  const std::string e = ErrorOf(path);
  EXPECT_EQ(e.rfind(path + ":5: unknown key 'frction' in object 'cube' (allowed: name, visual_mesh,", 0), 0u) << e;
  const std::string top = WriteCatalogue("object: []\n");
  EXPECT_EQ(ErrorOf(top).rfind(top + ":1: unknown key 'object' in the catalogue (allowed: objects)", 0), 0u)
      << ErrorOf(top);
  const std::string pose = WriteCatalogue(
      "objects:\n"
      "  - name: cube\n"
      "    visual_mesh: meshes/cube.obj\n"
      "    mass: 0.2\n"
      "    friction: 0.4\n"
      "    poses:\n"
      "      - name: flat\n"
      "        rpy: [0, 0, 0]\n");
  EXPECT_EQ(ErrorOf(pose).rfind(pose + ":8: unknown key 'rpy' in object 'cube' pose", 0), 0u) << ErrorOf(pose);
}

TEST(Catalogue, BadValuesNameObjectAndField) {
  const std::string base =
      "objects:\n"
      "  - name: cup\n"
      "    visual_mesh: meshes/cube.obj\n"
      "    poses:\n"
      "      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}\n";
  std::string path = WriteCatalogue(base + "    mass: -1\n    friction: 0.4\n");
  EXPECT_EQ(ErrorOf(path), path + ": object 'cup': mass must be > 0, got -1");
  path = WriteCatalogue(base + "    mass: 0\n    friction: 0.4\n");
  EXPECT_EQ(ErrorOf(path), path + ": object 'cup': mass must be > 0, got 0");
  path = WriteCatalogue(base + "    mass: 0.3\n    friction: 0.4\n    restitution: 1.5\n");
  EXPECT_EQ(ErrorOf(path), path + ": object 'cup': restitution must be in [0, 1], got 1.5");
  path = WriteCatalogue(base + "    mass: heavy\n    friction: 0.4\n");
  EXPECT_EQ(ErrorOf(path), path + ":6: object 'cup': mass: 'heavy' is not a number");
  path = WriteCatalogue(base + "    mass: 0.3\n");
  EXPECT_EQ(ErrorOf(path), path + ":2: object 'cup': missing key 'friction'");
  path = WriteCatalogue(
      "objects:\n  - name: cup\n    visual_mesh: meshes/mug.obj\n    mass: 0.3\n    friction: 0.4\n"
      "    poses: [{name: upright, rpy_deg: [0, 0, 0], can_topple: true}]\n");
  const std::string mesh = (std::filesystem::path(path).parent_path() / "meshes/mug.obj").string();
  EXPECT_EQ(ErrorOf(path), path + ": object 'cup': visual_mesh: no such mesh file '" + mesh + "'");
  path = WriteCatalogue(base + "    mass: 0.3\n    friction: 0.4\n  - name: cup\n    visual_mesh: meshes/cube.obj\n"
                               "    mass: 0.3\n    friction: 0.4\n    poses: [{name: a, rpy_deg: [0, 0, 0], can_topple: true}]\n");
  EXPECT_EQ(ErrorOf(path), path + ":8: duplicate object 'cup'");
  path = WriteCatalogue("objects:\n  - name: cup\n    mass: [1\n");
  EXPECT_EQ(ErrorOf(path).rfind(path + ":", 0), 0u);
  EXPECT_NE(ErrorOf(path).find("YAML syntax error"), std::string::npos) << ErrorOf(path);
  EXPECT_EQ(ErrorOf("/nonexistent/objects.yaml"), "/nonexistent/objects.yaml: cannot read catalogue file: No such file or directory");
}

TEST(Catalogue, OptionalKeysAndOrigins) {
  const std::string path = WriteCatalogue(
      "objects:\n"
      "  - name: cube\n"
      "    visual_mesh: meshes/cube.obj\n"
      "    collision_mesh: meshes/../meshes/cube.obj\n"
      "    convex_pieces: true\n"
      "    mesh_scale: 0.001\n"
      "    mass: 0.2\n"
      "    friction: 0.4\n"
      "    visual_origin: {xyz: [0.01, 0.02, 0.03], rpy: [0, 0, 1.57]}\n"
      "    poses:\n"
      "      - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}\n"
      "      - {name: side, rpy_deg: [90, 0, 0], can_topple: false}\n");
  const Catalogue c = LoadCatalogue(path);
  const ObjectSpec& s = c.objects.at(0);
  EXPECT_EQ(c.source, path);
  EXPECT_TRUE(s.convex_pieces);
  EXPECT_EQ(s.mesh_scale, 0.001);
  EXPECT_EQ(s.restitution, 0);
  EXPECT_EQ(s.collision_mesh, s.visual_mesh);  // normalised
  EXPECT_TRUE(s.X_OV.translation().isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  EXPECT_TRUE(s.X_OV.linear().isApprox(Eigen::AngleAxisd(1.57, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  EXPECT_TRUE(s.X_OC.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE((s.FindPose("side").q_OP * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

// The keys agpush catalogue import writes: kind, the measured solid, and
// per pose its drop statistics and whether the segmentation can see it.
TEST(Catalogue, ImportedKeys) {
  const std::string path = WriteCatalogue(
      "objects:\n"
      "  - name: cube\n"
      "    visual_mesh: meshes/cube.obj\n"
      "    mass: 0.2\n"
      "    friction: 0.4\n"
      "    kind: box\n"
      "    solid: {from: collision_union, volume: 0.001, center_of_mass: [0.5, 0.5, 0.5],\n"
      "            inertia_per_kg: [0.2, 0.3, 0.4, 0.01, 0, 0]}\n"
      "    poses:\n"
      "      - {name: rest1, rpy_deg: [0, 0, 0], can_topple: true, probability: 0.61, drops: 122}\n"
      "      - {name: rest2, rpy_deg: [90, 0, 0], can_topple: false, probability: 0.05, drops: 10, usable: false,\n"
      "         reason: too flat}\n");
  const ObjectSpec s = LoadCatalogue(path).objects.at(0);
  EXPECT_EQ(s.kind, "box");
  ASSERT_TRUE(s.solid.has_value());
  EXPECT_EQ(s.solid->from, "collision_union");
  EXPECT_EQ(s.solid->volume, 0.001);
  EXPECT_EQ(s.solid->center_of_mass, Eigen::Vector3d(0.5, 0.5, 0.5));
  EXPECT_EQ(s.solid->inertia_per_kg(0, 1), 0.01);
  EXPECT_EQ(s.solid->inertia_per_kg(1, 0), 0.01);
  EXPECT_EQ(s.solid->inertia_per_kg(2, 2), 0.4);
  EXPECT_EQ(s.poses[0].probability, 0.61);
  EXPECT_EQ(s.poses[0].drops, 122);
  EXPECT_TRUE(s.poses[0].usable);
  EXPECT_FALSE(s.poses[1].usable);
  EXPECT_EQ(s.poses[1].reason, "too flat");
  ASSERT_EQ(s.UsablePoses().size(), 1u);
  EXPECT_EQ(s.UsablePoses()[0]->name, "rest1");
  // Entries without them keep the defaults.
  const ObjectSpec& book = LoadCatalogue(test::SourcePath("assets/objects.yaml")).Find("book");
  EXPECT_EQ(book.kind, "");
  EXPECT_FALSE(book.solid.has_value());
  EXPECT_EQ(book.poses[0].probability, -1);
  EXPECT_TRUE(book.poses[0].usable);
}

TEST(Catalogue, BadImportedKeysNameTheField) {
  const std::string head = "objects:\n  - name: cube\n    visual_mesh: meshes/cube.obj\n    mass: 0.2\n    friction: 0.4\n";
  const std::string pose = "    poses: [{name: a, rpy_deg: [0, 0, 0], can_topple: true}]\n";
  std::string path = WriteCatalogue(head + "    kind: spaceship\n" + pose);
  EXPECT_EQ(ErrorOf(path), path + ":6: object 'cube': kind 'spaceship' is not one of box, bottle, cup, bowl, book, tool, "
                                  "fruit, plate, cutlery, other");
  path = WriteCatalogue(head + "    poses: [{name: a, rpy_deg: [0, 0, 0], can_topple: true, usable: false}]\n");
  EXPECT_EQ(ErrorOf(path), path + ":6: object 'cube' pose 'a': an unusable pose needs a reason");
  path = WriteCatalogue(head + "    poses: [{name: a, rpy_deg: [0, 0, 0], can_topple: true, usable: false, reason: x}]\n");
  EXPECT_TRUE(LoadCatalogue(path).objects.at(0).UsablePoses().empty());  // listed, never sampled
  path = WriteCatalogue(head + "    poses: [{name: a, rpy_deg: [0, 0, 0], can_topple: true, probability: 1.5}]\n");
  EXPECT_EQ(ErrorOf(path), path + ":6: object 'cube' pose 'a': probability must be in [0, 1]");
  path = WriteCatalogue(head + "    solid: {from: visual_mesh, volume: 0.001, center_of_mass: [0, 0, 0], "
                               "inertia_per_kg: [0.1, 0.1, 0.3, 0, 0, 0]}\n" + pose);
  EXPECT_EQ(ErrorOf(path), path + ":6: object 'cube' solid: inertia_per_kg is not the inertia of a solid (principal "
                                  "moments 0.1, 0.1, 0.3)");
  path = WriteCatalogue(head + "    solid: {from: hulls, volume: 0.001, center_of_mass: [0, 0, 0], "
                               "inertia_per_kg: [0.1, 0.1, 0.1, 0, 0, 0]}\n" + pose);
  EXPECT_EQ(ErrorOf(path), path + ":6: object 'cube' solid: from must be visual_mesh or collision_union, got 'hulls'");
}

TEST(Catalogue, ProceduralShapes) {
  const std::string path = WriteCatalogue(
      "objects:\n"
      "  - name: box\n"
      "    procedural: {box: {x: [0.04, 0.25], y: [0.05, 0.2], z: [0.1, 0.1]}, density: [150, 800]}\n"
      "    friction: 0.4\n"
      "  - name: can\n"
      "    procedural: {cylinder: {radius: [0.02, 0.06], height: [0.04, 0.25]}, density: [300, 300]}\n"
      "    friction: 0.5\n");
  const Catalogue c = LoadCatalogue(path);
  const ObjectSpec& box = c.Find("box");
  ASSERT_TRUE(box.procedural.has_value());
  EXPECT_EQ(box.procedural->kind, ProceduralShape::Kind::kBox);
  EXPECT_EQ(box.procedural->ranges[1][0], 0.05);
  EXPECT_EQ(box.procedural->density[1], 800);
  ASSERT_EQ(box.poses.size(), 3u);
  // y_up stands the box on a y face, x_up on an x face.
  EXPECT_TRUE((box.FindPose("y_up").q_OP * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((box.FindPose("x_up").q_OP * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_EQ(box.procedural->Volume({0.1, 0.2, 0.3}), 0.1 * 0.2 * 0.3);
  const TriangleMesh mesh = box.procedural->Mesh({0.1, 0.2, 0.3});
  EXPECT_TRUE(mesh.Min().isApprox(Eigen::Vector3d(-0.05, -0.1, 0)));  // base centre at the origin
  const ObjectSpec& can = c.Find("can");
  EXPECT_EQ(can.procedural->kind, ProceduralShape::Kind::kCylinder);
  EXPECT_EQ(can.poses[0].name, "upright");
  EXPECT_EQ(can.poses[1].name, "lying");
  EXPECT_NEAR(can.procedural->Volume({0.03, 0.1, 0}), kPi * 0.03 * 0.03 * 0.1, 1e-15);

  const std::string head = "objects:\n  - name: p\n    friction: 0.4\n";
  std::string bad = WriteCatalogue(head + "    procedural: {box: {x: [0.1, 0.2], y: [0.1, 0.2], z: [0.1, 0.2]}, "
                                          "cylinder: {radius: [0.1, 0.1], height: [0.1, 0.1]}, density: [1, 2]}\n");
  EXPECT_EQ(ErrorOf(bad), bad + ":4: object 'p' procedural: give exactly one of box and cylinder");
  bad = WriteCatalogue(head + "    procedural: {box: {x: [0.2, 0.1], y: [0.1, 0.2], z: [0.1, 0.2]}, density: [1, 2]}\n");
  EXPECT_EQ(ErrorOf(bad), bad + ":4: object 'p' procedural: x must have 0 < lo <= hi, got [0.2, 0.1]");
  bad = WriteCatalogue(head + "    visual_mesh: meshes/cube.obj\n"
                              "    procedural: {box: {x: [0.1, 0.2], y: [0.1, 0.2], z: [0.1, 0.2]}, density: [1, 2]}\n");
  EXPECT_EQ(ErrorOf(bad), bad + ":4: object 'p': a procedural object has no visual_mesh (its shape gives it)");
}

}  // namespace
}  // namespace agpush::sim
