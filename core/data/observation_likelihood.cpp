#include "core/data/observation_likelihood.h"

#include "core/data/match_rate.h"

namespace gdch {

bool AllowedManeuvers(const VehicleLattice& lattice, const ObservedPlay& play, int k,
                      AmbiguityRule rule, bool allowed[2]) {
  allowed[0] = allowed[1] = false;
  const bool ambiguous = play.ambiguous[static_cast<size_t>(k)];
  if (ambiguous && rule == AmbiguityRule::kDrop) return false;
  if (ambiguous && rule == AmbiguityRule::kStrict) {
    allowed[play.maneuvers[static_cast<size_t>(k)] == Maneuver::kWait ? 0 : 1] = true;
    return true;
  }
  // the maneuvers the observation is consistent with (both at an ambiguous level)
  for (int t : play.candidates[static_cast<size_t>(k)])
    allowed[lattice.trajectories()[static_cast<size_t>(t)].maneuver == Maneuver::kWait ? 0 : 1] =
        true;
  return true;
}

std::vector<LikelihoodCell> LikelihoodCells(const std::vector<ModelSpec>& models,
                                            const ModelRegistry& registry, int types) {
  std::vector<LikelihoodCell> cells;
  for (size_t m = 0; m < models.size(); ++m) {
    const bool complete = registry.Find(models[m].model)->complete_information();
    for (int a = 0; a < types; ++a) {
      if (!complete) {
        cells.push_back({static_cast<int>(m), a, -1});
        continue;
      }
      for (int b = 0; b < types; ++b) cells.push_back({static_cast<int>(m), a, b});
    }
  }
  return cells;
}

GameLikelihoods ObservationLikelihoods(SolveSession& session, const std::string& game,
                                       const ObservedJointPlay& joint,
                                       const std::vector<ModelSpec>& models,
                                       AmbiguityRule ambiguity, CellChances* chances) {
  const GameTree& tree = session.tree();
  const std::vector<double>& grid = session.type_grid();
  const std::vector<LikelihoodCell> cells =
      LikelihoodCells(models, session.registry(), static_cast<int>(grid.size()));
  GameLikelihoods out;
  out.game = game;
  if (chances) chances->assign(cells.size(), std::vector<std::vector<ManeuverChance>>(2));
  for (int v = 0; v < 2; ++v) {
    const VehicleLattice& lattice = tree.lattice(v);
    const ObservedPlay& play = joint.plays[static_cast<size_t>(v)];
    VehicleLikelihoods vl;
    vl.vehicle = v;
    std::vector<std::array<bool, 2>>& allowed = vl.allowed;
    for (int k = 0; k < joint.levels(); ++k) {
      bool a[2];
      if (!AllowedManeuvers(lattice, play, k, ambiguity, a)) continue;
      vl.levels.push_back(k);
      vl.chance.push_back(((a[0] ? 1 : 0) + (a[1] ? 1 : 0)) / 2.0);
      allowed.push_back({a[0], a[1]});
    }
    for (size_t ci = 0; ci < cells.size(); ++ci) {
      const LikelihoodCell& c = cells[ci];
      const ModelSpec& spec = models[static_cast<size_t>(c.model)];
      const double own = grid[static_cast<size_t>(c.own_type)];
      // the other's type matters only to a model of complete information
      const double other = c.other_type >= 0 ? grid[static_cast<size_t>(c.other_type)] : own;
      ModelQuery q;
      q.vehicle = v;
      q.types = v == 0 ? std::vector<double>{own, other} : std::vector<double>{other, own};
      q.options = spec.options;
      std::vector<double> p;
      for (size_t l = 0; l < vl.levels.size(); ++l) {
        const int k = vl.levels[l];
        const Solution sol = session.Solve(spec.model, q, k, joint.nodes[static_cast<size_t>(k)]);
        const ManeuverChance chance{sol.ManeuverProbability(lattice, Maneuver::kWait),
                                    sol.ManeuverProbability(lattice, Maneuver::kProceed), sol.mixed};
        const double sum = (allowed[l][0] ? chance.wait : 0.0) + (allowed[l][1] ? chance.proceed : 0.0);
        p.push_back(std::min(1.0, sum));
        if (chances) (*chances)[ci][size_t(v)].push_back(chance);
      }
      vl.probability.push_back(std::move(p));
    }
    out.vehicles.push_back(std::move(vl));
  }
  return out;
}

}  // namespace gdch
