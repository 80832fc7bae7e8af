// The lane graph of the road templates: connectors are exactly the junction's connecting
// lanes, in one junction, and successors meet where the lanes do.
#include <doctest/doctest.h>

#include <string>

#include "core/road/lane_graph.h"
#include "core/road/road_templates.h"

using namespace gdch;

namespace {
bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

TEST_CASE("LaneGraph: a four-way intersection's connectors form one junction") {
  for (int lanes : {1, 2}) {
    FourWayParams p;
    p.lanes_per_direction = lanes;
    const Road road = FourWayIntersection(p);
    const LaneGraph g = BuildLaneGraph(road);
    CHECK(g.junction_count == 1);
    REQUIRE(g.junction_box.size() == 1);
    CHECK(road.boxes[g.junction_box[0]].id == "box");
    for (size_t i = 0; i < road.lanes.size(); ++i) {
      const std::string& id = road.lanes[i].id;
      CAPTURE(id);
      CHECK(g.connector[i] == EndsWith(id, "_conn"));
      CHECK((g.junction[i] == 0) == g.connector[i]);
      for (int s : g.successors[i])
        CHECK((road.lanes[i].centreline.back() - road.lanes[s].centreline.front()).norm() <= kLaneJoinTolerance_m);
      // an approach lane reaches the through, left and right connectors of its direction
      if (EndsWith(id, "_in_0")) CHECK(g.successors[i].size() == (lanes == 1 ? 3u : 2u));
      if (g.connector[i]) {
        CHECK(g.predecessors[i].size() == 1);
        CHECK(g.successors[i].size() == 1);
      }
    }
  }
}

TEST_CASE("LaneGraph: a chain of lanes without forks has no junction") {
  const Road road = MergeTurnLane(MergeTurnLaneParams{});
  const LaneGraph g = BuildLaneGraph(road);
  CHECK(g.junction_count == 0);
  CHECK(g.junction_box.empty());
  size_t links = 0;
  for (size_t i = 0; i < road.lanes.size(); ++i) {
    CHECK(!g.connector[i]);
    links += g.successors[i].size();
  }
  CHECK(links == 3);  // turn -> turn_conn -> exit_west, through -> exit_north
}
