#pragma once
// numpy arrays to and from agpush's C++ types. Every converter checks the
// shape and names the argument in its std::invalid_argument (ValueError).

#include "agpush/features/object_cloud.h"
#include "agpush/features/trajectory.h"
#include "agpush/sim/push_simulation.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace agpush::python {

namespace py = pybind11;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// An (N, 3) array and a PCD VIEWPOINT `x y z qw qx qy qz` as the cloud a PCD
/// file with them would load to (features::LoadObjectCloud): the viewpoint
/// goes through float, as in the file, and becomes the cloud's sensor pose.
features::ObjectCloud CloudFromArrays(const FloatArray& points, const DoubleArray& viewpoint);

/// The cloud's points as an (N, 3) float32 array, and its sensor pose as the
/// 7-vector viewpoint (float values, as the PCD file holds them).
py::array_t<float> PointsArray(const pcl::PointCloud<pcl::PointXYZ>& cloud);
py::array_t<double> ViewpointArray(const pcl::PointCloud<pcl::PointXYZ>& cloud);

/// (M, 4) `t, x, y, z` to and from a fingertip trajectory.
features::Trajectory TrajectoryFromArray(const DoubleArray& a, const std::string& what);
py::array_t<double> TrajectoryArray(const features::Trajectory& trajectory);

/// (M, 8) `t, x, y, z, qw, qx, qy, qz` to and from object poses.
std::vector<sim::PoseSample> PosesFromArray(const DoubleArray& a, const std::string& what);
py::array_t<double> PosesArray(const std::vector<sim::PoseSample>& poses);

/// A length-n vector of doubles from any sequence or array.
Eigen::VectorXd VectorFrom(const DoubleArray& a, int n, const std::string& what);

/// A copy into a new numpy array.
py::array_t<double> ToArray(const Eigen::VectorXd& v);
py::array_t<float> ToArray(const Eigen::VectorXf& v);
py::array_t<double> ToArray(const Eigen::MatrixXd& m);

}  // namespace agpush::python
