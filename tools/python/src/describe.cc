// agpush.describe, descriptor_names, feature_names, read_cloud.
#include "arrays.h"
#include "bindings.h"
#include "push_input.h"

#include "agpush/features/registry.h"

#include <pybind11/stl.h>

#include <chrono>

namespace agpush::python {
namespace {

std::vector<features::DescriptorSpec> Specs(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ",") + n;
  if (list.empty()) throw std::invalid_argument("descriptors: the list is empty");
  return features::ParseDescriptorList(list);
}

// Every concrete name the registry takes, its octree families at levels 1..8
// ("+action" variants aside).
std::vector<std::string> DescriptorNames() {
  std::vector<std::string> names;
  for (const auto& line : features::DescriptorCatalogue()) {
    const std::string name = line.substr(0, line.find('\t'));
    if (name == "paper" || name.find('+') != std::string::npos) continue;
    if (name.size() > 2 && name.compare(name.size() - 2, 2, "-D") == 0) {
      for (int d = 1; d <= 8; ++d) names.push_back(name.substr(0, name.size() - 1) + std::to_string(d));
    } else {
      names.push_back(name);
    }
  }
  return names;
}

py::dict Describe(const FloatArray& points, const DoubleArray& viewpoint, const py::object& contact,
                  const py::object& trajectory, const py::object& push, const std::vector<std::string>& names) {
  const auto specs = Specs(names);
  const features::ObjectCloud cloud = CloudFromArrays(points, viewpoint);
  const PushArguments arguments = ReadPushArguments(contact, trajectory, push);
  std::vector<Eigen::VectorXf> values;
  {
    py::gil_scoped_release release;
    const features::DescriptorOptions options;
    const features::DescriptorInput input = PrepareInput(cloud, arguments, options);
    values = features::ComputeDescriptorsOrThrow(input, specs, options);
  }
  py::dict out;
  for (std::size_t i = 0; i < specs.size(); ++i) out[py::str(specs[i].name)] = ToArray(values[i]);
  return out;
}

// The seconds per call of Describe's C++ part, run `repeats` times in this
// process: the baseline of tools/python/bench_describe.py.
double DescribeSecondsInCpp(const FloatArray& points, const DoubleArray& viewpoint, const DoubleArray& trajectory,
                            const std::string& name, int repeats) {
  if (repeats < 1) throw std::invalid_argument("repeats must be >= 1, got " + std::to_string(repeats));
  const auto specs = Specs({name});
  const features::ObjectCloud cloud = CloudFromArrays(points, viewpoint);
  PushArguments arguments;
  arguments.trajectory = TrajectoryFromArray(trajectory, "trajectory");
  py::gil_scoped_release release;
  const features::DescriptorOptions options;
  const auto start = std::chrono::steady_clock::now();
  volatile float sink = 0;  // keeps every repeat's work observable
  for (int r = 0; r < repeats; ++r) {
    const features::DescriptorInput input = PrepareInput(cloud, arguments, options);
    sink = sink + features::ComputeDescriptor(input, specs.front(), options)[0];
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
}

void BindDescribeFunction(py::module_& m) {
  m.def("describe", &Describe, py::arg("points"), py::arg("viewpoint"), py::arg("contact") = py::none(),
        py::arg("trajectory") = py::none(), py::arg("push") = py::none(),
        py::arg("descriptors") = std::vector<std::string>{"agosf-3"},
        "The descriptors of one segmented object cloud and push, as `agpush describe`.\n\n"
        "Give exactly one of `trajectory` (a recorded push) and `push` (a planned one).\n\n"
        "Parameters\n"
        "----------\n"
        "points : (N, 3) array\n"
        "    The object's points in the table frame [m] (float64 goes through float32, as in a PCD file).\n"
        "viewpoint : sequence of 7 floats\n"
        "    The PCD VIEWPOINT x y z qw qx qy qz: the camera pose in the table frame (unit quaternion).\n"
        "contact : sequence of 3 floats, optional\n"
        "    An explicit contact point (x, y, z) [m] within 2 cm of the cloud; only with `trajectory`.\n"
        "    By default the cloud point nearest the first trajectory sample within 1.5 cm of the cloud.\n"
        "trajectory : (M, 4) array, optional\n"
        "    The fingertip's t [s], x, y, z [m] in the table frame; M >= 2, times never going back.\n"
        "push : sequence of 5 floats, optional\n"
        "    A planned push (x, y, z, dx, dy), as `agpush predict --push`: the contact [m], snapped to\n"
        "    the nearest cloud point (at most 2 cm away), and the horizontal push direction.\n"
        "descriptors : list of str, default [\"agosf-3\"]\n"
        "    Descriptor names (see descriptor_names; \"paper\" expands to Table II's rows).\n\n"
        "Returns\n"
        "-------\n"
        "dict of str to numpy.ndarray\n"
        "    One 1-D float32 array per descriptor, keyed by its canonical name, its values in\n"
        "    feature_names order.\n\n"
        "Raises\n"
        "------\n"
        "ValueError\n"
        "    Not exactly one of trajectory and push, contact without a trajectory, a wrong shape, a\n"
        "    non-finite value, an empty or unknown descriptor list, or a push that cannot be described\n"
        "    (the trajectory never reaches the cloud, the contact is too far from it, ...).\n"
        "TypeError\n"
        "    A complex array.");
}

// What describe takes and gives: the descriptor names and their values' names.
void BindDescriptorNames(py::module_& m) {
  m.def("descriptor_names", &DescriptorNames,
        "Every descriptor name describe takes.\n\n"
        "The octree families are listed at 1..8 levels; any name but 'action' also takes a\n"
        "'+action' suffix.\n\n"
        "Returns\n"
        "-------\n"
        "list of str\n"
        "    The names, in the registry's order.");
  m.def(
      "feature_names", [](const std::string& name) { return features::FeatureNames(features::ParseDescriptorName(name)); },
      py::arg("name"),
      "One name per value of a descriptor.\n\n"
      "Parameters\n"
      "----------\n"
      "name : str\n"
      "    One descriptor name (see descriptor_names).\n\n"
      "Returns\n"
      "-------\n"
      "list of str\n"
      "    A name per value, in the order describe returns the values.\n\n"
      "Raises\n"
      "------\n"
      "ValueError\n"
      "    An unknown descriptor name.");
}

void BindReadCloud(py::module_& m) {
  m.def(
      "read_cloud",
      [](const std::string& path) {
        const features::ObjectCloud cloud = features::LoadObjectCloud(path);
        return py::make_tuple(PointsArray(*cloud.points), ViewpointArray(*cloud.points));
      },
      py::arg("path"),
      "A PCD file's points and viewpoint, as describe takes them.\n\n"
      "Parameters\n"
      "----------\n"
      "path : str\n"
      "    A PCD file (any point type with x, y, z fields).\n\n"
      "Returns\n"
      "-------\n"
      "points : (N, 3) numpy.ndarray of float32\n"
      "    The points [m].\n"
      "viewpoint : (7,) numpy.ndarray of float64\n"
      "    Its VIEWPOINT x y z qw qx qy qz (the camera pose), float values as the file holds them.\n\n"
      "Raises\n"
      "------\n"
      "OSError\n"
      "    The file is missing or unreadable.\n"
      "ValueError\n"
      "    The cloud is not a valid object cloud (non-finite points, a bad viewpoint, ...).");
}

}  // namespace

void BindDescribe(py::module_& m) {
  BindDescribeFunction(m);
  BindDescriptorNames(m);
  BindReadCloud(m);
  m.def("_describe_seconds_in_cpp", &DescribeSecondsInCpp, py::arg("points"), py::arg("viewpoint"),
        py::arg("trajectory"), py::arg("name"), py::arg("repeats"));
}

}  // namespace agpush::python
