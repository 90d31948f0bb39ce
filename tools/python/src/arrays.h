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

/// A C-contiguous array of T from any real-valued array or sequence. numpy's
/// forced cast would drop a complex array's imaginary parts with only a
/// warning, so complex input is a TypeError (type_caster below).
template <typename T>
struct RealArray {
  using Array = py::array_t<T, py::array::c_style | py::array::forcecast>;
  Array array;
  py::ssize_t ndim() const { return array.ndim(); }
  py::ssize_t shape(py::ssize_t axis) const { return array.shape(axis); }
  template <typename... Index>
  const T& at(Index... index) const { return array.at(index...); }
  template <py::ssize_t Dims>
  auto unchecked() const { return array.template unchecked<Dims>(); }
  operator const py::array&() const { return array; }  // NOLINT: an array where one is expected
};
using FloatArray = RealArray<float>;
using DoubleArray = RealArray<double>;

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

/// A 2-D array as an Eigen matrix (the forest's input); std::invalid_argument
/// "<what> must be 2-D, got 1-D" otherwise.
Eigen::MatrixXf MatrixFrom(const FloatArray& a, const std::string& what);

/// A copy into a new numpy array.
py::array_t<double> ToArray(const Eigen::VectorXd& v);
py::array_t<float> ToArray(const Eigen::VectorXf& v);
py::array_t<double> ToArray(const Eigen::MatrixXd& m);

}  // namespace agpush::python

namespace pybind11::detail {

template <typename T>
struct type_caster<agpush::python::RealArray<T>> {
  using Value = agpush::python::RealArray<T>;
  PYBIND11_TYPE_CASTER(Value, const_name("numpy.ndarray[real]"));

  bool load(handle src, bool convert) {
    if (!convert && !isinstance<typename Value::Array>(src)) return false;
    const array as_is = array::ensure(src);
    if (as_is && as_is.dtype().kind() == 'c') {
      throw type_error("expected real numbers, got a complex array (dtype " +
                       str(as_is.dtype()).template cast<std::string>() + ")");
    }
    value.array = Value::Array::ensure(src);
    return static_cast<bool>(value.array);
  }
};

}  // namespace pybind11::detail
