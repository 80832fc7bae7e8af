#include "app/studio/document_guard.h"

#include <filesystem>

#include "core/io/scenario_json.h"
#include "core/scenario/scenario_templates.h"

namespace gdch::studio {

std::string DocumentAction::Describe() const {
  switch (kind) {
    case Kind::kNewFromTemplate:
      return "start a new " + argument + " scenario";
    case Kind::kOpen:
      return "open " + std::filesystem::path(argument).filename().string();
    case Kind::kRestore:
      return "restore the autosaved scenario";
    case Kind::kImport:
      return "import " + std::filesystem::path(argument).filename().string();
    case Kind::kQuit:
      return "quit";
  }
  return "continue";
}

std::optional<DocumentAction> DocumentGuard::Request(bool dirty, DocumentAction action) {
  if (!dirty) return action;
  pending_ = std::move(action);
  return std::nullopt;
}

std::optional<DocumentAction> DocumentGuard::Release() {
  std::optional<DocumentAction> out = std::move(pending_);
  pending_.reset();
  return out;
}

std::optional<DocumentAction> DocumentGuard::Discard() { return Release(); }

std::optional<DocumentAction> DocumentGuard::Saved() { return Release(); }

bool CarryOut(AppState& state, const DocumentAction& action) {
  switch (action.kind) {
    case DocumentAction::Kind::kNewFromTemplate:
      state.Reset(BuildScenarioFromTemplate(action.argument, {}));
      return false;
    case DocumentAction::Kind::kOpen:
      state.Open(action.argument);
      return false;
    case DocumentAction::Kind::kRestore:
      state.Reset(LoadScenarioFile(action.argument));
      return false;
    case DocumentAction::Kind::kImport:
      state.Reset(ImportCommonRoadFile(action.argument, action.import_options));
      return false;
    case DocumentAction::Kind::kQuit:
      return true;
  }
  return false;
}

}  // namespace gdch::studio
