#include "agpush/pipeline/catalogue/catalogue_import.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/pipeline/catalogue/catalogue_check.h"
#include "agpush/pipeline/catalogue/mesh_files.h"
#include "agpush/pipeline/catalogue/urdf_object.h"
#include "agpush/pipeline/generation/sample.h"
#include "agpush/sim/mass_properties.h"
#include "agpush/sim/object_model.h"
#include "agpush/sim/solid.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

using base::FormatG9;

void Transform(sim::TriangleMesh* mesh, const Eigen::Isometry3d& X) {
  for (auto& v : mesh->vertices) v = X * v;
}

// The solid the mass comes from, per kilogram (file comment).
sim::SolidProperties MeasureSolid(const sim::ObjectSpec& spec, const sim::ObjectMeshes& meshes) {
  sim::TriangleMesh visual = meshes.visual;
  Transform(&visual, spec.X_OV);
  if (sim::IsClosedSurface(visual)) {
    try {
      const sim::MassProperties p = sim::ComputeMassProperties({visual}, 1.0, spec.visual_mesh);
      return {"visual_mesh", p.volume, p.center_of_mass, p.inertia};
    } catch (const std::invalid_argument&) {
      // Closed but wound inwards or flat: the pieces are the better solid.
    }
  }
  std::vector<sim::TriangleMesh> hulls;
  for (sim::TriangleMesh part : meshes.collision_parts) {
    Transform(&part, spec.X_OC);
    hulls.push_back(sim::ComputeConvexHull(part.vertices));
  }
  const sim::MassProperties p = sim::UnionMassProperties(hulls, 1.0, spec.collision_mesh);
  return {"collision_union", p.volume, p.center_of_mass, p.inertia};
}

bool HasWord(const std::string& name, const std::vector<std::string>& words) {
  for (const auto& w : words) {
    if (name.find(w) != std::string::npos) return true;
  }
  return false;
}

Eigen::Vector3d Extent(const std::vector<sim::ConvexPiece>& pieces, const Eigen::Quaterniond& q) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& piece : pieces) {
    for (const auto& v : piece.hull_O) {
      lo = lo.cwiseMin(q * v);
      hi = hi.cwiseMax(q * v);
    }
  }
  return hi - lo;
}

void MarkInvisiblePoses(sim::ObjectSpec* spec, const std::vector<sim::FoundPose>& found, sim::DepthRenderer* renderer,
                        const SceneSettings& scene) {
  const sim::SegmentationOptions& seg = scene.segmentation;
  sim::Catalogue catalogue;
  catalogue.objects = {*spec};
  ModelCache models(catalogue);
  std::vector<std::string> names;
  for (const auto& pose : spec->poses) names.push_back(pose.name);
  const Scenario scenario = VisibilityScenario(spec->name, names);
  for (std::size_t k = 0; k < spec->poses.size(); ++k) {
    sim::RestingPose& pose = spec->poses[k];
    if (found[k].height < seg.min_cluster_height) {
      pose.usable = false;
      pose.reason = FormatG9(found[k].height * 100) + " cm tall: under the segmentation's " +
                    FormatG9(seg.min_cluster_height * 100) + " cm minimum above the table";
      continue;
    }
    const SimulatedSample s = SimulateSample(scenario, catalogue, scene, static_cast<std::int64_t>(k), &models, renderer);
    if (s.row.points < seg.min_cluster_points) {
      pose.usable = false;
      pose.reason = std::to_string(s.row.points) + " points at the default camera" +
                    (s.row.valid() ? "" : " (" + sim::ToString(s.row.reason) + ")") + ": under the segmentation's " +
                    std::to_string(seg.min_cluster_points);
    }
  }
}

std::string WriteMeshes(const UrdfObject& urdf, const CatalogueImportOptions& o, sim::ObjectSpec* spec) {
  const fs::path dir = fs::path(o.mesh_dir) / spec->name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());
  const std::string collision = (dir / "collision.obj").string();
  base::WriteFileAtomically(collision, base::ReadTextFile(urdf.collision.path, "collision mesh"));
  const std::string visual = (dir / "visual.obj").string();
  const sim::TriangleMesh full = sim::LoadMesh(urdf.visual.path);
  const sim::TriangleMesh kept = o.visual_triangles > 0 ? SimplifyMesh(full, o.visual_triangles) : sim::WeldVertices(full);
  base::WriteFileAtomically(visual, FormatObj({kept}, "visual"));
  spec->collision_mesh = collision;
  spec->visual_mesh = visual;
  return std::to_string(full.triangles.size()) + " visual triangles, " + std::to_string(kept.triangles.size()) + " kept";
}

