// impatient: accommodating until it has waited `patience` decision levels, then non-accommodating.
#include <algorithm>

#include "core/model/behaviour_model.h"
#include "core/model/impatient.h"
#include "core/model/one_step_response.h"

namespace gdch {
namespace {

class ImpatientModel : public BehaviourModel {
 public:
  std::string name() const override { return "impatient"; }
  std::string layer() const override { return "non-strategic"; }
  std::string summary() const override {
    return "switching automaton: accommodating until it has waited `patience` decision levels, "
           "then non-accommodating";
  }
  std::vector<std::string> option_names() const override { return {"patience", "step_safety"}; }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    return ParseImpatientOptions(options, pointer);
  }
  // a switch at levels 1 .. levels - 1 (patience 0 is NAC, patience >= levels AC)
  std::vector<std::string> estimate_variants(int levels) const override {
    std::vector<std::string> out;
    for (int w = 1; w <= std::max(1, levels - 1); ++w) out.push_back("patience=" + std::to_string(w));
    return out;
  }
  Solution Solve(SolveSession& session, const ModelQuery& q, int level, int64_t node) const override {
    const ImpatientOptions o = q.options.As<ImpatientOptions>();
    const GameTree& tree = session.tree();
    const NodeView view = MakeNodeView(tree, level, node);
    // the mode follows from the driver's own history, which its lattice node holds
    const int waits = WaitsBefore(tree.lattice(q.vehicle), view.member[q.vehicle]);
    const FloatSpan s = session.StepSafety(o.step_safety, level, node, q.vehicle);
    return LocalSolution(view, q.vehicle,
                         AutomatonActions(ImpatientMode(waits, o.patience), s,
                                          NodeManeuvers(tree, view, q.vehicle), q.own_type()));
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeImpatientModel() { return std::make_unique<ImpatientModel>(); }

}  // namespace gdch
