// Writing a played game or a road in the exchange formats, as the CLI's export and the
// studio's File > Export do: the files, their names and their headers in one place.
#pragma once

#include <string>
#include <vector>

#include "core/road/road.h"
#include "core/sim/rollout.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// The formats gdch writes.
enum class ExchangeFormat {
  kOpenScenario,  // .xosc, with its road as .xodr beside it
  kOpenDrive,     // .xodr: the road alone
  kCommonRoad,    // .xml: CommonRoad 2020a
};

/// Parses "xosc", "xodr" or "commonroad"; false otherwise.
bool ParseExchangeFormat(const std::string& name, ExchangeFormat* format);

/// The format a file name asks for by its extension (.xosc, .xodr, .xml); false otherwise.
bool ExchangeFormatOfPath(const std::string& path, ExchangeFormat* format);

/// `path` with its extension (if any) replaced by `extension` (".xodr").
std::string WithExtension(const std::string& path, const std::string& extension);

/// Writes `tree`'s scenario playing `sim`'s outcome `outcome` to `out` as OpenSCENARIO (and
/// its road to `out` with .xodr, which it references) or CommonRoad; `source` names the
/// scenario in CommonRoad's header. A road without lanes (a game extracted from recorded
/// traffic) is written with its paths as lanes (WithPathLanes). Returns the files written, the main one first. Each file is
/// written atomically; the headers carry the current UTC date. Throws std::invalid_argument
/// for kOpenDrive (use WriteRoadFile), an OpenSCENARIO `out` ending in .xodr, or an outcome the
/// result does not have; std::runtime_error when a file cannot be written.
std::vector<std::string> WritePlayedGame(const GameTree& tree, const SimulationResult& sim, size_t outcome,
                                         ExchangeFormat format, const std::string& out, const std::string& source);

/// Writes `road` (WithPathLanes) as OpenDRIVE 1.6 to `out`, its header named `name`.
void WriteRoadFile(const Road& road, const std::string& name, const std::string& out);

}  // namespace gdch
