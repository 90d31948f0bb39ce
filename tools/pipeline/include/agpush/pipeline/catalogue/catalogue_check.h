#pragma once
/// @file
/// Whether an imported catalogue object works in a scenario, pose by usable
/// pose: it stays put when placed (tilt under 2° over 1 s), the segmentation
/// sees it at the default camera (at least 500 points, no noise), some of 20
/// random pushes (kinect-v1 noise) give valid samples, and, given the full
/// visual mesh it was simplified from, the simplified mesh's rendered cloud
/// lies within 2 mm of the full one's (mean nearest-point distance, the
/// larger of both directions). tests/bench/catalogue_check runs it over a
/// whole catalogue; a test runs it on a handful.

#include "agpush/pipeline/generation/scenario.h"
#include "agpush/sim/catalogue.h"

#include <limits>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// Where a pose's visibility is judged, by the importer and by the check
/// alike: the object at the middle of the default start area at yaw 0 (so
/// that no random draw decides), the paper's camera, no noise, one centre
/// push per pose; sample k is poses[k].
Scenario VisibilityScenario(const std::string& object, const std::vector<std::string>& poses);

struct CatalogueCheckOptions {
  double max_tilt_deg = 2;
  double stay_seconds = 1;
  int pushes = 20;                ///< random pushes per pose, >= 1
  double max_cloud_distance = 0.002;  ///< [m]
};

struct PoseCheck {
  std::string object, pose;
  double tilt_deg = 0;           ///< placed, over stay_seconds
  int points = 0;                ///< segmented at the default camera, no noise
  int valid_pushes = 0;          ///< of options.pushes
  /// Mean nearest-point distance between the clouds of the simplified and
  /// the full visual mesh [m]; NaN without a full mesh.
  double simplified_distance = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> problems;  ///< empty when the pose passes
};

/// Checks every usable pose of `object`. `full_visual_mesh`, when not empty,
/// is the mesh the catalogue's visual mesh was simplified from.
std::vector<PoseCheck> CheckCatalogueObject(const sim::Catalogue& catalogue, const std::string& object,
                                            const std::string& full_visual_mesh, const CatalogueCheckOptions& options = {});

}  // namespace agpush::pipeline
