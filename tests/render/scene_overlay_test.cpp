// Figures that explain themselves and frame what matters: the legend, the scale bar, the
// time, and the fit to the vehicles.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/io/scenario_json.h"
#include "core/scenario/world.h"
#include "core/tree/game_tree.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/publication.h"
#include "render/scene_builder.h"
#include "render/scene_overlay.h"

using namespace gdch;
using namespace gdch::render;

namespace {

Scenario Shipped(const std::string& name) {
  return LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json");
}

// the pixel bounding box of every primitive whose tag starts with `prefix`
struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};
Box PixelBox(const Scene& scene, const ViewTransform& view, const std::string& prefix) {
  Box b;
  for (const Primitive& p : scene.items)
    if (p.tag.rfind(prefix, 0) == 0)
      for (const Vec2& q : p.points) {
        const Vec2 px = view.ToPixel(q);
        b.x0 = std::min(b.x0, px.x());
        b.y0 = std::min(b.y0, px.y());
        b.x1 = std::max(b.x1, px.x());
        b.y1 = std::max(b.y1, px.y());
      }
  return b;
}

const Primitive* Tagged(const Scene& scene, const std::string& tag) {
  for (const Primitive& p : scene.items)
    if (p.tag == tag) return &p;
  return nullptr;
}

}  // namespace

TEST_CASE("the scale bar is the largest 1, 2 or 5 times a power of ten that fits, labelled in m or km") {
  CHECK(ScaleBarLength_m(37.0) == 20.0);
  CHECK(ScaleBarLength_m(10.0) == 10.0);
  CHECK(ScaleBarLength_m(9.99) == 5.0);
  CHECK(ScaleBarLength_m(0.3) == doctest::Approx(0.2));
  CHECK(ScaleBarLength_m(5400.0) == 5000.0);
  CHECK(ScaleBarLength_m(0.0) == 0.0);
  CHECK(ScaleBarLength_m(-3.0) == 0.0);
  CHECK(LengthLabel(20.0) == "20 m");
  CHECK(LengthLabel(0.5) == "0.5 m");
  CHECK(LengthLabel(2000.0) == "2 km");
}

TEST_CASE("the overlay: a legend at the top left, a scale bar of the right length at the bottom left, the time") {
  // 4 px per m on 800 x 600: a fifth of the width is 40 m, so the bar is 20 m = 80 px
  ViewTransform view;
  view.width_px = 800;
  view.height_px = 600;
  view.scale_px_per_m = 4.0;
  view.offset_px = Vec2(123, -45);
  OverlayOptions o;
  o.vehicles = {"V1 left-turner", "V2 oncoming"};
  o.time_s = 2.0;
  const Scene overlay = BuildOverlay(view, o);
  for (const char* tag : {"legend:wait", "legend:proceed", "legend:chosen", "legend:candidate", "legend:vehicle:0",
                          "legend:vehicle:1"})
    CHECK(Tagged(overlay, tag) != nullptr);
  CHECK(Tagged(overlay, "legend:wait")->color == Palette().wait);
  CHECK(Tagged(overlay, "legend:proceed")->color == Palette().proceed);
  CHECK(Tagged(overlay, "legend:vehicle:1")->color == Palette().Vehicle(1));
  CHECK(Tagged(overlay, "legend:chosen")->width_px > Tagged(overlay, "legend:candidate")->width_px);
  CHECK(Tagged(overlay, "legend:vehicle:0:label")->text == "V1 left-turner");
  const Box legend = PixelBox(overlay, view, "legend");
  CHECK(legend.x0 == doctest::Approx(10.0));
  CHECK(legend.y0 == doctest::Approx(10.0));
  // the bar: its first line runs 80 px along the bottom left
  const Primitive* bar = Tagged(overlay, "scalebar");
  REQUIRE(bar != nullptr);
  const Primitive* line = nullptr;
  for (const Primitive& p : overlay.items)
    if (p.tag == "scalebar" && p.kind == PrimitiveKind::kPolyline && p.points.size() == 2 && p.width_px == 3.0)
      line = &p;
  REQUIRE(line != nullptr);
  const Vec2 a = view.ToPixel(line->points[0]), b = view.ToPixel(line->points[1]);
  CHECK(b.x() - a.x() == doctest::Approx(80.0));
  CHECK(a.y() == doctest::Approx(586.0));
  CHECK(Tagged(overlay, "scalebar:label")->text == "20 m");
  CHECK(Tagged(overlay, "time:label")->text == "t = 2.0 s");
  // what is turned off is not drawn
  o.legend = false;
  o.time_s = -1.0;
  const Scene bare = BuildOverlay(view, o);
  CHECK(bare.Count("legend") == 0);
  CHECK(bare.Count("time") == 0);
  CHECK(bare.Count("scalebar") > 0);
}

