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
  std::vector<std::string> option_names() const override {
    return {"robust_inner", "belief_rule", "step_safety", "cells"};
  }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    RobustOptions o;
    for (const auto& [key, value] : options) {
      RequireKnownOption(name(), key, pointer, option_names());
      const std::string where = pointer + "/" + key;
      if (key == "robust_inner")
        o.robust_inner = static_cast<RobustInner>(OptionChoice(value, {"max", "min", "mean"}, where));
      else if (key == "belief_rule")
        o.belief_rule = ParseBeliefRule(value, where);
      else if (key == "cells")
        o.switching_cells = OptionChoice(value, {"paper", "switching"}, where) == 1;
      else
        o.step_safety = ParseStepSafety(value, where);
    }
    return o;
  }
  void PlanAhead(AheadPlan& plan, int vehicle, const ModelOptions& options) const override {
    plan.Get<RobustAheadJob>().Add(vehicle, options.As<RobustOptions>(), plan.combinations());
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    const RobustNode& r =
        RobustFor(session, q.vehicle, q.own_type(), q.options.As<RobustOptions>()).At(level, node);
    return LocalSolution(MakeNodeView(session.tree(), level, node), q.vehicle, r.solution);
  }
  BeliefReport Beliefs(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    RobustSolver& solver = RobustFor(session, q.vehicle, q.own_type(), q.options.As<RobustOptions>());
    BeliefReport report;
    for (int j = 0; j < session.tree().vehicle_count(); ++j) {
      if (j == q.vehicle) continue;
      const CellMasks& m = solver.Beliefs(level, node, j);
      report.about.push_back({j, solver.cell_models(), m.masks.ToVector(), m.reset});
    }
    return report;
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeRobustModel() { return std::make_unique<RobustModel>(); }

}  // namespace gdch
