// agpush.train, load_model and Model: predict, predict_proba, plan.
#include "arguments.h"
#include "arrays.h"
#include "bindings.h"
#include "push_input.h"

#include "agpush/learning/forest.h"
#include "agpush/pipeline/model/model_file.h"
#include "agpush/pipeline/model/planning.h"
#include "agpush/pipeline/model/training.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <stdexcept>

namespace agpush::python {
namespace {

using namespace pybind11::literals;

struct PyModel {
  pipeline::Model model;
  std::string source;  ///< the file it came from, or what it was trained on: names it in errors
};

pipeline::TrainOptions TrainOptionsFrom(const std::string& descriptor, const std::string& target, const py::kwargs& kw) {
  pipeline::TrainOptions o;
  o.descriptor = descriptor;
  o.target = target;
  o.features.jobs = 0;
  for (const auto& [key_object, value] : kw) {
    const std::string key = key_object.cast<std::string>();
    if (key == "trees") o.forest.trees = IntegerArgument<int>(value, key);
    else if (key == "max_depth") o.forest.max_depth = IntegerArgument<int>(value, key);
    else if (key == "min_samples_per_node") o.forest.min_samples_per_node = IntegerArgument<int>(value, key);
    else if (key == "mtry") o.forest.mtry = IntegerArgument<int>(value, key);
    else if (key == "compute_importance") o.forest.compute_importance = BoolArgument(value, key);
    else if (key == "threads") o.forest.threads = o.features.jobs = IntegerArgument<int>(value, key);
    else if (key == "backend") o.forest.backend = learning::ForestBackendFromString(StringArgument(value, key));
    else if (key == "seed") o.seed = IntegerArgument<std::uint64_t>(value, key);
    else if (key == "exclude_objects") o.exclude_objects = StringListArgument(value, key);
    else if (key == "cache") o.features.cache_dir = value.is_none() ? "" : StringArgument(value, key);
    else {
      throw std::invalid_argument("train: unknown option '" + key +
                                  "' (trees, max_depth, min_samples_per_node, mtry, compute_importance, threads, "
                                  "backend, seed, exclude_objects, cache)");
    }
  }
  return o;
}

PyModel Train(const std::string& dataset, const std::string& descriptor, const std::string& target,
              const py::kwargs& kw) {
  const pipeline::TrainOptions options = TrainOptionsFrom(descriptor, target, kw);
  py::gil_scoped_release release;
  return PyModel{pipeline::TrainModel(dataset, options), "the model trained on " + dataset};
}

pipeline::Predictions PredictOne(const PyModel& m, const FloatArray& points, const DoubleArray& viewpoint,
                                 const py::object& push, const py::object& trajectory, const py::object& contact) {
  const features::ObjectCloud cloud = CloudFromArrays(points, viewpoint);
  const PushArguments arguments = ReadPushArguments(contact, trajectory, push);
  py::gil_scoped_release release;
  const features::DescriptorOptions options;
  const features::DescriptorInput input = PrepareInput(cloud, arguments, options);
  return pipeline::PredictInput(m.model, m.source, input, "cloud", options);
}

py::object Predict(const PyModel& m, const FloatArray& points, const DoubleArray& viewpoint, const py::object& push,
                   const py::object& trajectory, const py::object& contact) {
  const pipeline::Predictions p = PredictOne(m, points, viewpoint, push, trajectory, contact);
  if (!m.model.header.classification()) return py::float_(p.values[0]);
  return py::str(m.model.header.classes[static_cast<std::size_t>(p.predicted[0])]);
}

py::array_t<double> PredictProba(const PyModel& m, const FloatArray& points, const DoubleArray& viewpoint,
                                 const py::object& push, const py::object& trajectory, const py::object& contact) {
  pipeline::CheckClassificationModel(m.model, m.source);
  const pipeline::Predictions p = PredictOne(m, points, viewpoint, push, trajectory, contact);
  return ToArray(Eigen::VectorXd(p.probabilities.row(0).transpose()));
}

// The ranked candidates as one structured array, a row per candidate.
py::object Plan(const PyModel& m, const FloatArray& points, const DoubleArray& viewpoint, const std::string& goal,
                const py::object& candidates_object) {
  const int candidates = IntegerArgument<int>(candidates_object, "candidates");
  const features::ObjectCloud cloud = CloudFromArrays(points, viewpoint);
  pipeline::Plan plan;
  {
    py::gil_scoped_release release;
    plan = pipeline::PlanPush(m.model, m.source, cloud, goal, pipeline::PlanOptions::ForCandidates(candidates));
  }
  const auto& classes = m.model.header.classes;
  const auto k = static_cast<py::ssize_t>(classes.size());
  py::list fields;
  fields.append(py::make_tuple("rank", "i8"));
  fields.append(py::make_tuple("index", "i8"));
  fields.append(py::make_tuple("contact", "f8", py::make_tuple(3)));
  fields.append(py::make_tuple("direction", "f8", py::make_tuple(2)));
  fields.append(py::make_tuple("angle_deg", "f8"));
  fields.append(py::make_tuple("height", "f8"));
  fields.append(py::make_tuple("lateral", "f8"));
  fields.append(py::make_tuple("predicted", "U32"));
  fields.append(py::make_tuple("p_goal", "f8"));
  fields.append(py::make_tuple("probabilities", "f8", py::make_tuple(k)));
  const py::module_ np = py::module_::import("numpy");
  py::object out = np.attr("zeros")(plan.ranked.size(), "dtype"_a = fields);
  for (std::size_t r = 0; r < plan.ranked.size(); ++r) {
    const pipeline::PushCandidate& c = plan.ranked[r];
    py::object row = out[py::int_(r)];
    row[py::str("rank")] = r + 1;
    row[py::str("index")] = c.index;
    row[py::str("contact")] = py::make_tuple(c.contact_W.x(), c.contact_W.y(), c.contact_W.z());
    row[py::str("direction")] = py::make_tuple(c.direction_xy.x(), c.direction_xy.y());
    row[py::str("angle_deg")] = c.angle_deg;
    row[py::str("height")] = c.height;
    row[py::str("lateral")] = c.lateral;
    row[py::str("predicted")] = classes[static_cast<std::size_t>(c.predicted)];
    row[py::str("p_goal")] = c.probabilities[plan.goal];
    row[py::str("probabilities")] = ToArray(c.probabilities);
  }
  return out;
}

}  // namespace

void BindModel(py::module_& m) {
  const char* push_doc =
      "points (N, 3) and viewpoint (x y z qw qx qy qz) as for describe; push (x, y, z, dx, dy) or\n"
      "trajectory (M, 4) with an optional contact.";
  py::class_<PyModel>(m, "Model", "A random forest from agpush train, with what it was trained on.")
      .def("save", [](const PyModel& self, const std::string& path) { pipeline::SaveModel(path, self.model); },
           py::arg("path"), "Writes the model file (atomically), as agpush train does.")
      .def_property_readonly("descriptor", [](const PyModel& s) { return s.model.header.descriptor; })
      .def_property_readonly("target", [](const PyModel& s) { return s.model.header.target; })
      .def_property_readonly("classes", [](const PyModel& s) { return s.model.header.classes; })
      .def_property_readonly("feature_names", [](const PyModel& s) { return s.model.header.features; })
      .def_property_readonly("samples", [](const PyModel& s) { return s.model.header.samples; })
      .def_property_readonly("objects", [](const PyModel& s) { return s.model.header.objects; })
      .def_property_readonly(
          "feature_importances_",
          [](const PyModel& s) {
            if (!s.model.forest.options().compute_importance) {
              throw py::attribute_error(s.source + " was trained without importances: train(..., compute_importance=True)");
            }
            return ToArray(s.model.forest.VariableImportance(learning::ImportanceKind::kImpurity));
          },
          "Impurity importance per feature (normalised to sum 1, as scikit-learn's), in feature_names order.")
      .def(
          "_rows_proba",
          [](const PyModel& s, const FloatArray& X) {
            pipeline::CheckClassificationModel(s.model, s.source);
            const Eigen::MatrixXf M = MatrixFrom(X, "X");
            py::gil_scoped_release release;
            return Eigen::MatrixXd(s.model.forest.PredictProba(M));
          },
          py::arg("X"))
      .def(
          "_rows_value",
          [](const PyModel& s, const FloatArray& X) {
            const Eigen::MatrixXf M = MatrixFrom(X, "X");
            py::gil_scoped_release release;
            return Eigen::VectorXd(s.model.forest.PredictValue(M));
          },
          py::arg("X"))
      .def("predict", &Predict, py::arg("points"), py::arg("viewpoint"), py::arg("push") = py::none(),
           py::arg("trajectory") = py::none(), py::arg("contact") = py::none(),
           (std::string("The predicted class name (regression: the value). ") + push_doc).c_str())
      .def("predict_proba", &PredictProba, py::arg("points"), py::arg("viewpoint"), py::arg("push") = py::none(),
           py::arg("trajectory") = py::none(), py::arg("contact") = py::none(),
           (std::string("Vote fractions per class, in Model.classes order. ") + push_doc).c_str())
      .def("plan", &Plan, py::arg("points"), py::arg("viewpoint"), py::arg("goal"), py::arg("candidates") = py::int_(200),
           "The candidate pushes ranked by the goal's probability, as agpush plan: a structured array\n"
           "(rank, index, contact, direction, angle_deg, height, lateral, predicted, p_goal, probabilities).");
  m.def("train", &Train, py::arg("dataset"), py::arg("descriptor"), py::arg("target") = "label",
        "One descriptor's forest on every valid sample of a dataset, as agpush train. Options: trees,\n"
        "max_depth, min_samples_per_node, mtry, compute_importance, threads, backend, seed,\n"
        "exclude_objects, cache (a feature cache folder; default none).");
  m.def(
      "load_model", [](const std::string& path) { return PyModel{pipeline::LoadModel(path), path}; }, py::arg("path"),
      "A model file from agpush train or Model.save.");
}

}  // namespace agpush::python
