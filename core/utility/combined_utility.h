// Progress utility, the combination of safety and progress with a type, and horizon values.
#pragma once

#include "core/scenario/scenario.h"

namespace gdch {

/// Progress utility in [0, 1]: min(length / normaliser, 1) for a distance covered [m].
double ProgressUtility(double length_m, double normaliser_m);

/// Combined utility of a step with safety u_s, progress u_p and type gamma.
/// Lexicographic (default): 1 + u_p when u_s > gamma, else u_s; a value in [-1, 2] that
/// orders every safe-enough action above every unsafe one and safe ones by progress.
/// threshold_scalar (the paper's literal form): u_s when u_s <= gamma, else u_p.
double CombinedUtility(double safety, double progress, double gamma, Aggregation aggregation);

/// Weight of the last `terms` terms of a discounted mean: sum_{j<terms} delta^j.
double TailWeight(int terms, double discount);

/// Discounted mean of step utilities u_0..u_{n-1} followed by the continuation utility:
/// (sum_k delta^k u_k + delta^n u_C) / (sum_{k<=n} delta^k). Stays within the range of the
/// step utility (the normalisation constant of the paper's value).
double HorizonValue(const double* step_utilities, int steps, double continuation, double discount);

/// One step of backward induction that reproduces HorizonValue: the value of a step with
/// utility `step` followed by a child whose value `child_value` averages `child_terms` terms.
double BackupValue(double step, double child_value, int child_terms, double discount);

}  // namespace gdch
