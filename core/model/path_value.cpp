#include "core/model/path_value.h"

#include <cmath>

namespace gdch {

ValueRule::ValueRule(const GameSettings& game, double gamma)
    : combine_steps_(game.value_mode != GameSettings::ValueMode::kCombineMeans),
      lexicographic_(game.aggregation == Aggregation::kLexicographic),
      gamma_(gamma),
      levels_(static_cast<int>(std::lround(game.dt_h_s / game.dt_p_s))) {
  // the same weight BackupValue computes, once per number of child terms; the authors' rule
  // weighs a child as one term whatever it averages
  const bool recursive = game.value_mode == GameSettings::ValueMode::kAuthorsRecursive;
  for (int terms = 0; terms <= levels_ + 1; ++terms)
    weight_.push_back(recursive ? game.discount : game.discount * TailWeight(terms, game.discount));
}

PathValue ValueRule::DeadEnd() const {
  return PathValue{-1.0, 0.0, Combine(-1.0, 0.0)};
}

}  // namespace gdch
