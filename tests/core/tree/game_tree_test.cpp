#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <tuple>

#include "core/base/input_error.h"
#include "core/geom/footprint.h"
#include "core/io/scenario_json.h"
#include "core/tree/game_tree.h"
#include "core/tree/like_nodes.h"
#include "core/tree/tree_summary.h"
#include "core/utility/combined_utility.h"
#include "tests/core/test_util.h"

using namespace gdch;

namespace {

// vehicles on parallel straight roads `spacing_m` apart, all at 12 m/s
Scenario ParallelRoads(int vehicles, int wait, int proceed, double dt_p, double dt_h,
                       double spacing_m = 100.0) {
  Scenario s;
  s.name = "parallel";
  for (int i = 0; i < vehicles; ++i) {
    PathDef p;
    p.id = "road" + std::to_string(i);
    p.points = {{0.0, spacing_m * i}, {600.0, spacing_m * i}};
    s.road.paths.push_back(p);
    VehicleDef v;
    v.id = i + 1;
    v.path = p.id;
    v.s0_m = 10.0;
    v.speed_mps = 12.0;
    s.vehicles.push_back(v);
  }
  s.game.dt_p_s = dt_p;
  s.game.dt_h_s = dt_h;
  s.game.trajectories = {wait, proceed};
  return s;
}

// the minimum footprint gap over two sample sequences, every sample evaluated (no pruning)
double BruteGap(const std::vector<TrajectorySample>& a, const VehicleDef& va,
                const std::vector<TrajectorySample>& b, const VehicleDef& vb, double* centre) {
  double best = 1e300;
  *centre = 1e300;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const Footprint fa{Vec2(a[k].x_m, a[k].y_m), a[k].heading_rad, va.length_m, va.width_m};
    const Footprint fb{Vec2(b[k].x_m, b[k].y_m), b[k].heading_rad, vb.length_m, vb.width_m};
    best = std::min(best, FootprintGap(fa, fb));
    *centre = std::min(*centre, (fa.centre - fb.centre).norm());
  }
  return best;
}

}  // namespace

TEST_CASE("tree sizes equal the product formula when every candidate is feasible") {
  SUBCASE("two vehicles, 2 + 3 trajectories, three levels") {
    const GameTree tree(ParallelRoads(2, 2, 3, 1.0, 3.0));
    REQUIRE(tree.levels() == 3);
    for (int i = 0; i < 2; ++i) CHECK(tree.lattice(i).report().dropped_infeasible == 0);
    for (int k = 0; k < 3; ++k) {
      CHECK(tree.node_count(k) == static_cast<int64_t>(std::pow(25, k)));
      CHECK(tree.edge_count(k) == static_cast<int64_t>(std::pow(25, k + 1)));
    }
  }
  SUBCASE("three vehicles, 1 + 2 trajectories, two levels") {
    const GameTree tree(ParallelRoads(3, 1, 2, 2.0, 4.0));
    REQUIRE(tree.levels() == 2);
    CHECK(tree.edge_count(0) == 27);
    CHECK(tree.node_count(1) == 27);
    CHECK(tree.edge_count(1) == 729);
    for (int64_t n = 0; n < tree.node_count(1); ++n) CHECK(tree.action_count(1, n) == 27);
  }
}

TEST_CASE("node numbering: members, NodeOf and Child agree with the lattices") {
  const GameTree tree(test::Shipped("ic"));
  const int n = tree.vehicle_count();
  std::vector<int> members(n), traj(n), child(n);
  auto rng = test::Rng(11);
  for (int k = 0; k + 1 < tree.levels(); ++k) {
    for (int trial = 0; trial < 200; ++trial) {
      const int64_t node = std::uniform_int_distribution<int64_t>(0, tree.node_count(k) - 1)(rng);
      tree.NodeMembers(k, node, members.data());
      CHECK(tree.NodeOf(k, members.data()) == node);
      if (tree.action_count(k, node) == 0) continue;
      const int64_t a =
          std::uniform_int_distribution<int64_t>(0, tree.action_count(k, node) - 1)(rng);
      tree.ActionMembers(k, node, a, traj.data());
      for (int i = 0; i < n; ++i) {
        CHECK(tree.lattice(i).node_of(traj[i]) == members[i]);
        child[i] = tree.lattice(i).child_of(traj[i]);
      }
      CHECK(tree.Child(k, node, a) == tree.NodeOf(k + 1, child.data()));
    }
  }
}

