#include "features/synthetic_clouds.h"

#include "support/test_data.h"

#include <cmath>
#include <random>

namespace agpush::test {
namespace {
void Add(pcl::PointCloud<pcl::PointXYZ>* c, double x, double y, double z) {
  c->push_back(pcl::PointXYZ(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}
int Steps(double length, double step) { return static_cast<int>(std::floor(length / step + 1e-9)); }
}  // namespace

pcl::PointCloud<pcl::PointXYZ> SampleBoxFaces(const Eigen::Vector3d& min, const Eigen::Vector3d& size, double step) {
  pcl::PointCloud<pcl::PointXYZ> c;
  const int nx = Steps(size.x(), step), ny = Steps(size.y(), step), nz = Steps(size.z(), step);
  for (int i = 0; i <= nx; ++i)
    for (int k = 0; k <= nz; ++k) Add(&c, min.x() + i * step, min.y(), min.z() + k * step);  // front
  for (int i = 0; i <= nx; ++i)
    for (int j = 1; j <= ny; ++j) Add(&c, min.x() + i * step, min.y() + j * step, min.z() + size.z());  // top
  for (int j = 1; j <= ny; ++j)
    for (int k = 0; k < nz; ++k) {
      Add(&c, min.x(), min.y() + j * step, min.z() + k * step);             // left side
      Add(&c, min.x() + size.x(), min.y() + j * step, min.z() + k * step);  // right side
    }
  c.width = static_cast<std::uint32_t>(c.size());
  c.height = 1;
  return c;
}

pcl::PointCloud<pcl::PointXYZ> SampleBoxFacesRandom(const Eigen::Vector3d& min, const Eigen::Vector3d& size, int n,
                                                    std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double front = size.x() * size.z(), top = size.x() * size.y(), side = size.y() * size.z();
  const double total = front + top + 2 * side;
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < n; ++i) {
    const double w = uniform(rng) * total, u = uniform(rng), v = uniform(rng);
    if (w < front) Add(&c, min.x() + u * size.x(), min.y(), min.z() + v * size.z());
    else if (w < front + top) Add(&c, min.x() + u * size.x(), min.y() + v * size.y(), min.z() + size.z());
    else if (w < front + top + side) Add(&c, min.x(), min.y() + u * size.y(), min.z() + v * size.z());
    else Add(&c, min.x() + size.x(), min.y() + u * size.y(), min.z() + v * size.z());
  }
  c.width = static_cast<std::uint32_t>(c.size());
  c.height = 1;
  return c;
}

pcl::PointCloud<pcl::PointXYZ> SampleBoxGrid(const Eigen::Vector3d& min, const Eigen::Vector3d& size, int nx, int ny,
                                             int nz) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        Add(&c, min.x() + size.x() * (i + 0.5) / nx, min.y() + size.y() * (j + 0.5) / ny,
            min.z() + size.z() * (k + 0.5) / nz);
  c.width = static_cast<std::uint32_t>(c.size());
  c.height = 1;
  return c;
}

pcl::PointCloud<pcl::PointXYZ> SampleCylinderSide(const Eigen::Vector2d& centre, double radius, double height,
                                                  int n_angle, int n_height, double a0, double a1) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < n_angle; ++i) {
    const double a = a0 + (a1 - a0) * i / (n_angle - 1);
    for (int k = 0; k < n_height; ++k) {
      Add(&c, centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a), height * k / (n_height - 1));
    }
  }
  c.width = static_cast<std::uint32_t>(c.size());
  c.height = 1;
  return c;
}

pcl::PointCloud<pcl::PointXYZ> SampleSphereCap(const Eigen::Vector3d& centre, double radius, int n_sphere,
                                               const Eigen::Vector3d& axis, double max_polar) {
  pcl::PointCloud<pcl::PointXYZ> c;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const double cos_max = std::cos(max_polar);
  for (int i = 0; i < n_sphere; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n_sphere;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    if (d.dot(axis.normalized()) < cos_max) continue;
    const Eigen::Vector3d p = centre + radius * d;
    Add(&c, p.x(), p.y(), p.z());
  }
  c.width = static_cast<std::uint32_t>(c.size());
  c.height = 1;
  return c;
}

pcl::PointCloud<pcl::PointXYZ> SamplePlane(const Eigen::Vector2d& min, double side, int n, double z) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) Add(&c, min.x() + side * i / (n - 1), min.y() + side * j / (n - 1), z);
  c.width = static_cast<std::uint32_t>(c.size());
  c.height = 1;
  return c;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, y, z;
  X.translation() = position;
  return X;
}

features::Trajectory StraightPush(const Eigen::Vector3d& start, const Eigen::Vector3d& direction, double step,
                                  int samples) {
  features::Trajectory t;
  for (int i = 0; i < samples; ++i) t.push_back({i / 60.0, start + direction.normalized() * (step * i)});
  return t;
}

features::ObjectCloud Transform(const features::ObjectCloud& cloud, const Eigen::Isometry3d& X) {
  pcl::PointCloud<pcl::PointXYZ> moved;
  for (const auto& p : *cloud.points) {
    const Eigen::Vector3d q = X * p.getVector3fMap().cast<double>();
    moved.push_back(pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())));
  }
  moved.width = static_cast<std::uint32_t>(moved.size());
  moved.height = 1;
  return features::MakeObjectCloud(moved, X * cloud.X_WC);
}

features::Trajectory Transform(const features::Trajectory& trajectory, const Eigen::Isometry3d& X) {
  features::Trajectory out = trajectory;
  for (auto& s : out) s.p_WF = X * s.p_WF;
  return out;
}

namespace {
double Snap(double v) { return std::round(v * 1048576.0) / 1048576.0; }
}  // namespace

features::ObjectCloud Quantize(const features::ObjectCloud& cloud) {
  pcl::PointCloud<pcl::PointXYZ> q;
  for (const auto& p : *cloud.points) Add(&q, Snap(p.x), Snap(p.y), Snap(p.z));
  q.width = static_cast<std::uint32_t>(q.size());
  q.height = 1;
  return features::MakeObjectCloud(q, cloud.X_WC);
}

features::Trajectory Quantize(const features::Trajectory& trajectory) {
  features::Trajectory out = trajectory;
  for (auto& s : out) s.p_WF = s.p_WF.unaryExpr([](double v) { return Snap(v); });
  return out;
}

MilkScene QuantizedMilk(const Eigen::Isometry3d& X) {
  const auto cloud = Quantize(features::LoadObjectCloud(SharedDataPath("kinect/milk_world.pcd")));
  const auto trajectory = Quantize(features::LoadTrajectoryCsv(SharedDataPath("kinect/milk_push.csv")));
  return {Transform(cloud, X), Transform(trajectory, X)};
}

features::DescriptorInput GridPushInput() {
  const auto cloud = features::MakeObjectCloud(SampleBoxGrid({-0.04, 0.7, 0}, {0.08, 0.08, 0.08}, 4, 4, 4),
                                               LookAt({0, 0, 0.5}, {0, 0.74, 0.04}));
  return features::PrepareDescriptorInput(cloud, StraightPush({0, 0.6, 0.01}, {0, 1, 0}, 0.005, 40),
                                          Eigen::Vector3d(0, 0.71, 0.01), {}, {});
}

Eigen::Isometry3d YawThenTranslate(double yaw, const Eigen::Vector3d& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (std::abs(yaw - M_PI / 2) < 1e-12) X.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // exact
  X.translation() = t;
  return X;
}

}  // namespace agpush::test
