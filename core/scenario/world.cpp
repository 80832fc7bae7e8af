#include "core/scenario/world.h"

#include <algorithm>
#include <stdexcept>

#include "core/base/input_error.h"
#include "core/geom/polyline.h"

namespace gdch {

World::World(const Road& road) : road_(road) {
  // lanes first, so that a degenerate lane is reported at the lane rather than at its path
  for (size_t k = 0; k < road_.lanes.size(); ++k) {
    try {
      Path check(road_.lanes[k].centreline);
    } catch (const std::invalid_argument& e) {
      throw InputError("/road/lanes/" + std::to_string(k) + "/centreline", std::string("degenerate centreline: ") + e.what());
    }
  }
  for (size_t k = 0; k < road_.paths.size(); ++k) {
    const std::string ptr = "/road/paths/" + std::to_string(k);
    const PathDef& def = road_.paths[k];
    std::vector<Vec2> polyline = PathPolyline(road_, def, ptr);
    try {
      paths_.emplace_back(polyline);
    } catch (const std::invalid_argument& e) {
      throw InputError(ptr + (def.points.empty() ? "/lanes" : "/points"), std::string("degenerate path: ") + e.what());
    }
    const Path& path = paths_.back();

    // stop candidates: explicit, else stop lines, else box entries
    std::vector<double> stops;
    if (def.stop_s_m) {
      stops.push_back(*def.stop_s_m);
    } else {
      for (const StopLine& line : road_.stop_lines)
        for (double s : path.Crossings(line.from, line.to)) stops.push_back(s);
      if (stops.empty()) {
        for (const IntersectionBox& box : road_.boxes) {
          const size_t n = box.polygon.size();
          for (size_t i = 0; i < n; ++i) {
            for (double s : path.Crossings(box.polygon[i], box.polygon[(i + 1) % n])) {
              // an entry: just before is outside, just after is inside
              const bool before_in = PointInPolygon(path.PoseAt(s - 0.05).position, box.polygon);
              const bool after_in = PointInPolygon(path.PoseAt(s + 0.05).position, box.polygon);
              if (!before_in && after_in) stops.push_back(s);
            }
          }
        }
      }
    }
    std::sort(stops.begin(), stops.end());
    stops_.push_back(stops);
  }
}

int World::PathIndex(const std::string& id) const {
  for (size_t k = 0; k < road_.paths.size(); ++k)
    if (road_.paths[k].id == id) return static_cast<int>(k);
  return -1;
}

std::optional<double> World::StopCentreAhead(int path_index, double s_m, double half_length_m) const {
  for (double c : stops_[path_index]) {
    if (c - half_length_m > s_m + 0.05) return c - half_length_m;
  }
  return std::nullopt;
}

Footprint World::FootprintAt(int path_index, double s_m, double length_m, double width_m) const {
  const PathPose pose = paths_[path_index].PoseAt(s_m);
  return Footprint{pose.position, pose.heading_rad, length_m, width_m};
}

double ProgressLength(const PathDef& path, const ProgressConfig& progress) {
  if (path.progress_length_m) return *path.progress_length_m;
  const bool turning = path.kind == PathKind::kLeftTurn || path.kind == PathKind::kRightTurn;
  return turning ? progress.turning_length_m : progress.through_length_m;
}

}  // namespace gdch
