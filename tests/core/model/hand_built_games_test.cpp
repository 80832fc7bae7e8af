// Small games whose every model's answer is worked out by hand in the comments.
#include <doctest/doctest.h>

#include <cmath>

#include "core/model/automaton.h"
#include "core/model/level_k.h"
#include "core/model/robust.h"
#include "core/model/subgame_perfect.h"
#include "core/utility/combined_utility.h"
#include "tests/core/model/synthetic_games.h"

using namespace gdch;
using namespace gdch::test;
using V = std::vector<int>;

// Chicken, types (0, 0), lexicographic: u = 1 + progress when safety > 0, else safety.
// Payoffs (V1, V2): WW (1.2, 1.2), WP (1.2, 2.0), PW (2.0, 1.2), PP (-1, -1); trajectory 0 is
// the wait, 1 the proceed. The continuation repeats the step, so values equal step utilities.
TEST_CASE("chicken: every model by hand") {
  const GameTree tree(Chicken());
  SolveSession s(tree);
  const std::vector<double> t00 = {0.0, 0.0};

  // two pure equilibria WP and PW with equal sums (3.2); the key (vehicle 1 first, wait
  // before proceed) selects WP
  const SubgamePerfect& spne = SpneFor(s, t00);
  CHECK(spne.At(0, 0).equilibria == 2);
  CHECK(spne.At(0, 0).selected == 1);  // V1 local 0 (wait), V2 local 1 (proceed)
  CHECK(spne.At(0, 0).value[0].score == doctest::Approx(1.2));
  CHECK(spne.At(0, 0).value[1].score == doctest::Approx(2.0));
  CHECK(Root(s, "spne", t00, 0) == V{0});
  CHECK(Root(s, "spne", t00, 1) == V{1});
  SpneOptions all;
  all.spne_set = SpneSet::kAll;
  CHECK(Root(s, "spne", t00, 0, all) == V{0, 1});

  // SSPE: V1 against P: u_s(W,P) = 1 >= min(1, 0), u_s(P,P) = -1 is not; V2 against W: both safe
  CHECK(Root(s, "sspe", t00, 0) == V{0});
  CHECK(Root(s, "sspe", t00, 1) == V{0, 1});
  // MSPE: V1's maneuver is wait, best proceed against P is -1 < 1.2; V2's proceed 2.0 > wait 1.2
  CHECK(Root(s, "mspe", t00, 0) == V{0});
  CHECK(Root(s, "mspe", t00, 1) == V{1});

  // maxmax: W -> max(1.2, 1.2), P -> max(2.0, -1): proceed; maxmin: W -> 1.2, P -> -1: wait
  CHECK(Root(s, "maxmax", t00, 0) == V{1});
  CHECK(Root(s, "maxmin", t00, 0) == V{0});

  // automata: best-case step safety is 1 for both trajectories
  CHECK(Root(s, "ac", t00, 0) == V{0});
  CHECK(Root(s, "nac", t00, 0) == V{1});
  CHECK(Root(s, "ac", {1.0, 0.0}, 0) == V{0});  // m_W = 1 >= 1
  AutomatonOptions worst;
  worst.step_safety = StepSafetyReference::kWorstCase;
  // worst case: the proceed's safety is -1 < 0, so NAC waits
  CHECK(Root(s, "nac", t00, 0, worst) == V{0});

  // l1 at the root believes every AC and NAC type: level-0 plays W or P
  // pairs (eq. 3): the best pair is (P, W) with 2.0
  CHECK(Root(s, "l1", t00, 0) == V{1});
  // expected: W -> (1.2 + 1.2) / 2, P -> (2.0 - 1) / 2 = 0.5: wait
  LevelKOptions expected;
  expected.response = LevelKResponse::kExpected;
  CHECK(Root(s, "l1", t00, 0, expected) == V{0});
  // union: the best response to W is P, to P is W
  LevelKOptions uni;
  uni.response = LevelKResponse::kUnion;
  CHECK(Root(s, "l1", t00, 0, uni) == V{0, 1});

  // robust with gamma_R = 0: V2's cells predict {W} (ac), {P} (nac, l1, mspe), {W, P} (sspe):
  // wait is worth 1.2 against all; proceed's worst case is -1 (against {P})
  CHECK(Root(s, "robust", t00, 0) == V{0});
  RobustOptions mean;
  mean.robust_inner = RobustInner::kMean;
  CHECK(Root(s, "robust", t00, 0, mean) == V{0});

  // QLk, lambda 1: level-0 V2: U(W) = 1.2, U(P) = 2.0, so P0(W) = 1 / (1 + e^0.8);
  // EU(W) = 1.2, EU(P) = 2 P0(W) - P0(P); P1(W) = 1 / (1 + exp(EU(P) - EU(W)))
  const Solution q = s.Solve("qlk", ModelQuery{0, t00, {}}, 0, 0);
  const double p0w = 1.0 / (1.0 + std::exp(0.8));
  const double eu_p = 2.0 * p0w - (1.0 - p0w);
  REQUIRE(q.mixed);
  CHECK(q.probabilities[0] == doctest::Approx(1.0 / (1.0 + std::exp(eu_p - 1.2))));
  CHECK(q.probabilities[0] + q.probabilities[1] == doctest::Approx(1.0));
}

