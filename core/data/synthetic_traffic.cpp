#include "core/data/synthetic_traffic.h"

#include "core/data/csv_stream.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/base/input_error.h"
#include "core/data/csv_stream.h"
#include "core/data/text_table.h"
#include "core/geom/path.h"
#include "core/model/model_options.h"
#include "core/model/model_spec.h"
#include "core/road/road_templates.h"
#include "core/scenario/world.h"
#include "core/sim/rollout.h"

namespace gdch {

namespace {

// uniform in [0, 1) from the top 53 bits: the same numbers on every standard library
double Uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform(rng);
}
size_t Pick(std::mt19937_64& rng, size_t n) {
  return static_cast<size_t>(Uniform(rng) * static_cast<double>(n)) % n;
}

// one dense sample of a vehicle's motion
struct Motion {
  double t_s, x_m, y_m, heading_rad, speed_mps, accel_mps2;
};

// the piece of a path from arc position s on, resampled at 1 m
std::vector<Vec2> PathFrom(const Path& path, double s) {
  std::vector<Vec2> pts;
  const int n = std::max(1, static_cast<int>(std::ceil(path.length() - s)));
  for (int k = 0; k <= n; ++k) pts.push_back(path.PoseAt(s + (path.length() - s) * k / n).position);
  return pts;
}

Motion Interpolate(const std::vector<Motion>& m, double t) {
  auto it =
      std::lower_bound(m.begin(), m.end(), t, [](const Motion& a, double v) { return a.t_s < v; });
  if (it == m.begin()) return m.front();
  if (it == m.end()) return m.back();
  const Motion& b = *it;
  const Motion& a = *(it - 1);
  const double w = (t - a.t_s) / (b.t_s - a.t_s);
  double dh = std::remainder(b.heading_rad - a.heading_rad, 2.0 * 3.14159265358979323846);
  return {t,
          a.x_m + w * (b.x_m - a.x_m),
          a.y_m + w * (b.y_m - a.y_m),
          a.heading_rad + w * dh,
          a.speed_mps + w * (b.speed_mps - a.speed_mps),
          a.accel_mps2 + w * (b.accel_mps2 - a.accel_mps2)};
}

}  // namespace

