#include "app/studio/document_exchange.h"

#include <stdexcept>

#include "core/io/exchange_files.h"

namespace gdch::studio {

std::string ExportDocument(const AppState& state, const std::string& path) {
  ExchangeFormat format;
  if (!ExchangeFormatOfPath(path, &format))
    throw std::runtime_error(path + ": export writes .xosc (OpenSCENARIO), .xodr (OpenDRIVE) or .xml (CommonRoad)");
  if (format == ExchangeFormat::kOpenDrive) {
    WriteRoadFile(state.scenario().road, state.scenario().name, path);
    return "wrote " + path + " (" + std::to_string(state.scenario().road.lanes.size()) + " lanes)";
  }
  const SolveOutput* solved = state.Solved();
  if (!solved) throw std::runtime_error("the game is not solved for the document as it is: solve it (F5), then export");
  const SimulationResult sim = Simulate(*solved->session, solved->assignment, solved->types, RolloutOptions{});
  if (sim.outcomes.empty()) throw std::runtime_error("the game has no outcome to export");
  const std::string source = state.file_path().empty() ? state.scenario().name : state.file_path();
  const std::vector<std::string> files = WritePlayedGame(*solved->tree, sim, sim.most_probable, format, path, source);
  std::string message = "wrote " + files[0] + " (the most probable outcome: " +
                        ManeuverText(solved->scenario, sim.outcomes[sim.most_probable]) + ")";
  if (files.size() > 1) message += " and its road " + files[1];
  return message;
}

}  // namespace gdch::studio
