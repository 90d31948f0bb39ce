#include "pipeline/pushed_box.h"

namespace agpush::test {

features::ObjectCloud CloudOf(const std::vector<Eigen::Vector3f>& points, const Eigen::Isometry3d& X_WC) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const auto& p : points) cloud.push_back({p.x(), p.y(), p.z()});
  return features::MakeObjectCloud(cloud, X_WC);
}

pipeline::SampleContent PushedBox() {
  pipeline::SampleContent c;
  c.row.index = 3;
  c.row.object = "box";
  c.row.pose = "upright";
  c.row.push_category = sim::PushCategory::kBottom;
  c.row.label = sim::Label::kTranslate;
  c.row.status = sim::SampleStatus::kValid;
  c.row.contact_true_x = 0, c.row.contact_true_y = 0.73, c.row.contact_true_z = 0.05;
  c.row.push_dx = 0, c.row.push_dy = 1, c.row.push_dz = 0;
  c.cloud = CloudOf({{-0.02f, 0.74f, 0.01f}, {0.02f, 0.76f, 0.10f}});
  sim::PoseSample first, last;
  first.p_WO = {0, 0.75, 0.05};
  last.t = 1;
  last.p_WO = {0.05, 0.80, 0.05};
  c.poses = {first, last};
  c.missing = {"depth image"};
  return c;
}

}  // namespace agpush::test
