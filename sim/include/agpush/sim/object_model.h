#pragma once
/// @file
/// What is prepared once per (object, scale, mass) and then shared read-only
/// by every sample that simulates the object, from any number of threads:
/// collision pieces, mass properties, the visual mesh and per-pose boxes.
///
/// Frame O of the model: origin at the centre of mass, axes those of the
/// object's catalogue frame (the URDF link frame). Every vertex here is in O,
/// in metres, already scaled. The renderer draws `visual` at the object pose
/// X_WO that the simulation reports.

#include "agpush/sim/catalogue.h"
#include "agpush/sim/mass_properties.h"
#include "agpush/sim/mesh.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace agpush::sim {

/// One convex piece of the collision shape.
struct ConvexPiece {
  std::vector<Eigen::Vector3d> hull_O;  ///< vertices of the piece's convex hull in O [m]
  /// The hull shrunk by `margin`: Bullet's convex shape puts its collision
  /// margin around these, so the simulated surface is the hull (with edges
  /// rounded by the margin) rather than the hull inflated by it.
  std::vector<Eigen::Vector3d> core_O;
  double margin = 0;  ///< [m]
};

/// A resting pose with the object's box in it.
struct PoseGeometry {
  RestingPose pose;
  /// Axis-aligned box of the collision hulls rotated into the pose (yaw 0),
  /// relative to the centre of mass, world axes [m]. Resting on the table,
  /// the centre of mass is at height −box_min.z().
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
};

struct ObjectModel {
  std::string name;
  double scale = 1;               ///< applied to the catalogue geometry
  double mass = 0;                ///< [kg]
  double friction = 0;            ///< object–table Coulomb coefficient
  double restitution = 0;
  double rolling_friction = 0;    ///< [m]
  double spinning_friction = 0;   ///< [m]
  /// Volume and inertia of the collision geometry at uniform density, the
  /// inertia about the centre of mass in O's axes; center_of_mass is where
  /// O's origin lies in the (scaled) catalogue frame.
  MassProperties mass_properties;
  /// Principal axes: B has O's origin, R_OB's columns are the principal axes
  /// (right-handed) and principal_inertia the moments about them [kg m²].
  /// R_OB is the identity when O's axes are already principal.
  Eigen::Matrix3d R_OB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
  std::vector<ConvexPiece> pieces;  ///< one for a convex object
  TriangleMesh visual;              ///< the visual mesh in O
  std::vector<PoseGeometry> poses;  ///< in catalogue order

  /// Throws std::invalid_argument "object 'x': unknown pose 'p' (known: ...)".
  const PoseGeometry& FindPose(const std::string& pose_name) const;
};

struct ObjectModelOptions {
  double collision_margin = 0.001;  ///< Bullet collision margin of each piece [m], >= 0 (clamped on thin pieces)
  void Validate() const;            ///< throws std::invalid_argument naming the field
};

/// The meshes of a catalogue entry as loaded from disk (unscaled, in their
/// files' frames): loaded once, then turned into models at any scale and mass
/// without touching the disk again.
struct ObjectMeshes {
  std::vector<TriangleMesh> collision_parts;
  TriangleMesh visual;
};

/// Loads both meshes of `spec` (errors name the mesh file). A mesh more than
/// 2 m across after mesh_scale is refused as one exported in millimetres.
ObjectMeshes LoadObjectMeshes(const ObjectSpec& spec);

/// BuildObjectModel below, from meshes already loaded by LoadObjectMeshes.
ObjectModel BuildObjectModel(const ObjectSpec& spec, const ObjectMeshes& meshes, double scale, double mass,
                             const ObjectModelOptions& options = {});

/// Loads the meshes of `spec` (errors name the mesh file), scales the
/// catalogue geometry by `scale` (> 0), builds the collision pieces (one hull,
/// or one per part with spec.convex_pieces) and computes volume, centre of
/// mass and inertia from those hulls at uniform density with total `mass`
/// (> 0). A collision mesh whose hulls enclose no volume is an error naming
/// the file.
ObjectModel BuildObjectModel(const ObjectSpec& spec, double scale, double mass, const ObjectModelOptions& options = {});

/// The same at scale 1 with the catalogue mass.
ObjectModel BuildObjectModel(const ObjectSpec& spec);

}  // namespace agpush::sim