TEST_CASE("raw utilities equal an independent recomputation from the trajectories") {
  for (const char* name : {"lt", "ic"}) {
    for (SafetyPreset preset : {SafetyPreset::kLogistic, SafetyPreset::kAuthorsErf}) {
      CAPTURE(name);
      Scenario s = test::Shipped(name);
      s.game.safety.preset = preset;
      const GameTree tree(s);
      const SafetyCurve curve(s.game.safety, s.game.crash_gap_m);
      const int n = tree.vehicle_count();
      std::vector<int> traj(n);
      auto rng = test::Rng(5);
      for (int k = 0; k < tree.levels(); ++k) {
        for (int trial = 0; trial < 150; ++trial) {
          const int64_t node =
              std::uniform_int_distribution<int64_t>(0, tree.node_count(k) - 1)(rng);
          if (tree.action_count(k, node) == 0) continue;
          const int64_t a =
              std::uniform_int_distribution<int64_t>(0, tree.action_count(k, node) - 1)(rng);
          const int64_t edge = tree.edge_begin(k, node) + a;
          tree.ActionMembers(k, node, a, traj.data());
          const bool last = k + 1 == tree.levels();
          for (int i = 0; i < n; ++i) {
            double expected = 1.0, expected_cont = 1.0;
            for (int j = 0; j < n; ++j) {
              if (j == i) continue;
              const auto& ti = tree.lattice(i).trajectories()[traj[i]];
              const auto& tj = tree.lattice(j).trajectories()[traj[j]];
              double centre = 0;
              const double gap = BruteGap(ti.step, s.vehicles[i], tj.step, s.vehicles[j], &centre);
              CHECK(tree.PairGap(k, i, j, traj[i], traj[j]) == doctest::Approx(gap).epsilon(1e-5));
              expected =
                  std::min(expected, curve(preset == SafetyPreset::kLogistic ? gap : centre));
              if (last) {
                const double cgap =
                    BruteGap(tree.lattice(i).continuation(traj[i]), s.vehicles[i],
                             tree.lattice(j).continuation(traj[j]), s.vehicles[j], &centre);
                CHECK(tree.PairContinuationGap(i, j, traj[i], traj[j]) ==
                      doctest::Approx(cgap).epsilon(1e-5));
                expected_cont = std::min(expected_cont,
                                         curve(preset == SafetyPreset::kLogistic ? cgap : centre));
              }
            }
            CHECK(tree.safety(k, edge, i) == doctest::Approx(expected).epsilon(1e-5));
            if (last)
              CHECK(tree.continuation_safety(edge, i) ==
                    doctest::Approx(expected_cont).epsilon(1e-5));
          }
        }
      }
    }
  }
}

TEST_CASE("the build reports its progress rising to 1, and the tree is the same without it") {
  for (const char* name : {"lt", "ic"}) {
    CAPTURE(name);
    const Scenario s = test::Shipped(name);
    std::vector<double> seen;
    const GameTree observed(s, 2, GameTree::LikeNodes::kFind, [&](double f) { seen.push_back(f); });
    const GameTree plain(s, 2);
    // one call per block of pair-table rows and of edges: many, rising, ending at 1
    REQUIRE(seen.size() > 10);
    CHECK(std::is_sorted(seen.begin(), seen.end()));
    CHECK(seen.front() >= 0.0);
    CHECK(seen.back() == 1.0);
    // both reach the middle of the range: the tables' share and the edges' share are reported
    CHECK(std::count_if(seen.begin(), seen.end(), [](double f) { return f > 0.1 && f < 0.9; }) > 0);
    CHECK(std::count_if(seen.begin(), seen.end(), [](double f) { return f > 0.9 && f < 1.0; }) > 0);
    int64_t differ = 0;
    for (int k = 0; k < plain.levels(); ++k) {
      REQUIRE(observed.edge_count(k) == plain.edge_count(k));
      for (int64_t e = 0; e < plain.edge_count(k); ++e)
        for (int i = 0; i < plain.vehicle_count(); ++i) differ += observed.safety(k, e, i) != plain.safety(k, e, i);
    }
    CHECK(differ == 0);
  }
}

