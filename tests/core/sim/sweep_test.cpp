#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/base/atomic_file.h"
#include "core/io/sweep_files.h"
#include "core/sim/sweep.h"
#include "tests/core/test_util.h"

using namespace gdch;

namespace {

SweepOptions SmallOptions() {
  SweepOptions o;
  o.models = {"l1", "sspe", "qlk"};
  return o;
}

std::vector<std::pair<std::string, Scenario>> PpAndMbi() {
  Scenario pp = test::Shipped("pp");
  pp.sweep[0].values = {8.0, 12.0};  // two states keep the test short
  Scenario mbi = test::Shipped("mbi");
  mbi.sweep = {mbi.sweep[0]};
  mbi.sweep[0].values = {6.0, 8.0};
  return {{"pp", pp}, {"mbi", mbi}};
}

}  // namespace

TEST_CASE("the sweep plan is the product of the axes, the first slowest") {
  Scenario ic = test::Shipped("ic");
  const auto units = PlanSweep({{"ic", ic}}, SweepOptions{});
  REQUIRE(units.size() == 9);
  CHECK(units[0].state_values == "/vehicles/1/speed_mps=8;/vehicles/2/speed_mps=9");
  CHECK(units[1].state_values == "/vehicles/1/speed_mps=8;/vehicles/2/speed_mps=11");
  CHECK(units[3].state_values == "/vehicles/1/speed_mps=10;/vehicles/2/speed_mps=9");
  CHECK(units[8].instance.vehicles[2].speed_mps == 13.0);
  CHECK(RolloutsPerUnit(units[0], SweepOptions{}) == 5 * 125);
  // --speeds replaces every speed axis
  SweepOptions o;
  SweepAxis speeds;
  speeds.values = {5, 6};
  o.speeds = speeds;
  const auto replaced = PlanSweep({{"ic", ic}}, o);
  CHECK(replaced.size() == 4);
  CHECK(replaced[3].state_values == "/vehicles/1/speed_mps=6;/vehicles/2/speed_mps=6");
}

// the three rollout tables of `rows`, read back
std::vector<SweepRow> WrittenAndRead(const std::vector<SweepRow>& rows) {
  return ParseRunTables(RunsCsv(rows), RunVehiclesCsv(rows), StateValuesCsv(rows), "sweep");
}

TEST_CASE("summary equals a recomputation from runs.csv") {
  const SweepOptions o = SmallOptions();
  const auto rows = RunSweep(PlanSweep(PpAndMbi(), o), o, nullptr, nullptr);
  CHECK(rows.size() == 2 * 3 * 25 * 2);
  const std::vector<SweepRow> parsed = WrittenAndRead(rows);
  REQUIRE(parsed.size() == rows.size());
  // independently: mean over rows, SD over the per-type-combination means, mean crash
  std::map<std::pair<std::string, std::string>,
           std::map<std::vector<double>, std::pair<double, int>>>
      by;
  std::map<std::pair<std::string, std::string>, std::pair<double, double>>
      totals;  // success, crash sums
  for (const SweepRow& r : parsed) {
    auto& cell = by[{r.scenario, r.population}][r.types];
    cell.first += r.success;
    cell.second += 1;
    totals[{r.scenario, r.population}].first += r.success;
    totals[{r.scenario, r.population}].second += r.crash;
  }
  const auto summary = Summarize(parsed);
  CHECK(summary.size() == 6);
  for (const SummaryRow& s : summary) {
    const auto& types = by[{s.scenario, s.population}];
    double mean = 0;
    int n = 0;
    for (const auto& [t, c] : types) {
      mean += c.first / c.second;
      n += c.second;
    }
    mean /= types.size();
    double var = 0;
    for (const auto& [t, c] : types) var += std::pow(c.first / c.second - mean, 2);
    CHECK(s.count == n);
    CHECK(s.mean_success == doctest::Approx(totals[{s.scenario, s.population}].first / n));
    CHECK(s.sd_success == doctest::Approx(std::sqrt(var / types.size())));
    CHECK(s.crash_rate == doctest::Approx(totals[{s.scenario, s.population}].second / n));
  }
  // reading the tables back gives the same rows and the same text
  CHECK(RunsCsv(parsed) == RunsCsv(rows));
  CHECK(RunVehiclesCsv(parsed) == RunVehiclesCsv(rows));
  CHECK(StateValuesCsv(parsed) == StateValuesCsv(rows));
  for (size_t k = 0; k < rows.size(); ++k) {
    CAPTURE(k);
    CHECK(parsed[k].state_values == rows[k].state_values);
    CHECK(parsed[k].types == rows[k].types);
    CHECK(parsed[k].vehicle_ids == rows[k].vehicle_ids);
    CHECK(parsed[k].models == rows[k].models);
    CHECK(parsed[k].maneuvers == rows[k].maneuvers);
  }
}

