// agpush._core, the compiled part of `import agpush` (tools/python/agpush).
#include "bindings.h"

#include "agpush/pipeline/generation/assets.h"
#include "agpush/pipeline/version.h"

#include <stdexcept>

namespace {

// agpush's error contract in Python terms: a bad value (std::invalid_argument)
// is the caller's ValueError, a file problem (std::runtime_error) an OSError,
// each with the C++ message; a wrong type is a TypeError. Anything else is a
// bug: pybind11's RuntimeError.
void TranslateErrors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const pybind11::builtin_exception& e) {
    // pybind11's own (type_error, ...) derive from std::runtime_error: keep
    // their Python type.
    e.set_error();
  } catch (const std::invalid_argument& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::runtime_error& e) {
    PyErr_SetString(PyExc_OSError, e.what());
  }
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "agpush: push affordance descriptors, datasets, forests and simulation (C++ core)";
  pybind11::register_exception_translator(&TranslateErrors);
  m.attr("__version__") = agpush::pipeline::AgpushVersion();
  m.def("assets_dir", &agpush::pipeline::AssetsDir,
        "The assets folder (catalogues, meshes) a scenario without `catalogue:` uses.\n\n"
        "Returns\n"
        "-------\n"
        "str\n"
        "    The folder's path: the installed package's own copy, or the source tree's.");
  m.def("_set_assets_dir", &agpush::pipeline::SetAssetsDir, pybind11::arg("path"));
  agpush::python::BindDescribe(m);
  agpush::python::BindDataset(m);
  agpush::python::BindModel(m);
  agpush::python::BindForest(m);
  agpush::python::BindSimulate(m);
}
