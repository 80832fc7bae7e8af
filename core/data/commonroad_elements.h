// The elements of a CommonRoad document (2020a, 2018b) that both of gdch's CommonRoad readers
// take: the root, points, and a vehicle obstacle with its shape and states. Errors are
// InputErrors located "NAME: line L: /commonRoad/...".
#pragma once

#include <pugixml.hpp>

#include <string>

#include "core/data/recording.h"
#include "core/data/xml_place.h"
#include "core/geom/vec2.h"

namespace gdch {

/// The root of a CommonRoad document, parsed from `text` into `doc`: the <commonRoad> element,
/// its version (2020a or 2018b) and its time step [s]. InputError for malformed XML, another
/// root, another version or a time step that is not a positive number.
struct CommonRoadRoot {
  pugi::xml_node node;
  std::string version;
  double time_step_s = 0.0;
};
CommonRoadRoot ReadCommonRoadRoot(const XmlPlace& at, const std::string& text, pugi::xml_document* doc);

/// CommonRoad obstacle types gdch takes as vehicles: car, truck, bus, taxi, priorityVehicle.
bool IsCommonRoadVehicleType(const std::string& type);

/// True for a 2020a <dynamicObstacle> or a 2018b <obstacle> whose role is dynamic.
bool IsCommonRoadDynamicObstacle(const pugi::xml_node& node);

/// A <point>'s x and y [m]; InputError for a number that is not finite or a coordinate beyond
/// the engine's bounds (1000 km).
Vec2 ReadCommonRoadPoint(const XmlPlace& at, const pugi::xml_node& point);

/// A vehicle obstacle as a track: its id, type (as agent_class), one <rectangle> as its
/// footprint (positive length and width) and its states (initialState, then the trajectory's),
/// each an exact point, orientation, whole time step (t_s = step * dt_s) and velocity (>= 0),
/// with the acceleration when given (`has_accel` is cleared when a state has none). A time step
/// given twice is refused at its state.
RecordedTrack ReadCommonRoadVehicle(const XmlPlace& at, const pugi::xml_node& obstacle, double dt_s, bool* has_accel);

/// The whole text of a file; InputError "PATH: cannot be read" when it cannot be opened.
std::string ReadCommonRoadText(const std::string& path);

}  // namespace gdch