TEST_CASE("the rollout tables are tidy: scalar cells, a row per rollout and vehicle, a row per swept field") {
  const SweepOptions o = SmallOptions();
  const auto rows = RunSweep(PlanSweep(PpAndMbi(), o), o, nullptr, nullptr);
  const std::string runs = RunsCsv(rows), vehicles = RunVehiclesCsv(rows), values = StateValuesCsv(rows);
  // no packed cells: no ';' or '=' anywhere, and every line has the header's field count
  for (const std::string* t : {&runs, &vehicles, &values}) {
    CHECK(t->find(';') == std::string::npos);
    CHECK(t->find('=') == std::string::npos);
  }
  // PP and MBI have two vehicles each: two vehicle rows per rollout, their maneuvers a letter
  // per level
  CHECK(std::count(vehicles.begin(), vehicles.end(), '\n') == static_cast<long>(1 + 2 * rows.size()));
  CHECK(rows.front().maneuvers.size() == 2);
  for (const std::string& m : rows.front().maneuvers) CHECK(m.find_first_not_of("WP") == std::string::npos);
  // each (scenario, state) once per swept field
  std::set<std::pair<std::string, int>> states;
  size_t fields = 0;
  for (const SweepRow& r : rows)
    if (states.insert({r.scenario, r.state}).second) fields += std::count(r.state_values.begin(), r.state_values.end(), '=');
  CHECK(std::count(values.begin(), values.end(), '\n') == static_cast<long>(1 + fields));
}

TEST_CASE("shards merged equal one unsharded run, thread counts do not change the output") {
  SweepOptions o = SmallOptions();
  const auto units = PlanSweep(PpAndMbi(), o);
  o.threads = 1;
  const std::string one = RunsCsv(RunSweep(units, o, nullptr, nullptr));
  o.threads = 2;
  CHECK(RunsCsv(RunSweep(units, o, nullptr, nullptr)) == one);
  std::vector<SweepRow> merged;
  for (int k = 0; k < 3; ++k) {
    SweepOptions shard = o;
    shard.shard_index = k;
    shard.shard_count = 3;
    for (SweepRow& r : RunSweep(units, shard, nullptr, nullptr)) merged.push_back(r);
  }
  SortRows(merged);
  CHECK(RunsCsv(merged) == one);
  CHECK(SummaryCsv(Summarize(merged)) == SummaryCsv(Summarize(WrittenAndRead(RunSweep(units, o, nullptr, nullptr)))));
}

TEST_CASE("a cancelled sweep keeps its finished rows") {
  SweepOptions o = SmallOptions();
  const auto units = PlanSweep(PpAndMbi(), o);
  std::atomic<bool> cancel{false};
  int64_t seen = 0;
  const auto rows = RunSweep(
      units, o,
      [&](int64_t done, int64_t) {
        seen = done;
        if (done == 10) cancel = true;
      },
      &cancel);
  CHECK(rows.size() == 10);
  CHECK(seen == 10);
}

TEST_CASE("runs.csv errors name the file, line and column") {
  const std::string vehicles = "run,vehicle,model,type,maneuvers\n0,1,l1,0,PP\n", values = "scenario,state,field,value\n";
  CHECK_THROWS_WITH(ParseRunTables("nonsense\n", vehicles, values, "a"),
                    doctest::Contains("a/runs.csv: line 1: expected the header \"run,scenario,state,"));
  const std::string header =
      "run,scenario,state,population,mode,outcomes,success,crash,expected_min_gap_m,min_gap_m,avoidable,"
      "best_min_gap_m\n";
  CHECK_THROWS_WITH(ParseRunTables(header + "0,pp,0,l1,enumerated,3,high,0,1,1,1,2\n", vehicles, values, "r"),
                    "r/runs.csv: line 2, column 7: expected a number, got \"high\"");
  CHECK_THROWS_WITH(ParseRunTables(header + "0,pp,0,l1,enumerated,3,1,0,1,1,yes,2\n", vehicles, values, "r"),
                    "r/runs.csv: line 2, column 11: expected 0 or 1, got \"yes\"");
  CHECK_THROWS_WITH(ParseRunTables(header + "0,pp,0\n", vehicles, values, "r"), "r/runs.csv: line 2: expected 12 fields, got 3");
  CHECK_THROWS_WITH(ParseRunTables(header + "0,pp,\"x,l1\n", vehicles, values, "r"), "r/runs.csv: line 2: unterminated quoted field");
  CHECK_THROWS_WITH(ParseRunTables(header + "3,pp,0,l1,enumerated,3,1,0,1,1,1,2\n", vehicles, values, "r"),
                    "r/runs.csv: line 2, column 1: expected run 0 (runs are numbered in order)");
  const std::string run = header + "0,pp,0,l1,enumerated,3,1,0,1,1,1,2\n";
  CHECK_THROWS_WITH(ParseRunTables(run, "run,vehicle,model,type,maneuvers\n5,1,l1,0,PP\n", values, "r"),
                    "r/runs_vehicles.csv: line 2, column 1: no run 5 in r/runs.csv");
  CHECK_THROWS_WITH(ParseRunTables(run, "run,vehicle,model,type,maneuvers\n", values, "r"),
                    doctest::Contains("r/runs_vehicles.csv: run of pp state 0 has no vehicles"));
  CHECK_THROWS_WITH(ParseRunTables(run, vehicles, values + "pp,0,/vehicles/0/speed_mps,fast\n", "r"),
                    "r/state_values.csv: line 2, column 4: expected a number, got \"fast\"");
  // a well-formed one reads back
  const std::vector<SweepRow> ok = ParseRunTables(run, vehicles, values + "pp,0,/vehicles/0/speed_mps,8\n", "r");
  REQUIRE(ok.size() == 1);
  CHECK(ok[0].state_values == "/vehicles/0/speed_mps=8");
  CHECK(ok[0].types == std::vector<double>{0.0});
  CHECK(ok[0].maneuvers == std::vector<std::string>{"PP"});
}

