// The population figure from the shipped results' estimate.json: a bar per group worth one,
// largest first, lengths in proportion to the weights, the models beneath, and the rows that
// do not fit counted.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/base/atomic_file.h"
#include "core/io/estimate_files.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/plot.h"
#include "render/population_view.h"

using namespace gdch;
using namespace gdch::render;

namespace {

PopulationEstimate Shipped() {
  const std::string file = std::string(GDCH_SOURCE_DIR) + "/docs/results/population-synthetic/estimate.json";
  return ParseEstimateJson(ReadFile(file), file);
}

// a bar's extent: its polygon's x range and centre y
struct Extent {
  double x0, x1, y;
};
Extent ExtentOf(const Primitive& p) {
  double x0 = 1e300, x1 = -1e300, y = 0;
  for (const Vec2& q : p.points) {
    x0 = std::min(x0, q.x());
    x1 = std::max(x1, q.x());
    y += q.y() / static_cast<double>(p.points.size());
  }
  return {x0, x1, y};
}

}  // namespace

TEST_CASE("the population figure: groups largest first, bars in proportion, models beneath") {
  const PopulationEstimate e = Shipped();
  REQUIRE(e.roles.size() == 1);
  const RoleMixture& role = e.roles[0];
  const Scene fig = BuildPopulationFigure(e, 900, 720);
  size_t worth = 0;
  for (const CellGroup& g : role.groups) worth += g.weight >= kShownWeight ? 1 : 0;
  const int bars = fig.Count("all:bar:");
  CHECK(bars == static_cast<int>(std::min<size_t>(worth, size_t(kMaxBars))));
  CHECK(bars >= 5);
  // in order of weight, top down, each bar's length its weight on one scale
  std::vector<std::pair<Extent, double>> drawn;
  for (const Primitive& p : fig.items)
    if (p.tag.rfind("all:bar:", 0) == 0)
      drawn.push_back({ExtentOf(p), role.groups[size_t(std::stoi(p.tag.substr(8)))].weight});
  const double scale = (drawn[0].first.x1 - drawn[0].first.x0) / drawn[0].second;
  for (size_t k = 1; k < drawn.size(); ++k) {
    CHECK(drawn[k].first.y < drawn[k - 1].first.y);
    CHECK(drawn[k].second <= drawn[k - 1].second);
    CHECK((drawn[k].first.x1 - drawn[k].first.x0) == doctest::Approx(scale * drawn[k].second).epsilon(1e-9));
  }
  // a model bar per model with weight, and the tied groups' row
  int models = 0;
  for (const ModelWeight& m : role.models) models += m.weight >= kShownWeight ? 1 : 0;
  CHECK(fig.Count("all:modelbar:") == models + (role.tied_across_models >= kShownWeight ? 1 : 0));
  CHECK(fig.Count("all:interval:") >= bars - 1);
  // drawn off-screen, a bar carries its model's colour (above its middle, where the
  // interval's line runs)
  OffscreenRenderer renderer;
  const Image image = renderer.Render(fig, FigureView(900, 720), Palette().background);
  for (const Primitive& p : fig.items) {
    if (p.tag.rfind("all:bar:", 0) != 0) continue;
    const Extent x = ExtentOf(p);
    if (x.x1 - x.x0 < 8) continue;
    const Vec2 c = FigureView(900, 720).ToPixel(Vec2(0.5 * (x.x0 + x.x1), x.y + 4));
    CHECK(image.At(static_cast<int>(std::lround(c.x())), static_cast<int>(std::lround(c.y()))) == p.color);
  }
}

TEST_CASE("the population figure: in a short panel the rows that do not fit are counted") {
  const PopulationEstimate e = Shipped();
  const Scene fig = BuildPopulationFigure(e, 900, 300);
  const int bars = fig.Count("all:bar:");
  CHECK(bars >= 1);
  CHECK(bars < 5);
  bool counted = false;
  for (const Primitive& p : fig.items)
    counted |= p.tag == "note:all" && p.text.find("smaller groups not drawn") != std::string::npos;
  CHECK(counted);
}