namespace {

// one game's draws, in the order the generator gives them: the kind, the two start distances,
// the two speeds, the two types, the two models, the seed of its play
struct GameDraw {
  SynthTruth truth;
  GameVehicleSpec spec[2];
  std::vector<double> types;
  std::vector<VehicleModel> assignment;
  std::vector<ModelSpec> specs;  // as named: the label and the raw options
  uint64_t play_seed = 0;
};

GameDraw DrawGame(const SynthOptions& options, const std::vector<ModelSpec>& models, const World& world, int g,
                  std::mt19937_64& rng) {
  GameDraw d;
  d.truth.game = g;
  d.truth.kind = options.kinds[Pick(rng, options.kinds.size())];
  const bool lt = d.truth.kind == GameKind::kLeftTurn;
  const Path& turner_full = world.path(world.PathIndex(lt ? "nb_left" : "nb_right"));
  const Path& other_full = world.path(world.PathIndex(lt ? "sb_thru_0" : "eb_thru_0"));
  const std::optional<Conflict> full_conflict =
      FindConflict(d.truth.kind, turner_full.points(), other_full.points(), options.extraction);
  if (!full_conflict) throw std::logic_error("SynthesizeTraffic: template paths do not meet");
  const double s_start[2] = {
      full_conflict->turner_s_m - Uniform(rng, options.distance_min_m, options.distance_max_m),
      full_conflict->other_s_m - Uniform(rng, options.distance_min_m, options.distance_max_m)};
  const Path* full[2] = {&turner_full, &other_full};
  d.spec[0].speed_mps = Uniform(rng, options.turner_speed_min_mps, options.turner_speed_max_mps);
  d.spec[1].speed_mps = Uniform(rng, options.other_speed_min_mps, options.other_speed_max_mps);
  for (int v = 0; v < 2; ++v) {
    d.spec[v].track_id = 2 * g + 1 + v;
    d.spec[v].path_points = PathFrom(*full[v], std::max(0.0, s_start[v]));
    d.spec[v].s0_m = 0.0;
    d.spec[v].kind =
        v == 0 ? (lt ? PathKind::kLeftTurn : PathKind::kRightTurn) : PathKind::kThrough;
  }
  if (options.population.empty()) {
    const std::vector<double>& grid = GameSettings{}.type_grid;
    d.types = {grid[Pick(rng, grid.size())], grid[Pick(rng, grid.size())]};
    for (int v = 0; v < 2; ++v) d.specs.push_back(models[Pick(rng, models.size())]);
  } else {
    // `models` holds the population's drivers' models, in order
    double total = 0.0;
    for (const SynthOptions::Driver& driver : options.population) total += driver.weight;
    for (int v = 0; v < 2; ++v) {
      const double u = Uniform(rng) * total;
      size_t k = 0;
      for (double sum = options.population[0].weight; k + 1 < options.population.size() && u >= sum;)
        sum += options.population[++k].weight;
      d.types.push_back(options.population[k].gamma);
      d.specs.push_back(models[k]);
    }
  }
  for (int v = 0; v < 2; ++v) d.assignment.push_back({d.specs[size_t(v)].model, d.specs[size_t(v)].options});
  d.play_seed = rng();
  return d;
}

// both vehicles' dense motion: the played steps from the start, the last step's continuation,
// then the drive on to the end of each path
void PlayedMotion(const GameTree& tree, const Scenario& scenario, const RolloutOutcome& outcome,
                  const SynthOptions& options, std::vector<Motion> motion[2]) {
  const World& game_world = tree.world();
  std::vector<int> members(2);
  for (int v = 0; v < 2; ++v) {
    const VehicleDef& d = scenario.vehicles[static_cast<size_t>(v)];
    const Path& path = game_world.path(game_world.PathIndex(d.path));
    const PathPose p0 = path.PoseAt(d.s0_m);
    motion[v].push_back(
        {0.0, p0.position.x(), p0.position.y(), p0.heading_rad, d.speed_mps, d.accel_mps2});
  }
  double s_end[2] = {0, 0}, v_end[2] = {0, 0};
  for (int k = 0; k < tree.levels(); ++k) {
    tree.ActionMembers(k, outcome.nodes[static_cast<size_t>(k)],
                       outcome.actions[static_cast<size_t>(k)], members.data());
    for (int v = 0; v < 2; ++v) {
      const Trajectory& t =
          tree.lattice(v).trajectories()[static_cast<size_t>(members[static_cast<size_t>(v)])];
      for (const TrajectorySample& x : t.step)
        motion[v].push_back(
            {k * scenario.game.dt_p_s + x.t_s, x.x_m, x.y_m, x.heading_rad, x.v_mps, x.a_mps2});
      s_end[v] = t.end().s_m;
      v_end[v] = t.end().v_mps;
      if (k + 1 < tree.levels()) continue;
      // after the last level the driver keeps to its trajectory for the continuation the
      // game valued it by (dt_h), as a driver holds a decision until its next one
      for (const TrajectorySample& x : tree.lattice(v).continuation(members[static_cast<size_t>(v)])) {
        motion[v].push_back({k * scenario.game.dt_p_s + x.t_s, x.x_m, x.y_m, x.heading_rad, x.v_mps, x.a_mps2});
        s_end[v] = x.s_m;
        v_end[v] = x.v_mps;
      }
    }
  }
  const double dt = scenario.game.sample_dt_s;
  for (int v = 0; v < 2; ++v) {
    const VehicleDef& d = scenario.vehicles[static_cast<size_t>(v)];
    const Path& path = game_world.path(game_world.PathIndex(d.path));
    double s = s_end[v], speed = v_end[v], t = motion[v].back().t_s;
    while (s < path.length()) {
      const double a = speed < options.drive_on_speed_mps ? options.drive_on_accel_mps2 : 0.0;
      speed = std::min(options.drive_on_speed_mps, speed + a * dt);
      s += speed * dt;
      t += dt;
      const PathPose p = path.PoseAt(s);
      motion[v].push_back({t, p.position.x(), p.position.y(), p.heading_rad, speed, a});
    }
  }
}

// the motion sampled on the recording's frame grid from `start_s` on, as two tracks appended
// to `recording`; the time of the last sample [s]
double RecordTracks(const std::vector<Motion> motion[2], const GameDraw& draw,
                    const Scenario& scenario, double start_s, double frame_rate_hz,
                    Recording* recording) {
  double last_t = start_s;
  for (int v = 0; v < 2; ++v) {
    RecordedTrack track;
    track.id = draw.spec[v].track_id;
    track.agent_class = "car";
    track.length_m = scenario.vehicles[static_cast<size_t>(v)].length_m;
    track.width_m = scenario.vehicles[static_cast<size_t>(v)].width_m;
    const int64_t first = std::llround(start_s * frame_rate_hz);
    const int64_t last =
        static_cast<int64_t>(std::floor((start_s + motion[v].back().t_s) * frame_rate_hz + 1e-9));
    for (int64_t f = first; f <= last; ++f) {
      const double t_abs = static_cast<double>(f) / frame_rate_hz;
      const Motion m = Interpolate(motion[v], t_abs - start_s);
      track.samples.push_back({t_abs, m.x_m, m.y_m, m.heading_rad, m.speed_mps, m.accel_mps2});
    }
    last_t = std::max(last_t, track.samples.back().t_s);
    recording->tracks.push_back(std::move(track));
  }
  return last_t;
}

// the drawn game played once and recorded from `start_s` on; false when the draw cannot be
// played (a vehicle without trajectories), with nothing added. `last_t`: its last sample [s]
bool PlayAndRecord(GameDraw& draw, const SynthOptions& options, double start_s,
                   double frame_rate_hz, SynthResult* out, double* last_t) {
  Scenario scenario;
  try {
    scenario = InstantiateGame(draw.truth.kind, draw.spec[0], draw.spec[1], options.extraction,
                               "synthetic game " + std::to_string(draw.truth.game));
  } catch (const InputError&) {
    return false;
  }
  for (int v = 0; v < 2; ++v) {
    scenario.vehicles[static_cast<size_t>(v)].model = draw.assignment[static_cast<size_t>(v)].model;
    scenario.vehicles[static_cast<size_t>(v)].options = draw.specs[static_cast<size_t>(v)].option_values;
    scenario.vehicles[static_cast<size_t>(v)].gamma = draw.types[static_cast<size_t>(v)];
  }
  std::unique_ptr<GameTree> tree;
  try {
    tree = std::make_unique<GameTree>(scenario);
  } catch (const InputError&) {
    return false;
  }
  // one played outcome
  SolveSession session(*tree);
  RolloutOptions ro;
  ro.mode = ChoiceMode::kSample;
  ro.samples = 1;
  ro.seed = draw.play_seed;
  const SimulationResult sim = Simulate(session, draw.assignment, draw.types, ro);
  const RolloutOutcome& outcome = sim.outcomes.front();
  std::vector<Motion> motion[2];
  PlayedMotion(*tree, scenario, outcome, options, motion);
  *last_t = RecordTracks(motion, draw, scenario, start_s, frame_rate_hz, &out->recording);
  SynthTruth& truth = draw.truth;
  truth.turner_track = draw.spec[0].track_id;
  truth.other_track = draw.spec[1].track_id;
  truth.t0_s = start_s;
  truth.turner_model = draw.specs[0].label;
  truth.other_model = draw.specs[1].label;
  truth.turner_gamma = draw.types[0];
  truth.other_gamma = draw.types[1];
  for (int v = 0; v < 2; ++v) {
    std::string& letters = v == 0 ? truth.turner_maneuvers : truth.other_maneuvers;
    for (Maneuver m : outcome.maneuvers[static_cast<size_t>(v)])
      letters += m == Maneuver::kWait ? 'W' : 'P';
  }
  out->truth.push_back(truth);
  out->scenarios.push_back(scenario);
  return true;
}

}  // namespace