ImportedObject ImportOne(const std::string& urdf_path, const CatalogueImportOptions& o, sim::DepthRenderer* renderer,
                         const SceneSettings& scene) {
  const UrdfObject urdf = ReadUrdfObject(urdf_path);
  ImportedObject out;
  out.urdf = urdf_path;
  out.notes = urdf.notes;
  sim::ObjectSpec& spec = out.spec;
  spec.name = urdf.name;
  spec.visual_mesh = urdf.visual.path;
  spec.collision_mesh = urdf.collision.path;
  spec.convex_pieces = true;
  spec.mesh_scale = urdf.visual.scale;
  spec.friction = o.friction;
  // Real objects resist rolling: without it a scanned marker or fruit rolls
  // on a level table for ever, in the drops and in every push.
  spec.rolling_friction = o.poses.rolling_friction;
  spec.spinning_friction = o.poses.rolling_friction;
  spec.X_OV = urdf.visual.origin;
  spec.X_OC = urdf.collision.origin;
  sim::RestingPose drop;
  drop.name = "drop";  // the model needs a pose; the drops choose their own
  spec.poses = {drop};
  const sim::ObjectMeshes meshes = sim::LoadObjectMeshes(spec);  // refuses millimetres
  spec.solid = MeasureSolid(spec, meshes);
  if (o.mass_from_urdf) {
    if (!(urdf.urdf_mass > 0)) throw std::invalid_argument(urdf_path + ": --mass-from urdf: the URDF gives no mass");
    spec.mass = urdf.urdf_mass;
  } else {
    spec.mass = o.density * spec.solid->volume;
  }
  const sim::ObjectModel model = sim::BuildObjectModel(spec, meshes, 1.0, spec.mass);
  const sim::RestingPoseSearch search = sim::FindRestingPoses(model, o.poses);
  for (const auto& d : search.dropped) out.notes.push_back("dropped " + d);
  if (search.poses.empty()) {
    throw std::invalid_argument(urdf_path + ": no resting pose: none of " + std::to_string(o.poses.drops) +
                                " drops' clusters reached probability " + FormatG9(o.poses.min_probability) +
                                " and stayed put (" + std::to_string(search.settled) + " drops settled)");
  }
  spec.poses.clear();
  for (const auto& f : search.poses) {
    sim::RestingPose p;
    p.name = f.name;
    p.q_OP = f.q_OP;
    const Eigen::Vector3d extent = Extent(model.pieces, f.q_OP);
    p.can_topple = extent.z() >= 0.5 * std::min(extent.x(), extent.y());
    p.probability = f.probability;
    p.drops = f.drops;
    spec.poses.push_back(p);
  }
  const Eigen::Vector3d box = Extent(model.pieces, Eigen::Quaterniond::Identity());
  spec.kind = ProposeKind(spec.name, spec.solid->volume / box.prod());
  if (!o.mesh_dir.empty()) out.notes.push_back(WriteMeshes(urdf, o, &spec));
  MarkInvisiblePoses(&spec, search.poses, renderer, scene);
  if (spec.UsablePoses().empty()) out.notes.push_back("no usable pose: scenarios cannot use it");
  return out;
}

std::string Rounded(double v) { return FormatG9(std::abs(v) < 1e-9 ? 0.0 : v); }

std::string Vector(const Eigen::Vector3d& v) { return "[" + Rounded(v.x()) + ", " + Rounded(v.y()) + ", " + Rounded(v.z()) + "]"; }

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void CatalogueImportOptions::Validate() const {
  if (!(density > 0 && density < 25000)) {
    throw std::invalid_argument("catalogue import: density must be in (0, 25000) kg/m^3, got " + FormatG9(density));
  }
  if (!(friction >= 0)) throw std::invalid_argument("catalogue import: friction must be >= 0, got " + FormatG9(friction));
  if (visual_triangles != 0 && (visual_triangles < 100 || visual_triangles > 10000000)) {
    throw std::invalid_argument("catalogue import: visual_triangles must be 0 or in [100, 10000000], got " +
                                std::to_string(visual_triangles));
  }
  poses.Validate();
}

std::string ProposeKind(const std::string& object_name, double box_fill) {
  std::string name = object_name;
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  // Holders and containers first: a plate holder is no plate, a pen
  // container no pen.
  if (HasWord(name, {"holder", "container"})) return "other";
  if (HasWord(name, {"cup", "mug"})) return "cup";
  if (HasWord(name, {"bowl", "soap_dish"})) return "bowl";
  if (HasWord(name, {"plate"})) return "plate";
  if (HasWord(name, {"book"})) return "book";
  if (HasWord(name, {"fork", "knife", "spoon"})) return "cutlery";
  if (HasWord(name, {"apple", "banana", "lemon", "orange", "peach", "pear", "plum", "strawberry"})) return "fruit";
  if (HasWord(name, {"clamp", "hammer", "screwdriver", "drill", "scissors", "stapler", "marker", "pen", "poker",
                     "remote", "glue", "correction"})) {
    return "tool";
  }
  if (HasWord(name, {"bottle", "shampoo", "repellent", "blue_moon"})) return "bottle";
  if (HasWord(name, {"box", "suger", "sugar", "chip"})) return "box";
  return box_fill > 0.85 ? "box" : "other";
}

