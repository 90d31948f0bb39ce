#include "agpush/sim/catalogue.h"
#include "agpush/base/names.h"

#include "agpush/base/files.h"
#include "agpush/sim/primitive_meshes.h"
#include "agpush/base/numbers.h"

#include "agpush/yaml/yaml_reader.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace agpush::sim {
namespace {

using base::FormatG9;
namespace fs = std::filesystem;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

Eigen::Isometry3d ReadOrigin(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context) {
  r.CheckKeys(n, {"xyz", "rpy"}, context);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (n["rpy"]) X.linear() = QuaternionFromRpy(r.Vector3(n["rpy"], context, "rpy")).toRotationMatrix();
  if (n["xyz"]) X.translation() = r.Vector3(n["xyz"], context, "xyz");
  return X;
}

SolidProperties ReadSolid(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context) {
  r.CheckKeys(n, {"from", "volume", "center_of_mass", "inertia_per_kg"}, context);
  SolidProperties s;
  s.from = r.Scalar<std::string>(r.Required(n, "from", context), context, "from");
  if (s.from != "visual_mesh" && s.from != "collision_union") {
    r.Fail(n["from"], context + ": from must be visual_mesh or collision_union, got '" + s.from + "'");
  }
  s.volume = r.Number(r.Required(n, "volume", context), context, "volume");
  if (!(s.volume > 0)) r.Fail(n["volume"], context + ": volume must be > 0");
  s.center_of_mass = r.Vector3(r.Required(n, "center_of_mass", context), context, "center_of_mass");
  const YAML::Node i = r.Required(n, "inertia_per_kg", context);
  if (!i.IsSequence() || i.size() != 6) r.Fail(i, context + ": inertia_per_kg must be [ixx, iyy, izz, ixy, ixz, iyz]");
  double v[6];
  for (std::size_t k = 0; k < 6; ++k) v[k] = r.Number(i[k], context, "inertia_per_kg");
  s.inertia_per_kg << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  // A solid's inertia is positive definite and obeys the triangle inequality
  // on its principal moments; anything else was edited or mistyped.
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s.inertia_per_kg).eigenvalues();
  if (!(moments.minCoeff() > 0) || moments(2) > moments(0) + moments(1) + 1e-12 * moments(2)) {
    r.Fail(i, context + ": inertia_per_kg is not the inertia of a solid (principal moments " + FormatG9(moments(0)) +
                  ", " + FormatG9(moments(1)) + ", " + FormatG9(moments(2)) + ")");
  }
  return s;
}

std::array<double, 2> ReadRange(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context,
                                const std::string& what) {
  if (!n || !n.IsSequence() || n.size() != 2) r.Fail(n ? n : YAML::Node(), context + ": " + what + " must be [lo, hi]");
  const std::array<double, 2> range{r.Number(n[0], context, what), r.Number(n[1], context, what)};
  if (!(range[0] > 0 && range[0] <= range[1])) {
    r.Fail(n, context + ": " + what + " must have 0 < lo <= hi, got [" + FormatG9(range[0]) + ", " + FormatG9(range[1]) + "]");
  }
  return range;
}

RestingPose ShapePose(const std::string& name, const Eigen::Vector3d& rpy_deg, bool can_topple) {
  RestingPose p;
  p.name = name;
  p.q_OP = QuaternionFromRpy(kDegToRad * rpy_deg);
  p.can_topple = can_topple;
  return p;
}

