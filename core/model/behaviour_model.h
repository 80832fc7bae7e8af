// The one interface every behaviour model implements, and the registry that names them.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/model/ahead_work.h"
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
  /// The names of the options it takes in a vehicle's "options" object (none by default).
  virtual std::vector<std::string> option_names() const { return {}; }
  /// Its options from a vehicle's "options" object: InputError at `pointer`/NAME for an
  /// option it does not take (RequireKnownOption) or a bad value. The default takes none.
  virtual ModelOptions ParseOptions(const std::map<std::string, OptionValue>& options,
                                    const std::string& pointer) const;
  /// True when the solution depends on the other vehicles' types (complete information).
  virtual bool complete_information() const { return false; }
  /// The option sets ("patience=1") a population estimate expands the model into when it is
  /// named without options: a parameter of its own that each cell carries beside the type,
  /// for games of at most `levels` decision levels. Empty (the default): the model itself.
  virtual std::vector<std::string> estimate_variants(int /*levels*/) const { return {}; }
  /// Adds to `plan` what PrepareRuns may solve ahead, on several threads, for vehicle
  /// `vehicle` playing this model with `options` at the plan's type combinations, before the
  /// runs (the profiles' equilibria, the vehicle's QLk distributions or its solvers); nothing
  /// by default. Solving ahead changes no result (ahead_work.h).
  virtual void PlanAhead(AheadPlan& /*plan*/, int /*vehicle*/, const ModelOptions& /*options*/) const {}
  /// The vehicle's solution at joint node `node` of `level` (the node identifies the history).
  virtual Solution Solve(SolveSession& session, const ModelQuery& query, int level, int64_t node) const = 0;
  /// The one trajectory (lattice-wide index) the vehicle plays where a single choice is
  /// asked for (`--play selected`), given its `solution` at the node: by default the most
  /// probable member (a set's members are equally probable), ties to the smallest geometric
  /// key (SolveSession::TrajectoryRank); -1 for an empty solution. The satisficing
  /// equilibria return the selected equilibrium's action.
  virtual int Selected(SolveSession& session, const ModelQuery& query, int level, int64_t node,
                       const Solution& solution) const;
  /// What the vehicle believes about the others there (belief-forming models only).
  virtual BeliefReport Beliefs(SolveSession&, const ModelQuery&, int, int64_t) const { return {}; }
};

/// The models by name: an object the caller builds and owns (BuiltinModels, or its own with
/// more models registered), passed to the sessions that solve with it. Models are registered
/// explicitly, never by static initialisers, which a static library would drop.
class ModelRegistry {
 public:
  /// Adds a model; its name must be new to the registry (std::invalid_argument otherwise).
  void Register(std::unique_ptr<BehaviourModel> model);
  /// The model named `name`, or null.
  const BehaviourModel* Find(const std::string& name) const;
  /// The names in registration order.
  std::vector<std::string> Names() const;
  /// The names as one line for messages: "maxmax, maxmin, ...".
  std::string NameList() const;

 private:
  std::vector<std::unique_ptr<BehaviourModel>> models_;
};

/// Adds maxmax, maxmin, ac, nac, impatient, l1, qlk, spne, sspe, mspe and robust.
void RegisterBuiltinModels(ModelRegistry& registry);
/// A registry holding every built-in model (RegisterBuiltinModels).
ModelRegistry BuiltinModels();

// one factory per model file
std::unique_ptr<BehaviourModel> MakeMaxmaxModel();
std::unique_ptr<BehaviourModel> MakeMaxminModel();
std::unique_ptr<BehaviourModel> MakeAcModel();
std::unique_ptr<BehaviourModel> MakeNacModel();
std::unique_ptr<BehaviourModel> MakeImpatientModel();
std::unique_ptr<BehaviourModel> MakeLevelKModel();
std::unique_ptr<BehaviourModel> MakeQlkModel();
std::unique_ptr<BehaviourModel> MakeSpneModel();
std::unique_ptr<BehaviourModel> MakeSspeModel();
std::unique_ptr<BehaviourModel> MakeMspeModel();
std::unique_ptr<BehaviourModel> MakeRobustModel();

}  // namespace gdch
