// CommonRoad import: every shipped scenario exported and imported again keeps its lanes,
// stop lines, vehicles, sizes and initial states; the two recorded intersections import with
// the chosen obstacles; every refusal names the element and its line.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "core/base/input_error.h"
#include "core/data/commonroad_import.h"
#include "core/geom/path.h"
#include "core/io/commonroad_export.h"
#include "core/io/scenario_json.h"
#include "core/io/xml_text.h"
#include "core/model/solve_play.h"

using namespace gdch;

namespace {

std::string Source(const std::string& name) { return std::string(GDCH_SOURCE_DIR) + "/" + name; }

// a vehicle's initial footprint centre and heading, from its path and s0
PathPose StartPose(const Scenario& s, const VehicleDef& v) {
  const PathDef* def = s.road.FindPath(v.path);
  REQUIRE(def);
  return Path(PathPolyline(s.road, *def, "")).PoseAt(v.s0_m);
}

// the options that keep exactly these obstacles
CommonRoadImportOptions Only(std::vector<int64_t> ids) {
  CommonRoadImportOptions o;
  o.vehicles = std::move(ids);
  return o;
}

std::string ErrorOf(const std::string& xml, const CommonRoadImportOptions& options = {}) {
  try {
    ImportCommonRoad(xml, "f.xml", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// one straight lanelet along +x and obstacles given as text
std::string File(const std::string& obstacles, const std::string& lanelet_extra = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<commonRoad commonRoadVersion=\"2020a\" benchmarkID=\"ZAM_T-1_1_T-1\" timeStepSize=\"0.1\">\n"
         "  <lanelet id=\"1\">\n"
         "    <leftBound><point><x>0</x><y>1.75</y></point><point><x>50</x><y>1.75</y></point></leftBound>\n"
         "    <rightBound><point><x>0</x><y>-1.75</y></point><point><x>50</x><y>-1.75</y></point></rightBound>\n" +
         lanelet_extra + "  </lanelet>\n" + obstacles + "</commonRoad>\n";
}

std::string Obstacle(int id, const std::string& type, double x, double heading, const std::string& shape = "") {
  const std::string s = shape.empty() ? "<rectangle><length>4.5</length><width>1.8</width></rectangle>" : shape;
  char state[400];
  std::snprintf(state, sizeof state,
                "<position><point><x>%g</x><y>0.3</y></point></position><orientation><exact>%g</exact></orientation>"
                "<time><exact>0</exact></time><velocity><exact>7</exact></velocity>",
                x, heading);
  return "  <dynamicObstacle id=\"" + std::to_string(id) + "\">\n    <type>" + type + "</type>\n    <shape>" + s +
         "</shape>\n    <initialState>" + state + "</initialState>\n  </dynamicObstacle>\n";
}

}  // namespace

TEST_CASE("CommonRoad round trip: every shipped scenario's road, vehicles and initial states come back") {
  for (const std::string name : {"ic", "lt", "rt", "mbi", "pp"}) {
    CAPTURE(name);
    const Scenario s = LoadScenarioFile(Source("scenarios/" + name + ".json"));
    const GameTree tree(s);
    SolveSession session(tree);
    std::vector<double> types;
    for (const VehicleDef& v : s.vehicles) types.push_back(v.gamma);
    const SimulationResult sim = Simulate(session, ScenarioAssignment(s), types, RolloutOptions{});
    CommonRoadHeader header;
    header.time_step_s = s.game.sample_dt_s;
    const std::string xml = CommonRoadXml(s.road, PlayedObstacles(tree, sim, sim.most_probable), header);
    CommonRoadImportReport report;
    const Scenario back = ImportCommonRoad(xml, name + ".xml", {}, &report);
    // the road: every lane's centreline exactly (the bounds' midpoints), its width
    REQUIRE(back.road.lanes.size() == s.road.lanes.size());
    for (size_t i = 0; i < s.road.lanes.size(); ++i) {
      const Lane &a = s.road.lanes[i], &b = back.road.lanes[i];
      REQUIRE(a.centreline.size() == b.centreline.size());
      for (size_t k = 0; k < a.centreline.size(); ++k) CHECK((a.centreline[k] - b.centreline[k]).norm() < 1e-9);
      CHECK(b.width_m == doctest::Approx(a.width_m).epsilon(1e-12));
    }
    // every stop line that ends a lane
    for (const StopLine& line : s.road.stop_lines) {
      bool found = false;
      for (const StopLine& other : back.road.stop_lines)
        found = found || ((other.from - line.from).norm() < 1e-9 && (other.to - line.to).norm() < 1e-9);
      CHECK(found);
    }
    // the vehicles: ids, sizes, speeds; the start within 0.2 m and 3 degrees, or 10 degrees for
    // a path off the lanes (a pull-out's S-curve is replaced by the lane it starts in)
    REQUIRE(back.vehicles.size() == s.vehicles.size());
    for (size_t i = 0; i < s.vehicles.size(); ++i) {
      const VehicleDef &a = s.vehicles[i], &b = back.vehicles[i];
      CAPTURE(a.id);
      CHECK(b.id == a.id);
      CHECK(b.length_m == a.length_m);
      CHECK(b.width_m == a.width_m);
      CHECK(b.speed_mps == doctest::Approx(a.speed_mps).epsilon(1e-12));
      const PathPose pa = StartPose(s, a), pb = StartPose(back, b);
      CHECK((pa.position - pb.position).norm() < 0.2);
      const double degrees = s.road.FindPath(a.path)->points.empty() ? 3 : 10;
      CHECK(std::abs(std::remainder(pa.heading_rad - pb.heading_rad, 2 * M_PI)) < degrees * M_PI / 180);
    }
    CHECK(report.largest_offset_m < 0.2);
  }
}

TEST_CASE("CommonRoad import: the recorded intersections, by radius and by id") {
  CommonRoadImportOptions near;
  near.near = Vec2(0, 0);
  near.radius_m = 7.0;
  CommonRoadImportReport report;
  const Scenario lanker = ImportCommonRoadFile(Source("tests/data/commonroad/USA_Lanker-1_1_T-1.xml"), near, &report);
  CHECK(lanker.name == "USA_Lanker-1_1_T-1");
  CHECK(lanker.road.lanes.size() == 91);
  CHECK(lanker.vehicles.size() == 3);
  CHECK(report.too_far == 21);
  CHECK(report.largest_offset_m < 1.0);
  for (const VehicleDef& v : lanker.vehicles) {
    const PathPose p = StartPose(lanker, v);
    CHECK(p.position.norm() < 7.0 + report.largest_offset_m);
  }
  CommonRoadImportOptions by_id;
  by_id.vehicles = {lanker.vehicles[1].id, lanker.vehicles[0].id};
  const Scenario two = ImportCommonRoadFile(Source("tests/data/commonroad/USA_Lanker-1_1_T-1.xml"), by_id);
  REQUIRE(two.vehicles.size() == 2);
  CHECK(two.vehicles[0].id == lanker.vehicles[1].id);
  CHECK(two.vehicles[0].s0_m == lanker.vehicles[1].s0_m);
  // a later moment: the obstacles present then, their states then
  CommonRoadImportOptions later = near;
  later.time_s = 1.0;
  later.radius_m = 25.0;
  const Scenario peach = ImportCommonRoadFile(Source("tests/data/commonroad/USA_Peach-4_8_T-1.xml"), later, &report);
  CHECK(peach.vehicles.size() == 2);
  CHECK(report.absent == 2);
}

TEST_CASE("CommonRoad import: what cannot be a vehicle or a road is refused with its element") {
  const std::string car = Obstacle(7, "car", 5, 0);
  CHECK(ImportCommonRoad(File(car), "f.xml", {}).vehicles.size() == 1);
  CHECK(ErrorOf(File(Obstacle(7, "pedestrian", 5, 0)), Only({7})) ==
        "f.xml: line 7: /commonRoad/dynamicObstacle[@id='7']: obstacle 7 is a pedestrian; gdch's vehicles are cars, "
        "trucks and buses");
  CHECK(ErrorOf(File(Obstacle(7, "pedestrian", 5, 0))) ==
        "f.xml: no vehicle obstacle has a state at the time chosen (and lies within the radius)");
  CHECK(ErrorOf(File(Obstacle(7, "car", 5, 0, "<circle><radius>2</radius></circle>"))) ==
        "f.xml: line 9: /commonRoad/dynamicObstacle[@id='7']/shape: expected one <rectangle>; other shapes cannot be a "
        "vehicle's footprint");
  CHECK(ErrorOf(File(car), Only({8})) == "f.xml: --vehicles: no dynamic obstacle has the id 8");
  CHECK(ErrorOf(File(Obstacle(7, "car", 5, M_PI))).find("obstacle 7 at (5.00, 0.30), heading 180 deg: no lanelet within 2 m runs its way") !=
        std::string::npos);
  CHECK(ErrorOf(File(car, "    <successor ref=\"99\"/>\n")) ==
        "f.xml: line 6: /commonRoad/lanelet[@id='1']/successor: refers to lanelet 99, which the file does not have");
  CHECK(ErrorOf(File(car).replace(File(car).find("<x>50</x>"), 9, "<x>nan</x>")) ==
        "f.xml: line 4: /commonRoad/lanelet[@id='1']/leftBound/point/x: expected a finite number, found \"nan\"");
  CHECK(ErrorOf(File(Obstacle(7, "car", 5, 0, "<rectangle><length>-1</length><width>1.8</width></rectangle>"))) ==
        "f.xml: line 9: /commonRoad/dynamicObstacle[@id='7']/shape/rectangle: expected a positive length and width");
  CHECK(ErrorOf("<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\"></commonRoad>") ==
        "f.xml: line 1: /commonRoad: no <lanelet>: gdch needs a road");
  CHECK(ErrorOf("<OpenDRIVE/>") == "f.xml: line 1: not a CommonRoad file: expected the root element <commonRoad>");
  CHECK(ErrorOf("<commonRoad").find("f.xml: line 1: malformed XML") == 0);
  CommonRoadImportOptions off_step;
  off_step.time_s = 0.05;
  CHECK(ErrorOf(File(car), off_step).find("f.xml: --time-s 0.050000 is not a time step of 0.100000 s") == 0);
  off_step.time_s = 0.5;
  off_step.vehicles = {7};
  CHECK(ErrorOf(File(car), off_step) ==
        "f.xml: line 7: /commonRoad/dynamicObstacle[@id='7']: obstacle 7 has no state at time step 5; its states run "
        "from step 0 to 0");
  // a state given twice is refused, not overwritten
  std::string twice = car;
  const std::string initial = twice.substr(twice.find("<initialState>") + 14);
  const std::string state = initial.substr(0, initial.find("</initialState>"));
  twice.replace(twice.find("  </dynamicObstacle>"), 0, "    <trajectory><state>" + state + "</state></trajectory>\n");
  CHECK(ErrorOf(File(twice)) ==
        "f.xml: line 11: /commonRoad/dynamicObstacle[@id='7']/trajectory/state: a second state at time step 0");
  std::string nine;
  for (int i = 1; i <= 9; ++i) nine += Obstacle(10 + i, "car", 4.0 + 5 * i, 0);
  CHECK(ErrorOf(File(nine)) == "f.xml: 9 vehicles chosen; gdch plays at most 8: choose with --vehicles or a smaller --radius-m");
}

TEST_CASE("XmlDecimal: xs:decimal text, no exponent and at most 24 digits, as the number") {
  for (double v : {0.0, 1.75, -63.25, 1e-9 * -9.17215725593223397, 1.6e-10, 123456.789012345, -0.1, 3e-16}) {
    CAPTURE(v);
    const std::string text = XmlDecimal(v);
    CHECK(text.find_first_of("eE") == std::string::npos);
    int digits = 0;
    for (char c : text) digits += c >= '0' && c <= '9';
    CHECK(digits <= 24);
    CHECK(std::abs(std::stod(text) - v) <= 5.1e-16 + 1e-15 * std::abs(v));  // (15 decimals)
  }
  CHECK(XmlDecimal(1.75) == "1.75");
  CHECK(XmlDecimal(-9.172157e-9) == "-0.000000009172157");
}
