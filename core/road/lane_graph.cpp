#include "core/road/lane_graph.h"

#include <functional>
#include <numeric>

#include "core/geom/polyline.h"

namespace gdch {

namespace {

bool Joins(const Lane& from, const Lane& to) {
  return from.centreline.size() >= 2 && to.centreline.size() >= 2 &&
         (from.centreline.back() - to.centreline.front()).norm() <= kLaneJoinTolerance_m;
}

}  // namespace

Road WithPathLanes(const Road& road, double width_m) {
  if (!road.lanes.empty()) return road;
  Road out = road;
  for (const PathDef& p : road.paths)
    if (p.points.size() >= 2) out.lanes.push_back({p.id, p.points, width_m});
  return out;
}

LaneGraph BuildLaneGraph(const Road& road) {
  const int n = static_cast<int>(road.lanes.size());
  LaneGraph g;
  g.successors.assign(n, {});
  g.predecessors.assign(n, {});
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (a != b && Joins(road.lanes[a], road.lanes[b])) {
        g.successors[a].push_back(b);
        g.predecessors[b].push_back(a);
      }
  // a connector starts at a fork (one of several successors) or ends at a merge
  g.connector.assign(n, false);
  for (int i = 0; i < n; ++i) {
    for (int p : g.predecessors[i])
      if (g.successors[p].size() > 1) g.connector[i] = true;
    for (int s : g.successors[i])
      if (g.predecessors[s].size() > 1) g.connector[i] = true;
  }
  // junctions: connectors joined through a shared neighbour (union-find)
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  for (int i = 0; i < n; ++i) {
    if (!g.connector[i]) continue;
    for (const std::vector<int>* side : {&g.predecessors[i], &g.successors[i]})
      for (int neighbour : *side) {
        const std::vector<int>& shared = side == &g.predecessors[i] ? g.successors[neighbour] : g.predecessors[neighbour];
        for (int j : shared)
          if (g.connector[j]) parent[root(j)] = root(i);
      }
  }
  // and connectors inside one intersection box (the first box that holds a connector's middle)
  std::vector<int> box_of(n, -1);
  for (size_t b = 0; b < road.boxes.size(); ++b) {
    int first = -1;
    for (int i = 0; i < n; ++i) {
      if (!g.connector[i] || box_of[i] >= 0) continue;
      const std::vector<Vec2>& c = road.lanes[i].centreline;
      if (!PointInPolygon(c[c.size() / 2], road.boxes[b].polygon)) continue;
      box_of[i] = static_cast<int>(b);
      if (first < 0) first = i;
      else parent[root(i)] = root(first);
    }
  }
  g.junction.assign(n, -1);
  std::vector<int> id_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!g.connector[i]) continue;
    int& id = id_of_root[root(i)];
    if (id < 0) {
      id = g.junction_count++;
      g.junction_box.push_back(-1);
    }
    g.junction[i] = id;
    if (box_of[i] >= 0) g.junction_box[id] = box_of[i];
  }
  return g;
}

}  // namespace gdch
