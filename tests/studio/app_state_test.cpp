// The studio's editing model without a window: edits as commands, undo/redo, merging of
// drags, the unsaved-changes mark, atomic saves, the background solve, stepping, scripts.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "app/studio/app_state.h"
#include "app/studio/studio_script.h"
#include "app/studio/sweep_job.h"
#include "core/base/input_error.h"
#include "core/base/atomic_file.h"
#include "core/io/scenario_json.h"
#include "tests/core/test_util.h"

namespace gdch::studio {
namespace {

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST_CASE(
    "edits are commands: undo restores, redo replays, the dirty mark follows the saved state") {
  AppState s(test::Shipped("lt"));
  CHECK_FALSE(s.dirty());
  const double s0 = s.scenario().vehicles[0].s0_m;
  CHECK(s.MoveVehicle(0, s0 + 5).empty());
  CHECK(s.scenario().vehicles[0].s0_m == doctest::Approx(s0 + 5));
  CHECK(s.dirty());
  CHECK(s.SetNumber("/vehicles/1/speed_mps", 7.5).empty());
  CHECK(s.scenario().vehicles[1].speed_mps == 7.5);
  CHECK(s.history().DoneLabels().size() == 2);
  s.Undo();
  CHECK(s.scenario().vehicles[1].speed_mps != 7.5);
  s.Undo();
  CHECK(s.scenario().vehicles[0].s0_m == doctest::Approx(s0));
  CHECK_FALSE(s.dirty());  // back at the opened state
  s.Redo();
  CHECK(s.scenario().vehicles[0].s0_m == doctest::Approx(s0 + 5));
  CHECK(s.dirty());
  // a new edit clears the redo side
  CHECK(s.SetGamma(0, 0.3).empty());
  CHECK(s.scenario().vehicles[0].gamma == 0.5);  // snapped to the grid
  CHECK_FALSE(s.history().CanRedo());
}

TEST_CASE("a drag is one edit, a sealed history starts a new one") {
  AppState s(test::Shipped("lt"));
  const double s0 = s.scenario().vehicles[0].s0_m;
  for (int k = 1; k <= 10; ++k) CHECK(s.MoveVehicle(0, s0 + 0.5 * k).empty());
  CHECK(s.history().DoneLabels().size() == 1);
  s.SealHistory();
  CHECK(s.MoveVehicle(0, s0 + 8).empty());
  CHECK(s.history().DoneLabels().size() == 2);
  s.Undo();
  CHECK(s.scenario().vehicles[0].s0_m == doctest::Approx(s0 + 5));
  s.Undo();
  CHECK(s.scenario().vehicles[0].s0_m == doctest::Approx(s0));
}

TEST_CASE("an invalid edit is refused with the checker's message and changes nothing") {
  AppState s(test::Shipped("lt"));
  const std::string before = ScenarioToJson(s.scenario());
  // gamma outside [-1, 1] by pointer
  CHECK(s.SetNumber("/vehicles/0/gamma", 3.0).find("/vehicles/0/gamma") != std::string::npos);
  // a speed above the limit
  CHECK_FALSE(s.SetNumber("/vehicles/0/speed_mps", 99.0).empty());
  // onto the other vehicle: the footprints overlap at the start
  const VehicleDef& other = s.scenario().vehicles[1];
  Scenario overlap = s.scenario();
  overlap.vehicles[0].path = other.path;
  overlap.vehicles[0].s0_m = other.s0_m;
  CHECK_FALSE(s.Apply("overlap", "", overlap).empty());
  CHECK(ScenarioToJson(s.scenario()) == before);
  CHECK_FALSE(s.history().CanUndo());
}

TEST_CASE("add and delete vehicles, models by name") {
  AppState s(test::Shipped("lt"));
  const size_t n = s.scenario().vehicles.size();
  const std::string path = s.scenario().road.paths.back().id;
  REQUIRE(s.AddVehicle(path, 1.0) == "");
  CHECK(s.scenario().vehicles.size() == n + 1);
  CHECK(s.selected == static_cast<int>(n));
  CHECK(s.scenario().vehicles.back().id == 3);
  CHECK(s.DeleteVehicle(static_cast<int>(n)).empty());
  CHECK(s.scenario().vehicles.size() == n);
  CHECK(s.SetModel(1, "robust").empty());
  CHECK(s.scenario().vehicles[1].model == "robust");
  CHECK_FALSE(s.SetModel(5, "robust").empty());
  CHECK(s.AddVehicle("no-such-path", 0).find("no path") != std::string::npos);
}

TEST_CASE("save is atomic and marks the document clean, a failed save leaves the old file") {
  const std::string path = Temp("gdch_studio_save.json");
  AppState s(test::Shipped("lt"));
  CHECK(s.SetNumber("/vehicles/0/speed_mps", 6.0).empty());
  s.Save(path);
  CHECK_FALSE(s.dirty());
  CHECK(s.file_path() == path);
  CHECK(LoadScenarioFile(path).vehicles[0].speed_mps == 6.0);
  CHECK(s.SetNumber("/vehicles/0/speed_mps", 7.0).empty());
  CHECK_THROWS(s.Save("/nonexistent-dir-gdch/x.json"));
  CHECK(s.dirty());
  CHECK(LoadScenarioFile(path).vehicles[0].speed_mps == 6.0);
  // reopening
  AppState t(test::Shipped("pp"));
  t.Open(path);
  CHECK(t.scenario().vehicles[0].speed_mps == 6.0);
  CHECK_FALSE(t.dirty());
  CHECK_THROWS_AS(t.Open(test::SourcePath("tests/data/bad/") + "syntax-trailing-comma.json"),
                  InputError);
  std::filesystem::remove(path);
}

TEST_CASE(
    "solving runs in the background, stepping follows the played branch, edits make it stale") {
  AppState s(test::Shipped("lt"));
  s.cursor.model = "maxmax";
  s.StartSolve();
  s.solve_job().Wait();
  REQUIRE(s.solve_job().error().empty());
  const SolveOutput* out = s.Solved();
  REQUIRE(out);
  CHECK(out->play.nodes.front().level == 0);
  CHECK(s.Step(1));
  CHECK(s.cursor.level == 1);
  CHECK(out->Find(s.cursor.level, s.cursor.node) >= 0);
  CHECK(s.Step(1));
  // the path back to the root passes the nodes stepped through
  const std::vector<int64_t> path = s.PathToCursor();
  REQUIRE(path.size() == 3);
  CHECK(path[0] == 0);
  CHECK(path[2] == s.cursor.node);
  CHECK(out->Find(1, path[1]) >= 0);
  CHECK_FALSE(s.Step(1));  // the last level
  CHECK(s.Step(-2));
  CHECK(s.cursor.level == 0);
  CHECK(s.cursor.node == 0);
  CHECK(s.SetNumber("/vehicles/0/speed_mps", 4.0).empty());
  CHECK(s.Solved() == nullptr);
  // a cancelled solve reports it and keeps no output for the new scenario
  s.StartSolve();
  s.solve_job().Cancel();
  s.solve_job().Wait();
  CHECK((s.Solved() != nullptr || s.solve_job().error() == "cancelled"));
}

TEST_CASE(
    "comparing models: every model's choice at the reached nodes, the shown model's equal to the "
    "play") {
  AppState s(test::Shipped("lt"));
  s.cursor.model = "sspe";
  s.cursor.compare_models = true;
  s.StartSolve();
  s.solve_job().Wait();
  const SolveOutput* out = s.Solved();
  REQUIRE(out);
  REQUIRE(out->compared_models.size() == 11);
  REQUIRE(out->compared.size() == out->play.nodes.size());
  const size_t m = static_cast<size_t>(
      std::find(out->compared_models.begin(), out->compared_models.end(), "sspe") -
      out->compared_models.begin());
  REQUIRE(m < 10);
  for (size_t k = 0; k < out->play.nodes.size(); ++k)
    for (size_t i = 0; i < 2; ++i)
      CHECK(out->compared[k][m][i] == PlayedTrajectories(out->play.nodes[k].solutions[i]));
  // the comparison is part of what a solve is for: turning it off makes this one stale
  s.cursor.compare_models = false;
  CHECK(s.Solved() == nullptr);
}

TEST_CASE("the solve job (solving ahead on both cores) equals a fresh session model by model") {
  // the job calls PrepareRuns for the play and the comparison; the same play and every
  // model's choice at every reached node from a session that solves one query at a time
  AppState s(test::Shipped("lt"));
  s.cursor.model = "robust";
  s.cursor.compare_models = true;
  s.StartSolve();
  s.solve_job().Wait();
  REQUIRE(s.solve_job().error().empty());
  const SolveOutput* out = s.Solved();
  REQUIRE(out);
  const GameTree tree(out->scenario);
  SolveSession fresh(tree);
  const PlayResult play = SolvePlay(fresh, out->assignment, out->types, 2000);
  REQUIRE(play.nodes.size() == out->play.nodes.size());
  for (size_t k = 0; k < play.nodes.size(); ++k) {
    CHECK(play.nodes[k].node == out->play.nodes[k].node);
    for (size_t i = 0; i < play.nodes[k].solutions.size(); ++i)
      CHECK(play.nodes[k].solutions[i].trajectories ==
            out->play.nodes[k].solutions[i].trajectories);
  }
  for (size_t m = 0; m < out->compared_models.size(); ++m) {
    const std::vector<VehicleModel> assignment =
        HomogeneousAssignment(out->scenario, out->compared_models[m]);
    for (size_t k = 0; k < play.nodes.size(); ++k)
      for (int i = 0; i < tree.vehicle_count(); ++i) {
        CAPTURE(out->compared_models[m]);
        const ModelQuery q{i, out->types, assignment[size_t(i)].options};
        CHECK(PlayedTrajectories(fresh.Solve(out->compared_models[m], q, play.nodes[k].level,
                                             play.nodes[k].node)) == out->compared[k][m][size_t(i)]);
      }
  }
}

TEST_CASE("the sweep panel's job: one row per initial state for one model and type combination") {
  const Scenario pp = test::Shipped("pp");
  SweepOptions o;
  o.models = {"maxmax"};
  o.all_types = false;
  o.types = std::vector<double>(pp.vehicles.size(), 0.0);
  o.threads = 1;
  const std::vector<SweepUnit> units = PlanSweep({{"pp", pp}}, o);
  SweepJob job;
  job.Start(pp, o);
  job.Wait();
  CHECK(job.error() == "");
  CHECK(job.total() == static_cast<int64_t>(units.size()));
  CHECK(job.done() == job.total());
  CHECK(job.rows().size() == units.size());
  const std::vector<SummaryRow> summary = job.summary();
  REQUIRE(summary.size() == 1);
  CHECK(summary[0].population == "maxmax");
  CHECK(summary[0].count == static_cast<int64_t>(units.size()));
}

TEST_CASE("scripts: parsing errors name the line, actions edit, solve, step and save") {
  CHECK_THROWS_WITH(ParseScript("select 1\nfly 3\n", "s.txt"),
                    doctest::Contains("s.txt: line 2: unknown action \"fly\""));
  CHECK_THROWS_WITH(ParseScript("move 1\n", "s.txt"),
                    "s.txt: line 1: move takes 2 argument(s), got 1");
  CHECK_THROWS_WITH(ParseScript("gamma 1 high\n", "s.txt"),
                    "s.txt: line 1: gamma: expected a number, got \"high\"");
  const std::string out = Temp("gdch_studio_script.json");
  const std::vector<ScriptAction> script = ParseScript(
      "# edit, solve and save\nselect 2\nmove 1 15\ngamma 2 -0.6\nsolve\nstep 1\nsave " + out +
          "\n",
      "s.txt");
  CHECK(script.size() == 6);
  AppState s(test::Shipped("lt"));
  for (const ScriptAction& a : script) CHECK(RunScriptAction(s, a) == "");
  CHECK(s.selected == 1);
  CHECK(s.cursor.level == 1);
  const Scenario saved = LoadScenarioFile(out);
  CHECK(saved.vehicles[0].s0_m == 15.0);
  CHECK(saved.vehicles[1].gamma == -0.5);
  CHECK(RunScriptAction(s, ParseScript("select 9\n", "s")[0]) == "no vehicle with id 9");
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace gdch::studio

namespace gdch::studio {

TEST_CASE("the timeline moves vehicles within a step: node state at 0, samples between, the child at dt_p") {
  AppState s(test::Shipped("lt"));
  CHECK(s.PosesWithinStep(1.0).empty());  // not solved
  s.StartSolve();
  s.solve_job().Wait();
  const SolveOutput* out = s.Solved();
  REQUIRE(out);
  const GameTree& tree = *out->tree;
  const double dt_p = s.scenario().game.dt_p_s, dt = s.scenario().game.sample_dt_s;
  const std::vector<int> step = s.StepTrajectories();
  REQUIRE(step.size() == 2);
  for (int i = 0; i < 2; ++i) {
    CAPTURE(i);
    const Trajectory& tr = tree.lattice(i).trajectories()[static_cast<size_t>(step[static_cast<size_t>(i)])];
    const Path& path = tree.world().path(tree.lattice(i).path_index());
    // 0: where the vehicle starts
    const PathPose start = path.PoseAt(s.scenario().vehicles[static_cast<size_t>(i)].s0_m);
    CHECK((s.PosesWithinStep(0.0)[static_cast<size_t>(i)].position - start.position).norm() < 1e-9);
    // on a sample: the sample; halfway between two: their midpoint
    const TrajectorySample& a = tr.step[4];
    const TrajectorySample& b = tr.step[5];
    CHECK((s.PosesWithinStep(a.t_s)[static_cast<size_t>(i)].position - Vec2(a.x_m, a.y_m)).norm() < 1e-9);
    const Vec2 mid = s.PosesWithinStep(a.t_s + 0.5 * dt)[static_cast<size_t>(i)].position;
    CHECK((mid - 0.5 * (Vec2(a.x_m, a.y_m) + Vec2(b.x_m, b.y_m))).norm() < 1e-9);
    // dt_p: the step's end, where the child node starts
    CHECK((s.PosesWithinStep(dt_p)[static_cast<size_t>(i)].position - Vec2(tr.end().x_m, tr.end().y_m)).norm() < 1e-9);
  }
  // the step trajectories lead to the child Step(1) moves to; the trail there starts at the start
  const std::vector<PathPose> at_end = s.PosesWithinStep(dt_p);
  REQUIRE(s.Step(1));
  const std::vector<PathPose> at_child = s.PosesWithinStep(0.0);
  for (int i = 0; i < 2; ++i)
    CHECK((at_end[static_cast<size_t>(i)].position - at_child[static_cast<size_t>(i)].position).norm() < 1e-9);
  const std::vector<std::vector<Vec2>> trails = s.DrivenTrails(0.5 * dt_p);
  for (int i = 0; i < 2; ++i) {
    const Path& path = tree.world().path(tree.lattice(i).path_index());
    CHECK((trails[static_cast<size_t>(i)].front() - path.PoseAt(s.scenario().vehicles[static_cast<size_t>(i)].s0_m).position)
              .norm() < 1e-9);
    CHECK((trails[static_cast<size_t>(i)].back() - s.PosesWithinStep(0.5 * dt_p)[static_cast<size_t>(i)].position).norm() <
          1e-9);
    // one step of samples, half of the next, and the ends
    CHECK(trails[static_cast<size_t>(i)].size() >= tree.lattice(i).trajectories()[0].step.size() + 2);
  }
}

}  // namespace gdch::studio
