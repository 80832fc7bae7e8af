// Python arguments read into gdch's options, refused as ValueError naming the argument.
#pragma once

#include <cstdint>
#include <string>

#include "core/sim/rollout.h"

namespace gdch::python {

/// mode "enumerate" | "sample", play "uniform" | "selected", samples and max_outcomes >= 1.
RolloutOptions ParseRolloutOptions(const std::string& mode, int samples, uint64_t seed, const std::string& play,
                                   int64_t max_outcomes);

}  // namespace gdch::python
