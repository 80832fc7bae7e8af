// Studio scripts: a list of UI actions replayed for automated tests and demos
// (`gdch-studio --script FILE`). One action per line; '#' starts a comment:
//   select ID | set POINTER VALUE | move ID S_M | model ID NAME | gamma ID GAMMA |
//   add PATH S_M | delete ID | undo | redo | solve | step N | save PATH |
//   screenshot PATH | export PATH.svg|PATH.png | frames N | open PANEL | recover | quit |
//   import FILE.xml (CommonRoad, as File > Import) | exchange PATH.xosc|PATH.xodr|PATH.xml
//   (File > Export played game) | estimate PATH (an estimate.json or its folder, opened in
//   the Population panel)
// (open expands a panel: Scene, Inspector, Game, Tree, Beliefs, History, Utilities,
// Sweep, Population, Road.)
// Vehicles are named by id, as in the scenario file.
#pragma once

#include <string>
#include <vector>

#include "app/studio/app_state.h"

namespace gdch::studio {

struct ScriptAction {
  int line = 0;
  std::string verb;
  std::vector<std::string> args;
};

/// Parses a script; throws InputError "NAME: line L: ..." for an unknown action, a wrong
/// number of arguments or a malformed number.
std::vector<ScriptAction> ParseScript(const std::string& text, const std::string& name);

/// Carries out an action on the state; the window-side actions (screenshot, export, frames, open,
/// estimate, recover, quit) are the caller's. `solve` waits for the solve to finish. Returns "" or what went
/// wrong.
std::string RunScriptAction(AppState& state, const ScriptAction& action);

}  // namespace gdch::studio
