// The Python module's parts: each concept's bindings in a file of its own, added to the
// module by module.cpp. The module binds the public API (core/api/gdch.h, render/figure.h)
// and the types it returns.
#pragma once

#include <pybind11/pybind11.h>

namespace gdch::python {

namespace py = pybind11;

/// Scenario, Vehicle, GameSettings; load, validate, models.
void BindScenario(py::module_& m);
/// Tree (a scenario's Game), solve and its results, simulate and its outcomes.
void BindGame(py::module_& m);
/// sweep, merge and their tables.
void BindSweep(py::module_& m);
/// extract, load_games, match and their tables.
void BindData(py::module_& m);
/// render.
void BindRender(py::module_& m);

}  // namespace gdch::python
