// mspe: maneuver-satisfied perfect equilibrium: actions of the equilibrium maneuver that beat every action of the other maneuver.
#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/satisficing.h"
#include "core/model/solve_session.h"

namespace gdch {
namespace {

class MspeModel : public BehaviourModel {
 public:
  std::string name() const override { return "mspe"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override { return "maneuver-satisfied perfect equilibrium: actions of the equilibrium maneuver that beat every action of the other maneuver"; }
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
    return LocalSolution(MakeNodeView(session.tree(), level, node), q.vehicle, ManeuverSatisfied(session, q.types, q.vehicle, level, node));
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeMspeModel() { return std::make_unique<MspeModel>(); }

}  // namespace gdch
