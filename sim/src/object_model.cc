#include "agpush/sim/object_model.h"
#include "agpush/base/names.h"

#include "agpush/yaml/yaml_reader.h"

#include "agpush/base/numbers.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace agpush::sim {
namespace {

using base::FormatG9;

std::vector<Eigen::Vector3d> Transformed(const std::vector<Eigen::Vector3d>& points, const Eigen::Isometry3d& X,
                                         double scale) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(scale * (X * p));
  return out;
}

void PrincipalAxes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d* R_OB, Eigen::Vector3d* moments) {
  const double off = std::abs(inertia(0, 1)) + std::abs(inertia(0, 2)) + std::abs(inertia(1, 2));
  if (off <= 1e-9 * inertia.trace()) {
    // Keep O's axes when they are principal: no rotation to carry around.
    *R_OB = Eigen::Matrix3d::Identity();
    *moments = inertia.diagonal();
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  *R_OB = solver.eigenvectors();
  if (R_OB->determinant() < 0) R_OB->col(2) = -R_OB->col(2);
  *moments = solver.eigenvalues();
}

}  // namespace

void ObjectModelOptions::Validate() const {
  if (!(collision_margin >= 0 && collision_margin < 0.05))
    throw std::invalid_argument("object model options: collision_margin must be in [0, 0.05) m, got " +
                                base::FormatG9(collision_margin));
}

const PoseGeometry& ObjectModel::FindPose(const std::string& pose_name) const {
  std::vector<std::string> known;
  for (const auto& p : poses) {
    if (p.pose.name == pose_name) return p;
    known.push_back(p.pose.name);
  }
  throw std::invalid_argument("object '" + name + "': unknown pose '" + pose_name + "' (known: " + base::JoinNames(known) + ")");
}

namespace {

// agpush pushes household objects: a mesh larger than this in metres was
// almost certainly exported in millimetres (1000 times too large).
constexpr double kLargestObjectM = 2.0;

void CheckMetres(const TriangleMesh& mesh, const ObjectSpec& spec, const std::string& path) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double extent = (hi - lo).maxCoeff();
  if (extent > kLargestObjectM) {
    throw std::invalid_argument(path + ": the mesh is " + base::FormatG9(extent) + " m across at mesh_scale " +
                                base::FormatG9(spec.mesh_scale) + "; that looks like millimetres: set mesh_scale: " +
                                base::FormatG9(spec.mesh_scale * 0.001) + " for object '" + spec.name +
                                "' in the catalogue");
  }
}

}  // namespace

ObjectMeshes LoadObjectMeshes(const ObjectSpec& spec) {
  MeshLoadOptions load;
  load.scale = spec.mesh_scale;
  ObjectMeshes meshes;
  meshes.collision_parts = LoadMeshParts(spec.collision_mesh, load);
  meshes.visual = spec.visual_mesh == spec.collision_mesh ? MergeMeshes(meshes.collision_parts)
                                                          : LoadMesh(spec.visual_mesh, load);
  CheckMetres(meshes.visual, spec, spec.visual_mesh);
  return meshes;
}

ObjectModel BuildObjectModel(const ObjectSpec& spec, double scale, double mass, const ObjectModelOptions& options) {
  options.Validate();
  return BuildObjectModel(spec, LoadObjectMeshes(spec), scale, mass, options);
}

