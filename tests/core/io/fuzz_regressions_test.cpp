#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/check/scenario_check.h"
#include "core/data/commonroad_import.h"
#include "core/io/scenario_json.h"
#include "tests/core/test_util.h"
#include "tests/fuzz/commonroad_import_runs.h"

// every scenario file the fuzzers once crashed on is accepted, or refused with an InputError
// that says what is wrong; the folder must hold some (an empty or moved folder fails)
TEST_CASE("fuzz regressions load or fail cleanly") {
  const std::filesystem::path dir = gdch::test::SourcePath("tests/data/fuzz-regressions");
  REQUIRE(std::filesystem::is_directory(dir));
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_directory() || entry.path().extension() != ".json") continue;  // folders: dataset readers
    CAPTURE(entry.path().string());
    const std::string text = gdch::ReadFile(entry.path().string());
    try {
      gdch::Scenario s = gdch::ParseScenarioJson(text);
      gdch::CheckScenario(s);
    } catch (const gdch::InputError& e) {
      CHECK_FALSE(std::string(e.message()).empty());
    }
    ++replayed;
  }
  MESSAGE(replayed << " fuzz regressions replayed");
  CHECK(replayed >= 1);
}

// every CommonRoad file the import's fuzzer once crashed on imports, or is refused with an
// InputError that says what is wrong
TEST_CASE("fuzz regressions of the CommonRoad import import or fail cleanly") {
  const std::filesystem::path dir = gdch::test::SourcePath("tests/data/fuzz-regressions/commonroad_import");
  REQUIRE(std::filesystem::is_directory(dir));
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    CAPTURE(entry.path().string());
    const std::string text = gdch::ReadFile(entry.path().string());
    // the options the fuzz target ran it with
    for (const gdch::CommonRoadImportOptions& options : gdch::fuzz::CommonRoadImportRuns()) {
      try {
        gdch::ImportCommonRoad(text, entry.path().string(), options);
      } catch (const gdch::InputError& e) {
        CHECK_FALSE(std::string(e.message()).empty());
      }
    }
    ++replayed;
  }
  CHECK(replayed >= 1);
}
