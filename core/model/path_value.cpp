#include "core/model/path_value.h"

#include <cmath>

#include "core/utility/combined_utility.h"

namespace gdch {

ValueRule::ValueRule(const GameSettings& game, double gamma)
    : mode_(game.value_mode),
      aggregation_(game.aggregation),
      gamma_(gamma),
      discount_(game.discount),
      levels_(static_cast<int>(std::lround(game.dt_h_s / game.dt_p_s))) {}

double ValueRule::Combine(double safety, double progress) const {
  return CombinedUtility(safety, progress, gamma_, aggregation_);
}

PathValue ValueRule::Leaf(double ss, double sp, double cs, double cp) const {
  PathValue v;
  v.safety = BackupValue(ss, cs, 1, discount_);
  v.progress = BackupValue(sp, cp, 1, discount_);
  v.score = mode_ == GameSettings::ValueMode::kCombineSteps ? BackupValue(Combine(ss, sp), Combine(cs, cp), 1, discount_)
                                                             : Combine(v.safety, v.progress);
  return v;
}

PathValue ValueRule::Step(double ss, double sp, const PathValue& child, int level) const {
  // the child's value averages the steps after this one and the continuation
  const int child_terms = levels_ - level;
  PathValue v;
  v.safety = BackupValue(ss, child.safety, child_terms, discount_);
  v.progress = BackupValue(sp, child.progress, child_terms, discount_);
  v.score = mode_ == GameSettings::ValueMode::kCombineSteps ? BackupValue(Combine(ss, sp), child.score, child_terms, discount_)
                                                             : Combine(v.safety, v.progress);
  return v;
}

PathValue ValueRule::DeadEnd() const { return PathValue{-1.0, 0.0, Combine(-1.0, 0.0)}; }

}  // namespace gdch
