#include "core/model/level_k_beliefs.h"

#include <algorithm>
#include <map>
#include <memory>

#include "core/base/parallel_for.h"
#include "core/model/automaton.h"
#include "core/model/impatient.h"
#include "core/model/level_k.h"
#include "core/model/one_step_response.h"

namespace gdch {

LevelKOptions LevelKBeliefFamily(const LevelKOptions& o) {
  LevelKOptions k;
  k.level = o.level;
  k.belief_rule = o.belief_rule;
  k.step_safety = o.step_safety;
  k.response = o.level > 1 ? o.response : LevelKResponse::kPairs;
  k.switching_level0 = o.switching_level0;
  return k;
}

LevelKBeliefs::LevelKBeliefs(SolveSession& session, const LevelKOptions& options)
    : session_(session),
      options_(LevelKBeliefFamily(options)),
      tracker_(session.tree()),
      believed_(size_t(session.tree().vehicle_count())),
      filled_(size_t(session.tree().vehicle_count()), 0),
      patiences_(options.level <= 1 && options.switching_level0
                     ? BelievedPatiences(session.tree().levels())
                     : std::vector<int>{}) {
  static_assert(2 + kMaxBelievedPatiences <= ModelMasks::kCapacity, "the cells must fit the masks");
}

void LevelKBeliefs::Fill(int j) {
  if (filled_[j]) return;
  const GameTree& tree = session_.tree();
  // the automata read j's step safety at every node: computed first, then only read
  if (options_.level <= 1) session_.FillStepSafety(options_.step_safety, j);
  const CellTest test = [this](int level, int64_t node, int v, int m, int g, int observed) {
    return Consistent(level, node, v, m, g, observed);
  };
  // the flags' slices: j's trajectories at each node with joint actions
  FlagTable& flags = believed_[j];
  flags.begin.assign(size_t(tree.levels()), {});
  flags.pool.assign(size_t(tree.levels()), {});
  for (int level = 0; level < tree.levels(); ++level) {
    std::vector<uint32_t>& begin = flags.begin[size_t(level)];
    begin.assign(size_t(tree.node_count(level)) + 1, 0);
    for (int64_t node = 0; node < tree.node_count(level); ++node) {
      const NodeView view = MakeNodeView(tree, level, node);
      begin[size_t(node) + 1] =
          begin[size_t(node)] + uint32_t(view.actions == 0 ? 0 : view.count[j]);
    }
    flags.pool[size_t(level)].assign(begin.back(), 0);
  }
  // top down: a node's beliefs follow from its parent's
  std::vector<int> actions;
  for (int level = 0; level < tree.levels(); ++level) {
    tracker_.FillLevel(level, j, cell_models(), test);
    for (int64_t node = 0; node < tree.node_count(level); ++node)
      ComputeBelieved(level, node, j, &actions);
  }
  filled_[j] = 1;
}

// the automaton level-0 cell m plays at the node: ac, nac, or an impatient driver's mode,
// which its own waits on the way to the node decide
Automaton LevelKBeliefs::CellAutomaton(const NodeView& view, int j, int m) const {
  if (m < 2) return m == 0 ? Automaton::kAccommodating : Automaton::kNonAccommodating;
  const int waits = WaitsBefore(session_.tree().lattice(j), view.member[j]);
  return ImpatientMode(waits, patiences_[size_t(m - 2)]);
}

int LevelKBeliefs::cell_models() const {
  return options_.level <= 1 ? 2 + static_cast<int>(patiences_.size()) : 1;
}

// is cell (model m, type g) consistent with `observed` played by j at the node?
bool LevelKBeliefs::Consistent(int level, int64_t node, int j, int m, int g, int observed) {
  const std::vector<double>& grid = session_.type_grid();
  const GameTree& tree = session_.tree();
  const NodeView view = MakeNodeView(tree, level, node);
  if (options_.level <= 1) {
    const FloatSpan safety =
        session_.FilledStepSafety(options_.step_safety, level, node, j);
    return AutomatonConsistent(CellAutomaton(view, j, m), safety, NodeManeuvers(tree, view, j), grid[g],
                               observed, options_.belief_rule);
  }
  LevelKOptions lower = options_;
  lower.level = options_.level - 1;
  const LevelKNode& r = LevelKFor(session_, j, grid[g], lower).At(level, node);
  if (options_.belief_rule == BeliefRule::kTrajectory)
    return std::binary_search(r.solution.begin(), r.solution.end(), observed);
  const auto& maneuvers = NodeManeuvers(tree, view, j);
  for (int a : r.solution)
    if (maneuvers[a] == maneuvers[observed]) return true;
  return false;
}

// the flags of j's actions some consistent cell plays (a node without actions keeps none)
void LevelKBeliefs::ComputeBelieved(int level, int64_t node, int j, std::vector<int>* scratch) {
  const GameTree& tree = session_.tree();
  const NodeView view = MakeNodeView(tree, level, node);
  if (view.actions == 0) return;
  FlagTable& table = believed_[j];
  char* flags = table.pool[size_t(level)].data() + table.begin[size_t(level)][size_t(node)];
  const CellMasks& masks = tracker_.Computed(level, node, j);
  const std::vector<double>& grid = session_.type_grid();
  // the automata's inputs are the same for every type
  const std::vector<Maneuver>* maneuvers = nullptr;
  FloatSpan safety;
  if (options_.level <= 1) {
    maneuvers = &NodeManeuvers(tree, view, j);
    safety = session_.FilledStepSafety(options_.step_safety, level, node, j);
  }
  std::vector<int>& actions = *scratch;
  for (size_t g = 0; g < grid.size(); ++g) {
    if (options_.level <= 1) {
      for (int m = 0; m < cell_models(); ++m) {
        if (!(masks.masks[m] >> g & 1)) continue;
        AutomatonActionsInto(CellAutomaton(view, j, m), safety, *maneuvers, grid[g], &actions);
        for (int x : actions) flags[x] = 1;
      }
    } else if (masks.masks[0] >> g & 1) {
      LevelKOptions lower = options_;
      lower.level = options_.level - 1;
      for (int x : LevelKFor(session_, j, grid[g], lower).At(level, node).solution) flags[x] = 1;
    }
  }
}

bool FillStepSafetyAhead(SolveSession& session,
                         const std::vector<std::pair<StepSafetyReference, int>>& which, int threads,
                         const std::function<bool()>& stop) {
  ParallelFor(
      which.size(), threads,
      [&](size_t t, int) { session.FillStepSafety(which[t].first, which[t].second); }, stop);
  for (const auto& [reference, vehicle] : which)
    if (!session.step_safety_filled(reference, vehicle)) return false;
  return true;
}

std::vector<BeliefLevel> LevelKBeliefChain(SolveSession& session, const LevelKOptions& options, int observer,
                                           int about, int level, int64_t node) {
  std::vector<BeliefLevel> chain;
  for (int k = options.level, holder = observer, subject = about; k >= 1; --k, std::swap(holder, subject)) {
    LevelKOptions at = options;
    at.level = k;
    LevelKBeliefs& family = LevelKBeliefsFor(session, at);
    family.Fill(subject);
    const CellMasks& m = family.Beliefs(level, node, subject);
    chain.push_back({k, holder, VehicleBelief{subject, LevelKCellModels(at, session.tree().levels()), m.masks.ToVector(), m.reset}});
  }
  return chain;
}

LevelKBeliefs& LevelKBeliefsFor(SolveSession& session, const LevelKOptions& options) {
  struct Families {
    explicit Families(const GameTree&) {}
    std::map<decltype(LevelKOptions{}.Tuple()), std::unique_ptr<LevelKBeliefs>> by_family;
  };
  Families& f = session.Cache<Families>();
  const LevelKOptions family = LevelKBeliefFamily(options);
  return *FindOrBuild(session, f.by_family, family.Tuple(), "a level-k belief family",
                      [&] { return std::make_unique<LevelKBeliefs>(session, family); });
}

}  // namespace gdch
