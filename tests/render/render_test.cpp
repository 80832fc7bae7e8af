// The render layer on Mesa without a display (DISPLAY is unset by scripts/test.sh).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdlib>

#include "core/base/atomic_file.h"
#include "core/io/scenario_json.h"
#include "core/io/sweep_files.h"
#include "core/tree/game_tree.h"
#include "render/imgui_canvas.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/plot.h"
#include "render/belief_view.h"
#include "render/tree_view.h"
#include "render/utility_view.h"
#include "core/model/solve_play.h"
#include "render/scene_builder.h"
#include "render/svg_canvas.h"

using namespace gdch;
using namespace gdch::render;

namespace doctest {
template <>
struct StringMaker<gdch::render::Color> {
  static String convert(const gdch::render::Color& c) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "rgba(%d, %d, %d, %d)", c.r, c.g, c.b, c.a);
    return buf;
  }
};
}  // namespace doctest

namespace {

Scenario Shipped(const std::string& name) {
  return LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json");
}

struct Rendered {
  Scene scene;
  ViewTransform view;
  Image image;
};

Rendered RenderScenario(OffscreenRenderer& renderer, const GameTree& tree, int width, int height) {
  SceneViewOptions o;
  o.tree = &tree;
  Rendered r;
  r.scene = BuildScenarioScene(tree.scenario(), tree.world(), o);
  r.view = ViewTransform::Fit(r.scene.min, r.scene.max, width, height);
  r.image = renderer.Render(r.scene, r.view, Palette().background);
  return r;
}

}  // namespace

TEST_CASE("every shipped scenario renders off-screen: size, content, vehicle and wait pixels") {
  OffscreenRenderer renderer;
  MESSAGE("renderer: " << renderer.Describe());
  for (const char* name : {"lt", "rt", "ic", "mbi", "pp"}) {
    CAPTURE(std::string(name));
    const Scenario s = Shipped(name);
    const GameTree tree(s);
    const Rendered r = RenderScenario(renderer, tree, 900, 700);
    REQUIRE(r.image.width == 900);
    REQUIRE(r.image.height == 700);
    // the background is not all there is
    int other = 0;
    for (int y = 0; y < r.image.height; y += 3)
      for (int x = 0; x < r.image.width; x += 3) other += r.image.At(x, y) == Palette().background ? 0 : 1;
    CHECK(other > 300);  // of ~70,000 samples; the parking strip is long and thin
    // the colour at the projected centre of each vehicle is that vehicle's colour
    SceneViewOptions o;
    o.tree = &tree;
    for (int i = 0; i < tree.vehicle_count(); ++i) {
      const Vec2 c = r.view.ToPixel(VehicleCentre(s, tree.world(), o, i));
      CHECK(r.image.At(static_cast<int>(c.x()), static_cast<int>(c.y())) == Palette().Vehicle(i));
    }
    // a wait trajectory's end marker, away from every vehicle, carries the wait colour
    bool probed = false;
    for (const Primitive& p : r.scene.items) {
      if (p.kind != PrimitiveKind::kDisc || p.color != Palette().wait) continue;
      bool clear = true;
      for (int i = 0; i < tree.vehicle_count(); ++i)
        clear = clear && (VehicleCentre(s, tree.world(), o, i) - p.points[0]).norm() > 4.0;
      if (!clear) continue;
      const Vec2 c = r.view.ToPixel(p.points[0]);
      CHECK(r.image.At(static_cast<int>(std::lround(c.x())), static_cast<int>(std::lround(c.y()))) == Palette().wait);
      probed = true;
      break;
    }
    CHECK(probed);
  }
}

TEST_CASE("rendering twice gives identical bytes") {
  OffscreenRenderer renderer;
  const GameTree tree(Shipped("ic"));
  const std::string a = EncodePng(RenderScenario(renderer, tree, 640, 480).image);
  const std::string b = EncodePng(RenderScenario(renderer, tree, 640, 480).image);
  CHECK(a.size() > 1000);
  CHECK(a == b);
  CHECK(a.compare(1, 3, "PNG") == 0);
}

