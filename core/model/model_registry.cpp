#include "core/model/behaviour_model.h"

#include <stdexcept>

namespace gdch {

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
