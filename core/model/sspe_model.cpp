// sspe: safety-satisfied perfect equilibrium: actions at least as safe as min(equilibrium safety, own type) against the others' equilibrium actions.
#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/satisficing.h"
#include "core/model/solve_session.h"

namespace gdch {
namespace {

class SspeModel : public BehaviourModel {
 public:
  std::string name() const override { return "sspe"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override { return "safety-satisfied perfect equilibrium: actions at least as safe as min(equilibrium safety, own type) against the others' equilibrium actions"; }
  bool complete_information() const override { return true; }
  void PlanAhead(AheadPlan& plan, int, const ModelOptions&) const override {
    plan.Get<EquilibriaAhead>();
  }
  // the selected subgame-perfect equilibrium's action, always a member of the set
  int Selected(SolveSession& session, const ModelQuery& q, int level, int64_t node, const Solution&) const override {
    ModelQuery spne = q;
    spne.options = ModelOptions{};  // spne's defaults: the selected equilibrium alone
    const Solution s = session.Solve("spne", spne, level, node);
    return s.trajectories.empty() ? -1 : s.trajectories.front();
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    return LocalSolution(MakeNodeView(session.tree(), level, node), q.vehicle, SafetySatisfied(session, q.types, q.vehicle, level, node));
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeSspeModel() { return std::make_unique<SspeModel>(); }

}  // namespace gdch