TEST_CASE("unavoidable states are counted apart, and the avoidable crash rate leaves them out") {
  // two crossing roads, both vehicles held at 12 m/s: 30 m from the crossing each, they
  // must collide (state 0); with the second vehicle 80 m out it passes behind (state 1)
  Scenario s;
  PathDef a, b;
  a.id = "east";
  a.points = {{0, 0}, {300, 0}};
  a.proceed_speed_mps = SpeedRange{12, 12};
  b = a;
  b.id = "north";
  b.points = {{40, -100}, {40, 300}};
  s.road.paths = {a, b};
  VehicleDef v;
  v.id = 1;
  v.path = "east";
  v.s0_m = 10;
  v.speed_mps = 12;
  v.model = "ac";
  s.vehicles = {v, v};
  s.vehicles[1].id = 2;
  s.vehicles[1].path = "north";
  s.vehicles[1].s0_m = 70;
  s.game.trajectories = {0, 1};
  SweepAxis axis;
  axis.field = "/vehicles/1/s0_m";
  axis.values = {70.0, 20.0};
  s.sweep = {axis};
  SweepOptions o;
  o.models = {"l1", "robust"};
  const auto rows = RunSweep(PlanSweep({{"x", s}}, o), o, nullptr, nullptr);
  REQUIRE(rows.size() == 2 * 2 * 25);
  for (const SweepRow& r : rows) {
    CHECK(r.avoidable == (r.state == 1));
    CHECK(r.crash == (r.state == 0 ? 1.0 : 0.0));  // one trajectory each: the play is forced
  }
  for (const SummaryRow& sum : Summarize(rows)) {
    CHECK(sum.states == 2);
    CHECK(sum.unavoidable_states == 1);
    CHECK(sum.crash_rate == doctest::Approx(0.5));
    CHECK(sum.crash_rate_avoidable == 0.0);
    CHECK(sum.success_avoidable == 1.0);  // no success predicate: success is no crash
    CHECK(sum.crash_avoidable_ci_low == 0.0);
    CHECK(sum.crash_avoidable_ci_high == 0.0);
  }
  const auto states = SummarizeStates(rows);
  REQUIRE(states.size() == 4);  // two states x two models
  for (const StateSummaryRow& st : states) {
    CHECK(st.count == 25);
    CHECK(st.avoidable == (st.state == 1));
    CHECK(st.crash_rate == (st.state == 0 ? 1.0 : 0.0));
    if (st.state == 0) CHECK(st.best_min_gap_m <= s.game.crash_gap_m);
    if (st.state == 1) CHECK(st.best_min_gap_m > 1.0);
  }
  // summary.csv keeps the new columns through a round trip; a scenario with every state
  // unavoidable has empty avoidable cells (NaN)
  const auto parsed = ParseSummaryCsv(SummaryCsv(Summarize(rows)), "summary.csv");
  CHECK(parsed[0].unavoidable_states == 1);
  std::vector<SweepRow> only_crashes;
  for (const SweepRow& r : rows)
    if (r.state == 0) only_crashes.push_back(r);
  const std::string text = SummaryCsv(Summarize(only_crashes));
  CHECK(text.find(",1,1,,,,\n") != std::string::npos);
  CHECK(std::isnan(ParseSummaryCsv(text, "summary.csv")[0].crash_rate_avoidable));
}