SynthResult SynthesizeTraffic(const SynthOptions& options, double frame_rate_hz,
                              const std::function<void(int)>& progress,
                              const std::atomic<bool>* cancel) {
  if (options.games < 0) throw std::invalid_argument("SynthesizeTraffic: negative game count");
  if ((options.models.empty() && options.population.empty()) || options.kinds.empty())
    throw std::invalid_argument("SynthesizeTraffic: no models or kinds");
  for (const SynthOptions::Driver& driver : options.population)
    if (!(driver.weight >= 0.0) || !std::isfinite(driver.weight) || !std::isfinite(driver.gamma))
      throw std::invalid_argument("SynthesizeTraffic: a driver's weight must be finite and >= 0, its gamma finite");
  double population_weight = 0.0;
  for (const SynthOptions::Driver& driver : options.population) population_weight += driver.weight;
  if (!options.population.empty() && !(population_weight > 0.0))
    throw std::invalid_argument("SynthesizeTraffic: the population's weights sum to 0");
  const double frames_per_grid = frame_rate_hz * 0.2;
  if (!(frame_rate_hz > 0.0) || std::fabs(frames_per_grid - std::round(frames_per_grid)) > 1e-9)
    throw std::invalid_argument("SynthesizeTraffic: the frame rate must be a multiple of 5 Hz");
  const ModelRegistry models = BuiltinModels();
  std::vector<ModelSpec> specs;
  if (options.population.empty())
    for (const std::string& m : options.models) specs.push_back(ParseModelSpec(m, models, "--models"));
  else
    for (const SynthOptions::Driver& driver : options.population)
      specs.push_back(ParseModelSpec(driver.model, models, "--population"));
  // exits as long as an extracted game's path (which reaches path_after_m past the conflict,
  // inside the box): the game played and the game extracted from its tracks then have the
  // same paths, so the same trajectories
  FourWayParams layout;
  layout.exit_length_m = std::max(layout.exit_length_m, options.extraction.path_after_m);
  const Road road = FourWayIntersection(layout);
  const World world(road);
  std::mt19937_64 rng(options.seed);
  SynthResult out;
  out.road = road;
  out.recording.frame_rate_hz = frame_rate_hz;
  double start_s = 1.0;  // the first game starts 1 s into the recording
  for (int g = 0; g < options.games; ++g) {
    if (cancel && cancel->load()) break;
    // draw games until one can be played (a draw can leave a vehicle without trajectories)
    for (int attempt = 0;; ++attempt) {
      if (attempt >= 100)
        throw std::runtime_error("SynthesizeTraffic: no playable game in 100 draws");
      GameDraw draw = DrawGame(options, specs, world, g, rng);
      double last_t = start_s;
      if (!PlayAndRecord(draw, options, start_s, frame_rate_hz, &out, &last_t)) continue;
      // the next game starts after this one's last sample, on the 0.2 s grid
      start_s = std::ceil((last_t + options.gap_s) * 5.0 - 1e-9) / 5.0;
      break;
    }
    if (progress) progress(g + 1);
  }
  return out;
}

