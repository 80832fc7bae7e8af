#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <vector>

#include "core/base/input_error.h"
#include "core/base/atomic_file.h"
#include "core/io/json_duplicate_keys.h"
#include "core/io/scenario_json.h"
#include "core/check/scenario_check.h"
#include "core/scenario/scenario_templates.h"
#include "tests/core/test_util.h"

using namespace gdch;

TEST_CASE("load then save gives back an equivalent file, for every shipped scenario") {
  for (const char* name : {"lt", "rt", "ic", "mbi", "pp"}) {
    CAPTURE(name);
    const std::string text = ReadFile(test::SourcePath(std::string("scenarios/") + name + ".json"));
    const Scenario a = ParseScenarioJson(text);
    const std::string saved = ScenarioToJson(a);
    const Scenario b = ParseScenarioJson(saved);
    CHECK(ScenarioToJson(b) == saved);
    // the shipped file is exactly what its template writes, so the two cannot drift apart
    CHECK(saved == text);
  }
}

TEST_CASE("round trip keeps optional blocks: success, sweep, observed, options") {
  Scenario s = test::Shipped("ic");
  s.vehicles[0].options["level"] = 2.0;
  s.vehicles[0].options["response"] = std::string("union");
  s.vehicles[0].options["literal"] = true;
  s.road.paths[0].stop_s_m = 12.5;
  s.road.paths[0].proceed_speed_mps = SpeedRange{2.0, 9.0};
  s.road.paths[0].progress_length_m = 30.0;
  Observed obs;
  obs.source = "hand-made";
  obs.tracks.push_back({1, {{0.0, 1.0, 2.0, 0.5, 3.0}, {0.1, 1.3, 2.0, 0.5, 3.0}}});
  obs.maneuvers.push_back({1, {Maneuver::kWait, Maneuver::kProceed, Maneuver::kProceed}});
  s.observed = obs;
  SweepAxis listed;
  listed.field = "/vehicles/0/gamma";
  listed.values = {-0.5, 0.5};
  s.sweep.push_back(listed);
  const std::string text = ScenarioToJson(s);
  const Scenario back = ParseScenarioJson(text);
  CHECK(ScenarioToJson(back) == text);
  CHECK(std::get<double>(back.vehicles[0].options.at("level")) == 2.0);
  CHECK(std::get<std::string>(back.vehicles[0].options.at("response")) == "union");
  CHECK(std::get<bool>(back.vehicles[0].options.at("literal")));
  REQUIRE(back.observed.has_value());
  CHECK(back.observed->maneuvers[0].levels[0] == Maneuver::kWait);
  CHECK(back.observed->tracks[0].samples[1].x_m == 1.3);
  CHECK(back.sweep.size() == 3);
  CHECK(back.sweep[0].from_range);
  CHECK(back.sweep[2].values == std::vector<double>{-0.5, 0.5});
  CHECK(*back.road.paths[0].stop_s_m == 12.5);
}

TEST_CASE("a minimal file gets the documented defaults") {
  const char* text = R"({"schema_version": 1,
    "road": {"paths": [{"id": "p", "points": [[0, 0], [100, 0]]}]},
    "vehicles": [{"id": 4, "path": "p"}]})";
  const Scenario s = ParseScenarioJson(text);
  CHECK(s.vehicles[0].name == "V4");
  CHECK(s.vehicles[0].model == "l1");
  CHECK(s.vehicles[0].gamma == 0.0);
  CHECK(s.vehicles[0].length_m == 4.5);
  CHECK(s.vehicles[0].width_m == 1.8);
  CHECK(s.game.dt_p_s == 2.0);
  CHECK(s.game.dt_h_s == 6.0);
  CHECK(s.game.sample_dt_s == 0.1);
  CHECK(s.game.type_grid == std::vector<double>{-1, -0.5, 0, 0.5, 1});
  CHECK(s.game.trajectories.wait == 4);
  CHECK(s.game.trajectories.proceed == 4);
  CHECK(s.game.limits.max_jerk_mps3 == 2.0);
  CHECK(s.game.limits.max_lat_accel_mps2 == 5.6);
  CHECK(s.game.safety.preset == SafetyPreset::kLogistic);
  CHECK(s.game.aggregation == Aggregation::kLexicographic);
  CHECK(s.game.crash_gap_m == 0.1);
  CHECK(s.road.paths[0].kind == PathKind::kThrough);
  CHECK(s.success.kind == SuccessKind::kNone);
  CheckScenario(s);
}

