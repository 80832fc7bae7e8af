// gdch render: figures without a display (PNG through EGL off-screen OpenGL, or SVG).
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>

#include "app/cli/scenario_loading.h"
#include "app/cli/output_folder.h"
#include "app/cli/verbs.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/estimate_files.h"
#include "core/io/sweep_files.h"
#include "core/model/solve_play.h"
#include "core/sim/rollout.h"
#include "render/belief_view.h"
#include "render/figure.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/plot.h"
#include "render/population_view.h"
#include "render/publication.h"
#include "render/scene_builder.h"
#include "render/scene_overlay.h"
#include "render/svg_canvas.h"
#include "render/tree_view.h"
#include "render/utility_view.h"

namespace gdch::cli {

VerbSpec RenderSpec() {
  VerbSpec s;
  s.name = "render";
  s.usage =
      "gdch render FILE [--view scene] [--level K --node N] [--model NAME] [--size WxH] --out "
      "OUT.png|OUT.svg\n"
      "       gdch render --view sweep --summary SUMMARY.csv [--size WxH] --out OUT.png|OUT.svg\n"
      "       gdch render --view population --estimate ESTIMATE.json [--size WxH] --out OUT.png|OUT.svg";
  s.summary = "draw a figure without a display: PNG by off-screen OpenGL (EGL), or SVG";
  s.options = {
      {"view", true, "VIEW",
       "scene (default): road, vehicles, candidate trajectories; utilities: a node's joint-action "
       "safety matrix; "
       "beliefs: what a vehicle believes along the most probable rollout; tree: the nodes reached "
       "under the models' "
       "solutions; sweep: mean success vs SD per model; population: an estimate's weights"},
      {"vehicle", true, "ID",
       "utilities: the rows' vehicle; beliefs: the observer (default: the first that forms "
       "beliefs)"},
      {"against", true, "ID",
       "utilities: the columns' vehicle; beliefs: the vehicle believed about (default: the next)"},
      {"fix", true, "ID=T,...",
       "utilities with three vehicles or more: the local trajectory index each other vehicle "
       "plays"},
      {"frames", true, "DIR",
       "scene: write the most probable rollout as DIR/frame_NNNN.png (and DIR/rollout.mp4 with "
       "ffmpeg)"},
      {"summary", true, "FILE", "with --view sweep: the summary.csv of gdch sweep"},
      {"estimate", true, "FILE", "with --view population: the estimate.json of gdch estimate"},
      {"level", true, "K", "decision level of the node shown (default 0)"},
      {"node", true, "N", "joint node within the level (default 0, the start)"},
      {"model", true, "NAME",
       "emphasise the trajectories every vehicle's NAME solution chooses (default: each vehicle's "
       "own model)"},
      {"types", true, "LIST",
       "types for the chosen trajectories, one per vehicle (default: the file's)"},
      {"fit", true, "WHAT",
       "scene: vehicles (default: the vehicles, their trajectories and the intersection, with a margin) or road (the "
       "whole road)"},
      {"size", true, "WxH", "image size in pixels (default 1200x900; with --preset publication, its aspect)"},
      {"preset", true, "NAME",
       "screen (default) or publication: white, --width-cm wide at 300 dpi, laid out as a 480 px wide figure and "
       "drawn denser (text prints at 6 to 6.5 pt)"},
      {"width-cm", true, "CM", "with --preset publication: the printed width (default 8.5, one column)"},
      {"palette", true, "FILE",
       "scene: the colours, a palette text like the assets' palette.txt (default: that file, else the built-in "
       "colours)"},
      {"out", true, "OUT", "OUT.png or OUT.svg"}};
  s.min_positional = 0;
  s.max_positional = 1;
  return s;
}

namespace {

// what to draw and where: --out (its kind from the extension) or --frames, --view, --size
struct FigureRequest {
  bool frames = false, svg = false;
  std::string out, view;
  int width = 0, height = 0;
  render::FitTarget fit = render::FitTarget::kVehicles;
  /// The figure is laid out on width x height and drawn this many times denser (publication).
  double magnification = 1.0;
  /// The scene's colours; the figure's background is the palette's, or white in print.
  render::Palette palette;
  render::Color background = render::Palette().background;
  /// Text size of the scene overlay [layout px].
  double overlay_text_px = 13.0;
  /// --preset publication, --width-cm, and --size as given (a scene figure lays itself out).
  bool publication = false;
  double width_cm = 8.5;
  int asked_width = 0, asked_height = 0;
};

// the figure through `view` (laid out at the request's size), magnified and on the
// request's background, as SVG or PNG
void WriteFigure(const render::Scene& scene, const render::ViewTransform& layout_view, const FigureRequest& f,
                 const std::string& note = "") {
  CreateParentFolder(f.out);
  const render::ViewTransform view = layout_view.Magnified(f.magnification);
  if (f.svg) {
    render::SvgCanvas canvas(view.width_px, view.height_px, f.background);
    render::DrawScene(scene, view, canvas);
    WriteFileAtomic(f.out, canvas.Finish());
  } else {
    render::OffscreenRenderer renderer;
    WriteFileAtomic(f.out, render::EncodePng(renderer.Render(scene, view, f.background)));
  }
  std::fprintf(stderr, "wrote %s (%dx%d%s)\n", f.out.c_str(), view.width_px, view.height_px,
               note.empty() ? "" : (", " + note).c_str());
}

// the paper's Fig. 4: per scenario, each model's mean success (x) against its SD across types (y)
int RenderSweep(const Arguments& args, const FigureRequest& fig) {
  const int width = fig.width, height = fig.height;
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
  const std::vector<render::PlotPanel> panels = render::SweepPanels(rows);
  WriteFigure(render::BuildPlotFigure(panels, width, height), render::FigureView(width, height), fig);
  return kExitOk;
}

// an estimate's weights (gdch estimate writes the same figure as weights.png and .svg)
int RenderPopulation(const Arguments& args, const FigureRequest& fig) {
  if (!args.Has("estimate")) throw UsageError("--view population needs --estimate ESTIMATE.json");
  const std::string file = args.Value("estimate");
  std::string text;
  try {
    text = ReadFile(file);
  } catch (const std::exception& e) {
    throw InputError(file, e.what());
  }
  const PopulationEstimate estimate = ParseEstimateJson(text, file);
  // two roles side by side need the width of two panels unless a size was asked for
  const int width = args.Has("size") || estimate.roles.size() < 2 ? fig.width : 1500;
  WriteFigure(render::BuildPopulationFigure(estimate, width, fig.height), render::FigureView(width, fig.height), fig);
  return kExitOk;
}

// one PNG per sample time of the played path, and an MP4 when ffmpeg is installed
int RenderFrames(const GameTree& tree, const RolloutOutcome& path, const std::string& dir, const FigureRequest& fig) {
  const int width = fig.width, height = fig.height;
  const Scenario& s = tree.scenario();
  const int n = tree.vehicle_count();
  OutputFolder(dir).Create();
  // every vehicle's motion: the start, then the played steps' samples
  std::vector<std::vector<PathPose>> motion(n);
  std::vector<int> traj(n);
  for (int i = 0; i < n; ++i) {
    const Path& p = tree.world().path(tree.lattice(i).path_index());
    motion[i].push_back(p.PoseAt(s.vehicles[i].s0_m));
  }
  for (size_t k = 0; k < path.actions.size(); ++k) {
    tree.ActionMembers(static_cast<int>(k), path.nodes[k], path.actions[k], traj.data());
    for (int i = 0; i < n; ++i)
      for (const TrajectorySample& x : tree.lattice(i).trajectories()[traj[i]].step)
        motion[i].push_back(PathPose{Vec2(x.x_m, x.y_m), x.heading_rad, 0.0});
  }
  // one view for every frame: it frames the whole motion
  render::SceneViewOptions base;
  base.palette = fig.palette;
  base.trails.resize(n);
  for (int i = 0; i < n; ++i)
    for (const PathPose& p : motion[i]) base.trails[i].push_back(p.position);
  render::OverlayOptions overlay = render::ScenarioOverlay(s, 0.0);
  overlay.trajectories = false;  // frames draw the motion, not the candidates
  overlay.palette = fig.palette;
  const render::ViewTransform view = render::FitView(render::BuildScenarioScene(s, tree.world(), base), fig.fit, width,
                                                     height, 8.0, render::LegendWidth_px(overlay));
  render::OffscreenRenderer renderer;
  const size_t frames = motion[0].size();
  const int crash_frame =
      path.crash ? static_cast<int>(std::lround(path.crash_time_s / s.game.sample_dt_s)) : -1;
  for (size_t f = 0; f < frames; ++f) {
    render::SceneViewOptions o;
    o.palette = fig.palette;
    o.trails.resize(n);
    for (int i = 0; i < n; ++i) {
      o.poses.push_back(motion[i][f]);
      for (size_t k = 0; k <= f; ++k) o.trails[i].push_back(motion[i][k].position);
    }
    if (crash_frame >= 0 && static_cast<int>(f) >= crash_frame &&
        crash_frame < static_cast<int>(frames))
      o.crashes.push_back(0.5 * (motion[path.crash_a][crash_frame].position +
                                 motion[path.crash_b][crash_frame].position));
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04zu.png", f);
    render::Scene scene = render::BuildScenarioScene(s, tree.world(), o);
    overlay.time_s = static_cast<double>(f) * s.game.sample_dt_s;
    scene.Append(render::BuildOverlay(view, overlay));
    WriteFileAtomic(dir + name, render::EncodePng(renderer.Render(scene, view, fig.background)));
  }
  std::fprintf(stderr, "wrote %zu frames to %s (%s)\n", frames, dir.c_str(),
               ManeuverText(s, path).c_str());
  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
    const std::string cmd = "ffmpeg -loglevel error -y -framerate 10 -i '" + dir +
                            "/frame_%04d.png' -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' "
                            "-pix_fmt yuv420p '" +
                            dir + "/rollout.mp4'";
    if (std::system(cmd.c_str()) == 0)
      std::fprintf(stderr, "wrote %s/rollout.mp4\n", dir.c_str());
    else
      std::fprintf(stderr, "ffmpeg failed; the frames are there\n");
  } else {
    std::fprintf(stderr, "ffmpeg is not installed: no video, the frames are there\n");
  }
  return kExitOk;
}

}  // namespace