std::vector<SynthOptions::Driver> ReadSynthPopulation(std::istream& in, const std::string& source) {
  CsvStream csv(in, source);
  const int model = csv.Require("model"), gamma = csv.Require("gamma"), weight = csv.Require("weight");
  const ModelRegistry models = BuiltinModels();
  std::vector<SynthOptions::Driver> out;
  while (csv.Next()) {
    SynthOptions::Driver d;
    d.model = std::string(csv.Text(model));
    try {
      ParseModelSpec(d.model, models, "model");
    } catch (const InputError& e) {
      csv.Fail(model, e.message());
    }
    d.gamma = csv.Number(gamma);
    if (d.gamma < -1.0 || d.gamma > 1.0) csv.Fail(gamma, "expected a type in [-1, 1]");
    d.weight = csv.Number(weight);
    if (d.weight < 0.0) csv.Fail(weight, "expected a weight >= 0");
    out.push_back(d);
  }
  if (out.empty()) throw InputError(source, "no drivers after the header");
  double total = 0.0;
  for (const SynthOptions::Driver& d : out) total += d.weight;
  if (!(total > 0.0)) throw InputError(source, "the weights sum to 0");
  return out;
}

std::string SynthTruthCsv(const std::vector<SynthTruth>& truth) {
  TextTable t({"game", "kind", "turner_track", "other_track", "t0_s", "turner_model",
               "turner_gamma", "turner_maneuvers", "other_model", "other_gamma",
               "other_maneuvers"});
  for (const SynthTruth& g : truth)
    t.Row({std::to_string(g.game), GameKindName(g.kind), std::to_string(g.turner_track),
           std::to_string(g.other_track), TextTable::Num(g.t0_s), g.turner_model,
           TextTable::Num(g.turner_gamma), g.turner_maneuvers, g.other_model,
           TextTable::Num(g.other_gamma), g.other_maneuvers});
  return t.str();
}

}  // namespace gdch
