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

// The model file and what its header says it was trained on.
void BindModelHeader(py::class_<PyModel>& c) {
  c.def("save", [](const PyModel& self, const std::string& path) { pipeline::SaveModel(path, self.model); },
        py::arg("path"),
        "Writes the model file (atomically), as agpush train does.\n\n"
        "Parameters\n"
        "----------\n"
        "path : str\n"
        "    The model file to write (e.g. agosf-3.agmodel); its folder must exist.\n\n"
        "Returns\n"
        "-------\n"
        "None\n\n"
        "Raises\n"
        "------\n"
        "OSError\n"
        "    The file cannot be written.")
      .def_property_readonly("descriptor", [](const PyModel& s) { return s.model.header.descriptor; },
                             "str: the descriptor it was trained on (canonical name).")
      .def_property_readonly("target", [](const PyModel& s) { return s.model.header.target; },
                             "str: \"label\" (classification) or the regression target, e.g. \"forward_m\".")
      .def_property_readonly("classes", [](const PyModel& s) { return s.model.header.classes; },
                             "list of str: the class names, in predict_proba's order; empty for regression.")
      .def_property_readonly("feature_names", [](const PyModel& s) { return s.model.header.features; },
                             "list of str: one name per feature (column), as feature_names(descriptor).")
      .def_property_readonly("samples", [](const PyModel& s) { return s.model.header.samples; },
                             "int: the number of training rows.")
      .def_property_readonly("objects", [](const PyModel& s) { return s.model.header.objects; },
                             "list of str: the catalogue objects trained on, sorted (empty from a version-1 file).");
}

// The forest itself, on feature rows: its importances, and the batch
// predictions of the package's Model.predict (__init__.py).
void BindModelForest(py::class_<PyModel>& c) {
  c.def_property_readonly(
      "feature_importances_",
      [](const PyModel& s) {
        if (!s.model.forest.options().compute_importance) {
          throw py::attribute_error(s.source + " was trained without importances: train(..., compute_importance=True)");
        }
        return ToArray(s.model.forest.VariableImportance(learning::ImportanceKind::kImpurity));
      },
      "(n_features,) float32 array: impurity importance per feature (normalised to sum 1, as\n"
      "scikit-learn's), in feature_names order; AttributeError unless trained with\n"
      "compute_importance=True.")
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
          py::arg("X"));
}

// Applied to one cloud: a push's outcome, or the pushes ranked for a goal.
void BindModelPredict(py::class_<PyModel>& c) {
  const char* push_doc =
      "points (N, 3) and viewpoint (x y z qw qx qy qz) as for describe; push (x, y, z, dx, dy) or\n"
      "trajectory (M, 4) with an optional contact.";
  c.def("predict", &Predict, py::arg("points"), py::arg("viewpoint"), py::arg("push") = py::none(),
        py::arg("trajectory") = py::none(), py::arg("contact") = py::none(),
        (std::string("The predicted class name (regression: the value). ") + push_doc).c_str())
      .def("predict_proba", &PredictProba, py::arg("points"), py::arg("viewpoint"), py::arg("push") = py::none(),
           py::arg("trajectory") = py::none(), py::arg("contact") = py::none(),
           (std::string("Vote fractions per class, in Model.classes order. ") + push_doc).c_str())
      .def("plan", &Plan, py::arg("points"), py::arg("viewpoint"), py::arg("goal"), py::arg("candidates") = py::int_(200),
           "The candidate pushes of a cloud ranked by the goal's probability, as `agpush plan`.\n\n"
           "Candidates: 5 directions within +-45 degrees of +y, offsets across the object's silhouette\n"
           "and 4 contact heights; a line that meets no cloud point is dropped.\n\n"
           "Parameters\n"
           "----------\n"
           "points : (N, 3) array\n"
           "    The object's points in the table frame [m], as for describe.\n"
           "viewpoint : sequence of 7 floats\n"
           "    The PCD VIEWPOINT x y z qw qx qy qz (the camera pose), as for describe.\n"
           "goal : str\n"
           "    The outcome wanted: one of Model.classes.\n"
           "candidates : int, default 200\n"
           "    About how many candidate pushes to generate and score, 1..100000.\n\n"
           "Returns\n"
           "-------\n"
           "numpy.ndarray\n"
           "    A structured array, one row per candidate, best first (ties by index): rank (int64,\n"
           "    from 1), index (int64, generation order), contact (3 float64: the contact point [m]),\n"
           "    direction (2 float64: the unit push direction in x, y), angle_deg (float64, from +y,\n"
           "    counter-clockwise seen from above), height (float64, above the table [m]), lateral\n"
           "    (float64, the line's offset across the push [m]), predicted (str, the predicted class),\n"
           "    p_goal (float64) and probabilities (float64 per class, in Model.classes order).\n\n"
           "Raises\n"
           "------\n"
           "ValueError\n"
           "    A regression model, a goal that is not one of its classes, candidates outside\n"
           "    1..100000, a model whose descriptor fingerprint is not this build's, a bad cloud, or a\n"
           "    cloud no candidate push meets.\n"
           "TypeError\n"
           "    A candidates that is not an integer.");
}

