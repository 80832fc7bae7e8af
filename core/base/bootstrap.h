// Percentile bootstrap confidence intervals: how far a rate measured on a sample of cells
// (type combinations and initial states, or games) may be from the rate of the population
// the cells were drawn from.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace gdch {

/// A confidence interval [low, high] of a mean.
struct ConfidenceInterval {
  double low = 0.0;
  double high = 0.0;
};

/// Draws `resamples` resamples of `values` with replacement (each the sample's size, one
/// index per draw from `rng`'s raw bits, unbiased by rejection), takes each one's mean, and
/// returns the nearest-rank percentiles (1 - confidence) / 2 and (1 + confidence) / 2 of the
/// sorted means: with B resamples, the means at ranks ceil(B a) and ceil(B (1 - a)) for
/// a = (1 - confidence) / 2. One value, or none, gives [value, value] ([0, 0]).
ConfidenceInterval BootstrapMeanInterval(const std::vector<double>& values, std::mt19937_64& rng,
                                         int resamples = 2000, double confidence = 0.95);

/// A seed from a text (FNV-1a, 64 bits): an interval's seed from what it is of, so that the
/// same rows give the same interval however they were run, sharded or merged.
uint64_t SeedFromText(const std::string& text);

}  // namespace gdch