TEST_CASE("progress is the step length over the step's share of the normalisation length") {
  const Scenario s = test::Shipped("lt");
  const GameTree tree(s);
  // vehicle 1 turns left: L = 17 m over the 6 s horizon, so a 2 s step earns 1 at 17/3 m
  const auto& lat = tree.lattice(0);
  for (int t = 0; t < static_cast<int>(lat.trajectories().size()); t += 7) {
    const double expected = std::min(1.0, lat.trajectories()[t].step_length_m() / (17.0 / 3.0));
    CHECK(tree.progress(0, t) == doctest::Approx(expected).epsilon(1e-5));
  }
  // vehicle 2 drives straight through: L = 60 m
  const auto& lat2 = tree.lattice(1);
  CHECK(
      tree.progress(1, 0) ==
      doctest::Approx(std::min(1.0, lat2.trajectories()[0].step_length_m() / 20.0)).epsilon(1e-5));
}

TEST_CASE("a collision course produces crashes, far-apart vehicles are safe") {
  // two vehicles racing to the same crossing point at the same time
  Scenario s = ParallelRoads(2, 2, 2, 2.0, 6.0);
  s.road.paths[1].points = {{40.0, -60.0}, {40.0, 300.0}};
  s.vehicles[1].s0_m = 30.0;  // 30 m from the crossing at 12 m/s, like vehicle 1
  const GameTree crash(s);
  float min_gap = 1e9f, min_safety = 1.0f;
  for (int64_t e = 0; e < crash.edge_count(1); ++e)
    min_safety = std::min(min_safety, crash.safety(1, e, 0));
  for (int64_t node = 0; node < crash.node_count(1); ++node)
    for (int64_t a = 0; a < crash.action_count(1, node); ++a)
      min_gap = std::min(min_gap, crash.EdgeMinGap(1, node, a));
  CHECK(min_gap <= s.game.crash_gap_m);
  CHECK(min_safety == -1.0f);

  const GameTree apart(ParallelRoads(2, 2, 2, 2.0, 6.0, 500.0));
  for (int k = 0; k < apart.levels(); ++k)
    for (int64_t e = 0; e < apart.edge_count(k); ++e) CHECK(apart.safety(k, e, 0) > 0.999f);
}

TEST_CASE("raw utilities do not depend on the order of vehicles in the file") {
  const Scenario s = test::Shipped("lt");
  Scenario swapped = s;
  std::swap(swapped.vehicles[0], swapped.vehicles[1]);
  const GameTree a(s), b(swapped);
  REQUIRE(a.edge_count(2) == b.edge_count(2));
  std::vector<int> ma(2), mb(2), ta(2);
  for (int k = 0; k < a.levels(); ++k) {
    for (int64_t node = 0; node < a.node_count(k); node += 13) {
      a.NodeMembers(k, node, ma.data());
      mb = {ma[1], ma[0]};
      const int64_t node_b = b.NodeOf(k, mb.data());
      const int n0 = static_cast<int>(a.lattice(0).nodes()[ma[0]].trajectory_count);
      const int n1 = static_cast<int>(a.lattice(1).nodes()[ma[1]].trajectory_count);
      for (int64_t act = 0; act < a.action_count(k, node); ++act) {
        // (t0, t1) in a is (t1, t0) in b
        const int64_t t0 = act / n1, t1 = act % n1;
        const int64_t act_b = t1 * n0 + t0;
        CHECK(a.safety(k, a.edge_begin(k, node) + act, 0) ==
              b.safety(k, b.edge_begin(k, node_b) + act_b, 1));
        CHECK(a.safety(k, a.edge_begin(k, node) + act, 1) ==
              b.safety(k, b.edge_begin(k, node_b) + act_b, 0));
      }
    }
  }
}

