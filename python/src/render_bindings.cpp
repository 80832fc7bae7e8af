// Figures from Python: a node's scene as the bytes of a PNG or SVG file (what gdch render
// --view scene writes for the same arguments).
#include "python/src/opaque.h"

#include <pybind11/stl.h>

#include "render/figure.h"
#include "python/src/bindings.h"
#include "python/src/py_tree.h"

namespace gdch::python {

void BindRender(py::module_& m) {
  m.def("_render", [](const TreePtr& tree, const std::string& format, int width, int height, int level, int64_t node,
                      const std::string& model, const std::vector<double>& types, const std::string& fit,
                      bool publication, double width_cm, const std::string& palette_path) {
    if (format != "png" && format != "svg")
      throw InputError("format", "expected \"png\" or \"svg\", got \"" + format + "\"");
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
      throw InputError("size", "expected 16 <= width, height <= 8192");
    render::SceneFigureOptions o;
    o.width_px = width;
    o.height_px = height;
    o.level = level;
    o.node = node;
    o.model = model;
    o.types = types;
    if (!render::ParseFitTarget(fit, &o.fit))
      throw InputError("fit", "expected \"vehicles\" or \"road\", got \"" + fit + "\"");
    o.publication = publication;
    o.width_cm = width_cm;
    std::string error;
    if (!palette_path.empty()) {
      if (!render::LoadPaletteFile(palette_path, &o.palette, &error)) throw InputError("", error);
    } else {
      o.palette = render::AssetPalette(&error);
      // a broken assets palette: the built-in colours, said as the CLI says it on stderr
      if (!error.empty() && PyErr_WarnEx(PyExc_RuntimeWarning, error.c_str(), 1) != 0) throw py::error_already_set();
    }
    render::FigureBytes figure;
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> hold(tree->lock);
      try {
        figure = render::RenderSceneFigure(tree->game, o, format == "svg" ? render::FigureFormat::kSvg : render::FigureFormat::kPng);
      } catch (const std::invalid_argument& e) {  // a print size out of range
        throw InputError("width_cm", e.what());
      }
    }
    return py::bytes(figure.bytes);
  });
}

}  // namespace gdch::python
