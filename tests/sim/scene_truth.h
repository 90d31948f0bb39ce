#pragma once
// Ground truth computed by hand for the rendering tests: rays through pixel
// centres intersected with boxes and the table rectangle (no renderer
// involved), and pixel labels of a rendered scene.

#include "agpush/sim/camera.h"
#include "agpush/sim/depth_image.h"
#include "agpush/sim/depth_renderer.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace agpush::sim::test_truth {

struct Box {
  Eigen::Vector3d size;           // full side lengths
  Eigen::Isometry3d X_WB;         // centre and orientation in W
};

// Ray parameter t > 0 of the first hit of p + t d with the box (slab method
// in the box frame), if any.
inline std::optional<double> HitBox(const Box& box, const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W) {
  const Eigen::Isometry3d X_BW = box.X_WB.inverse();
  const Eigen::Vector3d p = X_BW * p_W, d = X_BW.linear() * d_W, h = 0.5 * box.size;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (std::abs(p[a]) > h[a]) return std::nullopt;
      continue;
    }
    double ta = (-h[a] - p[a]) / d[a], tb = (h[a] - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1 || t1 <= 0) return std::nullopt;
  return t0 > 0 ? t0 : t1;
}

inline std::optional<double> HitTable(const TableRectangle& table, const Eigen::Vector3d& p_W, const Eigen::Vector3d& d_W) {
  if (std::abs(d_W.z()) < 1e-15) return std::nullopt;
  const double t = -p_W.z() / d_W.z();
  if (t <= 0) return std::nullopt;
  const Eigen::Vector3d q = p_W + t * d_W;
  if (q.x() < table.x_min || q.x() > table.x_max || q.y() < table.y_min || q.y() > table.y_max) return std::nullopt;
  return t;
}

// Ray through the centre of pixel (u, v) in W, direction scaled so that its
// camera-frame z component is 1 (then t is the z-depth).
inline Eigen::Vector3d PixelRay_W(const CameraIntrinsics& k, const Eigen::Isometry3d& X_WC, int u, int v) {
  return X_WC.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
}

enum class Hit { kNone, kTable, kBox };

struct RayCast {
  double z = std::numeric_limits<double>::quiet_NaN();  // z-depth of the first hit
  Hit hit = Hit::kNone;
  int box = -1;
};

inline RayCast CastPixel(const CameraIntrinsics& k, const Eigen::Isometry3d& X_WC, const std::vector<Box>& boxes,
                         const std::optional<TableRectangle>& table, int u, int v) {
  const Eigen::Vector3d d = PixelRay_W(k, X_WC, u, v);
  RayCast best;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (const auto t = HitBox(boxes[i], X_WC.translation(), d); t && !(*t >= best.z)) {
      best = {*t, Hit::kBox, static_cast<int>(i)};
    }
  }
  if (table) {
    if (const auto t = HitTable(*table, X_WC.translation(), d); t && !(*t >= best.z)) best = {*t, Hit::kTable, -1};
  }
  return best;
}

// Distance of a point to the surface of a box.
inline double DistanceToBoxSurface(const Box& box, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = (box.X_WB.inverse() * p_W).cwiseAbs();
  const Eigen::Vector3d h = 0.5 * box.size;
  const Eigen::Vector3d outside = (p - h).cwiseMax(0.0);
  if (outside.norm() > 0) return outside.norm();
  return (h - p).minCoeff();  // inside: distance to the nearest face
}

}  // namespace agpush::sim::test_truth
