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

}  // namespace

void BindSimulate(py::module_& m) {
  // Before any OSMesa context exists, once per process (Mesa reads it once).
  pipeline::ConfigureRasterizerOnce();
  const char* sample_doc =
      "A dict: id, status, reason, label, row (its samples.csv line), motion, cloud ((points, viewpoint)\n"
      "or None), depth ((H, W) uint16 millimetres or None), trajectory (M, 4) and poses (M, 8).\n"
      "Written with write_cloud, write_depth_png, write_trajectory and write_poses they are the\n"
      "bytes agpush generate writes for the sample.";
  py::class_<Simulator>(m, "Simulator", "A scenario loaded once (meshes, catalogue) to simulate many samples.")
      .def(py::init([](const std::string& scenario, const py::object& seed) {
             return Simulator(scenario, OptionalSeed(seed, "seed"));
           }),
           py::arg("scenario"), py::arg("seed") = py::none())
      .def("simulate", &Simulator::Simulate, py::arg("index"), sample_doc)
      .def_property_readonly("count", &Simulator::count, "samples the scenario arranges (-1: a mixture, unbounded)")
      .def_property_readonly("seed", &Simulator::seed);
  m.def(
      "simulate",
      [](const std::string& scenario, std::int64_t index, const py::object& seed) {
        return Simulator(scenario, OptionalSeed(seed, "seed")).Simulate(index);
      },
      py::arg("scenario"), py::arg("index"), py::arg("seed") = py::none(),
      (std::string("Sample `index` of a scenario file, as agpush generate makes it. ") + sample_doc).c_str());
}

}  // namespace agpush::python
