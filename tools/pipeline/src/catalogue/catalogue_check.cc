#include "agpush/pipeline/catalogue/catalogue_check.h"

#include "agpush/base/numbers.h"
#include "agpush/pipeline/generation/sample.h"
#include "agpush/sim/resting_poses.h"

#include <pcl/kdtree/kdtree_flann.h>

#include <cmath>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

using base::FormatG9;

std::vector<std::string> UsablePoseNames(const sim::ObjectSpec& spec) {
  std::vector<std::string> names;
  for (const sim::RestingPose* pose : spec.UsablePoses()) names.push_back(pose->name);
  return names;
}

// One object, its usable poses each a sample group of `pushes` random
// pushes from the scenario's default ranges, with kinect-v1 noise.
Scenario RandomPushScenario(const sim::ObjectSpec& spec, int pushes) {
  Scenario s;
  s.name = "catalogue-check";
  for (const std::string& pose : UsablePoseNames(spec)) {
    SampleGroup g;
    g.object = spec.name;
    g.pose = pose;
    g.pushes = {{sim::PushCategory::kRandom, pushes}};
    g.ranges = s.defaults;
    s.samples.push_back(g);
  }
  return s;
}

// Mean distance from each point of `a` to its nearest point of `b`.
double MeanNearest(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& a, const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& b) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(b);
  std::vector<int> index(1);
  std::vector<float> squared(1);
  double sum = 0;
  for (const auto& p : a->points) {
    tree.nearestKSearch(p, 1, index, squared);
    sum += std::sqrt(static_cast<double>(squared[0]));
  }
  return sum / static_cast<double>(a->size());
}

}  // namespace

Scenario VisibilityScenario(const std::string& object, const std::vector<std::string>& poses) {
  Scenario s;
  s.name = "catalogue-visibility";
  s.noise.model = sim::NoiseModel::kNone;
  for (const std::string& pose : poses) {
    SampleGroup g;
    g.object = object;
    g.pose = pose;
    g.pushes = {{sim::PushCategory::kCentre, 1}};
    g.ranges = s.defaults;
    const StartRanges& area = s.defaults.start;
    const double x = 0.5 * (area.x.lo + area.x.hi), y = 0.5 * (area.y.lo + area.y.hi);
    g.ranges.start.x = {x, x};
    g.ranges.start.y = {y, y};
    g.ranges.start.yaw_deg = {0, 0};
    s.samples.push_back(g);
  }
  return s;
}

std::vector<PoseCheck> CheckCatalogueObject(const sim::Catalogue& catalogue, const std::string& object,
                                            const std::string& full_visual_mesh, const CatalogueCheckOptions& o) {
  if (o.pushes < 1) throw std::invalid_argument("catalogue check: pushes must be >= 1, got " + std::to_string(o.pushes));
  sim::Catalogue one;
  one.objects = {catalogue.Find(object)};
  const sim::ObjectSpec& spec = one.objects[0];
  sim::Catalogue full = one;
  if (!full_visual_mesh.empty()) full.objects[0].visual_mesh = full_visual_mesh;
  ModelCache models(one), full_models(full);
  const Scenario centre = VisibilityScenario(object, UsablePoseNames(spec));
  const Scenario random = RandomPushScenario(spec, o.pushes);
  const SceneSettings scene = SceneSettingsFor(centre), noisy = SceneSettingsFor(random);
  sim::DepthRenderer renderer(scene.intrinsics);
  const auto model = models.Get(object, 1.0, spec.mass);

  std::vector<PoseCheck> out;
  const auto usable = spec.UsablePoses();
  for (std::size_t k = 0; k < usable.size(); ++k) {
    PoseCheck c;
    c.object = object;
    c.pose = usable[k]->name;
    c.tilt_deg = sim::PlacedTiltDeg(*model, usable[k]->q_OP, o.stay_seconds, scene.sim.world);
    if (!(c.tilt_deg < o.max_tilt_deg)) c.problems.push_back("tilts " + FormatG9(c.tilt_deg) + " deg when placed");
    const auto index = static_cast<std::int64_t>(k);
    const SimulatedSample seen = SimulateSample(centre, one, scene, index, &models, &renderer);
    c.points = static_cast<int>(seen.row.points);
    if (c.points < scene.segmentation.min_cluster_points) {
      c.problems.push_back(std::to_string(c.points) + " points at the default camera");
    }
    for (int p = 0; p < o.pushes; ++p) {
      const auto sample = SimulateSample(random, one, noisy, index * o.pushes + p, &models, &renderer);
      if (sample.row.valid()) ++c.valid_pushes;
    }
    if (c.valid_pushes == 0) c.problems.push_back("none of " + std::to_string(o.pushes) + " random pushes is valid");
    if (!full_visual_mesh.empty() && seen.cloud && !seen.cloud->empty()) {
      const SimulatedSample reference = SimulateSample(centre, full, scene, index, &full_models, &renderer);
      if (!reference.cloud || reference.cloud->empty()) {
        c.problems.push_back("the full mesh gives no cloud");
      } else {
        c.simplified_distance =
            std::max(MeanNearest(seen.cloud, reference.cloud), MeanNearest(reference.cloud, seen.cloud));
        if (!(c.simplified_distance <= o.max_cloud_distance)) {
          c.problems.push_back("the simplified mesh's cloud is " + FormatG9(c.simplified_distance * 1000) +
                               " mm from the full mesh's");
        }
      }
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace agpush::pipeline