TEST_CASE("a tree over the memory budget is refused before expansion, with the numbers") {
  Scenario s = test::Shipped("ic");
  s.game.memory_budget_mib = 1.0;
  try {
    GameTree tree(s);
    FAIL("the tree was built");
  } catch (const ResourceError& e) {
    const std::string what = e.what();
    CHECK(what.find("more than the memory budget of 1 MiB") != std::string::npos);
    CHECK(what.find("reduce game.trajectories") != std::string::npos);
    CHECK(what.find("joint actions over 3 levels") != std::string::npos);
  }
  // the upper bound from the counts alone is never below the exact size
  const TreeSizeEstimate bound = UpperBoundTreeSize(test::Shipped("ic"));
  const GameTree tree(test::Shipped("ic"));
  CHECK(bound.bytes >= tree.estimate().bytes);
  CHECK(bound.edges_per_level[2] == 125.0 * 125.0 * 125.0);
  CHECK(tree.estimate().total_edges ==
        static_cast<double>(tree.edge_count(0) + tree.edge_count(1) + tree.edge_count(2)));
}

TEST_CASE("the budget counts the edge rows like nodes share, and bounds what the tree holds") {
  // IC: one row per edge would be about 43 MiB; its kinds of nodes keep 18
  const Scenario ic = test::Shipped("ic");
  const GameTree full(ic);
  const double row_mib = full.estimate().mib();
  CHECK(full.memory_bytes() <= full.estimate().bytes);
  const TreeSizeEstimate bound = UpperBoundTreeSize(ic);
  REQUIRE(bound.mib() > 2.0 * row_mib);
  // a budget between the two builds the tree: the rows fit
  Scenario between = ic;
  between.game.memory_budget_mib = 0.5 * (row_mib + bound.mib());
  CHECK_NOTHROW(GameTree{between});
  // a budget below the rows refuses it, naming what the rows need
  Scenario below = ic;
  below.game.memory_budget_mib = 0.9 * row_mib;
  try {
    GameTree tree(below);
    FAIL("the tree was built");
  } catch (const ResourceError& e) {
    char need[32];
    std::snprintf(need, sizeof need, "would need %.0f MiB", row_mib);
    CHECK(std::string(e.what()).find(need) != std::string::npos);
  }
  // without like nodes every node has its own rows: more memory, still within its estimate
  const GameTree own(ic, 0, GameTree::LikeNodes::kNone);
  CHECK(own.memory_bytes() > full.memory_bytes());
  CHECK(own.memory_bytes() <= own.estimate().bytes);
}

TEST_CASE("tree summary counts trajectories per vehicle, level and maneuver") {
  const GameTree tree(test::Shipped("pp"));
  const TreeSummary s = SummarizeTree(tree);
  REQUIRE(s.vehicles.size() == 2);
  // the parked vehicle is at rest: one wait (stay) and four proceed trajectories at the root
  CHECK(s.vehicles[0].levels[0].wait == 1);
  CHECK(s.vehicles[0].levels[0].proceed == 4);
  for (int k = 0; k < s.levels; ++k) {
    const auto& c = s.vehicles[1].levels[k];
    CHECK(c.wait + c.proceed == tree.lattice(1).level_trajectory_count(k));
  }
  CHECK(TreeSummaryText(s).find("total joint actions") != std::string::npos);
}

