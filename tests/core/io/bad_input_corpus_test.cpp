// The bad-input corpus (tests/data/bad) in-process: every file throws InputError with the
// expected location and message, and nothing else escapes.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "tests/core/test_util.h"

TEST_CASE("every bad input is reported with its location and expected message") {
  std::ifstream manifest(gdch::test::SourcePath("tests/data/bad/expected.tsv"));
  REQUIRE(manifest.good());
  std::string line;
  int count = 0;
  while (std::getline(manifest, line)) {
    if (line.empty()) continue;
    const size_t tab = line.find('\t');
    REQUIRE(tab != std::string::npos);
    const std::string name = line.substr(0, tab), expected = line.substr(tab + 1);
    CAPTURE(name);
    ++count;
    try {
      gdch::LoadScenarioFile(gdch::test::SourcePath("tests/data/bad/" + name + ".json"));
      FAIL("no error for " << name);
    } catch (const gdch::InputError& e) {
      CHECK(std::string(e.what()) == expected);
    }
  }
  CHECK(count >= 50);
}

TEST_CASE("the base of the corpus is valid") {
  CHECK_NOTHROW(gdch::LoadScenarioFile(gdch::test::SourcePath("tests/data/good/crossing.json")));
}
