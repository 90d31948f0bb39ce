// agpush.simulate and agpush.Simulator: one sample of a scenario, in memory,
// through the generator's own SimulateSample.
#include "arguments.h"
#include "arrays.h"
#include "bindings.h"

#include "agpush/pipeline/dataset/samples_csv.h"
#include "agpush/pipeline/generation/sample.h"

#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <optional>
#include <tuple>

namespace agpush::python {
namespace {

// One renderer per thread and camera: an OSMesa context belongs to the thread
// that made it current, and this lets Python threads simulate concurrently.
sim::DepthRenderer* ThreadRenderer(const sim::CameraIntrinsics& k) {
  using Key = std::tuple<int, int, double, double, double, double>;
  thread_local std::map<Key, std::unique_ptr<sim::DepthRenderer>> renderers;
  auto& r = renderers[Key{k.width, k.height, k.fx, k.fy, k.cx, k.cy}];
  if (!r) r = std::make_unique<sim::DepthRenderer>(k);
  return r.get();
}

class Simulator {
 public:
  Simulator(const std::string& scenario_path, std::optional<std::uint64_t> seed)
      : scenario_(pipeline::LoadScenario(scenario_path)) {
    if (seed) scenario_.seed = *seed;
    catalogue_ = std::make_unique<sim::Catalogue>(sim::LoadCatalogue(scenario_.catalogue));
    models_ = std::make_unique<pipeline::ModelCache>(*catalogue_);
    scene_ = pipeline::SceneSettingsFor(scenario_);
  }

  py::dict Simulate(std::int64_t index) const {
    std::optional<pipeline::SimulatedSample> s;
    {
      py::gil_scoped_release release;
      s = pipeline::SimulateSample(scenario_, *catalogue_, scene_, index, models_.get(), ThreadRenderer(scene_.intrinsics));
    }
    const pipeline::SampleRow& row = s->row;
    py::dict out;
    out["id"] = row.index;
    out["status"] = sim::ToString(row.status);
    out["reason"] = row.valid() ? std::string() : sim::ToString(row.reason);
    out["label"] = sim::ToString(row.label);
    out["row"] = pipeline::FormatSampleRow(row, pipeline::UsesProceduralObjects(scenario_, *catalogue_));
    py::dict motion;
    motion["displacement"] = py::make_tuple(row.disp_x, row.disp_y, row.disp_z);
    motion["yaw_change_deg"] = row.yaw_change_deg;
    motion["tilt_deg"] = row.tilt_deg;
    motion["travel_m"] = row.travel_m;
    out["motion"] = motion;
    out["cloud"] = s->cloud ? py::object(py::make_tuple(PointsArray(*s->cloud), ViewpointArray(*s->cloud))) : py::none();
    if (s->depth) {
      const std::vector<std::uint16_t> mm = sim::DepthMillimetres(*s->depth, "sample " + std::to_string(index));
      py::array_t<std::uint16_t> depth({static_cast<py::ssize_t>(s->depth->height), static_cast<py::ssize_t>(s->depth->width)});
      std::copy(mm.begin(), mm.end(), depth.mutable_data());
      out["depth"] = depth;
    } else {
      out["depth"] = py::none();
    }
    out["trajectory"] = TrajectoryArray(s->fingertip);
    out["poses"] = PosesArray(s->object_poses);
    return out;
  }

  std::int64_t count() const { return scenario_.mixture ? -1 : scenario_.count(); }
  std::uint64_t seed() const { return scenario_.seed; }

