#include "python/src/arguments.h"

#include "core/base/input_error.h"

namespace gdch::python {

RolloutOptions ParseRolloutOptions(const std::string& mode, int samples, uint64_t seed, const std::string& play,
                                   int64_t max_outcomes) {
  if (mode != "enumerate" && mode != "sample")
    throw InputError("mode", "expected \"enumerate\" or \"sample\", got \"" + mode + "\"");
  if (play != "uniform" && play != "selected")
    throw InputError("play", "expected \"uniform\" or \"selected\", got \"" + play + "\"");
  if (samples < 1) throw InputError("samples", "expected at least 1, got " + std::to_string(samples));
  if (max_outcomes < 1) throw InputError("max_outcomes", "expected at least 1, got " + std::to_string(max_outcomes));
  RolloutOptions o;
  o.mode = mode == "enumerate" ? ChoiceMode::kEnumerate : ChoiceMode::kSample;
  o.play = play == "uniform" ? PlayRule::kUniform : PlayRule::kSelected;
  o.samples = samples;
  o.seed = seed;
  o.max_outcomes = max_outcomes;
  return o;
}

}  // namespace gdch::python
