// The unsaved-changes flow of every action that replaces or closes the document (New from
// template, Open / Open recent / Shipped scenarios, Restore, Import CommonRoad, Quit and closing
// the window),
// through the guard and AppState, without a window.
#include <doctest/doctest.h>

#include <filesystem>

#include "app/studio/app_state.h"
#include "app/studio/document_guard.h"
#include "core/io/scenario_json.h"
#include "core/scenario/scenario_templates.h"
#include "tests/core/test_util.h"

namespace gdch::studio {
namespace {

using Kind = DocumentAction::Kind;

// every kind of action, with an argument that works
std::vector<DocumentAction> EveryAction() {
  const std::string pp = test::SourcePath("scenarios/pp.json");
  return {{Kind::kNewFromTemplate, ScenarioTemplates().front().name},
          {Kind::kOpen, pp},
          {Kind::kRestore, pp},
          {Kind::kImport, test::SourcePath("tests/fuzz/commonroad-import-seed.xml")},
          {Kind::kQuit, ""}};
}

// an opened document with one unsaved edit (the left-turner moved 5 m)
AppState EditedLeftTurn() {
  AppState s(test::Shipped("lt"));
  s.Open(test::SourcePath("scenarios/lt.json"));
  REQUIRE(s.MoveVehicle(0, s.scenario().vehicles[0].s0_m + 5).empty());
  REQUIRE(s.dirty());
  return s;
}

}  // namespace

TEST_CASE("with no unsaved edits every replacing action runs at once") {
  for (const DocumentAction& a : EveryAction()) {
    CAPTURE(a.Describe());
    AppState s(test::Shipped("lt"));
    DocumentGuard guard;
    const std::optional<DocumentAction> now = guard.Request(s.dirty(), a);
    REQUIRE(now.has_value());
    CHECK_FALSE(guard.asking());
    CHECK(CarryOut(s, *now) == (a.kind == Kind::kQuit));
  }
}

TEST_CASE("with unsaved edits every replacing action waits, and Cancel keeps the edit") {
  for (const DocumentAction& a : EveryAction()) {
    CAPTURE(a.Describe());
    AppState s = EditedLeftTurn();
    const double edited_s0 = s.scenario().vehicles[0].s0_m;
    DocumentGuard guard;
    CHECK_FALSE(guard.Request(s.dirty(), a).has_value());
    REQUIRE(guard.asking());
    CHECK(guard.pending()->kind == a.kind);
    guard.Cancel();
    CHECK_FALSE(guard.asking());
    // nothing ran: the same document, the edit and its mark
    CHECK(s.dirty());
    CHECK(s.scenario().vehicles[0].s0_m == edited_s0);
    CHECK(s.file_path() == test::SourcePath("scenarios/lt.json"));
    CHECK(s.history().CanUndo());
  }
}

TEST_CASE("Discard runs the waiting action: each replaces the document as it says") {
  const std::string pp = test::SourcePath("scenarios/pp.json");
  for (const DocumentAction& a : EveryAction()) {
    CAPTURE(a.Describe());
    AppState s = EditedLeftTurn();
    const double edited_s0 = s.scenario().vehicles[0].s0_m;
    DocumentGuard guard;
    guard.Request(s.dirty(), a);
    const std::optional<DocumentAction> released = guard.Discard();
    REQUIRE(released.has_value());
    CHECK_FALSE(guard.asking());
    const bool quit = CarryOut(s, *released);
    CHECK(quit == (a.kind == Kind::kQuit));
    switch (a.kind) {
      case Kind::kOpen:  // the file, clean and named
        CHECK(s.file_path() == pp);
        CHECK_FALSE(s.dirty());
        CHECK(s.scenario().name == LoadScenarioFile(pp).name);
        break;
      case Kind::kNewFromTemplate:  // a new unnamed document
        CHECK(s.file_path().empty());
        CHECK(s.scenario().vehicles.size() == BuildScenarioFromTemplate(a.argument, {}).vehicles.size());
        break;
      case Kind::kRestore:  // the recovery file's scenario, not yet saved anywhere
        CHECK(s.file_path().empty());
        CHECK(s.scenario().name == LoadScenarioFile(pp).name);
        break;
      case Kind::kImport:  // the CommonRoad file's scenario, a new unnamed document
        CHECK(s.file_path().empty());
        CHECK(s.scenario().road.lanes.size() == 3);
        CHECK(s.scenario().vehicles.size() == 2);
        break;
      case Kind::kQuit:  // the window layer quits; the document is left as it was
        CHECK(s.dirty());
        CHECK(s.scenario().vehicles[0].s0_m == edited_s0);
        break;
    }
  }
}

TEST_CASE("Save runs the waiting action once the save succeeded, a failed save keeps it waiting") {
  const std::string path = (std::filesystem::temp_directory_path() / "gdch_guard_saved.json").string();
  std::filesystem::remove(path);
  AppState s = EditedLeftTurn();
  DocumentGuard guard;
  guard.Request(s.dirty(), {Kind::kOpen, test::SourcePath("scenarios/pp.json")});
  // a save into a folder that does not exist fails: the question stays
  CHECK_THROWS(s.Save((std::filesystem::temp_directory_path() / "no_such_dir" / "x.json").string()));
  CHECK(guard.asking());
  CHECK(s.dirty());
  s.Save(path);
  CHECK_FALSE(s.dirty());
  const std::optional<DocumentAction> released = guard.Saved();
  REQUIRE(released.has_value());
  CarryOut(s, *released);
  CHECK(s.file_path() == test::SourcePath("scenarios/pp.json"));
  // the edit is in the saved file
  CHECK(LoadScenarioFile(path).vehicles[0].s0_m ==
        doctest::Approx(test::Shipped("lt").vehicles[0].s0_m + 5));
  std::filesystem::remove(path);
}

TEST_CASE("a failed open leaves the document and its edits as they were") {
  AppState s = EditedLeftTurn();
  const double edited_s0 = s.scenario().vehicles[0].s0_m;
  DocumentGuard guard;
  guard.Request(s.dirty(), {Kind::kOpen, "/no/such/scenario.json"});
  const std::optional<DocumentAction> released = guard.Discard();
  CHECK_THROWS(CarryOut(s, *released));
  CHECK(s.scenario().vehicles[0].s0_m == edited_s0);
  CHECK(s.file_path() == test::SourcePath("scenarios/lt.json"));
}

TEST_CASE("a second request while one waits replaces it, and the question names the action") {
  DocumentGuard guard;
  guard.Request(true, {Kind::kOpen, "/x/pp.json"});
  CHECK(guard.pending()->Describe() == "open pp.json");
  guard.Request(true, {Kind::kQuit, ""});
  CHECK(guard.pending()->Describe() == "quit");
  CHECK(DocumentAction{Kind::kNewFromTemplate, "left_turn"}.Describe() == "start a new left_turn scenario");
  CHECK(DocumentAction{Kind::kRestore, "/tmp/r.json"}.Describe() == "restore the autosaved scenario");
}

}  // namespace gdch::studio
