// gdch render: figures without a display (PNG through EGL off-screen OpenGL, or SVG).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/base/input_error.h"
#include "core/io/atomic_file.h"
#include "core/io/sweep_files.h"
#include "core/model/solve_play.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/plot.h"
#include "render/scene_builder.h"
#include "render/svg_canvas.h"

namespace gdch::cli {

VerbSpec RenderSpec() {
  VerbSpec s;
  s.name = "render";
  s.usage = "gdch render FILE [--view scene] [--level K --node N] [--model NAME] [--size WxH] --out OUT.png|OUT.svg\n"
            "       gdch render --view sweep --summary SUMMARY.csv [--size WxH] --out OUT.png|OUT.svg";
  s.summary = "draw a figure without a display: PNG by off-screen OpenGL (EGL), or SVG";
  s.options = {{"view", true, "VIEW", "scene (default): road, vehicles, candidate trajectories by maneuver; sweep: mean success vs SD per model"},
               {"summary", true, "FILE", "with --view sweep: the summary.csv of gdch sweep"},
               {"level", true, "K", "decision level of the node shown (default 0)"},
               {"node", true, "N", "joint node within the level (default 0, the start)"},
               {"model", true, "NAME", "emphasise the trajectories every vehicle's NAME solution chooses (default: each vehicle's own model)"},
               {"types", true, "LIST", "types for the chosen trajectories, one per vehicle (default: the file's)"},
               {"size", true, "WxH", "image size in pixels (default 1200x900)"},
               {"out", true, "OUT", "OUT.png or OUT.svg"}};
  s.min_positional = 0;
  s.max_positional = 1;
  return s;
}

namespace {

void WriteFigure(const render::Scene& scene, const render::ViewTransform& view, const std::string& out, bool svg) {
  if (svg) {
    render::SvgCanvas canvas(view.width_px, view.height_px, render::kBackground);
    render::DrawScene(scene, view, canvas);
    WriteFileAtomic(out, canvas.Finish());
  } else {
    render::OffscreenRenderer renderer;
    WriteFileAtomic(out, render::EncodePng(renderer.Render(scene, view, render::kBackground)));
  }
}

// the paper's Fig. 4: per scenario, each model's mean success (x) against its SD across types (y)
int RenderSweep(const Arguments& args, const std::string& out, bool svg, int width, int height) {
  if (!args.Has("summary")) throw UsageError("--view sweep needs --summary SUMMARY.csv");
  const std::string file = args.Value("summary");
  std::string text;
  try {
    text = ReadFile(file);
  } catch (const std::exception& e) {
    throw InputError(file, e.what());
  }
  const std::vector<SummaryRow> rows = ParseSummaryCsv(text, file);
  if (rows.empty()) throw InputError(file, "no rows to plot");
  std::vector<std::string> scenarios, models;
  double sd_max = 0.05;
  for (const SummaryRow& r : rows) {
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end()) scenarios.push_back(r.scenario);
    if (std::find(models.begin(), models.end(), r.population) == models.end()) models.push_back(r.population);
    sd_max = std::max(sd_max, r.sd_success);
  }
  std::vector<render::PlotPanel> panels;
  for (const std::string& sc : scenarios) {
    render::PlotPanel p;
    p.title = sc;
    p.x_label = "mean success";
    p.y_label = "SD across types";
    p.x_min = 0;
    p.x_max = 1;
    p.y_min = 0;
    p.y_max = std::ceil(sd_max * 1.15 * 20) / 20;
    for (size_t m = 0; m < models.size(); ++m)
      for (const SummaryRow& r : rows)
        if (r.scenario == sc && r.population == models[m])
          p.series.push_back({models[m], render::VehicleColor(static_cast<int>(m)), {Vec2(r.mean_success, r.sd_success)}, false});
    panels.push_back(p);
  }
  WriteFigure(render::BuildPlotFigure(panels, width, height), render::FigureView(width, height), out, svg);
  std::fprintf(stderr, "wrote %s (%dx%d)\n", out.c_str(), width, height);
  return kExitOk;
}

}  // namespace

int RunRender(const Arguments& args) {
  if (!args.Has("out")) throw UsageError("--out OUT.png|OUT.svg is required");
  const std::string out = args.Value("out");
  const bool svg = out.size() > 4 && out.compare(out.size() - 4, 4, ".svg") == 0;
  const bool png = out.size() > 4 && out.compare(out.size() - 4, 4, ".png") == 0;
  if (!svg && !png) throw UsageError("--out: expected a file ending in .png or .svg, got \"" + out + "\"");
  const std::string view_name = args.Value("view", "scene");
  if (view_name != "scene" && view_name != "sweep") throw UsageError("--view: expected scene or sweep, got \"" + view_name + "\"");
  int width = view_name == "sweep" ? 1100 : 1200, height = view_name == "sweep" ? 420 : 900;
  if (args.Has("size")) {
    const std::string size = args.Value("size");
    if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16 || width > 8192 || height > 8192)
      throw UsageError("--size: expected WxH with 16 <= W, H <= 8192, got \"" + size + "\"");
  }
  if (view_name == "sweep") return RenderSweep(args, out, svg, width, height);
  if (args.positional.empty()) throw UsageError("missing FILE; usage: gdch render FILE ... --out OUT");
  const std::string file = args.positional[0];
  const Scenario scenario = LoadScenarioForCli(file);
  const std::unique_ptr<GameTree> tree = BuildTreeForCli(file, scenario);
  render::SceneViewOptions opts;
  opts.tree = tree.get();
  opts.level = static_cast<int>(args.Number("level", 0));
  if (opts.level < 0 || opts.level >= tree->levels())
    throw UsageError("--level: expected 0 to " + std::to_string(tree->levels() - 1));
  opts.node = static_cast<int64_t>(args.Number("node", 0));
  if (opts.node < 0 || opts.node >= tree->node_count(opts.level))
    throw UsageError("--node: level " + std::to_string(opts.level) + " has nodes 0 to " + std::to_string(tree->node_count(opts.level) - 1));

  // the trajectories each vehicle's model chooses at the node
  SolveSession session(*tree);
  const int n = tree->vehicle_count();
  std::vector<VehicleModel> assignment;
  if (args.Has("model")) {
    if (!ModelRegistry::Builtin().Find(args.Value("model"))) throw UsageError("--model: unknown model \"" + args.Value("model") + "\"");
    assignment = HomogeneousAssignment(scenario, args.Value("model"));
  } else {
    assignment = ScenarioAssignment(scenario);
  }
  std::vector<double> types;
  if (args.Has("types")) types = ParseTypeList(args.Value("types"), n);
  else
    for (const VehicleDef& v : scenario.vehicles) types.push_back(v.gamma);
  for (int i = 0; i < n; ++i) {
    const Solution s = session.Solve(assignment[i].model, ModelQuery{i, types, assignment[i].options}, opts.level, opts.node);
    opts.chosen.push_back(PlayedTrajectories(s));
  }
  const render::Scene scene = render::BuildScenarioScene(scenario, tree->world(), opts);
  const render::ViewTransform view = render::ViewTransform::Fit(scene.min, scene.max, width, height);
  WriteFigure(scene, view, out, svg);
  std::fprintf(stderr, "wrote %s (%dx%d)\n", out.c_str(), width, height);
  return kExitOk;
}

}  // namespace gdch::cli
