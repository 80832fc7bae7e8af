// File > Export played game and File > Import CommonRoad, without a window: what each
// extension writes, the refusal before a solve, and an exported CommonRoad file imported as
// a new unsaved document.
#include <doctest/doctest.h>

#include <pugixml.hpp>

#include <filesystem>
#include <unistd.h>

#include "app/studio/app_state.h"
#include "app/studio/document_exchange.h"
#include "app/studio/document_guard.h"
#include "tests/core/test_util.h"

namespace gdch::studio {

TEST_CASE("Export played game: the road any time, the game once solved, by extension") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gdch-exchange-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  AppState state(test::Shipped("lt"));
  state.Open(test::SourcePath("scenarios/lt.json"));
  const std::string road = (dir / "lt.xodr").string();
  CHECK(ExportDocument(state, road) == "wrote " + road + " (20 lanes)");
  pugi::xml_document doc;
  CHECK(doc.load_file(road.c_str()));
  CHECK(std::distance(doc.child("OpenDRIVE").children("road").begin(), doc.child("OpenDRIVE").children("road").end()) == 20);
  CHECK_THROWS_WITH(ExportDocument(state, (dir / "lt.xosc").string()),
                    "the game is not solved for the document as it is: solve it (F5), then export");
  CHECK_THROWS_WITH(ExportDocument(state, (dir / "lt.txt").string()),
                    doctest::Contains("export writes .xosc (OpenSCENARIO), .xodr (OpenDRIVE) or .xml (CommonRoad)"));
  state.StartSolve();
  state.solve_job().Wait();
  state.solve_job().Poll();
  REQUIRE(state.Solved());
  const std::string game = (dir / "played.xosc").string();
  const std::string message = ExportDocument(state, game);
  CHECK(message.find("wrote " + game + " (the most probable outcome: 1:") == 0);
  CHECK(message.find("and its road " + (dir / "played.xodr").string()) != std::string::npos);
  CHECK(doc.load_file(game.c_str()));
  CHECK(std::string(doc.child("OpenSCENARIO").child("RoadNetwork").child("LogicFile").attribute("filepath").value()) ==
        "played.xodr");
  CHECK(std::filesystem::exists(dir / "played.xodr"));
  // CommonRoad, imported again as a new unsaved document with the same road and vehicles
  const std::string cr = (dir / "played.xml").string();
  CHECK(ExportDocument(state, cr).find("wrote " + cr) == 0);
  AppState other(test::Shipped("pp"));
  CHECK_FALSE(CarryOut(other, {DocumentAction::Kind::kImport, cr}));
  CHECK(other.file_path().empty());
  CHECK(other.scenario().road.lanes.size() == 20);
  REQUIRE(other.scenario().vehicles.size() == 2);
  CHECK(other.scenario().vehicles[0].id == state.scenario().vehicles[0].id);
  CHECK(other.scenario().vehicles[1].speed_mps == state.scenario().vehicles[1].speed_mps);
  // a refused import leaves the document as it was
  DocumentAction pick{DocumentAction::Kind::kImport, cr};
  pick.import_options.vehicles = {99};
  CHECK_THROWS_WITH(CarryOut(other, pick), doctest::Contains("--vehicles: no dynamic obstacle has the id 99"));
  CHECK(other.scenario().road.lanes.size() == 20);
  std::filesystem::remove_all(dir);
}

}  // namespace gdch::studio
