// OpenDRIVE export read back: every road's reference line, evaluated from the file's lines and
// arcs, follows its lane's centreline within 5 cm both ways; widths, offsets, links and
// junction connections match the lanes; for every shipped scenario and every template.
#include <doctest/doctest.h>

#include <pugixml.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "core/geom/polyline.h"
#include "core/io/opendrive_export.h"
#include "core/io/scenario_json.h"
#include "core/scenario/scenario_templates.h"

using namespace gdch;

namespace {

// the reference line of a <planView>, sampled every 5 cm, evaluated here from the file's
// numbers alone (a circle's centre, then its angle)
std::vector<Vec2> ReferenceLine(const pugi::xml_node& plan_view, double* length) {
  std::vector<Vec2> out;
  *length = 0.0;
  for (const pugi::xml_node& g : plan_view.children("geometry")) {
    const double x = g.attribute("x").as_double(), y = g.attribute("y").as_double();
    const double h = g.attribute("hdg").as_double(), len = g.attribute("length").as_double();
    CHECK(g.attribute("s").as_double() == doctest::Approx(*length).epsilon(1e-12));
    *length += len;
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
    const bool arc = g.child("arc");
    const double k = arc ? g.child("arc").attribute("curvature").as_double() : 0.0;
    if (arc) CHECK(k != 0.0);
    else CHECK(g.child("line"));
    const Vec2 centre(x - std::sin(h) / (arc ? k : 1), y + std::cos(h) / (arc ? k : 1));
    for (int i = 0; i <= n; ++i) {
      const double s = len * i / n;
      if (!arc) out.emplace_back(x + s * std::cos(h), y + s * std::sin(h));
      else {
        const double angle = h + k * s;  // the tangent's direction; the radius points 90 degrees off it
        out.push_back(centre + Vec2(std::sin(angle), -std::cos(angle)) / k);
      }
    }
  }
  return out;
}

double Distance(const Vec2& p, const std::vector<Vec2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, PointSegmentDistance(p, line[i], line[i + 1]));
  return best;
}

void CheckReadBack(const Road& road, const std::string& xml) {
  pugi::xml_document doc;
  REQUIRE(doc.load_string(xml.c_str()));
  const pugi::xml_node root = doc.child("OpenDRIVE");
  CHECK(root.child("header").attribute("revMajor").as_int() == 1);
  CHECK(root.child("header").attribute("revMinor").as_int() == 6);
  std::map<std::string, std::vector<Vec2>> lines;
  std::map<std::string, std::string> junction_of;
  size_t i = 0;
  for (const pugi::xml_node& r : root.children("road")) {
    REQUIRE(i < road.lanes.size());
    const Lane& lane = road.lanes[i++];
    CAPTURE(lane.id);
    CHECK(std::string(r.attribute("name").value()) == lane.id);
    double length = 0.0;
    const std::vector<Vec2> line = ReferenceLine(r.child("planView"), &length);
    CHECK(r.attribute("length").as_double() == doctest::Approx(length));
    CHECK(length == doctest::Approx(PolylineLength(lane.centreline)).epsilon(0.01));
    double worst = 0.0;
    for (const Vec2& p : lane.centreline) worst = std::max(worst, Distance(p, line));
    for (const Vec2& p : line) worst = std::max(worst, Distance(p, lane.centreline));
    CHECK(worst < 0.05);
    const pugi::xml_node lanes = r.child("lanes");
    CHECK(lanes.child("laneOffset").attribute("a").as_double() == doctest::Approx(0.5 * lane.width_m));
    const pugi::xml_node right = lanes.child("laneSection").child("right").child("lane");
    CHECK(right.attribute("id").as_int() == -1);
    CHECK(right.child("width").attribute("a").as_double() == lane.width_m);
    lines[r.attribute("id").value()] = line;
    junction_of[r.attribute("id").value()] = r.attribute("junction").value();
  }
  CHECK(i == road.lanes.size());
  // a road-to-road link joins the ends it names
  for (const pugi::xml_node& r : root.children("road")) {
    const std::vector<Vec2>& line = lines[r.attribute("id").value()];
    const pugi::xml_node succ = r.child("link").child("successor");
    if (succ && std::string(succ.attribute("elementType").value()) == "road") {
      REQUIRE(lines.count(succ.attribute("elementId").value()));
      CHECK((lines[succ.attribute("elementId").value()].front() - line.back()).norm() < 0.01);
    }
    const pugi::xml_node pred = r.child("link").child("predecessor");
    if (pred && std::string(pred.attribute("elementType").value()) == "road")
      CHECK((lines[pred.attribute("elementId").value()].back() - line.front()).norm() < 0.01);
  }
  // every connection starts its connecting road where the incoming road ends
  for (const pugi::xml_node& j : root.children("junction"))
    for (const pugi::xml_node& c : j.children("connection")) {
      const std::string in = c.attribute("incomingRoad").value(), conn = c.attribute("connectingRoad").value();
      REQUIRE(lines.count(in));
      REQUIRE(lines.count(conn));
      CHECK(junction_of[conn] == j.attribute("id").value());
      CHECK(junction_of[in] == "-1");
      CHECK((lines[conn].front() - lines[in].back()).norm() < 0.01);
    }
}

}  // namespace

TEST_CASE("OpenDRIVE export: every shipped scenario's road reads back within 5 cm") {
  for (const std::string name : {"ic", "lt", "rt", "mbi", "pp"}) {
    CAPTURE(name);
    const Scenario s = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json");
    CheckReadBack(s.road, OpenDriveXml(s.road, s.name, "2026-12-24T00:00:00"));
  }
}

TEST_CASE("OpenDRIVE export: every template's road reads back within 5 cm, intersections as junctions") {
  for (const ScenarioTemplate& t : ScenarioTemplates()) {
    CAPTURE(t.name);
    const Scenario s = BuildScenarioFromTemplate(t.name, {});
    const std::string xml = OpenDriveXml(s.road, s.name, "2026-12-24T00:00:00");
    CheckReadBack(s.road, xml);
    pugi::xml_document doc;
    REQUIRE(doc.load_string(xml.c_str()));
    const bool intersection = t.name != "mbi" && t.name != "pp" && t.name != "merge_turn_lane" && t.name != "parking_strip";
    CHECK(static_cast<bool>(doc.child("OpenDRIVE").child("junction")) == intersection);
  }
}
