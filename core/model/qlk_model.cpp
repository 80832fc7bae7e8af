// qlk (baseline): quantal level-1 against quantal-maxmax level-0 agents, looking ahead. The
// model's parts: its level-0 agents (qlk_level0.h), the level-1 solver (qlk_solver.h) and
// the work solved ahead (qlk.h, qlk_ahead.cpp).
#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"
#include "core/model/qlk.h"
#include "core/model/qlk_solver.h"

namespace gdch {

using namespace qlk;

namespace {

class QlkModel : public BehaviourModel {
 public:
  std::string name() const override { return "qlk"; }
  std::string layer() const override { return "strategic"; }
  std::string summary() const override {
    return "quantal level-k (baseline): quantal response P(a) ~ exp(lambda EU(a)) to "
           "quantal-maxmax level-0 agents";
  }
  bool complete_information() const override { return true; }
  std::vector<std::string> option_names() const override { return {"lambda"}; }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    QlkOptions o;
    for (const auto& [key, value] : options) {
      RequireKnownOption(name(), key, pointer, option_names());
      o.lambda = OptionNumber(value, pointer + "/" + key, 0.0, 1000.0, false);
    }
    return o;
  }
  void PlanAhead(AheadPlan& plan, int vehicle, const ModelOptions& options) const override {
    plan.Get<QlkAheadJob>().Add({vehicle, options.As<QlkOptions>().lambda});
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level,
                 int64_t node) const override {
    const NodeView view = MakeNodeView(session.tree(), level, node);
    const QlkResult& result =
        QlkFor(session, q.vehicle, q.options.As<QlkOptions>().lambda, q.types);
    std::vector<double> recomputed;
    const double* probability = nullptr;
    if (level + 1 == session.tree().levels()) {
      recomputed =
          LastLevelQlk(session, q.vehicle, q.options.As<QlkOptions>().lambda, q.types, view);
      probability = recomputed.data();
    } else {
      probability = result.probability.at(level, node);
    }
    Solution s;
    s.mixed = true;
    for (int a = 0; a < view.count[q.vehicle]; ++a) {
      s.trajectories.push_back(view.first[q.vehicle] + a);
      s.probabilities.push_back(probability[a]);
    }
    return s;
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeQlkModel() {
  return std::make_unique<QlkModel>();
}

}  // namespace gdch
