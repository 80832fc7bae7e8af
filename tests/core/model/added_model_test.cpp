// A model added from outside core, as a user would add an eleventh: its own file (here, this
// test), its own cache type and its own work solved ahead, and one Register call. Nothing in
// core names it.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <thread>

#include "core/base/input_error.h"
#include "core/check/scenario_check.h"
#include "core/model/behaviour_model.h"
#include "core/model/qlk.h"
#include "core/model/solve_play.h"
#include "core/model/solve_session.h"
#include "tests/core/test_util.h"

using namespace gdch;

namespace {

// a vehicle's trajectories (lattice-wide) of greatest step progress at a node, or within
// `tolerance` of it
std::vector<int> MostProgressTrajectories(const GameTree& tree, int level, int64_t node,
                                          int vehicle, double tolerance = 0.0) {
  int members[kMaxVehicles];
  tree.NodeMembers(level, node, members);
  const LatticeNode& ln = tree.lattice(vehicle).nodes()[size_t(members[vehicle])];
  float best = -1.0f;
  for (int b = 0; b < ln.trajectory_count; ++b)
    best = std::max(best, tree.progress(vehicle, ln.first_trajectory + b));
  std::vector<int> out;
  for (int b = 0; b < ln.trajectory_count; ++b)
    if (tree.progress(vehicle, ln.first_trajectory + b) >= best - tolerance)
      out.push_back(ln.first_trajectory + b);
  return out;
}

// the model's options, its own struct
struct MostProgressOptions {
  double tolerance = 0.0;  // [progress units] how far below the greatest progress still counts
  auto Tuple() const { return std::make_tuple(tolerance); }
};

// the model's cache: each vehicle's solution at every node it was asked for
struct MostProgressCache {
  explicit MostProgressCache(const GameTree&) {}
  std::map<std::tuple<int, int, int64_t>, Solution> solutions;  // (vehicle, level, node)
};

// its work solved ahead: every node of every vehicle asked for, counted
struct MostProgressAhead : AheadJob {
  std::vector<int> vehicles;
  static inline std::atomic<int> runs{0};
  static inline size_t combinations_seen = 0;
  void Run(SolveSession& session, const std::vector<std::vector<double>>& combinations, int,
           const std::function<bool()>&) override {
    ++runs;
    combinations_seen = combinations.size();
    MostProgressCache& cache = session.Cache<MostProgressCache>();
    const GameTree& tree = session.tree();
    for (int vehicle : vehicles)
      for (int level = 0; level < tree.levels(); ++level)
        for (int64_t node = 0; node < tree.node_count(level); ++node)
          cache.solutions[{vehicle, level, node}] =
              Solution::Uniform(MostProgressTrajectories(tree, level, node, vehicle));
  }
};

// plays the trajectories of greatest step progress, whatever the others do
class MostProgressModel : public BehaviourModel {
 public:
  std::string name() const override { return "most_progress"; }
  std::string layer() const override { return "non-strategic"; }
  std::string summary() const override { return "the trajectories of greatest step progress"; }
  std::vector<std::string> option_names() const override { return {"tolerance"}; }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    MostProgressOptions o;
    for (const auto& [key, value] : options) {
      RequireKnownOption(name(), key, pointer, option_names());
      o.tolerance = OptionNumber(value, pointer + "/" + key, 0.0, 1.0, false);
    }
    return o;
  }
  void PlanAhead(AheadPlan& plan, int vehicle, const ModelOptions&) const override {
    std::vector<int>& vehicles = plan.Get<MostProgressAhead>().vehicles;
    if (std::find(vehicles.begin(), vehicles.end(), vehicle) == vehicles.end())
      vehicles.push_back(vehicle);
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level,
                 int64_t node) const override {
    const double tolerance = q.options.As<MostProgressOptions>().tolerance;
    if (tolerance > 0.0)
      return Solution::Uniform(
          MostProgressTrajectories(session.tree(), level, node, q.vehicle, tolerance));
    // (a frozen session refuses the new cache slot or entry: the run is solved again)
    MostProgressCache& cache = session.Cache<MostProgressCache>();
    const auto key = std::make_tuple(q.vehicle, level, node);
    auto it = cache.solutions.find(key);
    if (it != cache.solutions.end()) return it->second;
    session.RequireWritable("a most_progress solution");
    return cache.solutions[key] =
               Solution::Uniform(MostProgressTrajectories(session.tree(), level, node, q.vehicle));
  }
};

ModelRegistry WithMostProgress() {
  ModelRegistry registry = BuiltinModels();
  registry.Register(std::make_unique<MostProgressModel>());
  return registry;
}

}  // namespace

TEST_CASE("an added model: registered by one call, found by name, its name unique") {
  ModelRegistry registry = WithMostProgress();
  const std::vector<std::string> names = registry.Names();
  REQUIRE(names.size() == BuiltinModels().Names().size() + 1);
  CHECK(names.back() == "most_progress");
  CHECK(registry.Find("most_progress") != nullptr);
  CHECK(registry.NameList().find(", most_progress") != std::string::npos);
  CHECK_THROWS_AS(registry.Register(std::make_unique<MostProgressModel>()), std::invalid_argument);
  // the built-in registry does not hold it: registries are the callers' own objects
  CHECK(BuiltinModels().Find("most_progress") == nullptr);
}