TEST_CASE("like nodes: an earlier node of the same kind with every edge's numbers bit for bit") {
  auto same_bits = [](float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; };
  for (const char* name : {"lt", "ic", "pp"}) {
    CAPTURE(name);
    const Scenario s = test::Shipped(name);
    const GameTree tree(s);
    const GameTree plain(s, 0, GameTree::LikeNodes::kNone);
    const int n = tree.vehicle_count();
    const int last = tree.levels() - 1;
    int64_t shared = 0, wrong = 0;
    std::vector<int> ma(n), mb(n);
    for (int k = 0; k < tree.levels(); ++k) {
      for (int64_t node = 0; node < tree.node_count(k); ++node) {
        CHECK(plain.LikeNode(k, node) == node);
        const int64_t like = tree.LikeNode(k, node);
        REQUIRE(like <= node);
        CHECK(tree.LikeNode(k, like) == like);  // the first of its kind
        if (like == node) continue;
        ++shared;
        // the members' like lattice nodes, each starting from the same state
        tree.NodeMembers(k, node, ma.data());
        tree.NodeMembers(k, like, mb.data());
        for (int i = 0; i < n; ++i) {
          CHECK(tree.LikeLatticeNode(i, ma[i]) == mb[i]);
          const LatticeNode& a = tree.lattice(i).nodes()[ma[i]];
          const LatticeNode& b = tree.lattice(i).nodes()[mb[i]];
          CHECK(a.state.s_m == b.state.s_m);
          CHECK(a.state.v_mps == b.state.v_mps);
          REQUIRE(a.trajectory_count == b.trajectory_count);
          for (int t = 0; t < a.trajectory_count; ++t) {
            const Trajectory& ta = tree.lattice(i).trajectories()[a.first_trajectory + t];
            const Trajectory& tb = tree.lattice(i).trajectories()[b.first_trajectory + t];
            wrong += ta.maneuver != tb.maneuver || ta.target_speed_mps != tb.target_speed_mps ||
                     !same_bits(tree.progress(i, a.first_trajectory + t),
                                tree.progress(i, b.first_trajectory + t));
            if (k == last)
              wrong += !same_bits(tree.continuation_progress(i, a.first_trajectory + t),
                                  tree.continuation_progress(i, b.first_trajectory + t));
          }
        }
        // every joint action's safety for every vehicle, the same bits
        REQUIRE(tree.action_count(k, node) == tree.action_count(k, like));
        for (int64_t e = 0; e < tree.action_count(k, node); ++e)
          for (int i = 0; i < n; ++i) {
            const int64_t ea = tree.edge_begin(k, node) + e, eb = tree.edge_begin(k, like) + e;
            wrong += !same_bits(tree.safety(k, ea, i), tree.safety(k, eb, i));
            if (k == last)
              wrong += !same_bits(tree.continuation_safety(ea, i), tree.continuation_safety(eb, i));
          }
      }
    }
    CHECK(wrong == 0);
    // many histories reach the same states on these roads
    CHECK(shared > tree.node_count(last) / 5);
  }
  // a synthetic game's utilities are arbitrary per trajectory: no node is like another
  const GameTree synthetic(test::FlatSyntheticGame());
  for (int k = 0; k < synthetic.levels(); ++k)
    for (int64_t node = 0; node < synthetic.node_count(k); ++node)
      CHECK(synthetic.LikeNode(k, node) == node);
}

TEST_CASE("kind numbers: 0, 1, 2, ... in order of the kinds' first nodes, shared by like nodes") {
  for (const char* name : {"lt", "ic", "pp"}) {
    CAPTURE(name);
    const Scenario s = test::Shipped(name);
    for (const GameTree::LikeNodes like :
         {GameTree::LikeNodes::kFind, GameTree::LikeNodes::kNone}) {
      const GameTree tree(s, 0, like);
      for (int k = 0; k < tree.levels(); ++k) {
        CAPTURE(k);
        // counted independently: a kind's number is how many first nodes come before it
        int64_t firsts = 0;
        std::vector<int64_t> number_of_first(size_t(tree.node_count(k)), -1);
        int64_t wrong = 0;
        for (int64_t node = 0; node < tree.node_count(k); ++node) {
          const int64_t first = tree.LikeNode(k, node);
          if (first == node) number_of_first[size_t(node)] = firsts++;
          wrong += tree.KindIndex(k, node) != number_of_first[size_t(first)];
        }
        CHECK(wrong == 0);
        CHECK(tree.kind_count(k) == firsts);
        if (like == GameTree::LikeNodes::kNone) CHECK(tree.kind_count(k) == tree.node_count(k));
      }
      const int last = tree.levels() - 1;
      if (like == GameTree::LikeNodes::kFind) CHECK(tree.kind_count(last) < tree.node_count(last));
    }
  }
}