namespace {

// The convex hulls of the collision mesh in O (scaled): one per part for
// convex_pieces, else one around all of it.
std::vector<TriangleMesh> CollisionHulls(const ObjectSpec& spec, const ObjectMeshes& meshes, double scale) {
  const std::vector<TriangleMesh>& parts = meshes.collision_parts;
  std::vector<std::vector<Eigen::Vector3d>> piece_points;
  if (spec.convex_pieces) {
    for (const auto& part : parts) piece_points.push_back(Transformed(part.vertices, spec.X_OC, scale));
  } else {
    piece_points.push_back(Transformed(MergeMeshes(parts).vertices, spec.X_OC, scale));
  }
  std::vector<TriangleMesh> hulls;
  for (const auto& points : piece_points) hulls.push_back(ComputeConvexHull(points));
  return hulls;
}

MassProperties ScaledMassProperties(const ObjectSpec& spec, const std::vector<TriangleMesh>& hulls, double scale,
                                    double mass) {
  if (!spec.solid) return ComputeMassProperties(hulls, mass, spec.collision_mesh);
  // The importer measured the true solid (the closed visual mesh, or the
  // union of overlapping pieces): summing overlapping hulls would count
  // the overlaps twice.
  MassProperties m;
  m.volume = spec.solid->volume * scale * scale * scale;
  m.center_of_mass = scale * spec.solid->center_of_mass;
  m.inertia = mass * scale * scale * spec.solid->inertia_per_kg;
  return m;
}

// The hulls about the centre of mass, each with its core shrunk by the margin.
std::vector<ConvexPiece> PiecesAbout(const std::vector<TriangleMesh>& hulls, const Eigen::Vector3d& com,
                                     double collision_margin) {
  std::vector<ConvexPiece> pieces;
  for (const auto& hull : hulls) {
    ConvexPiece piece;
    for (const auto& v : hull.vertices) piece.hull_O.push_back(v - com);
    const ShrunkHull core = ShrinkConvexHull(piece.hull_O, collision_margin);
    piece.core_O = core.vertices;
    piece.margin = core.shrink;
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// The pose's bounding box of the pieces' hulls, rotated into the pose.
PoseGeometry PoseBox(const RestingPose& pose, const std::vector<ConvexPiece>& pieces) {
  PoseGeometry g;
  g.pose = pose;
  g.box_min = Eigen::Vector3d::Constant(INFINITY);
  g.box_max = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& piece : pieces) {
    for (const auto& v : piece.hull_O) {
      const Eigen::Vector3d p = pose.q_OP * v;
      g.box_min = g.box_min.cwiseMin(p);
      g.box_max = g.box_max.cwiseMax(p);
    }
  }
  return g;
}

}  // namespace

ObjectModel BuildObjectModel(const ObjectSpec& spec, const ObjectMeshes& meshes, double scale, double mass,
                             const ObjectModelOptions& options) {
  options.Validate();
  const std::string what = "object '" + spec.name + "'";
  if (!(scale > 0 && std::isfinite(scale))) throw std::invalid_argument(what + ": scale must be > 0, got " + base::FormatG9(scale));
  if (!(mass > 0 && std::isfinite(mass))) throw std::invalid_argument(what + ": mass must be > 0, got " + base::FormatG9(mass));
  if (spec.poses.empty()) throw std::invalid_argument(what + ": no resting pose");

  const std::vector<TriangleMesh> hulls = CollisionHulls(spec, meshes, scale);
  ObjectModel model;
  model.name = spec.name;
  model.scale = scale;
  model.mass = mass;
  model.friction = spec.friction;
  model.restitution = spec.restitution;
  model.rolling_friction = spec.rolling_friction;
  model.spinning_friction = spec.spinning_friction;
  model.mass_properties = ScaledMassProperties(spec, hulls, scale, mass);
  PrincipalAxes(model.mass_properties.inertia, &model.R_OB, &model.principal_inertia);
  const Eigen::Vector3d com = model.mass_properties.center_of_mass;
  model.pieces = PiecesAbout(hulls, com, options.collision_margin);
  model.visual = meshes.visual;
  for (auto& v : model.visual.vertices) v = scale * (spec.X_OV * v) - com;
  for (const auto& pose : spec.poses) model.poses.push_back(PoseBox(pose, model.pieces));
  return model;
}

ObjectModel BuildObjectModel(const ObjectSpec& spec) { return BuildObjectModel(spec, 1.0, spec.mass); }

}  // namespace agpush::sim