TEST_CASE("an added model plays beside built-in ones and solves ahead through its own job") {
  const Scenario scenario = test::Shipped("lt");
  const GameTree tree(scenario, 1);
  const ModelRegistry registry = WithMostProgress();
  const std::vector<VehicleModel> assignment = {{"most_progress", {}}, {"maxmax", {}}};
  const std::vector<std::vector<double>> combinations =
      AllTypeCombinations(scenario.game.type_grid, 2);

  // solved one run at a time: at every reached node vehicle 0 plays its greatest progress
  SolveSession plain(tree, registry);
  const PlayResult play = SolvePlay(plain, assignment, {0.0, 0.0});
  REQUIRE(play.nodes.size() > 1);
  for (const ReachedNode& r : play.nodes) {
    CAPTURE(r.level);
    CAPTURE(r.node);
    CHECK(r.solutions[0].trajectories == MostProgressTrajectories(tree, r.level, r.node, 0));
    CHECK(r.solutions[1].trajectories ==
          plain.Solve("maxmax", ModelQuery{1, {0.0, 0.0}, {}}, r.level, r.node).trajectories);
  }

  // PrepareRuns runs the model's job once, for every combination, beside the built-in jobs
  MostProgressAhead::runs = 0;
  SolveSession ahead(tree, registry);
  PrepareRuns(ahead, {assignment, HomogeneousAssignment(scenario, "l1")}, combinations, 2);
  CHECK(MostProgressAhead::runs == 1);
  CHECK(MostProgressAhead::combinations_seen == combinations.size());

  // on the prepared session the runs find everything on two threads (nothing solved again),
  // and their results are the plain session's
  std::vector<PlayRequest> requests;
  for (const std::vector<double>& types : combinations) requests.push_back({assignment, types});
  std::vector<PlayResult> results(requests.size());
  const size_t again = SolvePlays(ahead, requests, 100000, 2,
                                  [&](size_t k, PlayResult&& r) { results[k] = std::move(r); });
  CHECK(again == 0);
  for (size_t k = 0; k < requests.size(); ++k) {
    const PlayResult expected = SolvePlay(plain, assignment, requests[k].types);
    REQUIRE(results[k].nodes.size() == expected.nodes.size());
    for (size_t m = 0; m < expected.nodes.size(); ++m)
      for (int i = 0; i < 2; ++i)
        CHECK(results[k].nodes[m].solutions[i].trajectories ==
              expected.nodes[m].solutions[i].trajectories);
  }

  // unprepared, a frozen run misses the model's cache and is solved again, correctly
  SolveSession unprepared(tree, registry);
  std::vector<PlayResult> again_results(requests.size());
  const size_t solved_again =
      SolvePlays(unprepared, requests, 100000, 2,
                 [&](size_t k, PlayResult&& r) { again_results[k] = std::move(r); });
  CHECK(solved_again > 0);
  CHECK(again_results.back().nodes.size() == results.back().nodes.size());
}

TEST_CASE("an added model in a scenario file: named, its options parsed by it, refused elsewhere") {
  Scenario scenario = test::Shipped("lt");
  scenario.vehicles[0].model = "most_progress";
  scenario.vehicles[0].options = {{"tolerance", 0.5}};
  const ModelRegistry registry = WithMostProgress();
  CHECK_NOTHROW(CheckScenario(scenario, registry));
  // the built-in models do not know it: refused at the vehicle's model, listing them
  try {
    CheckScenario(scenario);
    FAIL("an unknown model passed the check");
  } catch (const InputError& e) {
    CHECK(e.location() == "/vehicles/0/model");
    CHECK(e.message() ==
          "expected one of " + BuiltinModels().NameList() + ", got \"most_progress\"");
  }
  // its options are its own struct, with what the file gave
  const std::vector<VehicleModel> assignment = ScenarioAssignment(scenario, registry);
  CHECK(assignment[0].options.As<MostProgressOptions>().tolerance == 0.5);
  CHECK_THROWS_AS(assignment[0].options.As<QlkOptions>(), std::logic_error);
  // an option it does not take, and a value out of its range, at the option's pointer
  scenario.vehicles[0].options = {{"lambda", 1.0}};
  try {
    CheckScenario(scenario, registry);
    FAIL("an unknown option passed the check");
  } catch (const InputError& e) {
    CHECK(e.location() == "/vehicles/0/options/lambda");
    CHECK(e.message() == "model most_progress takes no option \"lambda\" (its options: tolerance)");
  }
  scenario.vehicles[0].options = {{"tolerance", 2.0}};
  CHECK_THROWS_WITH_AS(CheckScenario(scenario, registry),
                       "/vehicles/0/options/tolerance: expected a number in [0, 1], got 2",
                       InputError);
  // played with its option: every trajectory within the tolerance of the greatest progress
  scenario.vehicles[0].options = {{"tolerance", 0.5}};
  const GameTree tree(scenario, 1);
  SolveSession session(tree, registry);
  const PlayResult play = SolvePlay(session, ScenarioAssignment(scenario, registry), {0.0, 0.0});
  size_t wider = 0;
  for (const ReachedNode& r : play.nodes) {
    const std::vector<int> expected = MostProgressTrajectories(tree, r.level, r.node, 0, 0.5);
    CHECK(r.solutions[0].trajectories == expected);
    wider += expected.size() > MostProgressTrajectories(tree, r.level, r.node, 0).size();
  }
  CHECK(wider > 0);  // the option changes the answer somewhere
}
