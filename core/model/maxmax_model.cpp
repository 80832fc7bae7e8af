// maxmax (baseline): the own trajectories of largest best-case combined step utility.
#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"

namespace gdch {
namespace {

class MaxmaxModel : public BehaviourModel {
 public:
  std::string name() const override { return "maxmax"; }
  std::string layer() const override { return "non-strategic"; }
  std::string summary() const override { return "maxmax (baseline): the own trajectories of largest best-case combined step utility"; }
  Solution Solve(SolveSession& session, const ModelQuery& query, int level, int64_t node) const override {
    return ExtremalResponse(session, query, level, node, /*best_case=*/true);
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeMaxmaxModel() { return std::make_unique<MaxmaxModel>(); }

}  // namespace gdch
