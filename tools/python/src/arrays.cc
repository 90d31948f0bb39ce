#include "arrays.h"

#include <stdexcept>

namespace agpush::python {
namespace {

std::string ShapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

void RequireColumns(const py::array& a, py::ssize_t columns, const std::string& what, const char* layout) {
  if (a.ndim() != 2 || a.shape(1) != columns) {
    throw std::invalid_argument(what + ": expected an (N, " + std::to_string(columns) + ") array of " + layout +
                                ", got shape " + ShapeOf(a));
  }
}

}  // namespace

Eigen::VectorXd VectorFrom(const DoubleArray& a, int n, const std::string& what) {
  if (a.ndim() != 1 || a.shape(0) != n) {
    throw std::invalid_argument(what + ": expected " + std::to_string(n) + " numbers, got shape " + ShapeOf(a));
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = a.at(i);
  return v;
}

features::ObjectCloud CloudFromArrays(const FloatArray& points, const DoubleArray& viewpoint) {
  RequireColumns(points, 3, "points", "x, y, z");
  const Eigen::VectorXd vp = VectorFrom(viewpoint, 7, "viewpoint (x y z qw qx qy qz)");
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const auto p = points.unchecked<2>();
  cloud->resize(static_cast<std::size_t>(p.shape(0)));
  for (py::ssize_t i = 0; i < p.shape(0); ++i) (*cloud)[static_cast<std::size_t>(i)] = {p(i, 0), p(i, 1), p(i, 2)};
  cloud->width = static_cast<std::uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = true;
  cloud->sensor_origin_ = Eigen::Vector4f(static_cast<float>(vp[0]), static_cast<float>(vp[1]), static_cast<float>(vp[2]), 0.f);
  cloud->sensor_orientation_ = Eigen::Quaternionf(static_cast<float>(vp[3]), static_cast<float>(vp[4]),
                                                  static_cast<float>(vp[5]), static_cast<float>(vp[6]));
  features::ValidateViewpoint(cloud->sensor_origin_, cloud->sensor_orientation_, "viewpoint");
  features::ObjectCloud object;
  object.X_WC = features::ViewpointToPose(cloud->sensor_origin_, cloud->sensor_orientation_);
  object.points = cloud;
  features::ValidateObjectCloud(object, "points");
  return object;
}

py::array_t<float> PointsArray(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  py::array_t<float> a({static_cast<py::ssize_t>(cloud.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    m(k, 0) = cloud[i].x;
    m(k, 1) = cloud[i].y;
    m(k, 2) = cloud[i].z;
  }
  return a;
}

py::array_t<double> ViewpointArray(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  const Eigen::Vector4f& o = cloud.sensor_origin_;
  const Eigen::Quaternionf& q = cloud.sensor_orientation_;
  py::array_t<double> a(7);
  auto m = a.mutable_unchecked<1>();
  const float v[7] = {o.x(), o.y(), o.z(), q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 7; ++i) m(i) = v[i];
  return a;
}

features::Trajectory TrajectoryFromArray(const DoubleArray& a, const std::string& what) {
  RequireColumns(a, 4, what, "t, x, y, z");
  const auto m = a.unchecked<2>();
  features::Trajectory t(static_cast<std::size_t>(m.shape(0)));
  for (py::ssize_t i = 0; i < m.shape(0); ++i) {
    auto& s = t[static_cast<std::size_t>(i)];
    s.t = m(i, 0);
    s.p_WF = {m(i, 1), m(i, 2), m(i, 3)};
  }
  features::ValidateTrajectory(t, what);
  return t;
}

py::array_t<double> TrajectoryArray(const features::Trajectory& trajectory) {
  py::array_t<double> a({static_cast<py::ssize_t>(trajectory.size()), py::ssize_t{4}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    m(k, 0) = trajectory[i].t;
    for (int j = 0; j < 3; ++j) m(k, j + 1) = trajectory[i].p_WF[j];
  }
  return a;
}

std::vector<sim::PoseSample> PosesFromArray(const DoubleArray& a, const std::string& what) {
  RequireColumns(a, 8, what, "t, x, y, z, qw, qx, qy, qz");
  const auto m = a.unchecked<2>();
  std::vector<sim::PoseSample> poses(static_cast<std::size_t>(m.shape(0)));
  for (py::ssize_t i = 0; i < m.shape(0); ++i) {
    auto& p = poses[static_cast<std::size_t>(i)];
    p.t = m(i, 0);
    p.p_WO = {m(i, 1), m(i, 2), m(i, 3)};
    p.q_WO = Eigen::Quaterniond(m(i, 4), m(i, 5), m(i, 6), m(i, 7));
  }
  return poses;
}

py::array_t<double> PosesArray(const std::vector<sim::PoseSample>& poses) {
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), py::ssize_t{8}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    const auto& p = poses[i];
    const double v[8] = {p.t, p.p_WO.x(), p.p_WO.y(), p.p_WO.z(), p.q_WO.w(), p.q_WO.x(), p.q_WO.y(), p.q_WO.z()};
    for (int j = 0; j < 8; ++j) m(k, j) = v[j];
  }
  return a;
}

py::array_t<double> ToArray(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<float> ToArray(const Eigen::VectorXf& v) {
  py::array_t<float> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> ToArray(const Eigen::MatrixXd& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto out = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out(r, c) = m(r, c);
  return a;
}

Eigen::MatrixXf MatrixFrom(const FloatArray& a, const std::string& what) {
  if (a.ndim() != 2) throw std::invalid_argument(what + " must be 2-D, got " + std::to_string(a.ndim()) + "-D");
  const auto v = a.unchecked<2>();
  Eigen::MatrixXf M(v.shape(0), v.shape(1));
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    for (py::ssize_t j = 0; j < v.shape(1); ++j) M(i, j) = v(i, j);
  return M;
}

}  // namespace agpush::python
