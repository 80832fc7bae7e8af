// l1: dLk(A) level-k (k = 1 by default, up to 3) with consistent beliefs, looking ahead.
#include "core/model/behaviour_model.h"
#include "core/model/level_k.h"
#include "core/model/one_step_response.h"

namespace gdch {
namespace {

class LevelKModel : public BehaviourModel {
 public:
  std::string name() const override { return "l1"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override {
    return "dLk(A) level-1 (option level up to 3): best response to the level-0 automata and types consistent with the history";
  }
  void PlanAhead(AheadPlan& plan, int vehicle, const ModelOptions& options) const override {
    plan.Get<LevelKAheadJob>().Add(vehicle, options, plan.combinations());
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    const LevelKNode& r = LevelKFor(session, q.vehicle, q.own_type(), q.options).At(level, node);
    return LocalSolution(MakeNodeView(session.tree(), level, node), q.vehicle, r.solution);
  }
  BeliefReport Beliefs(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    LevelKSolver& solver = LevelKFor(session, q.vehicle, q.own_type(), q.options);
    BeliefReport report;
    for (int j = 0; j < session.tree().vehicle_count(); ++j) {
      if (j == q.vehicle) continue;
      const CellMasks& m = solver.Beliefs(level, node, j);
      report.about.push_back({j, LevelKCellModels(q.options.level), m.masks.ToVector(), m.reset});
    }
    return report;
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeLevelKModel() { return std::make_unique<LevelKModel>(); }

}  // namespace gdch
