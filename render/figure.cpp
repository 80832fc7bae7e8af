#include "render/figure.h"

#include "render/offscreen_renderer.h"
#include "render/publication.h"
#include "render/scene_overlay.h"
#include "render/svg_canvas.h"

namespace gdch::render {

namespace {

// the node's scene with each vehicle's chosen trajectories
SceneViewOptions NodeView(Game& game, const SceneFigureOptions& o) {
  const GameTree& tree = game.tree();
  if (o.level < 0 || o.level >= tree.levels())
    throw InputError("level", "expected 0 to " + std::to_string(tree.levels() - 1) + ", got " +
                                  std::to_string(o.level));
  if (o.node < 0 || o.node >= tree.node_count(o.level))
    throw InputError("node", "level " + std::to_string(o.level) + " has nodes 0 to " +
                                 std::to_string(tree.node_count(o.level) - 1) + ", got " + std::to_string(o.node));
  SceneViewOptions view;
  view.tree = &tree;
  view.level = o.level;
  view.node = o.node;
  view.palette = o.palette;
  const std::vector<VehicleModel> assignment = AssignModels(game.scenario(), o.model);
  const std::vector<double> types = TypesFor(game.scenario(), o.types);
  for (int i = 0; i < tree.vehicle_count(); ++i)
    view.chosen.push_back(PlayedTrajectories(
        game.session().Solve(assignment[i].model, ModelQuery{i, types, assignment[i].options}, o.level, o.node)));
  return view;
}

}  // namespace

FigureBytes DrawSceneFigure(Scene scene, const OverlayOptions* overlay, const FigureFrame& frame, Color background,
                            FigureFormat format, OffscreenRenderer::Context context) {
  int width = frame.width_px, height = frame.height_px;
  double magnification = 1.0;
  OverlayOptions shown = overlay ? *overlay : OverlayOptions();
  if (frame.publication) {
    const PrintSize p = PublicationSize(frame.width_cm, static_cast<double>(height) / width);
    width = p.layout_width_px;
    height = p.layout_height_px;
    magnification = p.magnification;
    background = kPublicationBackground;
    shown.text_size_px = 12.0;
  }
  // the scene right of the legend's column, so that the legend covers none of it
  const ViewTransform layout = FitView(scene, frame.fit, width, height, 8.0, overlay ? LegendWidth_px(shown) : 0.0);
  if (overlay) scene.Append(BuildOverlay(layout, shown));
  const ViewTransform view = layout.Magnified(magnification);
  FigureBytes out;
  out.width_px = view.width_px;
  out.height_px = view.height_px;
  if (format == FigureFormat::kSvg) {
    SvgCanvas canvas(view.width_px, view.height_px, background);
    DrawScene(scene, view, canvas);
    out.bytes = canvas.Finish();
  } else {
    OffscreenRenderer renderer(context);
    out.bytes = EncodePng(renderer.Render(scene, view, background));
  }
  return out;
}

FigureBytes RenderSceneFigure(Game& game, const SceneFigureOptions& o, FigureFormat format) {
  const Scenario& s = game.scenario();
  const Scene scene = BuildScenarioScene(s, game.tree().world(), NodeView(game, o));
  OverlayOptions overlay = ScenarioOverlay(s, o.level * s.game.dt_p_s);
  overlay.palette = o.palette;
  FigureFrame frame;
  frame.width_px = o.width_px;
  frame.height_px = o.height_px;
  frame.fit = o.fit;
  frame.publication = o.publication;
  frame.width_cm = o.width_cm;
  return DrawSceneFigure(scene, &overlay, frame, o.palette.background, format);
}

}  // namespace gdch::render
