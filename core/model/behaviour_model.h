// The one interface every behaviour model implements, and the registry that names them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/model/model_options.h"
#include "core/model/solution.h"

namespace gdch {

class SolveSession;

/// Whose solution is asked for, with which types and options.
struct ModelQuery {
  /// Index of the vehicle in the scenario.
  int vehicle = 0;
  /// The type of every vehicle, by index; the vehicle's own is types[vehicle]. Models of
  /// complete information (the equilibria) read all; the others read only their own.
  std::vector<double> types;
  ModelOptions options;

  double own_type() const { return types[vehicle]; }
};

/// A behaviour model of the generalized dynamic cognitive hierarchy (docs/models.md).
class BehaviourModel {
 public:
  virtual ~BehaviourModel() = default;
  /// Name used in scenario files and on the command line ("ac", "l1", ...).
  virtual std::string name() const = 0;
  /// "non-strategic", "strategic" or "robust".
  virtual std::string layer() const = 0;
  /// One line for --help and docs.
  virtual std::string summary() const = 0;
  /// True when the solution depends on the other vehicles' types (complete information).
  virtual bool complete_information() const { return false; }
  /// What PrepareRuns may solve ahead for this model, on several threads, before runs at
  /// many type profiles: the profiles' subgame-perfect equilibria (spne, sspe, mspe read
  /// them), the vehicle's QLk distributions, its level-k or robust solvers, or nothing.
  enum class AheadWork { kNone, kEquilibria, kQlk, kLevelK, kRobust };
  virtual AheadWork ahead_work() const { return AheadWork::kNone; }
  /// The vehicle's solution at joint node `node` of `level` (the node identifies the history).
  virtual Solution Solve(SolveSession& session, const ModelQuery& query, int level, int64_t node) const = 0;
  /// What the vehicle believes about the others there (belief-forming models only).
  virtual BeliefReport Beliefs(SolveSession&, const ModelQuery&, int, int64_t) const { return {}; }
};

/// The models by name. Registered explicitly (RegisterBuiltinModels), never by static
/// initialisers, which a static library would drop.
class ModelRegistry {
 public:
  void Register(std::unique_ptr<BehaviourModel> model);
  const BehaviourModel* Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  /// The registry holding every built-in model.
  static const ModelRegistry& Builtin();

 private:
  std::vector<std::unique_ptr<BehaviourModel>> models_;
};

/// Adds maxmax, maxmin, ac, nac, l1, qlk, spne, sspe, mspe and robust.
void RegisterBuiltinModels(ModelRegistry& registry);

// one factory per model file
std::unique_ptr<BehaviourModel> MakeMaxmaxModel();
std::unique_ptr<BehaviourModel> MakeMaxminModel();
std::unique_ptr<BehaviourModel> MakeAcModel();
std::unique_ptr<BehaviourModel> MakeNacModel();
std::unique_ptr<BehaviourModel> MakeLevelKModel();
std::unique_ptr<BehaviourModel> MakeQlkModel();
std::unique_ptr<BehaviourModel> MakeSpneModel();
std::unique_ptr<BehaviourModel> MakeSspeModel();
std::unique_ptr<BehaviourModel> MakeMspeModel();
std::unique_ptr<BehaviourModel> MakeRobustModel();

}  // namespace gdch