TEST_CASE("SVG export: valid XML with one element per vehicle and per trajectory") {
  for (const char* name : {"lt", "ic", "pp"}) {
    CAPTURE(name);
    const Scenario s = Shipped(name);
    const GameTree tree(s);
    SceneViewOptions o;
    o.tree = &tree;
    const Scene scene = BuildScenarioScene(s, tree.world(), o);
    SvgCanvas canvas(800, 600, Palette().background);
    DrawScene(scene, ViewTransform::Fit(scene.min, scene.max, 800, 600), canvas);
    const std::string svg = canvas.Finish();
    const std::string path = "/tmp/gdch-render-test-" + std::string(name) + ".svg";
    WriteFileAtomic(path, svg);
    CHECK(std::system(("xmllint --noout " + path).c_str()) == 0);
    // elements by class
    auto count = [&](const std::string& needle) {
      int n = 0;
      for (size_t at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
      return n;
    };
    CHECK(count("class=\"vehicle\"") == static_cast<int>(s.vehicles.size()));
    int trajectories = 0;
    for (int i = 0; i < tree.vehicle_count(); ++i) trajectories += tree.lattice(i).nodes()[0].trajectory_count;
    CHECK(count("class=\"trajectory\"") == trajectories);
    CHECK(scene.Count("trajectory:") == trajectories);
    std::remove(path.c_str());
  }
}

TEST_CASE("ear clipping fills non-convex polygons completely") {
  // an L shape: area 3 unit squares
  const std::vector<Vec2> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const std::vector<int> tri = TriangulatePolygon(l);
  REQUIRE(tri.size() == 12);
  double area = 0;
  for (size_t k = 0; k < tri.size(); k += 3) area += 0.5 * std::abs(Cross(l[tri[k + 1]] - l[tri[k]], l[tri[k + 2]] - l[tri[k]]));
  CHECK(area == doctest::Approx(3.0));
}

TEST_CASE("the sweep figure: one point per scenario and model, ticks, a legend") {
  const std::string text = ReadFile(std::string(GDCH_SOURCE_DIR) + "/docs/results/critical/summary.csv");
  const auto rows = ParseSummaryCsv(text, "summary.csv");
  REQUIRE(rows.size() == 15);
  std::vector<PlotPanel> panels(3);
  const char* names[] = {"ic", "mbi", "pp"};
  for (int k = 0; k < 3; ++k) {
    panels[k].title = names[k];
    for (const SummaryRow& r : rows)
      if (r.scenario == names[k]) panels[k].series.push_back({r.population, Palette().proceed, {Vec2(r.mean_success, r.sd_success)}, false, {}});
  }
  const Scene fig = BuildPlotFigure(panels, 1100, 420);
  CHECK(fig.Count("point:") == 15);
  CHECK(fig.Count("legend:") == 5);
  CHECK(fig.Count("axes:") == 3);
  CHECK(NiceTicks(0, 1, 6) == std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1});
  OffscreenRenderer renderer;
  const Image image = renderer.Render(fig, FigureView(1100, 420), Palette().background);
  // a data point's centre carries its colour
  for (const Primitive& p : fig.items) {
    if (p.tag.rfind("point:", 0) != 0) continue;
    const Vec2 c = FigureView(1100, 420).ToPixel(p.points[0]);
    CHECK(image.At(static_cast<int>(std::lround(c.x())), static_cast<int>(std::lround(c.y()))) == Palette().proceed);
  }
  CHECK_THROWS_WITH(ParseSummaryCsv("scenario,population\n", "s.csv"), doctest::Contains("s.csv: line 1: expected the header \"scenario,population,mean_success"));
}

TEST_CASE("the sweep figure's error bars span each success rate's bootstrap interval") {
  const auto rows = ParseSummaryCsv(
      ReadFile(std::string(GDCH_SOURCE_DIR) + "/docs/results/critical/summary.csv"), "summary.csv");
  const Scene fig = BuildPlotFigure(SweepPanels(rows), 1100, 420);
  // a bar and its two end caps per point
  CHECK(fig.Count("errorbar:") == 3 * 15);
  CHECK(fig.Count("point:") == 15);
  // every bar holds its point, and a wider interval draws a longer bar
  const std::vector<PlotPanel> panels = SweepPanels(rows);
  for (const PlotPanel& p : panels)
    for (const PlotSeries& series : p.series) {
      REQUIRE(series.x_intervals.size() == 1);
      CHECK(series.x_intervals[0].x() <= series.points[0].x());
      CHECK(series.x_intervals[0].y() >= series.points[0].x());
    }
  // each horizontal bar spans its interval in figure pixels: the panels are the same width,
  // so a bar's length over its interval's width is one scale for every bar
  std::vector<double> scales;
  size_t row = 0;
  for (const Primitive& p : fig.items) {
    if (p.tag.rfind("errorbar:", 0) != 0 || p.points[0].y() != p.points[1].y()) continue;
    const SummaryRow& r = rows[row++];
    if (r.success_ci_high - r.success_ci_low > 1e-6)
      scales.push_back((p.points[1].x() - p.points[0].x()) / (r.success_ci_high - r.success_ci_low));
  }
  REQUIRE(scales.size() >= 5);
  for (double s : scales) CHECK(s == doctest::Approx(scales[0]).epsilon(1e-6));
}

