// The accommodating automaton: waits while some wait trajectory is safe enough for its type, else proceeds.
#include "core/model/behaviour_model.h"
#include "core/model/one_step_response.h"

namespace gdch {
namespace {

class AcModel : public BehaviourModel {
 public:
  std::string name() const override { return "ac"; }
  std::string layer() const override { return "non-strategic"; }
  std::string summary() const override { return "accommodating automaton: waits while some wait trajectory is safe enough for its type, else proceeds"; }
  std::vector<std::string> option_names() const override { return {"step_safety"}; }
  ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                            const std::string& pointer) const override {
    return ParseAutomatonOptions(name(), options, pointer);
  }
  Solution Solve(SolveSession& session, const ModelQuery& query, int level, int64_t node) const override {
    return AutomatonSolution(session, Automaton::kAccommodating, query, level, node);
  }
};

}  // namespace

std::unique_ptr<BehaviourModel> MakeAcModel() { return std::make_unique<AcModel>(); }

}  // namespace gdch
