// maxmin (baseline): the own trajectories of largest worst-case combined step utility.
#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"

namespace gdch {
namespace {

class MaxminModel : public BehaviourModel {
 public:
  std::string name() const override { return "maxmin"; }
  std::string layer() const override { return "non-strategic"; }
  std::string summary() const override { return "maxmin (baseline): the own trajectories of largest worst-case combined step utility"; }
  Solution Solve(SolveSession& session, const ModelQuery& query, int level, int64_t node) const override {
    return ExtremalResponse(session, query, level, node, /*best_case=*/false);
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeMaxminModel() { return std::make_unique<MaxminModel>(); }

}  // namespace gdch
