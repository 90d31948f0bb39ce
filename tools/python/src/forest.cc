// agpush._core.Forest: agpush's forest on plain matrices, the engine under
// agpush.RandomForestClassifier / RandomForestRegressor (agpush/forest.py),
// which do the scikit-learn-style checking of arguments before calling here.
#include "arrays.h"
#include "bindings.h"

#include "agpush/learning/forest.h"

#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>

namespace agpush::python {
namespace {

using Forest = std::shared_ptr<learning::TrainedForest>;

learning::ForestOptions OptionsFrom(int trees, int max_depth, int min_samples_per_node, int mtry, int threads,
                                    bool importance) {
  learning::ForestOptions o;
  o.trees = trees;
  o.max_depth = max_depth;
  o.min_samples_per_node = min_samples_per_node;
  o.mtry = mtry;
  o.threads = threads;
  o.compute_importance = importance;
  return o;
}

Forest TrainClassifier(const FloatArray& X, const std::vector<int>& y, int n_classes, int trees, int max_depth,
                       int min_samples_per_node, int mtry, int threads, std::uint64_t seed, bool importance) {
  const Eigen::MatrixXf M = MatrixFrom(X, "X");
  const auto options = OptionsFrom(trees, max_depth, min_samples_per_node, mtry, threads, importance);
  py::gil_scoped_release release;
  return std::make_shared<learning::TrainedForest>(learning::TrainForest(M, y, n_classes, options, seed));
}

Forest TrainRegressor(const FloatArray& X, const DoubleArray& y, int trees, int max_depth, int min_samples_per_node,
                      int mtry, int threads, std::uint64_t seed, bool importance) {
  const Eigen::MatrixXf M = MatrixFrom(X, "X");
  const Eigen::VectorXd v = VectorFrom(y, static_cast<int>(M.rows()), "y");
  const auto options = OptionsFrom(trees, max_depth, min_samples_per_node, mtry, threads, importance);
  py::gil_scoped_release release;
  return std::make_shared<learning::TrainedForest>(learning::TrainRegressionForest(M, v, options, seed));
}

}  // namespace

void BindForest(py::module_& m) {
  py::class_<learning::TrainedForest, Forest>(m, "Forest",
      "A trained agpush forest on plain matrices: the engine under agpush.RandomForestClassifier and\n"
      "RandomForestRegressor, which check the arguments scikit-learn's way; use those instead.")
      .def_property_readonly("n_features", &learning::TrainedForest::n_features)
      .def_property_readonly("n_classes", &learning::TrainedForest::n_classes)
      .def(
          "predict_proba",
          [](const learning::TrainedForest& f, const FloatArray& X) {
            const Eigen::MatrixXf M = MatrixFrom(X, "X");
            Eigen::MatrixXd P;
            {
              py::gil_scoped_release release;
              P = f.PredictProba(M);
            }
            return ToArray(P);
          },
          py::arg("X"))
      .def(
          "predict_value",
          [](const learning::TrainedForest& f, const FloatArray& X) {
            const Eigen::MatrixXf M = MatrixFrom(X, "X");
            Eigen::VectorXd v;
            {
              py::gil_scoped_release release;
              v = f.PredictValue(M);
            }
            return ToArray(v);
          },
          py::arg("X"))
      .def(
          "importance",
          [](const learning::TrainedForest& f, const std::string& kind) {
            return ToArray(f.VariableImportance(learning::ImportanceKindFromString(kind)));
          },
          py::arg("kind"))
      .def("to_bytes", [](const learning::TrainedForest& f) { return py::bytes(f.ToBytes()); });
  m.def("_train_classifier", &TrainClassifier, py::arg("X"), py::arg("y"), py::arg("n_classes"), py::arg("trees"),
        py::arg("max_depth"), py::arg("min_samples_per_node"), py::arg("mtry"), py::arg("threads"), py::arg("seed"),
        py::arg("importance"));
  m.def("_train_regressor", &TrainRegressor, py::arg("X"), py::arg("y"), py::arg("trees"), py::arg("max_depth"),
        py::arg("min_samples_per_node"), py::arg("mtry"), py::arg("threads"), py::arg("seed"), py::arg("importance"));
  m.def(
      "_forest_from_bytes",
      [](const py::bytes& bytes) {
        return std::make_shared<learning::TrainedForest>(
            learning::TrainedForest::FromBytes(std::string(bytes), "pickled agpush forest"));
      },
      py::arg("data"));
}

}  // namespace agpush::python