TEST_CASE("three vehicles default to 2 wait + 3 proceed trajectories") {
  const char* text = R"({"schema_version": 1,
    "road": {"paths": [{"id": "p", "points": [[0, 0], [100, 0]]}]},
    "vehicles": [{"id": 1, "path": "p", "s0_m": 0}, {"id": 2, "path": "p", "s0_m": 20}, {"id": 3, "path": "p", "s0_m": 40}],
    "game": {"trajectories": {"proceed": 5}}})";
  const Scenario s = ParseScenarioJson(text);
  CHECK(s.game.trajectories.wait == 2);
  CHECK(s.game.trajectories.proceed == 5);
}

TEST_CASE("saves are atomic: a failed save leaves the old file intact") {
  const std::string dir = "/tmp/gdch-atomic-test";
  ::mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/s.json";
  const Scenario s = test::Shipped("lt");
  SaveScenarioFile(s, path);
  const std::string before = ReadFile(path);
  CHECK(ParseScenarioJson(before).vehicles.size() == 2);
  // a read-only folder makes the temporary file fail; the old file must survive unchanged
  if (::geteuid() != 0) {  // root ignores permissions
    ::chmod(dir.c_str(), 0555);
    CHECK_THROWS(SaveScenarioFile(test::Shipped("ic"), path));
    ::chmod(dir.c_str(), 0755);
    CHECK(ReadFile(path) == before);
  }
  // writing into a folder that does not exist fails with the reason
  CHECK_THROWS_WITH_AS(WriteFileAtomic(dir + "/missing/x.json", "{}"), doctest::Contains("No such file or directory"),
                       std::runtime_error);
  CHECK(ReadFile(path) == before);
  // a bare file name goes into the working folder, which is flushed after the rename as any
  // other folder is
  std::vector<char> cwd(4096);
  REQUIRE(::getcwd(cwd.data(), cwd.size()) != nullptr);
  REQUIRE(::chdir(dir.c_str()) == 0);
  WriteFileAtomic("bare.json", "{}");
  REQUIRE(::chdir(cwd.data()) == 0);
  CHECK(ReadFile(dir + "/bare.json") == "{}");
  std::remove((dir + "/bare.json").c_str());
  // no temporaries are left behind
  SaveScenarioFile(test::Shipped("ic"), path);
  CHECK(ParseScenarioJson(ReadFile(path)).vehicles.size() == 3);
  std::remove(path.c_str());
  CHECK(::rmdir(dir.c_str()) == 0);
}

TEST_CASE("the duplicate-key scan reads nothing past the text, whatever the bytes") {
  // the scan runs on text the parser accepted; here on arbitrary bytes too (sanitizers watch)
  std::mt19937_64 rng(23);
  const std::string alphabet = "{}[]\":,\\ a1\n";
  for (int round = 0; round < 2000; ++round) {
    std::string text(1 + rng() % 40, ' ');
    for (char& c : text) c = alphabet[rng() % alphabet.size()];
    try {
      io::RejectDuplicateKeys(text);
    } catch (const InputError&) {
    }
  }
  CHECK_THROWS_WITH(io::RejectDuplicateKeys("{\"a\": [1, {\"b\": 1, \"b\": 2}]}"),
                    "line 1, column 20: key \"b\" appears twice in /a/1 (first at line 1, column 12)");
  CHECK_NOTHROW(io::RejectDuplicateKeys("{\"a\": {\"b\": 1}, \"c\": {\"b\": 2}, \"a\\\"\": 3}"));
}