TEST_CASE("utility heat map: one cell per joint action of the slice, coloured by the row vehicle's safety") {
  const GameTree tree(Shipped("lt"));
  // a deeper node, where the values differ
  UtilityViewOptions u;
  u.tree = &tree;
  u.level = 2;
  u.node = tree.node_count(2) / 2;
  const Scene scene = BuildUtilityMatrix(u, 800, 600);
  std::vector<int> members(2);
  tree.NodeMembers(u.level, u.node, members.data());
  const int rows = tree.lattice(0).nodes()[members[0]].trajectory_count, cols = tree.lattice(1).nodes()[members[1]].trajectory_count;
  CHECK(scene.Count("cell:") == rows * cols);
  OffscreenRenderer renderer;
  const Image image = renderer.Render(scene, FigureView(800, 600), Palette().background);
  for (const Primitive& p : scene.items) {
    if (p.tag.rfind("cell:", 0) != 0) continue;
    int r = 0, c = 0;
    std::sscanf(p.tag.c_str(), "cell:%d:%d", &r, &c);
    const double v = tree.safety(u.level, tree.edge_begin(u.level, u.node) + r * cols + c, 0);
    CHECK(p.color == UtilityColor(v));
    const Vec2 centre = FigureView(800, 600).ToPixel(0.25 * (p.points[0] + p.points[1] + p.points[2] + p.points[3]));
    CHECK(image.At(static_cast<int>(centre.x()), static_cast<int>(centre.y())) == UtilityColor(v));
  }
  CHECK(UtilityColor(-1.0) == Color{202, 0, 32, 255});
  CHECK(UtilityColor(1.0) == Color{5, 113, 176, 255});
  CHECK(UtilityColor(0.0) == Color{240, 240, 240, 255});
}