TEST_CASE("fitting to the vehicles frames them and their trajectories, far larger than the road fit does") {
  for (const char* name : {"pp", "lt", "ic", "mbi"}) {
    CAPTURE(name);
    const Scenario s = Shipped(name);
    const World world(s.road);
    SceneViewOptions options;
    const Scene scene = BuildScenarioScene(s, world, options);
    REQUIRE(scene.has_focus());
    const ViewTransform road = FitView(scene, FitTarget::kRoad, 1200, 900);
    const ViewTransform vehicles = FitView(scene, FitTarget::kVehicles, 1200, 900);
    // every vehicle inside the image, with the margin around the focus
    const Box v = PixelBox(scene, vehicles, "vehicle:");
    CHECK(v.x0 >= 0);
    CHECK(v.y0 >= 0);
    CHECK(v.x1 <= 1200);
    CHECK(v.y1 <= 900);
    CHECK(vehicles.scale_px_per_m >= road.scale_px_per_m);
    // the focus (with its 8 m margin) spans the image in one direction, up to the 20 px border
    const double focus_w = (scene.focus_max.x() - scene.focus_min.x() + 16.0) * vehicles.scale_px_per_m;
    const double focus_h = (scene.focus_max.y() - scene.focus_min.y() + 16.0) * vehicles.scale_px_per_m;
    CHECK(std::max(focus_w / 1160.0, focus_h / 860.0) == doctest::Approx(1.0).epsilon(1e-6));
  }
  // PP is a long straight road: framing its two vehicles magnifies them many times
  const Scenario pp = Shipped("pp");
  const World world(pp.road);
  const Scene scene = BuildScenarioScene(pp, world, SceneViewOptions{});
  CHECK(FitView(scene, FitTarget::kVehicles, 1200, 900).scale_px_per_m >
        4.0 * FitView(scene, FitTarget::kRoad, 1200, 900).scale_px_per_m);
  FitTarget fit = FitTarget::kRoad;
  CHECK(ParseFitTarget("vehicles", &fit));
  CHECK(fit == FitTarget::kVehicles);
  CHECK_FALSE(ParseFitTarget("everything", &fit));
}

TEST_CASE("the focus takes in the intersection boxes the vehicles come near, not the ones farther on") {
  // with the candidate trajectories of the start: LT's turner reaches its box, MBI's box is
  // some 40 m past the end of every step, IC's turner is inside its box
  for (const auto& [name, box_in_focus] : {std::pair<const char*, bool>{"lt", true}, {"ic", true}, {"mbi", false}}) {
    CAPTURE(name);
    const Scenario s = Shipped(name);
    REQUIRE(!s.road.boxes.empty());
    const GameTree tree(s);
    SceneViewOptions options;
    options.tree = &tree;
    const Scene scene = BuildScenarioScene(s, tree.world(), options);
    bool inside = true;
    for (const Vec2& q : s.road.boxes[0].polygon)
      inside &= q.x() >= scene.focus_min.x() - 1e-9 && q.x() <= scene.focus_max.x() + 1e-9 &&
                q.y() >= scene.focus_min.y() - 1e-9 && q.y() <= scene.focus_max.y() + 1e-9;
    CHECK(inside == box_in_focus);
  }
}