// A procedural entry: its shape and density ranges, friction and the
// optional material keys; poses follow from the shape.
ObjectSpec ReadProcedural(const yaml::YamlReader& r, const YAML::Node& n, ObjectSpec spec, const std::string& context) {
  for (const char* key : {"visual_mesh", "collision_mesh", "convex_pieces", "mesh_scale", "mass", "poses", "solid",
                          "visual_origin", "collision_origin"}) {
    if (n[key]) r.Fail(n[key], context + ": a procedural object has no " + key + " (its shape gives it)");
  }
  const std::string where = context + " procedural";
  const YAML::Node p = n["procedural"];
  r.CheckKeys(p, {"box", "cylinder", "density"}, where);
  ProceduralShape shape;
  if (p["box"] && !p["cylinder"]) {
    r.CheckKeys(p["box"], {"x", "y", "z"}, where + " box");
    shape.kind = ProceduralShape::Kind::kBox;
    int a = 0;
    for (const char* axis : {"x", "y", "z"}) shape.ranges[a++] = ReadRange(r, r.Required(p["box"], axis, where), where, axis);
    spec.poses = {ShapePose("z_up", {0, 0, 0}, true), ShapePose("y_up", {90, 0, 0}, true),
                  ShapePose("x_up", {0, -90, 0}, true)};
  } else if (p["cylinder"] && !p["box"]) {
    r.CheckKeys(p["cylinder"], {"radius", "height"}, where + " cylinder");
    shape.kind = ProceduralShape::Kind::kCylinder;
    shape.ranges[0] = ReadRange(r, r.Required(p["cylinder"], "radius", where), where, "radius");
    shape.ranges[1] = ReadRange(r, r.Required(p["cylinder"], "height", where), where, "height");
    spec.poses = {ShapePose("upright", {0, 0, 0}, true), ShapePose("lying", {0, 90, 0}, false)};
  } else {
    r.Fail(p, where + ": give exactly one of box and cylinder");
  }
  shape.density = ReadRange(r, r.Required(p, "density", where), where, "density");
  spec.procedural = shape;
  spec.friction = r.Number(r.Required(n, "friction", context), context, "friction");
  if (!(spec.friction >= 0)) r.FailValue(spec.name, "friction must be >= 0, got " + FormatG9(spec.friction));
  if (n["restitution"]) spec.restitution = r.Number(n["restitution"], context, "restitution");
  if (n["rolling_friction"]) spec.rolling_friction = r.Number(n["rolling_friction"], context, "rolling_friction");
  if (n["spinning_friction"]) spec.spinning_friction = r.Number(n["spinning_friction"], context, "spinning_friction");
  return spec;
}

std::string ResolveMesh(const yaml::YamlReader& r, const fs::path& base, const std::string& object, const std::string& field,
                        const std::string& relative) {
  if (relative.empty()) r.FailValue(object, field + " must not be empty");
  const std::string path = fs::absolute(base / relative).lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) r.FailValue(object, field + ": no such mesh file '" + path + "'");
  return path;
}

// How errors name an object once its name is known.
std::string ObjectContext(const std::string& name) { return "object '" + name + "'"; }

// The optional kind, one of ObjectKinds().
void ReadKind(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context, ObjectSpec* spec) {
  if (!n["kind"]) return;
  spec->kind = r.Scalar<std::string>(n["kind"], context, "kind");
  const auto& kinds = ObjectKinds();
  if (std::find(kinds.begin(), kinds.end(), spec->kind) == kinds.end()) {
    r.Fail(n["kind"], context + ": kind '" + spec->kind + "' is not one of " + base::JoinNames(kinds));
  }
}

// The mesh files, relative to the catalogue's folder; the collision mesh
// defaults to the visual one.
void ReadMeshes(const yaml::YamlReader& r, const YAML::Node& n, const fs::path& base, ObjectSpec* spec) {
  const std::string context = ObjectContext(spec->name);
  spec->visual_mesh = ResolveMesh(r, base, spec->name, "visual_mesh",
                                  r.Scalar<std::string>(r.Required(n, "visual_mesh", context), context, "visual_mesh"));
  spec->collision_mesh = n["collision_mesh"]
                             ? ResolveMesh(r, base, spec->name, "collision_mesh",
                                           r.Scalar<std::string>(n["collision_mesh"], context, "collision_mesh"))
                             : spec->visual_mesh;
  if (n["convex_pieces"]) spec->convex_pieces = r.Scalar<bool>(n["convex_pieces"], context, "convex_pieces");
}

