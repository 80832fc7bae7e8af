#include "core/road/road.h"

#include <cstdio>

#include "core/base/input_error.h"

namespace gdch {

const Lane* Road::FindLane(const std::string& id) const {
  for (const Lane& l : lanes)
    if (l.id == id) return &l;
  return nullptr;
}

const PathDef* Road::FindPath(const std::string& id) const {
  for (const PathDef& p : paths)
    if (p.id == id) return &p;
  return nullptr;
}

const IntersectionBox* Road::FindBox(const std::string& id) const {
  for (const IntersectionBox& b : boxes)
    if (b.id == id) return &b;
  return nullptr;
}

const char* PathKindName(PathKind kind) {
  switch (kind) {
    case PathKind::kThrough: return "through";
    case PathKind::kLeftTurn: return "left_turn";
    case PathKind::kRightTurn: return "right_turn";
    case PathKind::kMerge: return "merge";
    case PathKind::kExit: return "exit";
  }
  return "through";
}

bool ParsePathKind(const std::string& name, PathKind* kind) {
  for (PathKind k : {PathKind::kThrough, PathKind::kLeftTurn, PathKind::kRightTurn, PathKind::kMerge,
                     PathKind::kExit}) {
    if (name == PathKindName(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

SpeedRange DefaultProceedSpeeds(PathKind kind) {
  switch (kind) {
    case PathKind::kLeftTurn: return {0.5, 12.0};
    case PathKind::kRightTurn: return {0.5, 8.0};
    case PathKind::kExit: return {8.0, 18.0};
    case PathKind::kThrough:
    case PathKind::kMerge: return {5.0, 18.0};
  }
  return {5.0, 18.0};
}

std::vector<Vec2> PathPolyline(const Road& road, const PathDef& def, const std::string& pointer) {
  if (!def.points.empty()) return def.points;
  std::vector<Vec2> out;
  for (size_t k = 0; k < def.lanes.size(); ++k) {
    const Lane* lane = road.FindLane(def.lanes[k]);
    const std::string here = pointer + "/lanes/" + std::to_string(k);
    if (!lane) throw InputError(here, "unknown lane \"" + def.lanes[k] + "\"");
    if (lane->centreline.empty()) continue;
    size_t first = 0;
    if (!out.empty()) {
      const double gap = (lane->centreline.front() - out.back()).norm();
      if (gap > 1.0) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "lane \"%s\" starts %.2f m from the end of the previous lane (at most 1 m allowed)",
                      lane->id.c_str(), gap);
        throw InputError(here, buf);
      }
      if (gap < 1e-6) first = 1;
    }
    out.insert(out.end(), lane->centreline.begin() + first, lane->centreline.end());
  }
  return out;
}

}  // namespace gdch
