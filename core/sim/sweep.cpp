#include "core/sim/sweep.h"

#include "core/base/bootstrap.h"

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
  if (o.homogeneous)
    for (const std::string& m : o.models) out.push_back({m, HomogeneousAssignment(s, m)});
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
        const auto populations = Populations(u.instance, options);
        const auto combos = Combos(u.instance, options);
        for (size_t p = 0; p < populations.size(); ++p) {
          for (size_t c = 0; c < combos.size(); ++c) {
            if (cancel && cancel->load()) return;
            RolloutOptions ro = options.rollout;
            ro.seed = Mix(options.rollout.seed ^ Mix(u.scenario_index * 1000003ull + u.state) ^ Mix(p * 7919ull + c));
            const SimulationResult r = Simulate(session, populations[p].second, combos[c], ro);
            SweepRow row;
            row.scenario = u.scenario;
            row.state = u.state;
            row.state_values = u.state_values;
            row.population = populations[p].first;
            row.types = combos[c];
            row.mode = r.mode == ChoiceMode::kEnumerate ? "enumerated" : "sampled";
            row.outcomes = static_cast<int64_t>(r.outcomes.size());
            row.success = r.success_probability;
            row.crash = r.crash_probability;
            row.expected_min_gap_m = r.expected_min_gap_m;
            row.min_gap_m = r.min_gap_m;
            row.maneuvers = r.outcomes.empty() ? "" : ManeuverText(u.instance, r.outcomes[r.most_probable]);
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
// (scenario, population), its rows' mean success and crash
struct SummaryCells {
  std::map<std::pair<std::vector<double>, int>, std::pair<double, double>> sums;
  std::map<std::pair<std::vector<double>, int>, int64_t> counts;
  void Add(const SweepRow& r) {
    auto& sum = sums[{r.types, r.state}];
    sum.first += r.success;
    sum.second += r.crash;
    ++counts[{r.types, r.state}];
  }
  // the cells' mean success and mean crash, in cell order
  void Means(std::vector<double>* success, std::vector<double>* crash) const {
    for (const auto& [cell, sum] : sums) {
      const double n = static_cast<double>(counts.at(cell));
      success->push_back(sum.first / n);
      crash->push_back(sum.second / n);
    }
  }
};

constexpr int kBootstrapResamples = 2000;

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
    cells[key].Means(&cell_success, &cell_crash);
    std::mt19937_64 rng(SeedFromText(key.first + "\n" + key.second));
    const ConfidenceInterval success = BootstrapMeanInterval(cell_success, rng, kBootstrapResamples);
    const ConfidenceInterval crashes = BootstrapMeanInterval(cell_crash, rng, kBootstrapResamples);
    s.success_ci_low = success.low;
    s.success_ci_high = success.high;
    s.crash_ci_low = crashes.low;
    s.crash_ci_high = crashes.high;
    out.push_back(s);
  }
  return out;
}

}  // namespace gdch
