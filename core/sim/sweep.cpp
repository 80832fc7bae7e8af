#include "core/sim/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include "core/base/bootstrap.h"
#include "core/base/input_error.h"
#include "core/check/scenario_check.h"
#include "core/model/model_spec.h"
#include "core/model/solve_play.h"
#include "core/scenario/scenario_fields.h"
#include "core/tree/game_tree.h"

namespace gdch {
namespace {

uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<std::pair<std::string, std::vector<VehicleModel>>> Populations(const Scenario& s, const SweepOptions& o) {
  std::vector<std::pair<std::string, std::vector<VehicleModel>>> out;
  if (o.homogeneous) {
    const ModelRegistry registry = BuiltinModels();
    for (const std::string& m : o.models) {
      // "qlk:lambda=0.5" plays those options; a bare name each vehicle's own from the file
      const ModelSpec spec = ParseModelSpec(m, registry, "--models");
      if (spec.options.empty())
        out.push_back({m, HomogeneousAssignment(s, spec.model, registry)});
      else
        out.push_back({m, std::vector<VehicleModel>(s.vehicles.size(), VehicleModel{spec.model, spec.options})});
    }
  }
  if (o.mixed) out.push_back({"mixed", ScenarioAssignment(s)});
  return out;
}

std::vector<std::vector<double>> Combos(const Scenario& s, const SweepOptions& o) {
  if (o.all_types) return AllTypeCombinations(s.game.type_grid, static_cast<int>(s.vehicles.size()));
  return {o.types};
}

}  // namespace

std::vector<SweepUnit> PlanSweep(const std::vector<std::pair<std::string, Scenario>>& scenarios, const SweepOptions& options) {
  std::vector<SweepUnit> units;
  for (size_t si = 0; si < scenarios.size(); ++si) {
    const auto& [name, scenario] = scenarios[si];
    std::vector<SweepAxis> axes = scenario.sweep;
    if (options.speeds) {
      bool any = false;
      for (SweepAxis& a : axes) {
        if (a.field.size() > 10 && a.field.compare(a.field.size() - 10, 10, "/speed_mps") == 0) {
          const std::string field = a.field;
          a = *options.speeds;
          a.field = field;
          any = true;
        }
      }
      if (!any) throw InputError("--speeds", name + " has no speed axis in its sweep (see docs/scenario-format.md, sweep)");
    }
    // the product of the axes, the first slowest
    size_t states = 1;
    for (const SweepAxis& a : axes) states *= a.values.size();
    for (size_t k = 0; k < states; ++k) {
      SweepUnit u;
      u.scenario = name;
      u.scenario_index = static_cast<int>(si);
      u.state = static_cast<int>(k);
      u.instance = scenario;
      size_t rest = k, stride = states;
      for (size_t a = 0; a < axes.size(); ++a) {
        stride /= axes[a].values.size();
        const double v = axes[a].values[rest / stride];
        rest %= stride;
        std::string error;
        if (!SetNumericField(u.instance, axes[a].field, v, &error)) throw InputError(name + ": /sweep/" + std::to_string(a), error);
        u.state_values += (a ? ";" : "") + axes[a].field + "=" + Number(v);
      }
      try {
        CheckScenario(u.instance);
      } catch (const InputError& e) {
        throw InputError(name + ": state " + std::to_string(k) + " (" + u.state_values + "): " + e.location(), e.message());
      }
      units.push_back(std::move(u));
    }
  }
  return units;
}

int64_t RolloutsPerUnit(const SweepUnit& unit, const SweepOptions& options) {
  return static_cast<int64_t>(Populations(unit.instance, options).size() * Combos(unit.instance, options).size());
}

void SortRows(std::vector<SweepRow>& rows) {
  std::sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) {
    return std::tie(a.scenario, a.state, a.population, a.types) < std::tie(b.scenario, b.state, b.population, b.types);
  });
}

