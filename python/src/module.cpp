// The `gdch._gdch` extension: gdch's public API for Python (gdch/__init__.py re-exports it).
#include <pybind11/pybind11.h>

#include "core/api/gdch.h"
#include "python/src/bindings.h"
#include "render/assets.h"

namespace py = pybind11;

PYBIND11_MODULE(_gdch, m) {
  m.doc() = "gdch: game-theoretic models of driving behaviour (generalized dynamic cognitive hierarchy)";
  m.attr("__version__") = GDCH_VERSION_STRING;
  m.attr("version_info") = py::make_tuple(GDCH_VERSION_MAJOR, GDCH_VERSION_MINOR, GDCH_VERSION_PATCH);
  // wrong input: ValueError with the CLI's message ("FILE: /pointer: message"); a valid input
  // over its budget: gdch.ResourceError (a RuntimeError)
  static py::exception<gdch::ResourceError> resource_error(m, "ResourceError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gdch::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const gdch::ResourceError& e) {
      resource_error(e.what());
    }
  });
  m.def("assets_dir", &gdch::render::AssetsDir, "The assets folder in use (fonts, palette, default layout).");
  gdch::python::BindScenario(m);
  gdch::python::BindGame(m);
  gdch::python::BindSweep(m);
  gdch::python::BindData(m);
  gdch::python::BindRender(m);
}