// Scale, mass and contact coefficients: all read first, then checked, so
// that a missing key is reported before a bad value.
void ReadPhysics(const yaml::YamlReader& r, const YAML::Node& n, const std::string& context, ObjectSpec* spec) {
  auto number = [&](const char* key, bool required, double fallback) {
    const YAML::Node v = n[key];
    if (!v) {
      if (required) r.Fail(n, context + ": missing key '" + key + "'");
      return fallback;
    }
    return r.Number(v, context, key);
  };
  spec->mesh_scale = number("mesh_scale", false, 1.0);
  spec->mass = number("mass", true, 0);
  spec->friction = number("friction", true, 0);
  spec->restitution = number("restitution", false, 0);
  spec->rolling_friction = number("rolling_friction", false, 0);
  spec->spinning_friction = number("spinning_friction", false, 0);
  const std::string& name = spec->name;
  if (!(spec->mesh_scale > 0)) r.FailValue(name, "mesh_scale must be > 0, got " + base::FormatG9(spec->mesh_scale));
  if (!(spec->mass > 0)) r.FailValue(name, "mass must be > 0, got " + base::FormatG9(spec->mass));
  if (!(spec->friction >= 0)) r.FailValue(name, "friction must be >= 0, got " + base::FormatG9(spec->friction));
  if (!(spec->restitution >= 0 && spec->restitution <= 1))
    r.FailValue(name, "restitution must be in [0, 1], got " + base::FormatG9(spec->restitution));
  if (!(spec->rolling_friction >= 0))
    r.FailValue(name, "rolling_friction must be >= 0, got " + base::FormatG9(spec->rolling_friction));
  if (!(spec->spinning_friction >= 0))
    r.FailValue(name, "spinning_friction must be >= 0, got " + base::FormatG9(spec->spinning_friction));
}

// One entry of `poses`; `spec` holds the poses read before it.
RestingPose ReadPose(const yaml::YamlReader& r, const YAML::Node& p, const std::string& context,
                     const ObjectSpec& spec) {
  r.CheckKeys(p, {"name", "rpy_deg", "can_topple", "probability", "drops", "usable", "reason"}, context + " pose");
  RestingPose pose;
  pose.name = r.Scalar<std::string>(r.Required(p, "name", context + " pose"), context, "pose name");
  if (!base::IsPlainName(pose.name)) r.FailValue(spec.name, "pose name '" + pose.name + "' must match [A-Za-z0-9_-]+");
  for (const auto& other : spec.poses)
    if (other.name == pose.name) r.FailValue(spec.name, "duplicate pose '" + pose.name + "'");
  const std::string pose_context = context + " pose '" + pose.name + "'";
  pose.q_OP = QuaternionFromRpy(kDegToRad * r.Vector3(r.Required(p, "rpy_deg", pose_context), pose_context, "rpy_deg"));
  pose.can_topple = r.Scalar<bool>(r.Required(p, "can_topple", pose_context), pose_context, "can_topple");
  if (p["probability"]) {
    pose.probability = r.Number(p["probability"], pose_context, "probability");
    if (!(pose.probability >= 0 && pose.probability <= 1)) r.Fail(p["probability"], pose_context + ": probability must be in [0, 1]");
  }
  if (p["drops"]) pose.drops = r.Integer<int>(p["drops"], pose_context, "drops", 0, 1000000000);
  if (p["usable"]) pose.usable = r.Scalar<bool>(p["usable"], pose_context, "usable");
  if (p["reason"]) pose.reason = r.Scalar<std::string>(p["reason"], pose_context, "reason");
  if (!pose.usable && pose.reason.empty()) r.Fail(p, pose_context + ": an unusable pose needs a reason");
  return pose;
}