TEST_CASE("visiting by kind: every node once, each kind's first before the nodes like it") {
  for (const char* name : {"lt", "pp", "ic"}) {
    CAPTURE(name);
    const GameTree tree(test::Shipped(name));
    for (int level = 0; level < tree.levels(); ++level) {
      CAPTURE(level);
      const int64_t nodes = tree.node_count(level);
      // in node order: first() exactly at the nodes that are their own kind, like() with it
      std::vector<int> seen(size_t(nodes), 0);
      int64_t firsts = 0;
      ForEachNodeByKind(
          tree, level,
          [&](int64_t node) {
            ++seen[size_t(node)];
            ++firsts;
            CHECK(tree.LikeNode(level, node) == node);
          },
          [&](int64_t kind, int64_t node) {
            ++seen[size_t(node)];
            CHECK(kind < node);
            CHECK(kind == tree.LikeNode(level, node));
            CHECK(FirstOfKind(tree, level, kind));
          });
      CHECK(std::count(seen.begin(), seen.end(), 1) == nodes);
      // by kind: a permutation whose kinds are contiguous, each opened by its first node, in
      // increasing order within a kind
      const ConstSpan<uint32_t> order = tree.nodes_by_kind(level);
      REQUIRE(int64_t(order.size()) == nodes);
      std::set<int64_t> closed;
      int64_t kinds = 0, current = -1, previous = -1;
      VisitByKind(tree, level, [&](int64_t kind, int64_t node) {
        if (kind != current) {
          CHECK(kind == node);  // a kind opens with its first node
          CHECK(closed.insert(kind).second);
          current = kind;
          ++kinds;
        } else {
          CHECK(node > previous);
        }
        previous = node;
      });
      CHECK(kinds == firsts);
      CHECK(std::set<int64_t>(order.begin(), order.end()).size() == size_t(nodes));
    }
    // the last level of these trees has like nodes, so the check above is not vacuous
    const int last = tree.levels() - 1;
    int64_t like = 0;
    for (int64_t node = 0; node < tree.node_count(last); ++node) like += !FirstOfKind(tree, last, node);
    CHECK(like > 0);
  }
}

