#pragma once
/// The gnplab Python module's C++ half (gnplab._gnplab): thin bindings over the experiment
/// library. The Gymnasium-shaped classes and the friendly signatures are the Python half
/// (python/gnplab/); docs/python.md is the reference of both.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>

#include "tools/scenario/scenario.hpp"

namespace gnplab::python {

namespace py = pybind11;

/// A loaded scenario as Python holds it: shared by every env, controller and individual made
/// from it, so none outlives what it reads.
using ScenarioHandle = std::shared_ptr<const Scenario>;

void bindScenario(py::module_& m);
void bindEnvs(py::module_& m);
void bindRuns(py::module_& m);

}  // namespace gnplab::python
