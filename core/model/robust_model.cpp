// robust: the robust response (equation 4) to every (model, type) cell consistent with the history.
#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/robust.h"

namespace gdch {
namespace {

class RobustModel : public BehaviourModel {
 public:
  std::string name() const override { return "robust"; }
  std::string layer() const override { return "robust"; }
  std::string summary() const override {
    return "robust response: argmax over own actions of the worst case over consistent (model, type) cells of others";
  }
  void PlanAhead(AheadPlan& plan, int vehicle, const ModelOptions& options) const override {
    plan.Get<RobustAheadJob>().Add(vehicle, options, plan.combinations());
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    const RobustNode& r = RobustFor(session, q.vehicle, q.own_type(), q.options).At(level, node);
    return LocalSolution(MakeNodeView(session.tree(), level, node), q.vehicle, r.solution);
  }
  BeliefReport Beliefs(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    RobustSolver& solver = RobustFor(session, q.vehicle, q.own_type(), q.options);
    BeliefReport report;
    for (int j = 0; j < session.tree().vehicle_count(); ++j) {
      if (j == q.vehicle) continue;
      const CellMasks& m = solver.Beliefs(level, node, j);
      report.about.push_back({j, RobustSolver::CellModels(), m.masks.ToVector(), m.reset});
    }
    return report;
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeRobustModel() { return std::make_unique<RobustModel>(); }

}  // namespace gdch
