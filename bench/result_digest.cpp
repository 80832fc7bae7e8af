// gdch_result_digest: one digest per scenario of every tree table, and one per scenario and
// model of every solution and belief at every node of every level, for checking that a change
// to the engine changes no result (docs/performance.md, "Checking that nothing changed").
//   gdch_result_digest SCENARIO.json...
// Prints "FILE tree DIGEST" and "FILE MODEL DIGEST" lines; run it before and after a change
// and compare the outputs. Every model is solved ahead first (PrepareRuns, as gdch solve
// --types all does) for every type combination; with more than 25 combinations every sixth is
// digested.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "core/model/solve_play.h"
#include "core/model/solve_session.h"
#include "core/tree/game_tree.h"

namespace {

using namespace gdch;

// FNV-1a over the bytes of the values added
class Digest {
 public:
  void Bytes(const void* data, size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      hash_ ^= b[i];
      hash_ *= 1099511628211ull;
    }
  }
  template <typename T>
  void Add(const T& value) {
    Bytes(&value, sizeof value);
  }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 1469598103934665603ull;
};

// every pair's gap, u_s and (last level) continuation gap, every edge's step and continuation
// safety
uint64_t TreeDigest(const GameTree& tree) {
  Digest d;
  const int n = tree.vehicle_count(), last = tree.levels() - 1;
  for (int k = 0; k < tree.levels(); ++k) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const VehicleLattice& li = tree.lattice(i);
        const VehicleLattice& lj = tree.lattice(j);
        for (int ti = li.level_trajectory_begin(k); ti < li.level_trajectory_begin(k + 1); ++ti)
          for (int tj = lj.level_trajectory_begin(k); tj < lj.level_trajectory_begin(k + 1); ++tj) {
            d.Add(tree.PairGap(k, i, j, ti, tj));
            d.Add(tree.PairSafety(k, i, j, ti, tj));
            if (k == last) d.Add(tree.PairContinuationGap(i, j, ti, tj));
          }
      }
    for (int64_t e = 0; e < tree.edge_count(k); ++e)
      for (int i = 0; i < n; ++i) {
        d.Add(tree.safety(k, e, i));
        if (k == last) d.Add(tree.continuation_safety(e, i));
      }
  }
  return d.value();
}

void AddSolution(Digest& d, const Solution& s) {
  d.Add(s.mixed);
  for (int t : s.trajectories) d.Add(t);
  for (double p : s.probabilities) d.Add(p);
  d.Add(-7);
}

void AddBeliefs(Digest& d, const BeliefReport& report) {
  for (const VehicleBelief& b : report.about) {
    d.Add(b.vehicle);
    d.Add(b.reset);
    for (const std::string& m : b.models) d.Bytes(m.data(), m.size());
    for (uint64_t mask : b.masks) d.Add(mask);
  }
  d.Add(-9);
}

void DigestScenario(const std::string& file) {
  const Scenario scenario = LoadScenarioFile(file);
  const GameTree tree(scenario);
  std::printf("%s tree %016llx\n", file.c_str(), static_cast<unsigned long long>(TreeDigest(tree)));
  SolveSession session(tree);
  const int n = tree.vehicle_count();
  const std::vector<std::vector<double>> combos = AllTypeCombinations(scenario.game.type_grid, n);
  const std::vector<std::string> names = session.registry().Names();
  std::vector<std::vector<VehicleModel>> assignments;
  for (const std::string& m : names) assignments.push_back(HomogeneousAssignment(scenario, m));
  PrepareRuns(session, assignments, combos, 0);
  const size_t step = combos.size() > 25 ? 6 : 1;
  for (size_t m = 0; m < names.size(); ++m) {
    const BehaviourModel& model = *session.registry().Find(names[m]);
    Digest d;
    for (size_t c = 0; c < combos.size(); c += step)
      for (int i = 0; i < n; ++i) {
        const ModelQuery q{i, combos[c], assignments[m][size_t(i)].options};
        for (int level = 0; level < tree.levels(); ++level)
          for (int64_t node = 0; node < tree.node_count(level); ++node) {
            AddSolution(d, model.Solve(session, q, level, node));
            AddBeliefs(d, model.Beliefs(session, q, level, node));
          }
      }
    std::printf("%s %s %016llx\n", file.c_str(), names[m].c_str(),
                static_cast<unsigned long long>(d.value()));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: gdch_result_digest SCENARIO.json...\n");
    return 2;
  }
  for (int a = 1; a < argc; ++a) {
    try {
      DigestScenario(argv[a]);
    } catch (const InputError& e) {
      std::fprintf(stderr, "gdch_result_digest: %s: %s\n", argv[a], e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gdch_result_digest: %s: %s\n", argv[a], e.what());
      return 1;
    }
  }
  return 0;
}
