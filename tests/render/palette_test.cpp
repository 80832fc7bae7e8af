// The palette: the shipped file is the built-in colours, a palette text round-trips, a broken
// one is refused with its line, and a scene and its legend are drawn in the palette given.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "core/io/scenario_json.h"
#include "core/scenario/world.h"
#include "core/tree/game_tree.h"
#include "render/palette.h"
#include "render/scene_builder.h"
#include "render/scene_overlay.h"

using namespace gdch;
using namespace gdch::render;

TEST_CASE("palette: the shipped assets/palette.txt holds the built-in colours") {
  Palette shipped;
  shipped.wait = Color{1, 2, 3, 4};  // overwritten when the file is read
  std::string error;
  REQUIRE_MESSAGE(LoadPaletteFile(std::string(GDCH_SOURCE_DIR) + "/assets/palette.txt", &shipped, &error), error);
  CHECK(shipped == Palette());
}

TEST_CASE("palette: a palette's text reads back equal, names left out keep the defaults") {
  Palette p;
  p.background = {0, 0, 0, 255};
  p.wait = {255, 0, 255, 255};
  p.grid = {10, 20, 30, 40};
  p.faint_alpha = 12;
  p.vehicles = {{1, 2, 3, 255}, {4, 5, 6, 7}};
  Palette back;
  std::string error;
  REQUIRE(ParsePalette(PaletteText(p), &back, &error));
  CHECK(back == p);
  REQUIRE(ParsePalette("# only one\n\n  wait = #FF00ff  \n", &back, &error));
  Palette expected;
  expected.wait = {255, 0, 255, 255};
  CHECK(back == expected);
  CHECK(back.Vehicle(9) == Palette().Vehicle(1));  // eight vehicle colours, cycled
}

TEST_CASE("palette: a broken line is refused with its number and what was expected") {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"wait = #d66000\nwiat = #d66000\n", "line 2: unknown name \"wiat\""},
      {"wait = d66000\n", "line 1: wait: expected a colour #rrggbb or #rrggbbaa, found \"d66000\""},
      {"wait = #d6600\n", "line 1: wait: expected a colour"},
      {"wait = #d66g00\n", "line 1: wait: expected a colour"},
      {"\n\nfaint_alpha = 300\n", "line 3: faint_alpha must be an integer from 0 to 255, found \"300\""},
      {"faint_alpha = half\n", "line 1: faint_alpha must be an integer"},
      {"wait #d66000\n", "line 1: expected `name = #rrggbb`"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    Palette p;
    p.text = {9, 9, 9, 255};
    std::string error;
    CHECK_FALSE(ParsePalette(c.text, &p, &error));
    CHECK(error.rfind(c.message, 0) == 0);
    CHECK(p.text == Color{9, 9, 9, 255});  // untouched
  }
  // a file's error names the file and the line; a missing file says so
  const std::string path = "/tmp/gdch-palette-test-" + std::to_string(getpid()) + ".txt";
  std::ofstream(path) << "text = #000000\nlane = #ffffff\n";
  Palette p;
  std::string error;
  CHECK_FALSE(LoadPaletteFile(path, &p, &error));
  CHECK(error.rfind(path + ":2: unknown name \"lane\"", 0) == 0);
  std::remove(path.c_str());
  CHECK_FALSE(LoadPaletteFile(path, &p, &error));
  CHECK(error == path + ": cannot be read");
}

TEST_CASE("palette: the scene and its legend are drawn in the palette given") {
  const Scenario s = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/lt.json");
  const GameTree tree(s);
  SceneViewOptions o;
  o.tree = &tree;
  o.chosen = {{tree.lattice(0).nodes()[0].first_trajectory}, {}};
  o.palette.wait = {255, 0, 255, 255};
  o.palette.proceed = {0, 255, 0, 255};
  o.palette.lane_surface = {1, 1, 1, 255};
  o.palette.faint_alpha = 33;
  o.palette.vehicles = {{7, 7, 7, 255}};
  const Scene scene = BuildScenarioScene(s, tree.world(), o);
  int waits = 0, proceeds = 0, faint = 0;
  for (const Primitive& p : scene.items) {
    if (p.tag.rfind("trajectory:", 0) == 0) {
      const bool wait = p.tag.find(":wait") != std::string::npos;
      const Color expected = wait ? o.palette.wait : o.palette.proceed;
      CHECK(p.color.r == expected.r);
      CHECK(p.color.g == expected.g);
      CHECK(p.color.b == expected.b);
      waits += wait;
      proceeds += !wait;
      faint += p.color.a == 33;
    }
    if (p.tag.rfind("lane:", 0) == 0) CHECK(p.color == o.palette.lane_surface);
    if (p.tag.rfind("vehicle:", 0) == 0) CHECK(p.color == Color{7, 7, 7, 255});  // one colour, cycled
  }
  CHECK(waits > 0);
  CHECK(proceeds > 0);
  CHECK(faint > 0);  // vehicle 1's candidates beside its chosen one
  OverlayOptions overlay = ScenarioOverlay(s, 0.0);
  overlay.palette = o.palette;
  const Scene legend = BuildOverlay(FitView(scene, FitTarget::kVehicles, 800, 600), overlay);
  for (const Primitive& p : legend.items) {
    if (p.tag == "legend:wait") CHECK(p.color == o.palette.wait);
    if (p.tag == "legend:proceed") CHECK(p.color == o.palette.proceed);
    if (p.tag == "legend:vehicle:1") CHECK(p.color == Color{7, 7, 7, 255});
  }
  CHECK(legend.Count("legend:wait") > 0);
}
