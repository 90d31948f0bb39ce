#pragma once
// The parts of the agpush Python module, each defined in its own file.

#include <pybind11/pybind11.h>

namespace agpush::python {

void BindDescribe(pybind11::module_& m);  // describe.cc
void BindDataset(pybind11::module_& m);   // dataset.cc
void BindModel(pybind11::module_& m);     // model.cc
void BindForest(pybind11::module_& m);    // forest.cc
void BindSimulate(pybind11::module_& m);  // simulate.cc

}  // namespace agpush::python