namespace {


FigureRequest ParseFigureRequest(const Arguments& args) {
  FigureRequest f;
  // --frames writes a folder of PNGs; every other figure goes to --out
  f.frames = args.Has("frames");
  if (!f.frames && !args.Has("out"))
    throw UsageError("--out OUT.png|OUT.svg (or --frames DIR) is required");
  f.out = args.Value("out", "");
  f.svg = f.out.size() > 4 && f.out.compare(f.out.size() - 4, 4, ".svg") == 0;
  const bool png = f.out.size() > 4 && f.out.compare(f.out.size() - 4, 4, ".png") == 0;
  if (!f.out.empty() && !f.svg && !png)
    throw UsageError("--out: expected a file ending in .png or .svg, got \"" + f.out + "\"");
  f.view = args.Value("view", "scene");
  if (f.view != "scene" && f.view != "sweep" && f.view != "utilities" && f.view != "beliefs" &&
      f.view != "tree" && f.view != "population")
    throw UsageError("--view: expected scene, utilities, beliefs, tree, sweep or population, got \"" + f.view +
                     "\"");
  f.width = f.view == "sweep" ? 1100 : f.view == "population" ? 900 : 1200;
  f.height = f.view == "sweep" ? 420 : f.view == "population" ? 720 : 900;
  if (args.Has("size")) {
    const std::string size = args.Value("size");
    if (std::sscanf(size.c_str(), "%dx%d", &f.width, &f.height) != 2 || f.width < 16 ||
        f.height < 16 || f.width > 8192 || f.height > 8192)
      throw UsageError("--size: expected WxH with 16 <= W, H <= 8192, got \"" + size + "\"");
  }
  if (f.frames && f.view != "scene") throw UsageError("--frames goes with --view scene");
  const std::string preset = args.Value("preset", "screen");
  if (preset != "screen" && preset != "publication")
    throw UsageError("--preset: expected screen or publication, got \"" + preset + "\"");
  if (args.Has("width-cm") && preset != "publication") throw UsageError("--width-cm goes with --preset publication");
  f.asked_width = f.width;
  f.asked_height = f.height;
  if (preset == "publication") {
    if (f.frames) throw UsageError("--preset publication goes with --out, not --frames");
    double cm = 8.5;
    if (args.Has("width-cm") && !ParseNumber(args.Value("width-cm"), &cm))
      throw UsageError("--width-cm: expected a number, got \"" + args.Value("width-cm") + "\"");
    render::PrintSize p;
    try {
      p = render::PublicationSize(cm, static_cast<double>(f.height) / f.width);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--preset publication: ") + e.what());
    }
    f.publication = true;
    f.width_cm = cm;
    f.width = p.layout_width_px;
    f.height = p.layout_height_px;
    f.magnification = p.magnification;
    f.background = render::kPublicationBackground;
    f.overlay_text_px = 12.0;
  }
  if (args.Has("palette")) {
    if (f.view != "scene") throw UsageError("--palette goes with --view scene");
    std::string error;
    if (!render::LoadPaletteFile(args.Value("palette"), &f.palette, &error)) throw InputError("", error);
  } else {
    std::string warning;
    f.palette = render::AssetPalette(&warning);
    if (!warning.empty()) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  if (preset != "publication") f.background = f.palette.background;
  if (args.Has("fit") && !render::ParseFitTarget(args.Value("fit"), &f.fit))
    throw UsageError("--fit: expected vehicles or road, got \"" + args.Value("fit") + "\"");
  if (args.Has("fit") && f.view != "scene") throw UsageError("--fit goes with --view scene");
  return f;
}

void WriteAndReport(const render::Scene& scene, const FigureRequest& f) {
  WriteFigure(scene, render::FigureView(f.width, f.height), f);
}

// The scenario, its tree, the node of --level and --node, and what each vehicle's model
// (--model, --types) plays there.
struct NodeFigure {
  Scenario scenario;
  std::unique_ptr<Game> game;
  const GameTree* tree = nullptr;
  SolveSession* session = nullptr;
  std::vector<VehicleModel> assignment;
  std::vector<double> types;
  render::SceneViewOptions view;

  // the index of the vehicle whose id `option` gives, or `fallback` without it
  int VehicleIndex(const Arguments& args, const char* option, int fallback) const {
    if (!args.Has(option)) return fallback;
    const int id = static_cast<int>(args.Number(option, 0));
    for (size_t i = 0; i < scenario.vehicles.size(); ++i)
      if (scenario.vehicles[i].id == id) return static_cast<int>(i);
    throw UsageError(std::string("--") + option + ": no vehicle with id " + std::to_string(id));
  }
};

NodeFigure LoadNodeFigure(const Arguments& args) {
  if (args.positional.empty())
    throw UsageError("missing FILE; usage: gdch render FILE ... --out OUT");
  const std::string file = args.positional[0];
  NodeFigure f;
  f.scenario = LoadScenarioForCli(file);
  f.game = std::make_unique<Game>(f.scenario, file);
  f.tree = &f.game->tree();
  f.session = &f.game->session();
  const GameTree& tree = *f.tree;
  f.view.tree = f.tree;
  f.view.level = static_cast<int>(args.Number("level", 0));
  if (f.view.level < 0 || f.view.level >= tree.levels())
    throw UsageError("--level: expected 0 to " + std::to_string(tree.levels() - 1));
  f.view.node = static_cast<int64_t>(args.Number("node", 0));
  if (f.view.node < 0 || f.view.node >= tree.node_count(f.view.level))
    throw UsageError("--node: level " + std::to_string(f.view.level) + " has nodes 0 to " +
                     std::to_string(tree.node_count(f.view.level) - 1));
  // what each vehicle plays (the scene figure emphasises its choices at the node)
  f.assignment = AssignmentFromArgs(args, f.scenario);
  f.types = TypesFromArgs(args, f.scenario);
  return f;
}

// --fix ID=T,...: the local trajectory each listed vehicle is held at (0 for the others)
std::vector<int> ParseFixed(const Arguments& args, const NodeFigure& f) {
  const GameTree& tree = *f.tree;
  const int n = tree.vehicle_count();
  std::vector<int> fixed(n, 0);
  if (!args.Has("fix")) return fixed;
  std::vector<int> members(n);
  tree.NodeMembers(f.view.level, f.view.node, members.data());
  std::stringstream ss(args.Value("fix"));
  std::string item;
  while (std::getline(ss, item, ',')) {
    int id = 0, local = 0;
    if (std::sscanf(item.c_str(), "%d=%d", &id, &local) != 2)
      throw UsageError("--fix: expected ID=T[,ID=T...], got \"" + item + "\"");
    int i = -1;
    for (int k = 0; k < n; ++k)
      if (f.scenario.vehicles[k].id == id) i = k;
    if (i < 0) throw UsageError("--fix: no vehicle with id " + std::to_string(id));
    const int count = tree.lattice(i).nodes()[members[i]].trajectory_count;
    if (local < 0 || local >= count)
      throw UsageError("--fix: vehicle " + std::to_string(id) + " has trajectories 0 to " +
                       std::to_string(count - 1) + " at this node");
    fixed[i] = local;
  }
  return fixed;
}

int RenderUtilities(const Arguments& args, const NodeFigure& f, const FigureRequest& fig) {
  const int n = f.tree->vehicle_count();
  if (n < 2) throw UsageError("--view utilities needs two vehicles or more");
  render::UtilityViewOptions u;
  u.tree = f.tree;
  u.level = f.view.level;
  u.node = f.view.node;
  u.row_vehicle = f.VehicleIndex(args, "vehicle", 0);
  u.column_vehicle = f.VehicleIndex(args, "against", (u.row_vehicle + 1) % n);
  if (u.column_vehicle == u.row_vehicle)
    throw UsageError("--against: expected a vehicle other than --vehicle");
  u.fixed = ParseFixed(args, f);
  WriteAndReport(render::BuildUtilityMatrix(u, fig.width, fig.height), fig);
  return kExitOk;
}

int RenderTreeFigure(NodeFigure& f, const FigureRequest& fig) {
  const PlayResult play = SolvePlay(*f.session, f.assignment, f.types, 400);
  const SimulationResult sim = Simulate(*f.session, f.assignment, f.types, RolloutOptions{});
  render::TreeViewOptions t;
  t.tree = f.tree;
  for (const ReachedNode& r : play.nodes) t.nodes.push_back({r.level, r.node});
  if (!sim.outcomes.empty()) t.highlight = sim.outcomes[sim.most_probable].nodes;
  WriteFigure(render::BuildTreeView(t, fig.width, fig.height), render::FigureView(fig.width, fig.height), fig,
              std::to_string(play.nodes.size()) + " nodes" + (play.truncated ? ", truncated at 400" : ""));
  return kExitOk;
}

// the beliefs of --vehicle (or the first vehicle that forms any) about --against along `path`
int RenderBeliefs(const Arguments& args, NodeFigure& f, const RolloutOutcome& path,
                  const FigureRequest& fig) {
  SolveSession& session = *f.session;
  const int n = f.tree->vehicle_count();
  int observer = -1;
  if (args.Has("vehicle")) observer = f.VehicleIndex(args, "vehicle", 0);
  for (int i = 0; i < n && observer < 0; ++i)
    if (!session.registry()
             .Find(f.assignment[i].model)
             ->Beliefs(session, ModelQuery{i, f.types, f.assignment[i].options}, 0, 0)
             .about.empty())
      observer = i;
  if (observer < 0)
    throw UsageError("no vehicle forms beliefs here; give l1 or robust with --model");
  const BehaviourModel* model = session.registry().Find(f.assignment[observer].model);
  const ModelQuery q{observer, f.types, f.assignment[observer].options};
  if (model->Beliefs(session, q, 0, 0).about.empty())
    throw UsageError("--vehicle: model " + f.assignment[observer].model +
                     " forms no beliefs (l1 and robust do)");
  const int about = f.VehicleIndex(args, "against", (observer + 1) % n);
  render::BeliefHistory h;
  h.observer = "V" + std::to_string(f.scenario.vehicles[observer].id) + " (" +
               f.assignment[observer].model + ")";
  h.about = "V" + std::to_string(f.scenario.vehicles[about].id);
  h.type_grid = f.scenario.game.type_grid;
  h.dt_p_s = f.scenario.game.dt_p_s;
  for (size_t k = 0; k < path.nodes.size(); ++k) {
    const BeliefReport report = model->Beliefs(session, q, static_cast<int>(k), path.nodes[k]);
    for (const VehicleBelief& b : report.about) {
      if (b.vehicle != about) continue;
      h.models = b.models;
      h.masks.push_back(b.masks);
      h.resets.push_back(b.reset);
    }
  }
  if (h.masks.empty())
    throw UsageError("--against: the observer holds no beliefs about that vehicle");
  WriteAndReport(render::BuildBeliefView(h, fig.width, fig.height), fig);
  return kExitOk;
}

}  // namespace

int RunRender(const Arguments& args) {
  const FigureRequest fig = ParseFigureRequest(args);
  if (fig.view == "sweep") return RenderSweep(args, fig);
  if (fig.view == "population") return RenderPopulation(args, fig);
  NodeFigure f = LoadNodeFigure(args);
  if (fig.view == "utilities") return RenderUtilities(args, f, fig);
  if (fig.view == "tree") return RenderTreeFigure(f, fig);
  if (fig.view == "beliefs" || fig.frames) {
    // the most probable rollout under the assignment
    const SimulationResult sim = Simulate(*f.session, f.assignment, f.types, RolloutOptions{});
    if (sim.outcomes.empty()) throw std::runtime_error("the rollout has no outcome");
    const RolloutOutcome& path = sim.outcomes[sim.most_probable];
    if (fig.view == "beliefs") return RenderBeliefs(args, f, path, fig);
    return RenderFrames(*f.tree, path, args.Value("frames"), fig);
  }
  // the scene: what the library's figure call draws (the same bytes as gdch.render's)
  render::SceneFigureOptions o;
  o.width_px = fig.asked_width;
  o.height_px = fig.asked_height;
  o.level = f.view.level;
  o.node = f.view.node;
  o.model = args.Value("model", "");
  o.types = f.types;
  o.fit = fig.fit;
  o.publication = fig.publication;
  o.width_cm = fig.width_cm;
  o.palette = fig.palette;
  const render::FigureBytes figure =
      render::RenderSceneFigure(*f.game, o, fig.svg ? render::FigureFormat::kSvg : render::FigureFormat::kPng);
  CreateParentFolder(fig.out);
  WriteFileAtomic(fig.out, figure.bytes);
  std::fprintf(stderr, "wrote %s (%dx%d)\n", fig.out.c_str(), figure.width_px, figure.height_px);
  return kExitOk;
}

}  // namespace gdch::cli
