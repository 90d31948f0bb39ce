#include "agpush/sim/back_projection.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace agpush::sim {

pcl::PointCloud<pcl::PointXYZ> BackProject(const DepthImage& image, const CameraIntrinsics& intrinsics,
                                           const Eigen::Isometry3d& X_WC) {
  intrinsics.Validate();
  if (image.width != intrinsics.width || image.height != intrinsics.height ||
      image.z.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw std::invalid_argument("back-projection: the depth image is " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " (" + std::to_string(image.z.size()) +
                                " values) but the intrinsics are " + std::to_string(intrinsics.width) + "x" +
                                std::to_string(intrinsics.height));
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<pcl::PointXYZ> cloud(static_cast<std::uint32_t>(image.width), static_cast<std::uint32_t>(image.height));
  cloud.is_dense = false;
  cloud.sensor_origin_ = Eigen::Vector4f(static_cast<float>(X_WC.translation().x()),
                                         static_cast<float>(X_WC.translation().y()),
                                         static_cast<float>(X_WC.translation().z()), 0.f);
  cloud.sensor_orientation_ = Eigen::Quaternionf(X_WC.linear().cast<float>());
  // p_W = t + z · R · ((u - cx) / fx, (v - cy) / fy, 1): the ray direction in
  // W is affine in u along a row, so each pixel costs a few multiply-adds,
  // written per coordinate with selects so that the compiler vectorises the
  // row (the same operations in the same order as Eigen's expression).
  const Eigen::Vector3d t = X_WC.translation();
  const Eigen::Vector3d step_u = X_WC.linear().col(0) / intrinsics.fx;
  for (int v = 0; v < image.height; ++v) {
    const Eigen::Vector3d row_start = X_WC.linear() * Eigen::Vector3d(-intrinsics.cx / intrinsics.fx,
                                                                       (v - intrinsics.cy) / intrinsics.fy, 1.0);
    const float* z_row = image.z.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(image.width);
    pcl::PointXYZ* out = &cloud[static_cast<std::size_t>(v) * static_cast<std::size_t>(image.width)];
    for (int u = 0; u < image.width; ++u) {
      const double z = z_row[u];
      const bool finite = std::abs(z) <= std::numeric_limits<double>::max();  // false for NaN and ±inf
      const double du = u;
      const double x = t.x() + z * (row_start.x() + du * step_u.x());
      const double y = t.y() + z * (row_start.y() + du * step_u.y());
      const double w = t.z() + z * (row_start.z() + du * step_u.z());
      out[u].x = finite ? static_cast<float>(x) : nan;
      out[u].y = finite ? static_cast<float>(y) : nan;
      out[u].z = finite ? static_cast<float>(w) : nan;
      out[u].data[3] = 1.0f;  // as PointXYZ's constructors set it
    }
  }
  return cloud;
}

}  // namespace agpush::sim
