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

}  // namespace

void BindDescribe(py::module_& m) {
  m.def("describe", &Describe, py::arg("points"), py::arg("viewpoint"), py::arg("contact") = py::none(),
        py::arg("trajectory") = py::none(), py::arg("push") = py::none(),
        py::arg("descriptors") = std::vector<std::string>{"agosf-3"},
        "The descriptors of one segmented object cloud (table frame) and push, as `agpush describe`.\n\n"
        "points: (N, 3) array; viewpoint: the PCD VIEWPOINT x y z qw qx qy qz (camera pose in the\n"
        "table frame); trajectory: (M, 4) t, x, y, z with an optional contact (x, y, z), or push:\n"
        "(x, y, z, dx, dy). Returns {name: float32 array}.");
  m.def("descriptor_names", &DescriptorNames,
        "Every descriptor name describe takes (octree families at 1..8 levels); any but 'action'\n"
        "also takes a '+action' suffix.");
  m.def(
      "feature_names", [](const std::string& name) { return features::FeatureNames(features::ParseDescriptorName(name)); },
      py::arg("name"), "One name per value of the descriptor.");
  m.def(
      "read_cloud",
      [](const std::string& path) {
        const features::ObjectCloud cloud = features::LoadObjectCloud(path);
        return py::make_tuple(PointsArray(*cloud.points), ViewpointArray(*cloud.points));
      },
      py::arg("path"), "A PCD file as (points (N, 3) float32, viewpoint 7-vector).");
  m.def("_describe_seconds_in_cpp", &DescribeSecondsInCpp, py::arg("points"), py::arg("viewpoint"),
        py::arg("trajectory"), py::arg("name"), py::arg("repeats"));
}

}  // namespace agpush::python
