#include "core/model/behaviour_model.h"

#include <stdexcept>

#include "core/model/solve_session.h"

namespace gdch {

int BehaviourModel::Selected(SolveSession& session, const ModelQuery& query, int, int64_t,
                             const Solution& solution) const {
  int best = -1;
  for (size_t k = 0; k < solution.trajectories.size(); ++k) {
    const int t = solution.trajectories[k];
    if (best < 0) {
      best = static_cast<int>(k);
      continue;
    }
    const double p = solution.probabilities[k], q = solution.probabilities[static_cast<size_t>(best)];
    const int rank = session.TrajectoryRank(query.vehicle, t);
    const int best_rank = session.TrajectoryRank(query.vehicle, solution.trajectories[static_cast<size_t>(best)]);
    if (p > q + 1e-12 || (p >= q - 1e-12 && rank < best_rank)) best = static_cast<int>(k);
  }
  return best < 0 ? -1 : solution.trajectories[static_cast<size_t>(best)];
}

ModelOptions BehaviourModel::ParseOptions(const std::map<std::string, OptionValue>& options,
                                          const std::string& pointer) const {
  for (const auto& entry : options) RequireKnownOption(name(), entry.first, pointer, option_names());
  return {};
}

void ModelRegistry::Register(std::unique_ptr<BehaviourModel> model) {
  if (Find(model->name()))
    throw std::invalid_argument("a model named \"" + model->name() + "\" is registered already");
  models_.push_back(std::move(model));
}

const BehaviourModel* ModelRegistry::Find(const std::string& name) const {
  for (const auto& m : models_)
    if (m->name() == name) return m.get();
  return nullptr;
}

std::vector<std::string> ModelRegistry::Names() const {
  std::vector<std::string> names;
  for (const auto& m : models_) names.push_back(m->name());
  return names;
}

std::string ModelRegistry::NameList() const {
  std::string list;
  for (const auto& m : models_) list += (list.empty() ? "" : ", ") + m->name();
  return list;
}

void RegisterBuiltinModels(ModelRegistry& registry) {
  registry.Register(MakeMaxmaxModel());
  registry.Register(MakeMaxminModel());
  registry.Register(MakeAcModel());
  registry.Register(MakeNacModel());
  registry.Register(MakeImpatientModel());
  registry.Register(MakeLevelKModel());
  registry.Register(MakeQlkModel());
  registry.Register(MakeSpneModel());
  registry.Register(MakeSspeModel());
  registry.Register(MakeMspeModel());
  registry.Register(MakeRobustModel());
}

ModelRegistry BuiltinModels() {
  ModelRegistry registry;
  RegisterBuiltinModels(registry);
  return registry;
}

}  // namespace gdch
