#pragma once
/// @file
/// One object of a URDF collection, read with urdfdom: the meshes of its
/// link and their scale and origin, for `agpush catalogue import`.
///
/// Collections such as pybullet-URDF-models name every robot `model.urdf`,
/// so an object is named after the URDF's folder. A visual mesh the URDF
/// names but the folder lacks falls back to another mesh in the folder (the
/// collision mesh last), with a note; a missing collision mesh falls back to
/// the visual mesh. The URDF's mass is kept only for `--mass-from urdf`
/// (collections often give one placeholder for all); friction is a
/// scenario's randomised parameter, not read.

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct UrdfMesh {
  std::string path;  ///< absolute
  double scale = 1;  ///< uniform (the catalogue has one mesh_scale)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< the mesh frame in the link frame
};

struct UrdfObject {
  std::string name;  ///< the folder's name
  std::string urdf;  ///< the file read
  UrdfMesh visual, collision;
  double urdf_mass = 0;      ///< [kg], 0 when the URDF gives none
  std::vector<std::string> notes;  ///< fallbacks taken, e.g. a missing visual mesh
};

/// Reads `urdf_path`. Throws std::invalid_argument naming the file: for text
/// that is not a URDF (urdfdom's own message, which it would otherwise print
/// on stderr, is part of it), no link with a mesh, no usable mesh at all,
/// or scales that are not uniform or differ between the two meshes.
UrdfObject ReadUrdfObject(const std::string& urdf_path);

/// The URDFs that `path` names: the file itself, or every `*.urdf` in a
/// folder and in its direct subfolders, sorted. Throws std::invalid_argument
/// naming the path when there is none.
std::vector<std::string> FindUrdfs(const std::string& path);

}  // namespace agpush::pipeline