// V1 may wait or proceed; V2 has a single trajectory. At level 0 every pair is safe and
// proceeding earns more (one-step: proceed). But proceeding leads to a node where every
// option of V1 crashes (-1), while waiting leads to a node where proceeding is safe (2.0).
// With the discounted mean over the remaining step, the next step and the continuation:
//   wait:    (1.2 + 2 * 2.0) / 3 = 1.733,   proceed: (2.0 + 2 * -1) / 3 = 0.
TEST_CASE("l1 looks ahead: the one-step and the look-ahead answers differ") {
  SyntheticGame g;
  g.maneuvers = {{W, P}, {W}};
  g.levels = 2;
  // V1's level-1 trajectories 4 and 5 follow its root proceed (trajectory 1)
  g.pair_safety = [](int level, int, int, int ti, int) { return level == 1 && ti >= 4 ? -1.0 : 1.0; };
  g.continuation_safety = [](int, int, int ti, int) { return ti >= 4 ? -1.0 : 1.0; };
  g.progress = [](int i, int t) { return i == 0 && t % 2 == 1 ? 1.0 : 0.2; };
  g.continuation_progress = g.progress;
  const GameTree tree(g);
  SolveSession s(tree);
  const std::vector<double> types = {0.0, 0.0};
  // the one-step answer (maxmax here: everything safe, proceed progresses most)
  CHECK(Root(s, "maxmax", types, 0) == V{1});
  // the look-ahead answer
  CHECK(Root(s, "l1", types, 0) == V{0});
  const LevelKNode& root = LevelKFor(s, 0, 0.0, {}).At(0, 0);
  CHECK(root.value.score == doctest::Approx((1.2 + 2 * 2.0) / 3.0));
  // after waiting, l1 proceeds; after proceeding, every option is equally bad
  CHECK(LevelKFor(s, 0, 0.0, {}).At(1, 0).solution == V{1});
  CHECK(LevelKFor(s, 0, 0.0, {}).At(1, 1).solution == V{0, 1});
  // SPNE agrees: V1 waits at the root
  CHECK(Root(s, "spne", types, 0) == V{0});
}

