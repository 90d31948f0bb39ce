#pragma once
/// @file
/// The object catalogue, `assets/objects.yaml`: for each object its meshes,
/// mass, friction, restitution and the resting poses a scenario can choose.
///
/// Loaded strictly: an unknown key is an error naming the file, line and key;
/// a bad value is an error naming the file, object and field, e.g.
/// "assets/objects.yaml: object 'cup': mass must be > 0, got -1". Mesh paths
/// in the YAML are relative to the YAML file and absolute after loading.
///
/// Schema (optional keys with their defaults):
/// ```yaml
/// objects:
///   - name: coffee_cup                 # [A-Za-z0-9_-]+, unique
///     visual_mesh: meshes/coffee_cup.obj
///     collision_mesh: meshes/coffee_cup_collision.obj   # default: visual_mesh
///     convex_pieces: true              # default false (see ObjectSpec)
///     mesh_scale: 1.0                  # mesh units to metres, > 0
///     mass: 0.32                       # kg, > 0
///     friction: 0.45                   # object–table Coulomb coefficient, >= 0
///     restitution: 0.1                 # [0, 1], default 0
///     rolling_friction: 0.0            # Bullet rolling friction [m], >= 0, default 0
///     spinning_friction: 0.0           # Bullet spinning friction [m], >= 0, default 0
///     visual_origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}     # URDF convention: metres, radians
///     collision_origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
///     kind: cup                        # optional: box, bottle, cup, bowl, book, tool, fruit, plate, cutlery, other
///     solid:                           # optional: mass properties of the true solid (agpush catalogue import)
///       from: visual_mesh              # visual_mesh (closed) or collision_union (voxels of the overlapping pieces)
///       volume: 2.1e-4                 # [m^3] at mesh_scale
///       center_of_mass: [0, 0, 0.04]   # in the catalogue frame [m]
///       inertia_per_kg: [ixx, iyy, izz, ixy, ixz, iyz]   # about the centre of mass, catalogue axes [m^2]
///     poses:                           # at least one
///       - {name: upright, rpy_deg: [0, 0, 0], can_topple: true}
///       # found by physics (optional): the share of random drops that ended
///       # in it, how many, and whether the segmentation can see it
///       - {name: rest2, rpy_deg: [90, 0, 0], can_topple: true, probability: 0.31, drops: 62,
///          usable: false, reason: "0.9 cm tall: under the segmentation's 1.5 cm above the table"}
/// ```
/// Without `solid`, mass properties come from the collision hulls (their
/// union when the pieces do not overlap, as for every hand-made entry).
/// `rpy` follows URDF: R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes.

#include "agpush/sim/mesh.h"

#include <Eigen/Geometry>

#include <array>

#include <optional>
#include <string>
#include <vector>

namespace agpush::sim {

/// One way the object can be set on the table.
struct RestingPose {
  std::string name;  ///< e.g. "upright", "side", "flat"; unique per object
  /// Rotation that brings the object from its catalogue frame into this pose;
  /// the start yaw about +z is applied after it.
  Eigen::Quaterniond q_OP = Eigen::Quaterniond::Identity();
  bool can_topple = true;  ///< whether pushes in this pose can topple the object (Table I: the book never does)
  /// Found by physics: the raw share of random drops that settled here (not
  /// renormalised), and how many; negative / 0 when the catalogue says none.
  double probability = -1;
  int drops = 0;
  /// A pose the segmentation cannot see (too flat, too few points) is listed
  /// but never sampled; `reason` says why.
  bool usable = true;
  std::string reason;
};

/// Mass properties per kilogram of the solid an importer measured (see the
/// file comment): scaled by mass and scale when a model is built.
struct SolidProperties {
  std::string from;  ///< "visual_mesh" or "collision_union"
  double volume = 0;                                          ///< [m^3] at mesh_scale, scale 1
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();   ///< catalogue frame [m]
  Eigen::Matrix3d inertia_per_kg = Eigen::Matrix3d::Zero();   ///< about the centre of mass [m^2]
};

/// A box or cylinder whose size is drawn per sample (from the sample's own
/// seed stream, pipeline/generation/scenario.h) instead of read from a mesh:
///
/// ```yaml
///   - name: random_box
///     procedural: {box: {x: [0.04, 0.25], y: [0.04, 0.25], z: [0.04, 0.25]}, density: [150, 800]}
///     friction: 0.4
///   - name: random_cylinder
///     procedural: {cylinder: {radius: [0.02, 0.06], height: [0.04, 0.25]}, density: [150, 800]}
///     friction: 0.4
/// ```
/// No mesh, mass or poses are given: the mass is the drawn density times
/// the drawn volume, and the poses are the shape's: a box on each of its
/// three face pairs (`z_up`, `y_up`, `x_up`), a cylinder `upright` and
/// `lying`.
struct ProceduralShape {
  enum class Kind { kBox, kCylinder };
  Kind kind = Kind::kBox;
  /// [lo, hi] per dimension [m]: box x, y, z; cylinder radius, height (the
  /// third unused).
  std::array<std::array<double, 2>, 3> ranges{};
  std::array<double, 2> density{0, 0};  ///< [kg/m^3]

