#include "core/io/openscenario_export.h"

#include <stdexcept>

#include "core/base/version.h"
#include "core/io/xml_text.h"

namespace gdch {

namespace {

std::string WorldPosition(const TrackSample& s) {
  return "<Position><WorldPosition x=\"" + XmlNumber(s.x_m) + "\" y=\"" + XmlNumber(s.y_m) + "\" z=\"0\" h=\"" + XmlNumber(s.heading_rad) +
         "\"/></Position>";
}

// a trigger that fires once simulation time reaches t [s]
std::string TimeTrigger(const char* element, const std::string& name, double t_s, const std::string& indent) {
  return indent + "<" + element + "><ConditionGroup><Condition name=\"" + name +
         "\" delay=\"0\" conditionEdge=\"" + (t_s > 0 ? "rising" : "none") +
         "\"><ByValueCondition><SimulationTimeCondition value=\"" + XmlNumber(t_s) +
         "\" rule=\"greaterOrEqual\"/></ByValueCondition></Condition></ConditionGroup></" + element + ">\n";
}

std::string EntityName(const VehicleDef& v) { return "V" + std::to_string(v.id); }

// [SECTION] the document's parts

// a nominal axle (OpenSCENARIO requires two; gdch's vehicles have none): 0.6 m wheels,
// the track 85 % of the width, `position_x` from the footprint's centre [m]
std::string Axle(const char* element, double max_steering_rad, double position_x_m, double width_m) {
  return std::string("<") + element + " maxSteering=\"" + XmlNumber(max_steering_rad) + "\" wheelDiameter=\"0.6\" trackWidth=\"" +
         XmlNumber(0.85 * width_m) + "\" positionX=\"" + XmlNumber(position_x_m) + "\" positionZ=\"0.3\"/>";
}

std::string Entities(const Scenario& s) {
  const KinematicLimits& lim = s.game.limits;
  std::string out = "  <Entities>\n";
  for (const VehicleDef& v : s.vehicles) {
    out += "    <ScenarioObject name=\"" + EntityName(v) + "\">\n"
           "      <Vehicle name=\"" + XmlEscaped(v.name.empty() ? EntityName(v) : v.name) + "\" vehicleCategory=\"car\">\n"
           "        <BoundingBox><Center x=\"0\" y=\"0\" z=\"0.75\"/><Dimensions width=\"" + XmlNumber(v.width_m) +
           "\" length=\"" + XmlNumber(v.length_m) + "\" height=\"1.5\"/></BoundingBox>\n"
           "        <Performance maxSpeed=\"" + XmlNumber(lim.max_speed_mps) + "\" maxAcceleration=\"" + XmlNumber(lim.max_accel_mps2) +
           "\" maxDeceleration=\"" + XmlNumber(lim.max_accel_mps2) + "\"/>\n"
           "        <Axles>" + Axle("FrontAxle", 0.5, 0.3 * v.length_m, v.width_m) +
           Axle("RearAxle", 0.0, -0.3 * v.length_m, v.width_m) + "</Axles>\n"
           "        <Properties><Property name=\"gdch:model\" value=\"" + XmlEscaped(v.model) +
           "\"/><Property name=\"gdch:gamma\" value=\"" + XmlNumber(v.gamma) + "\"/></Properties>\n"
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
    out += "                  <Vertex time=\"" + XmlNumber(x.t_s) + "\">" + WorldPosition(x) + "</Vertex>\n";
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
                            const std::string& date, const std::string& road_file) {
  if (outcome >= result.outcomes.size())
    throw std::out_of_range("outcome " + std::to_string(outcome) + " of " + std::to_string(result.outcomes.size()));
  const Scenario& s = tree.scenario();
  const RolloutOutcome& o = result.outcomes[outcome];
  std::vector<std::vector<TrackSample>> motion;
  for (int i = 0; i < tree.vehicle_count(); ++i) motion.push_back(OutcomeMotion(tree, o, i));
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenSCENARIO>\n";
  out += "  <FileHeader revMajor=\"1\" revMinor=\"2\" date=\"" + XmlEscaped(date) + "\" description=\"" +
         XmlEscaped(s.name + ": outcome " + std::to_string(outcome) + " (weight " + XmlNumber(o.weight) + ") " +
                 ManeuverText(s, o) + (o.crash ? ", crash" : "")) +
         "\" author=\"gdch " GDCH_VERSION_STRING "\"/>\n";
  out += "  <CatalogLocations/>\n";
  out += road_file.empty() ? "  <RoadNetwork/>\n"
                           : "  <RoadNetwork><LogicFile filepath=\"" + XmlEscaped(road_file) + "\"/></RoadNetwork>\n";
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