 private:
  pipeline::Scenario scenario_;
  std::unique_ptr<sim::Catalogue> catalogue_;
  std::unique_ptr<pipeline::ModelCache> models_;  // thread-safe; refers to *catalogue_
  pipeline::SceneSettings scene_;
};

// The docstrings' shared parts: what a sample is, its index, and the errors
// of loading a scenario with a seed.
constexpr const char* kSampleReturnsDoc =
    "Returns\n"
    "-------\n"
    "dict\n"
    "    id (int); status, reason (\"\" when valid) and label (str); row (str, its samples.csv line);\n"
    "    motion (dict: displacement (dx, dy, dz) [m], yaw_change_deg, tilt_deg, travel_m);\n"
    "    cloud ((points (N, 3) float32, viewpoint (7,) float64), or None when nothing was\n"
    "    segmented); depth ((H, W) uint16 millimetres, 0 = no measurement, or None);\n"
    "    trajectory ((M, 4) float64 fingertip t [s], x, y, z [m] at 60 Hz) and poses ((M, 8)\n"
    "    float64 object poses t, x, y, z, qw, qx, qy, qz). Written with write_cloud,\n"
    "    write_depth_png, write_trajectory and write_poses they are the bytes agpush generate\n"
    "    writes for the sample.\n\n";
constexpr const char* kIndexParameterDoc =
    "index : int\n"
    "    The sample's id: 0 <= index < the scenario's count (any index >= 0 for a mixture).\n";
constexpr const char* kSeedErrorsDoc =
    "Raises\n"
    "------\n"
    "ValueError\n"
    "    A malformed scenario (naming file, line and key), an index outside the scenario, or a\n"
    "    seed outside 0..2**64-1.\n"
    "TypeError\n"
    "    A seed that is not an integer.\n"
    "OSError\n"
    "    The scenario or its catalogue cannot be read.";

// A scenario loaded once, to simulate many samples.
void BindSimulator(py::module_& m) {
  const std::string simulate_doc =
      "Simulates, renders and segments one sample of the scenario, in memory.\n\n"
      "Parameters\n"
      "----------\n" +
      std::string(kIndexParameterDoc) + "\n" + kSampleReturnsDoc +
      "Raises\n"
      "------\n"
      "ValueError\n"
      "    An index outside the scenario.";
  py::class_<Simulator>(m, "Simulator",
                        "A scenario loaded once (meshes, catalogue) to simulate many samples; threads may\n"
                        "simulate concurrently.")
      .def(py::init([](const std::string& scenario, const py::object& seed) {
             return Simulator(scenario, OptionalSeed(seed, "seed"));
           }),
           py::arg("scenario"), py::arg("seed") = py::none(),
           "Loads a scenario file and its catalogue.\n\n"
           "Parameters\n"
           "----------\n"
           "scenario : str\n"
           "    The scenario YAML file.\n"
           "seed : int, optional\n"
           "    Replaces the scenario's seed.\n\n"
           "Raises\n"
           "------\n"
           "ValueError\n"
           "    A malformed scenario (naming file, line and key), or a seed outside 0..2**64-1.\n"
           "TypeError\n"
           "    A seed that is not an integer.\n"
           "OSError\n"
           "    The scenario or its catalogue cannot be read.")
      .def("simulate", &Simulator::Simulate, py::arg("index"), simulate_doc.c_str())
      .def_property_readonly("count", &Simulator::count,
                             "int: the samples the scenario arranges (-1: a mixture, unbounded).")
      .def_property_readonly("seed", &Simulator::seed, "int: the seed it simulates with (the scenario's, or seed=).");
}

// One sample, loading the scenario for it.
void BindSimulateFunction(py::module_& m) {
  const std::string function_doc =
      std::string("Sample `index` of a scenario file, as agpush generate makes it (a sample depends only on\n"
                  "the scenario, its seed and the index).\n\n"
                  "Parameters\n"
                  "----------\n"
                  "scenario : str\n"
                  "    The scenario YAML file.\n") +
      kIndexParameterDoc +
      "seed : int, optional\n"
      "    Replaces the scenario's seed.\n\n" +
      kSampleReturnsDoc + kSeedErrorsDoc;
  m.def(
      "simulate",
      [](const std::string& scenario, std::int64_t index, const py::object& seed) {
        return Simulator(scenario, OptionalSeed(seed, "seed")).Simulate(index);
      },
      py::arg("scenario"), py::arg("index"), py::arg("seed") = py::none(), function_doc.c_str());
}

}  // namespace

void BindSimulate(py::module_& m) {
  // Before any OSMesa context exists, once per process (Mesa reads it once).
  pipeline::ConfigureRasterizerOnce();
  BindSimulator(m);
  BindSimulateFunction(m);
}

}  // namespace agpush::python
