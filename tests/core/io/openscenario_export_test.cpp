// OpenSCENARIO export read back: every vehicle's entity, its footprint, its initial state and
// every vertex of its trajectory equal gdch's own numbers (the file carries 17 digits).
#include <doctest/doctest.h>

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/io/openscenario_export.h"
#include "core/io/scenario_json.h"
#include "core/model/solve_play.h"

using namespace gdch;

TEST_CASE("OpenSCENARIO export: entities, initial states and trajectories read back as gdch's") {
  for (const std::string name : {"lt", "ic", "pp"}) {
    CAPTURE(name);
    const Scenario s = LoadScenarioFile(std::string(GDCH_SOURCE_DIR) + "/scenarios/" + name + ".json");
    const GameTree tree(s);
    SolveSession session(tree);
    std::vector<double> types;
    for (const VehicleDef& v : s.vehicles) types.push_back(v.gamma);
    const SimulationResult sim = Simulate(session, ScenarioAssignment(s), types, RolloutOptions{});
    REQUIRE(!sim.outcomes.empty());
    const std::string xml = OpenScenarioXml(tree, sim, sim.most_probable, "2026-12-24T00:00:00");
    pugi::xml_document doc;
    REQUIRE(doc.load_string(xml.c_str()));
    const pugi::xml_node root = doc.child("OpenSCENARIO");
    CHECK(root.child("FileHeader").attribute("revMinor").as_int() == 2);
    // one entity per vehicle, with its footprint
    size_t entities = 0;
    for (const pugi::xml_node& o : root.child("Entities").children("ScenarioObject")) {
      const VehicleDef& v = s.vehicles[entities++];
      CHECK(std::string(o.attribute("name").value()) == "V" + std::to_string(v.id));
      const pugi::xml_node dims = o.child("Vehicle").child("BoundingBox").child("Dimensions");
      CHECK(dims.attribute("length").as_double() == v.length_m);
      CHECK(dims.attribute("width").as_double() == v.width_m);
      CHECK(o.child("Vehicle").child("Performance").attribute("maxSpeed").as_double() == s.game.limits.max_speed_mps);
    }
    CHECK(entities == s.vehicles.size());
    // the initial states and every vertex, within 1 cm (exactly, at 17 digits)
    const RolloutOutcome& o = sim.outcomes[sim.most_probable];
    size_t i = 0;
    for (const pugi::xml_node& p : root.child("Storyboard").child("Init").child("Actions").children("Private")) {
      const std::vector<TrackSample> motion = OutcomeMotion(tree, o, static_cast<int>(i));
      const pugi::xml_node w = p.child("PrivateAction").child("TeleportAction").child("Position").child("WorldPosition");
      CHECK(std::abs(w.attribute("x").as_double() - motion[0].x_m) < 0.01);
      CHECK(std::abs(w.attribute("y").as_double() - motion[0].y_m) < 0.01);
      ++i;
    }
    CHECK(i == s.vehicles.size());
    i = 0;
    for (const pugi::xml_node& g : root.child("Storyboard").child("Story").child("Act").children("ManeuverGroup")) {
      const std::vector<TrackSample> motion = OutcomeMotion(tree, o, static_cast<int>(i));
      const pugi::xml_node polyline = g.child("Maneuver").child("Event").child("Action").child("PrivateAction")
                                          .child("RoutingAction").child("FollowTrajectoryAction").child("Trajectory")
                                          .child("Shape").child("Polyline");
      size_t k = 0;
      double worst_m = 0;
      for (const pugi::xml_node& v : polyline.children("Vertex")) {
        REQUIRE(k < motion.size());
        const pugi::xml_node w = v.child("Position").child("WorldPosition");
        CHECK(v.attribute("time").as_double() == doctest::Approx(motion[k].t_s));
        worst_m = std::max({worst_m, std::abs(w.attribute("x").as_double() - motion[k].x_m),
                            std::abs(w.attribute("y").as_double() - motion[k].y_m)});
        CHECK(w.attribute("h").as_double() == doctest::Approx(motion[k].heading_rad));
        ++k;
      }
      CHECK(k == motion.size());
      CHECK(worst_m < 1e-9);  // far inside the 1 cm asked
      ++i;
    }
    CHECK(i == s.vehicles.size());
    // the storyboard stops at the horizon
    CHECK(root.child("Storyboard").child("StopTrigger").child("ConditionGroup").child("Condition")
              .child("ByValueCondition").child("SimulationTimeCondition").attribute("value").as_double() == s.game.dt_h_s);
  }
}