TEST_CASE("belief views mark exactly the consistent cells") {
  BeliefHistory h;
  h.observer = "V1 (l1)";
  h.about = "V2";
  h.type_grid = {-1, -0.5, 0, 0.5, 1};
  h.models = {"ac", "nac"};
  h.masks = {{0b11111, 0b11111}, {0b00111, 0b11000}, {0b00110, 0b10000}};
  h.resets = {false, false, false};
  const Scene interval = BuildBeliefView(h, 900, 500);
  CHECK(interval.Count("belief:") == 10 + 5 + 3);
  CHECK(interval.Count("belief:1:nac:0.5") == 1);
  CHECK(interval.Count("belief:2:ac:-1") == 0);
  CHECK(interval.Count("interval:") == 5);  // every model-level with two types or more
  // a legend above the plot (every marker below it): a swatch in each model's colour by
  // its name; both axes titled; the type sizes follow the figure
  auto tagged = [](const Scene& scene, const std::string& tag) -> const Primitive* {
    for (const Primitive& p : scene.items)
      if (p.tag == tag) return &p;
    return nullptr;
  };
  double highest_marker = 0.0;
  for (const Primitive& p : interval.items)
    if (p.tag.rfind("belief:", 0) == 0) highest_marker = std::max(highest_marker, p.points[0].y());
  for (const char* model : {"ac", "nac"}) {
    CAPTURE(model);
    const Primitive* swatch = tagged(interval, std::string("legend:swatch:") + model);
    const Primitive* name = tagged(interval, std::string("legend:") + model);
    REQUIRE(swatch);
    REQUIRE(name);
    CHECK(swatch->color == Palette().Vehicle(std::string(model) == "ac" ? 0 : 2));
    CHECK(swatch->points[0].x() < name->points[0].x());
    CHECK(swatch->points[0].y() > highest_marker);
    CHECK(name->points[0].y() - name->text_size_px > highest_marker);  // (a text hangs from its top)
  }
  CHECK(tagged(interval, "axis:type"));
  CHECK(tagged(interval, "axis:time"));
  CHECK(tagged(interval, "legend:ac")->text_size_px == 12.0);
  const Scene large = BuildBeliefView(h, 1200, 900);
  REQUIRE(tagged(large, "legend:ac"));
  CHECK(tagged(large, "legend:ac")->text_size_px == 18.0);
  h.models = {"ac", "nac", "l1", "sspe", "mspe"};
  h.masks = {{31, 31, 31, 31, 31}, {1, 0, 0, 2, 0}};
  h.resets = {false, true};
  const Scene grid = BuildBeliefView(h, 900, 500);
  CHECK(grid.Count("belief:") == 25 + 2);
  CHECK(grid.Count("belief:1:sspe:-0.5") == 1);
  CHECK(grid.Count("reset:1") == 1);
  // the grids say what their fills mean
  CHECK(grid.Count("legend:swatch:consistent") == 1);
  CHECK(grid.Count("legend:swatch:ruled_out") == 1);
  for (const Primitive& p : grid.items)
    if (p.tag == "legend:swatch:consistent") CHECK(p.color == Palette().Vehicle(0));
  // on a landscape figure the grids fill the height under the titles (square cells left the
  // top half empty), and the titles, type labels and cells do not overlap (a text hangs from
  // its top)
  for (const auto& [width, height] :
       {std::pair{1200, 900}, std::pair{900, 500}, std::pair{600, 900}}) {
    CAPTURE(width);
    CAPTURE(height);
    const Scene tall = BuildBeliefView(h, width, height);
    double cells_low = 1e9, cells_high = -1e9, type_label_low = 1e9;
    for (const Primitive& p : tall.items) {
      if (p.tag.rfind("belief:", 0) == 0 || p.tag == "empty")
        for (const Vec2& q : p.points) {
          cells_low = std::min(cells_low, q.y());
          cells_high = std::max(cells_high, q.y());
        }
      if (p.tag == "typelabel")
        type_label_low = std::min(type_label_low, p.points[0].y() - p.text_size_px);
    }
    const Primitive* title = tagged(tall, "title");
    const Primitive* grid_title = tagged(tall, "axis:type");
    REQUIRE(title);
    REQUIRE(grid_title);
    const double title_low = title->points[0].y() - title->text_size_px;
    CHECK(type_label_low > cells_high);
    CHECK(grid_title->points[0].y() - grid_title->text_size_px > type_label_low);
    CHECK(title_low > grid_title->points[0].y());
    // cells up to three times as tall as wide: a tall narrow figure keeps some room
    const double used = (cells_high - cells_low) / (title_low - cells_low);
    if (width > height) CHECK(used > 0.8);
    CHECK(used > 0.25);
  }
}

TEST_CASE("tree view: one node per reached node, one edge to each from its parent") {
  const GameTree tree(Shipped("mbi"));
  SolveSession session(tree);
  const PlayResult play = SolvePlay(session, ScenarioAssignment(tree.scenario()), {0.0, 0.0}, 400);
  TreeViewOptions t;
  t.tree = &tree;
  for (const ReachedNode& r : play.nodes) t.nodes.push_back({r.level, r.node});
  t.highlight = {0};
  const Scene scene = BuildTreeView(t, 800, 600);
  CHECK(scene.Count("node:") == static_cast<int>(play.nodes.size()));
  CHECK(scene.Count("edge:") == static_cast<int>(play.nodes.size()) - 1);
  CHECK(scene.Count("node:0:0") == 1);
}

TEST_CASE("utility slice of three vehicles: the fixed vehicle's trajectory selects the values") {
  const GameTree tree(Shipped("ic"));
  UtilityViewOptions u;
  u.tree = &tree;
  u.level = 1;
  u.node = 7;
  u.row_vehicle = 0;
  u.column_vehicle = 1;
  std::vector<int> members(3);
  tree.NodeMembers(u.level, u.node, members.data());
  const int c1 = tree.lattice(1).nodes()[members[1]].trajectory_count, c2 = tree.lattice(2).nodes()[members[2]].trajectory_count;
  for (int fixed = 0; fixed < c2; ++fixed) {
    u.fixed = {0, 0, fixed};
    const Scene scene = BuildUtilityMatrix(u, 600, 400);
    for (const Primitive& p : scene.items) {
      if (p.tag.rfind("cell:", 0) != 0) continue;
      int r = 0, c = 0;
      std::sscanf(p.tag.c_str(), "cell:%d:%d", &r, &c);
      const int64_t action = (static_cast<int64_t>(r) * c1 + c) * c2 + fixed;
      CHECK(p.color == UtilityColor(tree.safety(u.level, tree.edge_begin(u.level, u.node) + action, 0)));
    }
  }
}
