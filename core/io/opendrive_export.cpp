#include "core/io/opendrive_export.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/version.h"
#include "core/geom/plan_curve.h"
#include "core/io/xml_text.h"
#include "core/road/lane_graph.h"

namespace gdch {

namespace {

constexpr int kFirstJunctionId = 1000;

std::string RoadId(int lane) { return std::to_string(lane + 1); }

// the junction's intersection box, else a numbered name
std::string JunctionName(const Road& road, const LaneGraph& g, int j) {
  return g.junction_box[j] >= 0 ? road.boxes[g.junction_box[j]].id : "junction " + std::to_string(j + 1);
}

// [SECTION] a road's parts

std::string LinkElement(const char* element, const LaneGraph& g, int lane,
                        const std::vector<int>& neighbours, const char* contact) {
  if (neighbours.empty()) return "";
  const int other = neighbours.front();
  // a road that meets a junction links to the junction, not to one of its connecting roads
  if (!g.connector[lane] && g.connector[other])
    return std::string("<") + element + " elementType=\"junction\" elementId=\"" +
           std::to_string(kFirstJunctionId + g.junction[other]) + "\"/>";
  return std::string("<") + element + " elementType=\"road\" elementId=\"" + RoadId(other) + "\" contactPoint=\"" +
         contact + "\"/>";
}

// the lane's link to the lanes of linked roads (not to junctions: their connections say it)
std::string LaneLink(const LaneGraph& g, int lane) {
  std::string out;
  const auto linked = [&](const std::vector<int>& n) { return !n.empty() && !(!g.connector[lane] && g.connector[n[0]]); };
  if (linked(g.predecessors[lane])) out += "<predecessor id=\"-1\"/>";
  if (linked(g.successors[lane])) out += "<successor id=\"-1\"/>";
  return out.empty() ? "" : "<link>" + out + "</link>";
}

std::string PlanView(const std::vector<CurvePiece>& pieces) {
  std::string out = "    <planView>\n";
  double s = 0.0;
  for (const CurvePiece& p : pieces) {
    out += "      <geometry s=\"" + XmlNumber(s) + "\" x=\"" + XmlNumber(p.start.x()) + "\" y=\"" +
           XmlNumber(p.start.y()) + "\" hdg=\"" + XmlNumber(p.heading_rad) + "\" length=\"" + XmlNumber(p.length_m) +
           "\">" + (p.curvature_per_m == 0.0 ? "<line/>" : "<arc curvature=\"" + XmlNumber(p.curvature_per_m) + "\"/>") +
           "</geometry>\n";
    s += p.length_m;
  }
  return out + "    </planView>\n";
}

std::string RoadElement(const Road& road, const LaneGraph& g, int i) {
  const Lane& lane = road.lanes[i];
  const std::vector<CurvePiece> pieces = FitPlanCurve(lane.centreline, kOpenDriveFitTolerance_m);
  double length = 0.0;
  for (const CurvePiece& p : pieces) length += p.length_m;
  const std::string junction = g.connector[i] ? std::to_string(kFirstJunctionId + g.junction[i]) : "-1";
  std::string link = LinkElement("predecessor", g, i, g.predecessors[i], "end") +
                     LinkElement("successor", g, i, g.successors[i], "start");
  std::string out = "  <road name=\"" + XmlEscaped(lane.id) + "\" length=\"" + XmlNumber(length) + "\" id=\"" +
                    RoadId(i) + "\" junction=\"" + junction + "\" rule=\"RHT\">\n";
  if (!link.empty()) out += "    <link>" + link + "</link>\n";
  out += PlanView(pieces);
  const std::string w = XmlNumber(lane.width_m);
  out += "    <lanes>\n"
         "      <laneOffset s=\"0\" a=\"" + XmlNumber(0.5 * lane.width_m) + "\" b=\"0\" c=\"0\" d=\"0\"/>\n"
         "      <laneSection s=\"0\">\n"
         "        <center><lane id=\"0\" type=\"none\" level=\"false\"/></center>\n"
         "        <right><lane id=\"-1\" type=\"driving\" level=\"false\">" + LaneLink(g, i) +
         "<width sOffset=\"0\" a=\"" + w + "\" b=\"0\" c=\"0\" d=\"0\"/></lane></right>\n"
         "      </laneSection>\n"
         "    </lanes>\n"
         "  </road>\n";
  return out;
}

// [SECTION] junctions

std::string JunctionElement(const Road& road, const LaneGraph& g, int j) {
  std::string out = "  <junction name=\"" + XmlEscaped(JunctionName(road, g, j)) + "\" id=\"" +
                    std::to_string(kFirstJunctionId + j) + "\" type=\"default\">\n";
  int connection = 0;
  for (size_t i = 0; i < road.lanes.size(); ++i) {
    if (g.junction[i] != j) continue;
    for (int incoming : g.predecessors[i]) {
      if (g.connector[incoming]) continue;
      out += "    <connection id=\"" + std::to_string(connection++) + "\" incomingRoad=\"" + RoadId(incoming) +
             "\" connectingRoad=\"" + RoadId(static_cast<int>(i)) +
             "\" contactPoint=\"start\"><laneLink from=\"-1\" to=\"-1\"/></connection>\n";
    }
  }
  return out + "  </junction>\n";
}

// the header's bounding box: every lane's points widened by half its width
std::string Extent(const Road& road) {
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (const Lane& l : road.lanes)
    for (const Vec2& p : l.centreline) {
      lo_x = std::min(lo_x, p.x() - 0.5 * l.width_m), hi_x = std::max(hi_x, p.x() + 0.5 * l.width_m);
      lo_y = std::min(lo_y, p.y() - 0.5 * l.width_m), hi_y = std::max(hi_y, p.y() + 0.5 * l.width_m);
    }
  if (!(lo_x <= hi_x)) return "";
  return " north=\"" + XmlNumber(hi_y) + "\" south=\"" + XmlNumber(lo_y) + "\" east=\"" + XmlNumber(hi_x) + "\" west=\"" +
         XmlNumber(lo_x) + "\"";
}

}  // namespace

std::string OpenDriveXml(const Road& road, const std::string& name, const std::string& date) {
  const LaneGraph g = BuildLaneGraph(road);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<OpenDRIVE>\n";
  out += "  <header revMajor=\"1\" revMinor=\"6\" name=\"" + XmlEscaped(name) + "\" version=\"1\" date=\"" +
         XmlEscaped(date) + "\"" + Extent(road) + " vendor=\"gdch " GDCH_VERSION_STRING "\"/>\n";
  for (size_t i = 0; i < road.lanes.size(); ++i) out += RoadElement(road, g, static_cast<int>(i));
  for (int j = 0; j < g.junction_count; ++j) out += JunctionElement(road, g, j);
  return out + "</OpenDRIVE>\n";
}

}  // namespace gdch