std::vector<SweepRow> RunSweep(const std::vector<SweepUnit>& all_units, const SweepOptions& options,
                               const std::function<void(int64_t, int64_t)>& progress, const std::atomic<bool>* cancel) {
  std::vector<const SweepUnit*> units;
  for (size_t k = 0; k < all_units.size(); ++k)
    if (static_cast<int>(k % options.shard_count) == options.shard_index) units.push_back(&all_units[k]);
  int64_t total = 0;
  for (const SweepUnit* u : units) total += RolloutsPerUnit(*u, options);

  std::vector<SweepRow> rows;
  std::mutex lock;
  std::atomic<size_t> next{0};
  int64_t done = 0;
  std::string failure;
  auto worker = [&] {
    while (true) {
      const size_t k = next.fetch_add(1);
      if (k >= units.size() || (cancel && cancel->load())) return;
      const SweepUnit& u = *units[k];
      try {
        // one tree and one session per initial state, shared by every model and type combination
        const GameTree tree(u.instance, options.threads > 1 ? 1 : 0);
        SolveSession session(tree);
        const EscapePath escape = FindEscapePath(tree);
        const auto populations = Populations(u.instance, options);
        const auto combos = Combos(u.instance, options);
        // what the rollouts read, solved ahead on this thread: every combination's
        // equilibria, level-k and robust for every own type together (sharing the last
        // level's edge reads and the work of like nodes), QLk's distributions; the results are
        // the same
        std::vector<std::vector<VehicleModel>> assignments;
        for (const auto& population : populations) assignments.push_back(population.second);
        PrepareRuns(session, assignments, combos, 1, [&] { return cancel && cancel->load(); });
        for (size_t p = 0; p < populations.size(); ++p) {
          for (size_t c = 0; c < combos.size(); ++c) {
            if (cancel && cancel->load()) return;
            RolloutOptions ro = options.rollout;
            ro.seed = Mix(options.rollout.seed ^ Mix(u.scenario_index * 1000003ull + u.state) ^ Mix(p * 7919ull + c));
            const SimulationSummary r =
                SimulateSummary(session, populations[p].second, combos[c], ro);
            SweepRow row;
            row.scenario = u.scenario;
            row.state = u.state;
            row.state_values = u.state_values;
            row.population = populations[p].first;
            row.types = combos[c];
            row.mode = r.mode == ChoiceMode::kEnumerate ? "enumerated" : "sampled";
            row.outcomes = r.outcome_count;
            row.success = r.success_probability;
            row.crash = r.crash_probability;
            row.expected_min_gap_m = r.expected_min_gap_m;
            row.min_gap_m = r.min_gap_m;
            row.avoidable = escape.avoidable;
            row.best_min_gap_m = escape.min_gap_m;
            for (size_t i = 0; i < u.instance.vehicles.size(); ++i) {
              row.vehicle_ids.push_back(u.instance.vehicles[i].id);
              row.models.push_back(populations[p].second[i].model);
              std::string letters;
              const RolloutOutcome& shown = r.most_probable_outcome;
              if (r.outcome_count > 0)
                for (Maneuver m : shown.maneuvers[i]) letters += m == Maneuver::kWait ? 'W' : 'P';
              row.maneuvers.push_back(letters);
              if (options.trajectories && r.outcome_count > 0)
                row.motion.push_back(OutcomeMotion(tree, shown, static_cast<int>(i)));
            }
            if (options.trajectories && r.outcome_count > 0) {
              row.motion_outcome = static_cast<int64_t>(r.most_probable);
              row.motion_weight = r.most_probable_outcome.weight;
            }
            std::lock_guard<std::mutex> g(lock);
            rows.push_back(std::move(row));
            ++done;
            if (progress) progress(done, total);
          }
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> g(lock);
        if (failure.empty()) failure = u.scenario + " state " + std::to_string(u.state) + " (" + u.state_values + "): " + e.what();
        return;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(units.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (!failure.empty()) throw std::runtime_error(failure);
  SortRows(rows);
  return rows;
}

namespace {

// the cells a summary's intervals resample: each (type combination, initial state) of one
// (scenario, population), its rows' mean success and crash, and whether its state is avoidable
struct SummaryCells {
  struct Cell {
    double success = 0.0, crash = 0.0;
    int64_t count = 0;
    bool avoidable = true;
  };
  std::map<std::pair<std::vector<double>, int>, Cell> cells;
  void Add(const SweepRow& r) {
    Cell& c = cells[{r.types, r.state}];
    c.success += r.success;
    c.crash += r.crash;
    c.avoidable = r.avoidable;
    ++c.count;
  }
  // the cells' mean success and mean crash, in cell order (only avoidable states' cells)
  void Means(bool avoidable_only, std::vector<double>* success, std::vector<double>* crash) const {
    for (const auto& [key, c] : cells) {
      if (avoidable_only && !c.avoidable) continue;
      success->push_back(c.success / static_cast<double>(c.count));
      crash->push_back(c.crash / static_cast<double>(c.count));
    }
  }
};

constexpr int kBootstrapResamples = 2000;

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? std::nan("") : sum / static_cast<double>(v.size());
}

// the avoidable states' columns and the state counts of a summary row
void SummarizeAvoidable(const SummaryCells& cells, std::mt19937_64& rng, SummaryRow* s) {
  std::map<int, bool> states;
  for (const auto& [key, c] : cells.cells) states[key.second] = c.avoidable;
  s->states = static_cast<int>(states.size());
  for (const auto& [state, avoidable] : states) s->unavoidable_states += !avoidable;
  std::vector<double> success, crash;
  cells.Means(true, &success, &crash);
  s->success_avoidable = Mean(success);
  s->crash_rate_avoidable = Mean(crash);
  s->crash_avoidable_ci_low = s->crash_avoidable_ci_high = std::nan("");
  if (crash.empty()) return;
  const ConfidenceInterval ci = BootstrapMeanInterval(crash, rng, kBootstrapResamples);
  s->crash_avoidable_ci_low = ci.low;
  s->crash_avoidable_ci_high = ci.high;
}

}  // namespace

std::vector<SummaryRow> Summarize(const std::vector<SweepRow>& rows) {
  // (scenario, population) -> types -> successes
  std::map<std::pair<std::string, std::string>, std::map<std::vector<double>, std::vector<double>>> groups;
  std::map<std::pair<std::string, std::string>, std::pair<double, int64_t>> crash;
  std::map<std::pair<std::string, std::string>, SummaryCells> cells;
  for (const SweepRow& r : rows) {
    groups[{r.scenario, r.population}][r.types].push_back(r.success);
    auto& c = crash[{r.scenario, r.population}];
    c.first += r.crash;
    c.second += 1;
    cells[{r.scenario, r.population}].Add(r);
  }
  std::vector<SummaryRow> out;
  for (const auto& [key, by_types] : groups) {
    SummaryRow s;
    s.scenario = key.first;
    s.population = key.second;
    double total = 0.0;
    int64_t count = 0;
    std::vector<double> per_types;
    for (const auto& [types, successes] : by_types) {
      double sum = 0.0;
      for (double x : successes) sum += x;
      total += sum;
      count += static_cast<int64_t>(successes.size());
      per_types.push_back(sum / successes.size());
    }
    s.count = count;
    s.mean_success = total / count;
    double mean_t = 0.0;
    for (double x : per_types) mean_t += x;
    mean_t /= per_types.size();
    double var = 0.0;
    for (double x : per_types) var += (x - mean_t) * (x - mean_t);
    s.sd_success = std::sqrt(var / per_types.size());
    s.crash_rate = crash[key].first / crash[key].second;
    // the intervals: seeded from what they are of, the same however the rows were run
    std::vector<double> cell_success, cell_crash;
    cells[key].Means(false, &cell_success, &cell_crash);
    std::mt19937_64 rng(SeedFromText(key.first + "\n" + key.second));
    const ConfidenceInterval success = BootstrapMeanInterval(cell_success, rng, kBootstrapResamples);
    const ConfidenceInterval crashes = BootstrapMeanInterval(cell_crash, rng, kBootstrapResamples);
    s.success_ci_low = success.low;
    s.success_ci_high = success.high;
    s.crash_ci_low = crashes.low;
    s.crash_ci_high = crashes.high;
    SummarizeAvoidable(cells[key], rng, &s);
    out.push_back(s);
  }
  return out;
}

std::vector<StateSummaryRow> SummarizeStates(const std::vector<SweepRow>& rows) {
  std::map<std::tuple<std::string, int, std::string>, StateSummaryRow> by_state;
  for (const SweepRow& r : rows) {
    StateSummaryRow& s = by_state[{r.scenario, r.state, r.population}];
    s.scenario = r.scenario;
    s.state = r.state;
    s.state_values = r.state_values;
    s.population = r.population;
    s.avoidable = r.avoidable;
    s.best_min_gap_m = r.best_min_gap_m;
    s.mean_success += r.success;
    s.crash_rate += r.crash;
    ++s.count;
  }
  std::vector<StateSummaryRow> out;
  for (auto& [key, s] : by_state) {
    s.mean_success /= static_cast<double>(s.count);
    s.crash_rate /= static_cast<double>(s.count);
    out.push_back(s);
  }
  return out;
}

}  // namespace gdch
