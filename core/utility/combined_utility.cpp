#include "core/utility/combined_utility.h"

#include <algorithm>
#include <cmath>

namespace gdch {

double ProgressUtility(double length_m, double normaliser_m) {
  if (normaliser_m <= 0.0) return 1.0;
  return std::clamp(length_m / normaliser_m, 0.0, 1.0);
}

double CombinedUtility(double safety, double progress, double gamma, Aggregation aggregation) {
  if (aggregation == Aggregation::kLexicographic) return safety > gamma ? 1.0 + progress : safety;
  return safety <= gamma ? safety : progress;
}

double TailWeight(int terms, double discount) {
  if (discount == 1.0) return terms;
  return (1.0 - std::pow(discount, terms)) / (1.0 - discount);
}

double HorizonValue(const double* u, int steps, double continuation, double discount) {
  double sum = 0.0, weight = 0.0, d = 1.0;
  for (int k = 0; k < steps; ++k) {
    sum += d * u[k];
    weight += d;
    d *= discount;
  }
  sum += d * continuation;
  weight += d;
  return sum / weight;
}

double BackupValue(double step, double child_value, int child_terms, double discount) {
  const double w = discount * TailWeight(child_terms, discount);
  return (step + w * child_value) / (1.0 + w);
}

}  // namespace gdch