CatalogueImport ImportUrdfObjects(const std::vector<std::string>& urdfs, const CatalogueImportOptions& options,
                                  const ImportProgress& progress) {
  options.Validate();
  Scenario scene_source;
  const SceneSettings scene = SceneSettingsFor(scene_source);
  sim::DepthRenderer renderer(scene.intrinsics);
  CatalogueImport out;
  for (std::size_t i = 0; i < urdfs.size(); ++i) {
    const std::string name = fs::absolute(urdfs[i]).lexically_normal().parent_path().filename().string();
    if (std::find(options.exclude.begin(), options.exclude.end(), name) != options.exclude.end()) {
      out.skipped.push_back({name, "excluded"});
    } else {
      try {
        out.objects.push_back(ImportOne(urdfs[i], options, &renderer, scene));
      } catch (const std::exception& e) {
        out.skipped.push_back({name, e.what()});
      }
    }
    if (progress) progress(i + 1, urdfs.size(), name);
  }
  return out;
}

std::string FormatCatalogueYaml(const CatalogueImport& imported, const std::string& yaml_dir, const std::string& command) {
  const fs::path base = fs::absolute(yaml_dir).lexically_normal();
  const auto relative = [&](const std::string& path) {
    return fs::absolute(path).lexically_normal().lexically_relative(base).string();
  };
  std::string y = "# Written by `" + command + "` (pipeline/catalogue/catalogue_import.h):\n"
                  "# mass from the solid's volume, resting poses from random drops, visibility at the default camera.\n"
                  "objects:\n";
  for (const auto& o : imported.objects) {
    const sim::ObjectSpec& s = o.spec;
    y += "  - name: " + s.name + "\n";
    for (const auto& note : o.notes) y += "    # " + note + "\n";
    y += "    kind: " + s.kind + "\n";
    y += "    visual_mesh: " + relative(s.visual_mesh) + "\n";
    y += "    collision_mesh: " + relative(s.collision_mesh) + "\n";
    y += "    convex_pieces: true\n";
    if (s.mesh_scale != 1) y += "    mesh_scale: " + FormatG9(s.mesh_scale) + "\n";
    y += "    mass: " + FormatG9(s.mass) + "\n";
    y += "    friction: " + FormatG9(s.friction) + "\n";
    y += "    rolling_friction: " + FormatG9(s.rolling_friction) + "\n";
    y += "    spinning_friction: " + FormatG9(s.spinning_friction) + "\n";
    const auto origin = [&](const char* key, const Eigen::Isometry3d& X) {
      if (X.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) return;
      const Eigen::Vector3d rpy = sim::RpyDegFromQuaternion(Eigen::Quaterniond(X.linear())) * (3.14159265358979323846 / 180);
      y += std::string("    ") + key + ": {xyz: " + Vector(X.translation()) + ", rpy: " + Vector(rpy) + "}\n";
    };
    origin("visual_origin", s.X_OV);
    origin("collision_origin", s.X_OC);
    const sim::SolidProperties& solid = *s.solid;
    const Eigen::Matrix3d& I = solid.inertia_per_kg;
    y += "    solid: {from: " + solid.from + ", volume: " + FormatG9(solid.volume) +
         ", center_of_mass: " + Vector(solid.center_of_mass) + ",\n            inertia_per_kg: [" + Rounded(I(0, 0)) +
         ", " + Rounded(I(1, 1)) + ", " + Rounded(I(2, 2)) + ", " + Rounded(I(0, 1)) + ", " + Rounded(I(0, 2)) + ", " +
         Rounded(I(1, 2)) + "]}\n";
    y += "    poses:\n";
    for (const auto& p : s.poses) {
      y += "      - {name: " + p.name + ", rpy_deg: " + Vector(sim::RpyDegFromQuaternion(p.q_OP)) +
           ", can_topple: " + (p.can_topple ? "true" : "false") + ", probability: " + FormatG9(p.probability) +
           ", drops: " + std::to_string(p.drops);
      if (!p.usable) y += ",\n         usable: false, reason: " + Quoted(p.reason);
      y += "}\n";
    }
  }
  return y;
}

}  // namespace agpush::pipeline