// How a Model is made.
void BindTrainAndLoad(py::module_& m) {
  m.def("train", &Train, py::arg("dataset"), py::arg("descriptor"), py::arg("target") = "label",
        "One descriptor's forest on every valid, describable sample of a dataset, as `agpush train`.\n\n"
        "Parameters\n"
        "----------\n"
        "dataset : str\n"
        "    The dataset folder.\n"
        "descriptor : str\n"
        "    One descriptor name (see descriptor_names).\n"
        "target : str, default \"label\"\n"
        "    \"label\" to classify, or a regression target: forward_m, lateral_m, yaw_change_deg,\n"
        "    tilt_deg or travel_m.\n"
        "**options\n"
        "    trees (int, default 500), max_depth (int, default 0: unlimited), min_samples_per_node\n"
        "    (int, default 1), mtry (int, features per split; default 0: floor(sqrt(dims))),\n"
        "    compute_importance (bool, default False), threads (int, default 0: every core),\n"
        "    backend (str, \"agpush\" or \"opencv-rtrees\"; default \"agpush\"), seed (int, default 1),\n"
        "    exclude_objects (list of str: objects whose samples are left out), cache (str, a\n"
        "    feature cache folder; default None: no cache).\n\n"
        "Returns\n"
        "-------\n"
        "Model\n"
        "    The trained model; Model.save writes the file agpush train would.\n\n"
        "Raises\n"
        "------\n"
        "ValueError\n"
        "    An unknown option, descriptor or target, an option out of range, a dataset with one\n"
        "    class only, or an empty regression target.\n"
        "TypeError\n"
        "    An option of the wrong type.\n"
        "OSError\n"
        "    A missing or unreadable dataset.");
  m.def(
      "load_model", [](const std::string& path) { return PyModel{pipeline::LoadModel(path), path}; }, py::arg("path"),
      "Reads a model file from agpush train or Model.save.\n\n"
      "Parameters\n"
      "----------\n"
      "path : str\n"
      "    The model file.\n\n"
      "Returns\n"
      "-------\n"
      "Model\n\n"
      "Raises\n"
      "------\n"
      "OSError\n"
      "    The file is missing, unreadable, not a model file, or corrupt.");
}

}  // namespace

void BindModel(py::module_& m) {
  py::class_<PyModel> model(m, "Model",
                            "A random forest from agpush train, with what it was trained on (its model file's header).\n\n"
                            "Made by train or load_model; predict, predict_proba and plan apply it.");
  BindModelHeader(model);
  BindModelForest(model);
  BindModelPredict(model);
  BindTrainAndLoad(m);
}

}  // namespace agpush::python
