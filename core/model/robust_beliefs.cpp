#include "core/model/robust_beliefs.h"

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "core/model/automaton.h"
#include "core/model/impatient.h"
#include "core/model/level_k.h"
#include "core/model/one_step_response.h"
#include "core/model/satisficing.h"
#include "core/model/subgame_perfect.h"

namespace gdch {

LevelKOptions RobustLevel1Options(const RobustOptions& o) {
  LevelKOptions l1;
  l1.belief_rule = o.belief_rule;
  l1.step_safety = o.step_safety;
  return l1;
}

std::vector<double> RobustCellProfile(int vehicles, double gamma, int j, double type) {
  std::vector<double> types(size_t(vehicles), gamma);
  types[j] = type;
  return types;
}

std::vector<std::string> RobustBeliefs::CellModelsOf(const RobustOptions& options, int levels) {
  std::vector<std::string> m = {"ac", "nac", "l1", "sspe", "mspe"};
  if (options.switching_cells)
    for (int w : BelievedPatiences(levels)) m.push_back("impatient:patience=" + std::to_string(w));
  return m;
}

RobustBeliefs::RobustBeliefs(SolveSession& session, double gamma, const RobustOptions& options)
    : session_(session),
      gamma_(gamma),
      options_(RobustLevel1Options(options)),
      cell_models_(CellModelsOf(options, session.tree().levels())),
      patiences_(options.switching_cells ? BelievedPatiences(session.tree().levels()) : std::vector<int>{}),
      tracker_(session.tree()) {
  static_assert(5 + kMaxBelievedPatiences <= ModelMasks::kCapacity, "the cells must fit the masks");
  const GameTree& tree = session.tree();
  const size_t n = size_t(tree.vehicle_count());
  int64_t offset = 0;
  for (int level = 0; level < tree.levels(); ++level) {
    level_offset_.push_back(offset);
    offset += tree.node_count(level);
  }
  kept_.resize(n);
  level1_.assign(n, {});
  equilibria_.assign(n, {});
  prepared_.assign(n, 0);
  filled_.assign(n, 0);
}

void RobustBeliefs::Prepare(int j) {
  if (prepared_[j]) return;
  const std::vector<double>& grid = session_.type_grid();
  const int n = session_.tree().vehicle_count();
  session_.FillStepSafety(options_.step_safety, j);
  for (double type : grid) {
    level1_[j].push_back(&LevelKFor(session_, j, type, options_));
    equilibria_[j].push_back(&SpneFor(session_, RobustCellProfile(n, gamma_, j, type)));
  }
  prepared_[j] = 1;
}

void RobustBeliefs::Fill(int j) {
  if (filled_[j]) return;
  if (!prepared_[j]) throw std::logic_error("robust beliefs filled before they were prepared");
  const GameTree& tree = session_.tree();
  const int models = static_cast<int>(cell_models_.size());
  const int types = static_cast<int>(session_.type_grid().size());
  // every cell of every node above the last level has a slot
  const size_t cells = cell_models_.size() * session_.type_grid().size();
  kept_[j] = std::make_unique<KeptPredictions>();
  kept_[j]->span.assign(size_t(level_offset_.back()) * cells, IndexSpan());
  kept_[j]->kept.assign(size_t(level_offset_.back()) * cells, 0);
  // is cell (m, g) consistent with `observed` played by j at the (parent) node?
  const CellTest test = [&](int level, int64_t node, int v, int m, int g, int observed) {
    const IndexSpan p = Keep(level, node, v, m, g);
    if (options_.belief_rule == BeliefRule::kTrajectory)
      return std::binary_search(p.begin(), p.end(), observed);
    const NodeView view = MakeNodeView(tree, level, node);
    const auto& maneuvers = NodeManeuvers(tree, view, v);
    for (int a : p)
      if (maneuvers[a] == maneuvers[observed]) return true;
    return false;
  };
  // top down: a node's beliefs follow from its parent's and the predictions kept there; the
  // robust solvers read the predictions of every consistent cell above the last level
  for (int level = 0; level < tree.levels(); ++level) {
    const bool last = level + 1 == tree.levels();
    tracker_.FillLevel(level, j, models, test);
    if (last) continue;
    for (int64_t node = 0; node < tree.node_count(level); ++node) {
      if (MakeNodeView(tree, level, node).actions == 0) continue;
      const CellMasks& masks = tracker_.Computed(level, node, j);
      for (int m = 0; m < models; ++m)
        for (int g = 0; g < types; ++g)
          if (masks.masks[m] >> g & 1) Keep(level, node, j, m, g);
    }
  }
  filled_[j] = 1;
}

uint64_t RobustBeliefs::KeptKey(int level, int64_t node, int m, int g) const {
  const uint64_t types = session_.type_grid().size();
  const uint64_t cells = cell_models_.size() * types;
  return uint64_t(level_offset_[level] + node) * cells + uint64_t(m) * types + uint64_t(g);
}

IndexSpan RobustBeliefs::Keep(int level, int64_t node, int j, int m, int g) {
  if (level + 1 >= session_.tree().levels())
    throw std::logic_error("robust predictions are kept above the last level only");
  KeptPredictions& k = *kept_[j];
  const uint64_t key = KeptKey(level, node, m, g);
  if (!k.kept[key]) {
    PredictInto(MakeNodeView(session_.tree(), level, node), j, m, g, &k.scratch);
    k.span[key] = k.arena.Store(k.scratch);
    k.kept[key] = 1;
  }
  return k.span[key];
}

IndexSpan RobustBeliefs::Kept(int level, int64_t node, int j, int m, int g) const {
  const KeptPredictions* k = kept_[j].get();
  const uint64_t key = KeptKey(level, node, m, g);
  if (!k || level + 1 >= session_.tree().levels() || !k->kept[key])
    throw std::logic_error("robust prediction read before it was kept");
  return k->span[key];
}

void RobustBeliefs::PredictInto(const NodeView& view, int j, int m, int g,
                                std::vector<int>* out) const {
  const GameTree& tree = session_.tree();
  const double type = session_.type_grid()[g];
  switch (m) {
    case 0:
    case 1: {
      const FloatSpan safety =
          session_.FilledStepSafety(options_.step_safety, view.level, view.node, j);
      AutomatonActionsInto(m == 0 ? Automaton::kAccommodating : Automaton::kNonAccommodating,
                           safety, NodeManeuvers(tree, view, j), type, out);
      return;
    }
    case 3:
    case 4:
      // the equilibrium cells: j has the cell's type, everyone else the robust agent's own
      if (m == 3)
        SafetySatisfiedInto(*equilibria_[j][g], view, j, out);
      else
        ManeuverSatisfiedInto(*equilibria_[j][g], view, j, out);
      return;
    case kLevel1Cell: {
      const IndexSpan s = Level1Prediction(view.level, view.node, j, g);
      out->assign(s.begin(), s.end());
      return;
    }
    default: {
      // an impatient driver: its mode from its own waits on the way to the node
      const FloatSpan safety =
          session_.FilledStepSafety(options_.step_safety, view.level, view.node, j);
      const int waits = WaitsBefore(tree.lattice(j), view.member[j]);
      AutomatonActionsInto(ImpatientMode(waits, patiences_[size_t(m - 5)]), safety,
                           NodeManeuvers(tree, view, j), type, out);
    }
  }
}

IndexSpan RobustBeliefs::Level1Prediction(int level, int64_t node, int j, int g) const {
  return level1_[j][g]->At(level, node).solution;
}

int64_t RobustBeliefs::LeafPredictionInput(const NodeView& view, int j, int m, int g) const {
  switch (m) {
    case 0:
    case 1:
      return static_cast<int64_t>(options_.step_safety);
    case 2:
      return static_cast<int64_t>(reinterpret_cast<intptr_t>(level1_[j][g]));
    case 3:
    case 4:
      return equilibria_[j][g]->Selected(view.level, view.node);
    default:
      // (its prediction is shared at the same node alone: PredictsFromNodeAlone)
      return static_cast<int64_t>(options_.step_safety);
  }
}

RobustBeliefs& RobustBeliefsFor(SolveSession& session, double gamma, const RobustOptions& options) {
  struct Families {
    explicit Families(const GameTree&) {}
    std::map<std::tuple<double, int, int, bool>, std::unique_ptr<RobustBeliefs>> by_family;
  };
  Families& f = session.Cache<Families>();
  const std::tuple<double, int, int, bool> key{gamma, static_cast<int>(options.belief_rule),
                                               static_cast<int>(options.step_safety), options.switching_cells};
  return *FindOrBuild(session, f.by_family, key, "a robust belief family",
                      [&] { return std::make_unique<RobustBeliefs>(session, gamma, options); });
}

}  // namespace gdch
