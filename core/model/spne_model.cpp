// spne: the vehicle's action in the selected subgame-perfect equilibrium (complete information).
#include <algorithm>

#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/subgame_perfect.h"

namespace gdch {
namespace {

class SpneModel : public BehaviourModel {
 public:
  std::string name() const override { return "spne"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override {
    return "subgame-perfect Nash equilibrium by backward induction with combined utilities and "
           "known types";
  }
  std::vector<std::string> option_names() const override { return {"spne_set"}; }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    SpneOptions o;
    for (const auto& [key, value] : options) {
      RequireKnownOption(name(), key, pointer, option_names());
      o.spne_set = static_cast<SpneSet>(OptionChoice(value, {"selected", "all"}, pointer + "/" + key));
    }
    return o;
  }
  bool complete_information() const override { return true; }
  void PlanAhead(AheadPlan& plan, int, const ModelOptions&) const override {
    plan.Get<EquilibriaAhead>();
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level,
                 int64_t node) const override {
    const SubgamePerfect& spne = SpneFor(session, q.types);
    const NodeView view = MakeNodeView(session.tree(), level, node);
    // the selected action alone is stored; the listed equilibria take the node's analysis
    // again (SubgamePerfect::At), so only the "all" set asks for them
    const int64_t selected = spne.Selected(level, node);
    if (selected < 0) return {};
    std::vector<int> locals = {view.Local(q.vehicle, selected)};
    if (q.options.As<SpneOptions>().spne_set == SpneSet::kAll)
      for (int64_t a : spne.At(level, node).listed) locals.push_back(view.Local(q.vehicle, a));
    return LocalSolution(view, q.vehicle, locals);
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeSpneModel() {
  return std::make_unique<SpneModel>();
}

}  // namespace gdch
