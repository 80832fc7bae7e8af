#include "core/io/openscenario_export.h"

#include <stdexcept>

#include "core/base/version.h"
#include "core/data/text_table.h"

namespace gdch {

namespace {

// numbers as the shortest text that reads back as the same double
std::string Num(double v) { return TextTable::Num(v); }

std::string Escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string WorldPosition(const TrackSample& s) {
  return "<Position><WorldPosition x=\"" + Num(s.x_m) + "\" y=\"" + Num(s.y_m) + "\" z=\"0\" h=\"" + Num(s.heading_rad) +
         "\"/></Position>";
}

// a trigger that fires once simulation time reaches t [s]
std::string TimeTrigger(const char* element, const std::string& name, double t_s, const std::string& indent) {
  return indent + "<" + element + "><ConditionGroup><Condition name=\"" + name +
         "\" delay=\"0\" conditionEdge=\"" + (t_s > 0 ? "rising" : "none") +
         "\"><ByValueCondition><SimulationTimeCondition value=\"" + Num(t_s) +
         "\" rule=\"greaterOrEqual\"/></ByValueCondition></Condition></ConditionGroup></" + element + ">\n";
}

std::string EntityName(const VehicleDef& v) { return "V" + std::to_string(v.id); }

// [SECTION] the document's parts

// a nominal axle (OpenSCENARIO requires two; gdch's vehicles have none): 0.6 m wheels,
// the track 85 % of the width, `position_x` from the footprint's centre [m]
std::string Axle(const char* element, double max_steering_rad, double position_x_m, double width_m) {
  return std::string("<") + element + " maxSteering=\"" + Num(max_steering_rad) + "\" wheelDiameter=\"0.6\" trackWidth=\"" +
         Num(0.85 * width_m) + "\" positionX=\"" + Num(position_x_m) + "\" positionZ=\"0.3\"/>";
}

std::string Entities(const Scenario& s) {
  const KinematicLimits& lim = s.game.limits;
  std::string out = "  <Entities>\n";
  for (const VehicleDef& v : s.vehicles) {
    out += "    <ScenarioObject name=\"" + EntityName(v) + "\">\n"
           "      <Vehicle name=\"" + Escaped(v.name.empty() ? EntityName(v) : v.name) + "\" vehicleCategory=\"car\">\n"
           "        <BoundingBox><Center x=\"0\" y=\"0\" z=\"0.75\"/><Dimensions width=\"" + Num(v.width_m) +
           "\" length=\"" + Num(v.length_m) + "\" height=\"1.5\"/></BoundingBox>\n"
           "        <Performance maxSpeed=\"" + Num(lim.max_speed_mps) + "\" maxAcceleration=\"" + Num(lim.max_accel_mps2) +
           "\" maxDeceleration=\"" + Num(lim.max_accel_mps2) + "\"/>\n"
           "        <Axles>" + Axle("FrontAxle", 0.5, 0.3 * v.length_m, v.width_m) +
           Axle("RearAxle", 0.0, -0.3 * v.length_m, v.width_m) + "</Axles>\n"
           "        <Properties><Property name=\"gdch:model\" value=\"" + Escaped(v.model) +
           "\"/><Property name=\"gdch:gamma\" value=\"" + Num(v.gamma) + "\"/></Properties>\n"
           "      </Vehicle>\n"
           "    </ScenarioObject>\n";
  }
  return out + "  </Entities>\n";
}

std::string ManeuverGroup(const VehicleDef& v, const std::vector<TrackSample>& motion) {
  const std::string name = EntityName(v);
  std::string out = "        <ManeuverGroup maximumExecutionCount=\"1\" name=\"" + name + " plays\">\n"
                    "          <Actors selectTriggeringEntities=\"false\"><EntityRef entityRef=\"" + name + "\"/></Actors>\n"
                    "          <Maneuver name=\"" + name + " played\">\n"
                    "            <Event name=\"" + name + " follows\" priority=\"overwrite\">\n"
                    "              <Action name=\"" + name + " trajectory\"><PrivateAction><RoutingAction><FollowTrajectoryAction>\n"
                    "                <Trajectory name=\"" + name + " played\" closed=\"false\"><Shape><Polyline>\n";
  for (const TrackSample& x : motion)
    out += "                  <Vertex time=\"" + Num(x.t_s) + "\">" + WorldPosition(x) + "</Vertex>\n";
  out += "                </Polyline></Shape></Trajectory>\n"
         "                <TimeReference><Timing domainAbsoluteRelative=\"absolute\" scale=\"1\" offset=\"0\"/></TimeReference>\n"
         "                <TrajectoryFollowingMode followingMode=\"position\"/>\n"
         "              </FollowTrajectoryAction></RoutingAction></PrivateAction></Action>\n" +
         TimeTrigger("StartTrigger", name + " at start", 0.0, "              ") +
         "            </Event>\n"
         "          </Maneuver>\n"
         "        </ManeuverGroup>\n";
  return out;
}

}  // namespace

std::string OpenScenarioXml(const GameTree& tree, const SimulationResult& result, size_t outcome,
                            const std::string& date) {
  if (outcome >= result.outcomes.size())
    throw std::out_of_range("outcome " + std::to_string(outcome) + " of " + std::to_string(result.outcomes.size()));
  const Scenario& s = tree.scenario();
  const RolloutOutcome& o = result.outcomes[outcome];
  std::vector<std::vector<TrackSample>> motion;
  for (int i = 0; i < tree.vehicle_count(); ++i) motion.push_back(OutcomeMotion(tree, o, i));
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSCENARIO>\n";
  out += "  <FileHeader revMajor=\"1\" revMinor=\"2\" date=\"" + Escaped(date) + "\" description=\"" +
         Escaped(s.name + ": outcome " + std::to_string(outcome) + " (weight " + Num(o.weight) + ") " +
                 ManeuverText(s, o) + (o.crash ? ", crash" : "")) +
         "\" author=\"gdch " GDCH_VERSION_STRING "\"/>\n";
  out += "  <CatalogLocations/>\n  <RoadNetwork/>\n";
  out += Entities(s);
  out += "  <Storyboard>\n    <Init><Actions>\n";
  for (size_t i = 0; i < s.vehicles.size(); ++i)
    out += "      <Private entityRef=\"" + EntityName(s.vehicles[i]) + "\"><PrivateAction><TeleportAction>" +
           WorldPosition(motion[i].front()) + "</TeleportAction></PrivateAction></Private>\n";
  out += "    </Actions></Init>\n    <Story name=\"gdch\">\n      <Act name=\"the game played\">\n";
  for (size_t i = 0; i < s.vehicles.size(); ++i) out += ManeuverGroup(s.vehicles[i], motion[i]);
  out += TimeTrigger("StartTrigger", "at start", 0.0, "        ");
  out += "      </Act>\n    </Story>\n";
  out += TimeTrigger("StopTrigger", "horizon", s.game.dt_h_s, "    ");
  out += "  </Storyboard>\n</OpenSCENARIO>\n";
  return out;
}

}  // namespace gdch