  /// The mesh of dimensions `dims` (box x y z, or cylinder radius height),
  /// its base centre at the origin, +z up, as the catalogue's meshes.
  TriangleMesh Mesh(const Eigen::Vector3d& dims) const;
  double Volume(const Eigen::Vector3d& dims) const;
};

/// The object kinds of the catalogue's optional `kind` key.
const std::vector<std::string>& ObjectKinds();

struct ObjectSpec {
  std::string name;
  std::string visual_mesh;     ///< absolute path after loading
  std::string collision_mesh;  ///< absolute; equals visual_mesh when the YAML gives none
  /// true: every part of the collision mesh (OBJ object, glTF primitive) is
  /// one convex piece and the collision shape is their compound (concave
  /// objects: the mug, YCB's collision_vhacd.obj). false: one convex hull of
  /// all collision-mesh vertices.
  bool convex_pieces = false;
  double mesh_scale = 1.0;       ///< mesh units to metres, applied to both meshes
  double mass = 0;               ///< [kg]
  double friction = 0;           ///< object–table Coulomb coefficient
  double restitution = 0;        ///< [0, 1]
  double rolling_friction = 0;   ///< Bullet rolling friction [m]
  double spinning_friction = 0;  ///< Bullet spinning friction [m]
  /// Mesh frames in the object's catalogue frame O (the URDF link frame):
  /// a mesh vertex p_V is at X_OV * p_V in O.
  Eigen::Isometry3d X_OV = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();
  std::vector<RestingPose> poses;  ///< at least one
  std::string kind;                ///< one of ObjectKinds(), or empty
  /// A shape drawn per sample: then visual_mesh and collision_mesh are empty
  /// and `mass` is 0 (SampleSetupFor draws both).
  std::optional<ProceduralShape> procedural;
  std::optional<SolidProperties> solid;  ///< absent: mass properties from the collision hulls

  /// The poses a scenario may sample (usable), in catalogue order; empty for
  /// an object the segmentation cannot see in any pose (it stays listed,
  /// with the reasons, and scenarios cannot use it).
  std::vector<const RestingPose*> UsablePoses() const;

  /// Throws std::invalid_argument "object 'x': unknown pose 'p' (known: a, b)".
  const RestingPose& FindPose(const std::string& pose_name) const;
};

struct Catalogue {
  std::string source;  ///< the YAML path as given to LoadCatalogue
  std::vector<ObjectSpec> objects;

  /// Throws std::invalid_argument "unknown object 'x' (known: a, b, ...)".
  const ObjectSpec& Find(const std::string& name) const;
};

/// Loads and validates a catalogue (see the file comment). Throws
/// std::runtime_error when the file cannot be read and std::invalid_argument
/// for a YAML syntax error, an unknown or missing key, a bad value or a mesh
/// file that does not exist.
Catalogue LoadCatalogue(const std::string& yaml_path);

/// URDF roll-pitch-yaw [rad] to a rotation: Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond QuaternionFromRpy(const Eigen::Vector3d& rpy);

}  // namespace agpush::sim