TEST_CASE("every lattice node's trajectories are the generator's for its state, bit for bit") {
  // the lattice generates a repeated state's trajectories once and copies them (and their
  // continuations, which copies share): check every node against a generation of its own, the
  // summed counts, and that a repeated last-level state names its first node's continuations
  auto same_samples = [](const std::vector<TrajectorySample>& a,
                         const std::vector<TrajectorySample>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(TrajectorySample)) == 0);
  };
  for (const char* name : {"lt", "pp", "ic"}) {
    CAPTURE(name);
    const Scenario s = test::Shipped(name);
    const GameTree tree(s);
    const World& world = tree.world();
    const GameSettings& game = s.game;
    int repeated = 0;
    int64_t shared_states = 0;  // last-level nodes naming an earlier node's continuations
    for (int i = 0; i < tree.vehicle_count(); ++i) {
      const VehicleLattice& lat = tree.lattice(i);
      const Path& path = world.path(lat.path_index());
      GenerationReport report;
      int64_t wrong = 0;
      std::set<std::tuple<double, double, double>> states;
      std::map<std::tuple<double, double, double>, const LatticeNode*> first_at_last;
      int64_t unshared = 0;
      const int last = tree.levels() - 1;
      for (const LatticeNode& node : lat.nodes()) {
        repeated += !states.insert({node.state.s_m, node.state.v_mps, node.state.a_mps2}).second;
        if (node.level == last) {
          const auto first =
              first_at_last.emplace(std::make_tuple(node.state.s_m, node.state.v_mps, node.state.a_mps2), &node);
          for (int k = 0; !first.second && k < node.trajectory_count; ++k)
            unshared += &lat.continuation(node.first_trajectory + k) !=
                        &lat.continuation(first.first->second->first_trajectory + k);
        }
        const TrajectoryRequest rq = TrajectoryRequestFor(world, s.vehicles[i], game, node.state);
        const std::vector<Trajectory> own = GenerateTrajectories(rq, &report);
        REQUIRE(static_cast<int>(own.size()) == node.trajectory_count);
        for (int k = 0; k < node.trajectory_count; ++k) {
          const Trajectory& t = lat.trajectories()[node.first_trajectory + k];
          wrong += t.maneuver != own[k].maneuver || t.aggressive != own[k].aggressive ||
                   t.target_speed_mps != own[k].target_speed_mps ||
                   t.s_transient_end_m != own[k].s_transient_end_m ||
                   !same_samples(t.step, own[k].step);
          if (node.level == last) {
            const int count = static_cast<int>(std::lround(game.dt_h_s / game.sample_dt_s));
            wrong += !same_samples(lat.continuation(node.first_trajectory + k),
                                   SampleTrajectory(path, own[k].profile, own[k].s_start_m,
                                                    game.dt_p_s, game.sample_dt_s, count));
          }
        }
      }
      CHECK(wrong == 0);
      CHECK(unshared == 0);
      shared_states += lat.level_node_count(last) - static_cast<int64_t>(first_at_last.size());
      CHECK(report.candidates == lat.report().candidates);
      CHECK(report.dropped_infeasible == lat.report().dropped_infeasible);
      CHECK(report.dropped_merged == lat.report().dropped_merged);
    }
    CHECK(repeated > 10);  // states are reached again on these roads
    CHECK(shared_states > 0);
  }
}

TEST_CASE("every shipped scenario keeps a proceed trajectory wherever a curve lies ahead") {
  // a target too fast for a turn slows for it, so no node on a curved path loses every
  // proceed trajectory to the lateral limit; every kept trajectory respects that limit
  for (const char* name : {"lt", "rt", "pp", "mbi", "ic"}) {
    CAPTURE(name);
    const Scenario s = test::Shipped(name);
    const GameTree tree(s);
    int capped = 0;
    for (int i = 0; i < tree.vehicle_count(); ++i) {
      const VehicleLattice& lat = tree.lattice(i);
      const Path& path = tree.world().path(lat.path_index());
      const bool curved = path.MaxAbsCurvature(0.0, path.length()) > 1e-3;
      capped += lat.report().capped_for_curve;
      for (const LatticeNode& node : lat.nodes()) {
        int proceed = 0;
        for (int k = node.first_trajectory; k < node.first_trajectory + node.trajectory_count; ++k) {
          const Trajectory& t = lat.trajectories()[k];
          proceed += t.maneuver == Maneuver::kProceed;
          CHECK(t.peak_lat_accel_mps2 <= s.game.limits.max_lat_accel_mps2 + 1e-9);
          CHECK(t.profile.peak_abs_accel_mps2() <= s.game.limits.max_accel_mps2 + 1e-6);
          CHECK(t.profile.peak_abs_jerk_mps3() <= s.game.limits.max_jerk_mps3 + 1e-6);
        }
        if (curved) CHECK(proceed > 0);
      }
    }
    // the turning scenarios' lattices hold capped targets, the straight ones none
    const std::string n = name;
    CHECK((capped > 0) == (n == "lt" || n == "rt" || n == "mbi"));
  }
}
