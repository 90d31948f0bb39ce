#pragma once
/// @file
/// `agpush catalogue import`: catalogue entries (sim/catalogue.h) from URDF
/// objects, with what their URDFs do not say found from the meshes and by
/// physics.
///
/// - Mass: the volume of the object's solid times `density`. The solid is the
///   visual mesh when it is closed (sim::IsClosedSurface), else the union of
///   the convex collision pieces, which overlap (sim::UnionMassProperties);
///   the centre of mass and inertia come from the same solid and are written
///   as the entry's `solid`.
/// - Resting poses: sim::FindRestingPoses, with the raw drop frequency as
///   `probability` (not renormalised). A pose standing under the
///   segmentation's minimum cluster height, or giving fewer than its minimum
///   points at the default camera (catalogue_check.h's VisibilityScenario),
///   is listed with `usable: false` and the reason.
/// - `can_topple`: the pose is at least half as tall as its narrower side.
/// - `kind`: proposed from the name, else from the shape (checked by hand in
///   a committed catalogue).
/// - Meshes: referenced where they are, or with `mesh_dir` copied there
///   (collision as is, visual simplified by meshoptimizer to at most
///   `visual_triangles`).
/// The same inputs and options give the same YAML, byte for byte.

#include "agpush/sim/catalogue.h"
#include "agpush/sim/resting_poses.h"

#include <functional>
#include <string>
#include <vector>

namespace agpush::pipeline {

struct CatalogueImportOptions {
  /// [kg/m^3]. 500: the four YCB objects of assets/objects.yaml, real mass
  /// over their scanned volume, range from about 200 (the cracker box) to
  /// 1000 (the soup can); packaged goods and hollow plastic sit in between.
  double density = 500;
  bool mass_from_urdf = false;   ///< the URDF's <mass> instead (collections often hold a placeholder)
  double friction = 0.4;         ///< object–table coefficient written; scenarios randomise it
  sim::RestingPoseOptions poses;
  std::string mesh_dir;          ///< empty: reference the source meshes
  int visual_triangles = 3000;   ///< with mesh_dir; 0 copies the visual mesh unchanged
  std::vector<std::string> exclude;  ///< object names to leave out
  void Validate() const;         ///< throws std::invalid_argument naming the field
};

struct ImportedObject {
  sim::ObjectSpec spec;            ///< poses, solid, kind filled in; mesh paths absolute
  std::vector<std::string> notes;  ///< fallbacks and dropped poses
  std::string urdf;
};

struct CatalogueImport {
  std::vector<ImportedObject> objects;  ///< in the order of the URDFs
  std::vector<std::pair<std::string, std::string>> skipped;  ///< URDF (or name), reason
};

using ImportProgress = std::function<void(std::size_t done, std::size_t total, const std::string& name)>;

/// Imports each URDF; an object that cannot be imported is skipped with its
/// reason (the error it raised), never thrown.
CatalogueImport ImportUrdfObjects(const std::vector<std::string>& urdfs, const CatalogueImportOptions& options,
                                  const ImportProgress& progress = {});

/// The catalogue YAML of the imported objects, mesh paths relative to
/// `yaml_dir`; `command` is recorded in the header comment.
std::string FormatCatalogueYaml(const CatalogueImport& imported, const std::string& yaml_dir, const std::string& command);

/// The kind proposed for an object: by name words first, else by shape
/// (volume over bounding box).
std::string ProposeKind(const std::string& name, double box_fill);

}  // namespace agpush::pipeline