ObjectSpec ReadObject(const yaml::YamlReader& r, const YAML::Node& n, const fs::path& base, std::size_t index) {
  const std::string where = "object #" + std::to_string(index + 1);
  if (!n.IsMap()) r.Fail(n, where + " must be a mapping");
  ObjectSpec spec;
  spec.name = r.Scalar<std::string>(r.Required(n, "name", where), where, "name");
  if (!base::IsPlainName(spec.name)) r.Fail(n["name"], where + ": name '" + spec.name + "' must match [A-Za-z0-9_-]+");
  const std::string context = ObjectContext(spec.name);
  r.CheckKeys(n,
              {"name", "visual_mesh", "collision_mesh", "convex_pieces", "mesh_scale", "mass", "friction",
               "restitution", "rolling_friction", "spinning_friction", "visual_origin", "collision_origin", "poses",
               "kind", "solid", "procedural"},
              context);
  ReadKind(r, n, context, &spec);
  if (n["procedural"]) return ReadProcedural(r, n, std::move(spec), context);
  ReadMeshes(r, n, base, &spec);
  ReadPhysics(r, n, context, &spec);
  if (n["visual_origin"]) spec.X_OV = ReadOrigin(r, n["visual_origin"], context + " visual_origin");
  if (n["collision_origin"]) spec.X_OC = ReadOrigin(r, n["collision_origin"], context + " collision_origin");
  if (n["solid"]) spec.solid = ReadSolid(r, n["solid"], context + " solid");

  const YAML::Node poses = r.Required(n, "poses", context);
  if (!poses.IsSequence() || poses.size() == 0) r.FailValue(spec.name, "poses must be a non-empty list");
  for (const auto& p : poses) spec.poses.push_back(ReadPose(r, p, context, spec));
  return spec;
}

}  // namespace

TriangleMesh ProceduralShape::Mesh(const Eigen::Vector3d& dims) const {
  TriangleMesh mesh = kind == Kind::kBox ? MakeBoxMesh(dims) : MakeCylinderMesh(dims.x(), dims.y());
  const double half_height = kind == Kind::kBox ? dims.z() / 2 : dims.y() / 2;
  for (auto& v : mesh.vertices) v.z() += half_height;
  return mesh;
}

double ProceduralShape::Volume(const Eigen::Vector3d& dims) const {
  return kind == Kind::kBox ? dims.prod() : 3.14159265358979323846 * dims.x() * dims.x() * dims.y();
}

const std::vector<std::string>& ObjectKinds() {
  static const std::vector<std::string> kKinds = {"box",   "bottle", "cup",   "bowl",    "book", "tool",
                                                  "fruit", "plate",  "cutlery", "other"};
  return kKinds;
}

std::vector<const RestingPose*> ObjectSpec::UsablePoses() const {
  std::vector<const RestingPose*> out;
  for (const auto& p : poses) {
    if (p.usable) out.push_back(&p);
  }
  return out;
}

Eigen::Quaterniond QuaternionFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .normalized();
}

const RestingPose& ObjectSpec::FindPose(const std::string& pose_name) const {
  std::vector<std::string> known;
  for (const auto& p : poses) {
    if (p.name == pose_name) return p;
    known.push_back(p.name);
  }
  throw std::invalid_argument("object '" + name + "': unknown pose '" + pose_name + "' (known: " + base::JoinNames(known) + ")");
}

const ObjectSpec& Catalogue::Find(const std::string& name) const {
  std::vector<std::string> known;
  for (const auto& o : objects) {
    if (o.name == name) return o;
    known.push_back(o.name);
  }
  throw std::invalid_argument("unknown object '" + name + "' (known: " + base::JoinNames(known) + ")");
}

Catalogue LoadCatalogue(const std::string& yaml_path) {
  const std::string text = base::ReadTextFile(yaml_path, "catalogue");
  const YAML::Node root = yaml::ParseYaml(text, yaml_path);
  const yaml::YamlReader r(yaml_path);
  if (!root.IsMap()) throw std::invalid_argument(yaml_path + ": the catalogue must be a mapping with key 'objects'");
  r.CheckKeys(root, {"objects"}, "the catalogue");
  const YAML::Node objects = r.Required(root, "objects", "the catalogue");
  if (!objects.IsSequence() || objects.size() == 0) r.Fail(objects, "'objects' must be a non-empty list");
  const fs::path base = fs::absolute(fs::path(yaml_path)).parent_path();
  Catalogue catalogue;
  catalogue.source = yaml_path;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    ObjectSpec spec = ReadObject(r, objects[i], base, i);
    for (const auto& other : catalogue.objects)
      if (other.name == spec.name) r.Fail(objects[i]["name"], "duplicate object '" + spec.name + "'");
    catalogue.objects.push_back(std::move(spec));
  }
  return catalogue;
}

}  // namespace agpush::sim
