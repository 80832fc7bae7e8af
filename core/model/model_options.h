// The options of the behaviour models. Each model has its own plain struct of options with
// defaults, mapped one-to-one to a vehicle's "options" object in the scenario file
// (AutomatonOptions, LevelKOptions, QlkOptions, SpneOptions, RobustOptions); ModelOptions
// carries any model's struct to it, and the model parses its own (BehaviourModel::ParseOptions)
// with the readers below.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/base/type_tag.h"
#include "core/scenario/scenario.h"

namespace gdch {

/// Which step safety a non-strategic agent reads for a trajectory at a node.
enum class StepSafetyReference {
  kBestCase,          // the largest gap to the others' available trajectories (authors; default)
  kWorstCase,         // the smallest gap
  kConstantVelocity,  // the gap to the others continuing at their current speed
};

/// Trajectory-level consistency (Definition 1's trace; default) or maneuver level (Theorem 1).
enum class BeliefRule { kTrajectory, kManeuver };

/// One model's options, whichever model's: empty (every option at its model's default) or
/// holding that model's struct. A model reads its own with As<T>().
class ModelOptions {
 public:
  /// No options given: the model reads its defaults.
  ModelOptions() = default;
  /// Holds a model's options struct (any struct with a Tuple() of its fields).
  template <typename T, typename = decltype(std::declval<const T&>().Tuple())>
  ModelOptions(const T& options)
      : held_(std::make_shared<const Held<T>>(options)), tag_(TypeTag<T>()) {}

  /// The options as model struct T: the one held, or T's defaults when empty. Throws
  /// std::logic_error when another model's options are held.
  template <typename T>
  T As() const {
    if (!held_) return T{};
    if (tag_ != TypeTag<T>()) throw std::logic_error("model options of one model read as another's");
    return static_cast<const Held<T>*>(held_.get())->value;
  }
  /// True when no options are held.
  bool empty() const { return !held_; }

 private:
  struct Base {
    virtual ~Base() = default;
  };
  template <typename T>
  struct Held : Base {
    explicit Held(const T& v) : value(v) {}
    T value;
  };
  std::shared_ptr<const Base> held_;
  const void* tag_ = nullptr;  // TypeTag of the held struct
};

// [SECTION] reading a model's "options" object (InputError at the option's JSON pointer)

/// Throws InputError at `pointer`/`key` when `key` is not in `names`, naming `model` and the
/// options it takes. A model's parser calls it for each key before reading the key's value.
void RequireKnownOption(const std::string& model, const std::string& key,
                        const std::string& pointer, const std::vector<std::string>& names);
/// The index of a named choice; InputError at `where` listing the choices otherwise.
int OptionChoice(const OptionValue& value, const std::vector<std::string>& choices,
                 const std::string& where);
/// A number in [lo, hi] (an integer when `integer`); InputError at `where` otherwise.
double OptionNumber(const OptionValue& value, const std::string& where, double lo, double hi,
                    bool integer);
/// "best", "worst" or "constant_velocity".
StepSafetyReference ParseStepSafety(const OptionValue& value, const std::string& where);
/// "trajectory" or "maneuver".
BeliefRule ParseBeliefRule(const OptionValue& value, const std::string& where);

}  // namespace gdch
