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
  std::vector<std::string> option_names() const override {
    return {"level", "response", "belief_rule", "step_safety", "level0"};
  }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    LevelKOptions o;
    for (const auto& [key, value] : options) {
      RequireKnownOption(name(), key, pointer, option_names());
      const std::string where = pointer + "/" + key;
      if (key == "level")
        o.level = static_cast<int>(OptionNumber(value, where, 1, 3, true));
      else if (key == "response")
        o.response = static_cast<LevelKResponse>(OptionChoice(value, {"pairs", "expected", "union"}, where));
      else if (key == "belief_rule")
        o.belief_rule = ParseBeliefRule(value, where);
      else if (key == "level0")
        o.switching_level0 = OptionChoice(value, {"automata", "switching"}, where) == 1;
      else
        o.step_safety = ParseStepSafety(value, where);
    }
    return o;
  }
  void PlanAhead(AheadPlan& plan, int vehicle, const ModelOptions& options) const override {
    plan.Get<LevelKAheadJob>().Add(vehicle, options.As<LevelKOptions>(), plan.combinations());
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    const LevelKNode& r =
        LevelKFor(session, q.vehicle, q.own_type(), q.options.As<LevelKOptions>()).At(level, node);
    return LocalSolution(MakeNodeView(session.tree(), level, node), q.vehicle, r.solution);
  }
  BeliefReport Beliefs(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    const LevelKOptions options = q.options.As<LevelKOptions>();
    LevelKSolver& solver = LevelKFor(session, q.vehicle, q.own_type(), options);
    BeliefReport report;
    for (int j = 0; j < session.tree().vehicle_count(); ++j) {
      if (j == q.vehicle) continue;
      const CellMasks& m = solver.Beliefs(level, node, j);
      report.about.push_back({j, LevelKCellModels(options, session.tree().levels()), m.masks.ToVector(), m.reset});
    }
    return report;
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeLevelKModel() { return std::make_unique<LevelKModel>(); }

}  // namespace gdch
