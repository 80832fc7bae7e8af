#include "app/studio/studio_script.h"

#include <cmath>
#include <map>
#include <sstream>

#include "app/studio/document_exchange.h"
#include "app/studio/document_guard.h"
#include "core/base/input_error.h"

namespace gdch::studio {

namespace {

// how many arguments each action takes
const std::map<std::string, int>& Arity() {
  static const std::map<std::string, int> arity = {
      {"select", 1},     {"set", 2},    {"move", 2}, {"model", 2}, {"gamma", 2},  {"add", 2},
      {"delete", 1},     {"undo", 0},   {"redo", 0}, {"solve", 0}, {"step", 1},   {"save", 1},
      {"screenshot", 1}, {"frames", 1}, {"quit", 0}, {"open", 1},  {"export", 1}, {"recover", 0},
      {"interactive", 0}, {"time", 1}, {"import", 1}, {"exchange", 1},
      {"estimate", 1}};
  return arity;
}

bool ToNumber(const std::string& text, double* value) {
  std::istringstream in(text);
  in >> *value;
  return in && in.eof() && std::isfinite(*value);
}

int VehicleIndex(const AppState& state, const std::string& id_text) {
  double id = 0;
  if (!ToNumber(id_text, &id)) return -1;
  for (size_t k = 0; k < state.scenario().vehicles.size(); ++k)
    if (state.scenario().vehicles[k].id == id) return static_cast<int>(k);
  return -1;
}

}  // namespace

std::vector<ScriptAction> ParseScript(const std::string& text, const std::string& name) {
  std::vector<ScriptAction> actions;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    ScriptAction a;
    a.line = number;
    if (!(words >> a.verb)) continue;
    for (std::string w; words >> w;) a.args.push_back(w);
    const std::string where = name + ": line " + std::to_string(number);
    const auto it = Arity().find(a.verb);
    if (it == Arity().end()) {
      std::string known;
      for (const auto& [verb, n] : Arity()) known += (known.empty() ? "" : ", ") + verb;
      throw InputError(where, "unknown action \"" + a.verb + "\" (actions: " + known + ")");
    }
    if (static_cast<int>(a.args.size()) != it->second)
      throw InputError(where, a.verb + " takes " + std::to_string(it->second) +
                                  " argument(s), got " + std::to_string(a.args.size()));
    // numbers where numbers are due
    auto number_at = [&](size_t k) {
      double v = 0;
      if (!ToNumber(a.args[k], &v))
        throw InputError(where, a.verb + ": expected a number, got \"" + a.args[k] + "\"");
    };
    if (a.verb == "time") number_at(0);
    if (a.verb == "select" || a.verb == "delete" || a.verb == "step" || a.verb == "frames")
      number_at(0);
    if (a.verb == "set" || a.verb == "add") number_at(1);
    if (a.verb == "move" || a.verb == "gamma") {
      number_at(0);
      number_at(1);
    }
    if (a.verb == "model") number_at(0);
    actions.push_back(std::move(a));
  }
  return actions;
}

std::string RunScriptAction(AppState& state, const ScriptAction& a) {
  double x = 0;
  auto vehicle = [&](const std::string& id) {
    const int k = VehicleIndex(state, id);
    if (k < 0) throw std::runtime_error("no vehicle with id " + id);
    return k;
  };
  try {
    if (a.verb == "select") {
      state.selected = vehicle(a.args[0]);
    } else if (a.verb == "set") {
      ToNumber(a.args[1], &x);
      return state.SetNumber(a.args[0], x);
    } else if (a.verb == "move") {
      ToNumber(a.args[1], &x);
      const std::string e = state.MoveVehicle(vehicle(a.args[0]), x);
      state.SealHistory();
      return e;
    } else if (a.verb == "model") {
      return state.SetModel(vehicle(a.args[0]), a.args[1]);
    } else if (a.verb == "gamma") {
      ToNumber(a.args[1], &x);
      const std::string e = state.SetGamma(vehicle(a.args[0]), x);
      state.SealHistory();
      return e;
    } else if (a.verb == "add") {
      ToNumber(a.args[1], &x);
      return state.AddVehicle(a.args[0], x);
    } else if (a.verb == "delete") {
      return state.DeleteVehicle(vehicle(a.args[0]));
    } else if (a.verb == "undo") {
      state.Undo();
    } else if (a.verb == "redo") {
      state.Redo();
    } else if (a.verb == "solve") {
      state.StartSolve();
      state.solve_job().Wait();
      if (!state.solve_job().error().empty()) return "solve: " + state.solve_job().error();
    } else if (a.verb == "step") {
      ToNumber(a.args[0], &x);
      if (!state.Step(static_cast<int>(x)))
        return "step: cannot move " + a.args[0] + " level(s) from level " +
               std::to_string(state.cursor.level);
    } else if (a.verb == "save") {
      state.Save(a.args[0]);
    } else if (a.verb == "import") {
      // what File > Import CommonRoad does with its default choice (every vehicle at step 0)
      CarryOut(state, {DocumentAction::Kind::kImport, a.args[0]});
    } else if (a.verb == "exchange") {
      ExportDocument(state, a.args[0]);
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace gdch::studio