TEST_CASE("a vehicle's label goes to its left when another vehicle beside it is nearer on the right") {
  // MBI: the merging V1 drives in the right lane level with V2 in the left one
  const Scenario s = Shipped("mbi");
  const World world(s.road);
  const Scene scene = BuildScenarioScene(s, world, SceneViewOptions{});
  const auto label = [&](int id) -> const Primitive& {
    for (const Primitive& p : scene.items)
      if (p.tag == "label:" + std::to_string(id)) return p;
    FAIL("no label");
    return scene.items[0];
  };
  const Vec2 v1 = VehicleCentre(s, world, SceneViewOptions{}, 0), v2 = VehicleCentre(s, world, SceneViewOptions{}, 1);
  REQUIRE(v1.x() > v2.x());
  CHECK_FALSE(label(1).align_right);
  CHECK(label(1).points[0].x() > v1.x());
  CHECK(label(2).align_right);  // its text ends left of V2, away from V1
  CHECK(label(2).points[0].x() < v2.x());
  // drawn so: in the PNG, V2's label's text ends left of V2's footprint
  const ViewTransform view = FitView(scene, FitTarget::kVehicles, 800, 600);
  OffscreenRenderer renderer;
  const Image image = renderer.Render(scene, view, Palette().background);
  const Vec2 anchor = view.ToPixel(label(2).points[0]);
  const Box footprint = PixelBox(scene, view, "vehicle:2");
  int text_px = 0, past_anchor = 0;
  for (int y = static_cast<int>(anchor.y()); y < static_cast<int>(anchor.y()) + 14; ++y)
    for (int x = 0; x < static_cast<int>(footprint.x0); ++x) {
      const Color c = image.At(x, y);
      if (c.r < 120 && c.g < 120 && c.b < 120) {
        ++text_px;
        past_anchor += x > anchor.x() + 1;
      }
    }
  CHECK(text_px > 20);
  CHECK(past_anchor == 0);
  // alone on their sides of the road (IC's oncoming pair is a car length apart): rightwards
  const Scenario ic = Shipped("ic");
  const Scene ic_scene = BuildScenarioScene(ic, World(ic.road), SceneViewOptions{});
  for (const Primitive& p : ic_scene.items)
    if (p.tag.rfind("label:", 0) == 0) CHECK_FALSE(p.align_right);
}

TEST_CASE("a publication figure: 8.5 cm at 300 dpi laid out on 480 px and drawn 2.09 times denser") {
  const PrintSize p = PublicationSize(8.5);
  CHECK(p.image_width_px == 1004);  // 8.5 / 2.54 * 300 = 1003.9
  CHECK(p.image_height_px == 753);
  CHECK(p.layout_width_px == 480);
  CHECK(p.layout_height_px == 360);
  CHECK(p.magnification == doctest::Approx(1004.0 / 480.0));
  CHECK_THROWS_AS(PublicationSize(0.5), std::invalid_argument);
  CHECK_THROWS_AS(PublicationSize(8.5, 20.0), std::invalid_argument);
  // magnifying a view scales positions, the world scale and the pixel sizes alike
  ViewTransform v;
  v.width_px = 480;
  v.height_px = 360;
  v.scale_px_per_m = 3.0;
  v.offset_px = Vec2(40, 25);
  const ViewTransform m = v.Magnified(2.0);
  CHECK(m.width_px == 960);
  CHECK(m.height_px == 720);
  CHECK(m.pixel_scale == 2.0);
  const Vec2 q(7.0, -4.0);
  CHECK((m.ToPixel(q) - 2.0 * v.ToPixel(q)).norm() < 1e-9);
}

TEST_CASE("a fit that keeps the legend's column free puts every vehicle right of it") {
  const Scenario s = Shipped("ic");
  const World world(s.road);
  const Scene scene = BuildScenarioScene(s, world, SceneViewOptions{});
  const OverlayOptions o = ScenarioOverlay(s, 0.0);
  const double legend = LegendWidth_px(o);
  CHECK(legend > 100.0);  // "V3 oncoming outer" and its swatch
  const ViewTransform view = FitView(scene, FitTarget::kVehicles, 1200, 900, 8.0, legend);
  const Box v = PixelBox(scene, view, "vehicle:");
  CHECK(v.x0 >= legend);
  CHECK(v.x1 <= 1200);
  OverlayOptions none = o;
  none.legend = false;
  CHECK(LegendWidth_px(none) == 0.0);
}

TEST_CASE("the grid: a line every scale bar length across the view, none when too dense") {
  // 800 x 600 px at 4 px/m from the origin: x 0 to 200 m, y 0 to 150 m; the scale bar (and the
  // grid) is 20 m, so x = 0, 20, ..., 200 (11 lines) and y = 0, 20, ..., 140 (8 lines)
  ViewTransform view;
  view.width_px = 800;
  view.height_px = 600;
  view.scale_px_per_m = 4.0;
  const Scene grid = BuildGrid(view);
  CHECK(grid.Count("grid") == 19);
  for (const Primitive& p : grid.items) {
    REQUIRE(p.points.size() == 2);
    const bool vertical = p.points[0].x() == p.points[1].x();
    const double at = vertical ? p.points[0].x() : p.points[0].y();
    CHECK(std::fmod(at + 1e-9, 20.0) == doctest::Approx(0.0).epsilon(1e-6));
  }
  CHECK(BuildGrid(view, 5.0).Count("grid") == 41 + 31);
  CHECK(BuildGrid(view, 0.1).Count("grid") == 0);  // 3,500 lines: not drawn
}
