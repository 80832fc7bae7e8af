#include <doctest/doctest.h>

#include <dirent.h>

#include <string>

#include "core/base/input_error.h"
#include "core/io/atomic_file.h"
#include "core/io/scenario_json.h"
#include "core/scenario/scenario_check.h"
#include "tests/core/test_util.h"

TEST_CASE("fuzz regressions load or fail cleanly") {
  const std::string dir = gdch::test::SourcePath("tests/data/fuzz-regressions");
  DIR* d = opendir(dir.c_str());
  REQUIRE(d != nullptr);
  int replayed = 0;
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name == "." || name == ".." || name == "README.md" || e->d_type == DT_DIR)
      continue;  // folders: dataset readers
    CAPTURE(name);
    const std::string text = gdch::ReadFile(dir + "/" + name);
    try {
      gdch::Scenario s = gdch::ParseScenarioJson(text);
      gdch::CheckScenario(s);
    } catch (const gdch::InputError&) {
    }
    ++replayed;
  }
  closedir(d);
  MESSAGE(replayed << " fuzz regressions replayed");
}