// A 3 x 3 game over one level: V1 and V2 each have one wait and two proceeds (slow, fast).
// Safety: a fast proceed against anything but a wait is -1; slow against slow is 0.3; the rest 1.
// Progress: wait 0.1, slow 0.5, fast 1.0. Types (0.5, 0.5): u = 1 + progress when safety > 0.5.
//         V2: W        S          F
//   V1 W  (1.1, 1.1) (1.1, 1.5) (1.1, 2.0)
//      S  (1.5, 1.1) (0.3, 0.3) (-1, -1)
//      F  (2.0, 1.1) (-1, -1)   (-1, -1)
// Pure equilibria: (W, F) and (F, W), sums 3.1 each; the key (V1 first, wait first) picks (W, F).
TEST_CASE("3 x 3: equilibria, satisficing sets, automata") {
  SyntheticGame g;
  g.maneuvers = {{W, P, P}, {W, P, P}};
  g.levels = 1;
  auto safety = [](int ti, int tj) {
    if ((ti == 2 && tj != 0) || (tj == 2 && ti != 0)) return -1.0;
    if (ti == 1 && tj == 1) return 0.3;
    return 1.0;
  };
  g.pair_safety = [safety](int, int, int, int ti, int tj) { return safety(ti, tj); };
  g.continuation_safety = [safety](int, int, int ti, int tj) { return safety(ti, tj); };
  g.progress = [](int, int t) { return t == 0 ? 0.1 : (t == 1 ? 0.5 : 1.0); };
  g.continuation_progress = g.progress;
  const GameTree tree(g);
  SolveSession s(tree);
  const std::vector<double> types = {0.5, 0.5};
  CHECK(SpneFor(s, types).At(0, 0).equilibria == 2);
  CHECK(Root(s, "spne", types, 0) == V{0});
  CHECK(Root(s, "spne", types, 1) == V{2});
  // SSPE V1 against F: only the wait is safe (1 >= min(1, 0.5)); V2 against W: all are safe
  CHECK(Root(s, "sspe", types, 0) == V{0});
  CHECK(Root(s, "sspe", types, 1) == V{0, 1, 2});
  // MSPE V2: maneuver proceed; the wait gives 1.1; slow 1.5 and fast 2.0 both beat it
  CHECK(Root(s, "mspe", types, 1) == V{1, 2});
  // best-case step safety: W 1, S 1 (against W), F 1 (against W): AC(0.5) waits, NAC proceeds both
  CHECK(Root(s, "ac", types, 0) == V{0});
  CHECK(Root(s, "nac", types, 0) == V{1, 2});
  // worst case: W 1, S -1, F -1: NAC(0.5) finds no proceed safe enough and waits
  AutomatonOptions worst;
  worst.step_safety = StepSafetyReference::kWorstCase;
  CHECK(Root(s, "nac", types, 0, worst) == V{0});
  // maxmin: W 1.1, S -1, F -1
  CHECK(Root(s, "maxmin", types, 0) == V{0});
  // maxmax: W 1.1, S 1.5, F 2.0
  CHECK(Root(s, "maxmax", types, 0) == V{2});

  // l1: every AC type waits (m_W = 1), every NAC type proceeds slow or fast (both 1), so the
  // believed level-0 set is {W, S, F}. Pairs: the best pair is (F, W) at 2.0.
  CHECK(Root(s, "l1", types, 0) == V{2});
  // expected: W 1.1; S (1.5 + 0.3 - 1) / 3 = 0.27; F (2 - 1 - 1) / 3 = 0
  LevelKOptions expected;
  expected.response = LevelKResponse::kExpected;
  CHECK(Root(s, "l1", types, 0, expected) == V{0});
  // union: against W the best is F; against S and F it is W
  LevelKOptions uni;
  uni.response = LevelKResponse::kUnion;
  CHECK(Root(s, "l1", types, 0, uni) == V{0, 2});
  // robust (gamma_R 0.5): the ac cells predict {W}, the nac cells {S, F}, l1 {F}. Waiting is
  // worth 1.1 against every prediction; slow proceed has at most 0.3 against {S, F}, fast -1
  // against {F}: whatever the satisficing cells predict, the worst case picks the wait.
  CHECK(Root(s, "robust", types, 0) == V{0});

  // QLk (lambda 1): level-0 V2's best-case utilities are W 1.1, S 1.5, F 2.0; V1's expected
  // value of each own action against that mixture, then its softmax
  const double z0 = std::exp(1.1) + std::exp(1.5) + std::exp(2.0);
  const double p0[3] = {std::exp(1.1) / z0, std::exp(1.5) / z0, std::exp(2.0) / z0};
  const double eu[3] = {1.1, 1.5 * p0[0] + 0.3 * p0[1] - 1.0 * p0[2], 2.0 * p0[0] - p0[1] - p0[2]};
  const double z1 = std::exp(eu[0]) + std::exp(eu[1]) + std::exp(eu[2]);
  const Solution q = s.Solve("qlk", ModelQuery{0, types, {}}, 0, 0);
  for (int a = 0; a < 3; ++a) CHECK(q.probabilities[a] == doctest::Approx(std::exp(eu[a]) / z1));
}

TEST_CASE("no pure equilibrium: the joint action of least maximal regret") {
  // with shared pair safeties such stage games are rare: search random one-level games of
  // three vehicles (deterministically) and check the fallback on the first found, by brute force
  auto rng = Rng(404);
  bool found = false;
  for (int attempt = 0; attempt < 4000 && !found; ++attempt) {
    const SyntheticGame g = RandomGame(rng, 3, 1, 2);
    const GameTree tree(g);
    SolveSession s(tree);
    std::vector<double> types;
    for (int i = 0; i < 3; ++i) types.push_back(tree.scenario().game.type_grid[rng() % 5]);
    const NodeView view = MakeNodeView(tree, 0, 0);
    // payoff of vehicle i for joint action a: combined step utility averaged with the continuation
    auto payoff = [&](int i, int64_t a) {
      const int t = view.Trajectory(i, a);
      const double step = CombinedUtility(tree.safety(0, a, i), tree.progress(i, t), types[i], Aggregation::kLexicographic);
      const double cont = CombinedUtility(tree.continuation_safety(a, i), tree.continuation_progress(i, t), types[i],
                                          Aggregation::kLexicographic);
      return (step + cont) / 2.0;
    };
    auto regret = [&](int64_t a) {
      double r = 0;
      for (int i = 0; i < 3; ++i)
        for (int x = 0; x < view.count[i]; ++x) r = std::max(r, payoff(i, view.WithLocal(a, i, x)) - payoff(i, a));
      return r;
    };
    int nash = 0;
    double least = 1e9;
    for (int64_t a = 0; a < view.actions; ++a) {
      nash += regret(a) <= 1e-9;
      least = std::min(least, regret(a));
    }
    const EquilibriumNode& e = SpneFor(s, types).At(0, 0);
    CHECK(e.equilibria == nash);
    if (nash > 0) continue;
    found = true;
    CHECK(regret(e.selected) == doctest::Approx(least));
  }
  CHECK(found);
}
