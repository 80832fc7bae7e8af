#include "core/data/game_extraction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include <Eigen/Dense>

#include "core/base/input_error.h"
#include "core/base/parallel_for.h"
#include "core/check/scenario_check.h"
#include "core/data/observed_play.h"
#include "core/geom/path.h"
#include "core/geom/polyline.h"
#include "core/scenario/world.h"
#include "core/tree/vehicle_lattice.h"

namespace gdch {

namespace {

constexpr double kPi = 3.14159265358979323846;

double AngleBetween(const Vec2& a, const Vec2& b) {
  return std::fabs(std::atan2(Cross(a, b), a.dot(b))) * 180.0 / kPi;
}

// the part of a path between arc positions [a, b], resampled at `spacing` (the path's
// smoothed geometry, so trimming does not move it)
std::vector<Vec2> PathPiece(const Path& path, double a, double b, double spacing) {
  a = std::max(0.0, a);
  b = std::min(path.length(), b);
  std::vector<Vec2> pts;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a) / spacing)));
  for (int k = 0; k <= n; ++k) pts.push_back(path.PoseAt(a + (b - a) * k / n).position);
  return pts;
}

std::string Fmt(const char* format, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

}  // namespace

double FittedAcceleration(const RecordedTrack& track, double t_s, double half_window_s) {
  // normal equations of v = c0 + c1 (t - t_s) + c2 (t - t_s)^2; the slope at t_s is c1
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  int n = 0;
  for (const RecordedSample& s : track.samples) {
    const double d = s.t_s - t_s;
    if (std::fabs(d) > half_window_s + 1e-9) continue;
    const Eigen::Vector3d row(1.0, d, d * d);
    ata += row * row.transpose();
    atb += row * s.speed_mps;
    ++n;
  }
  if (n < 3) return 0.0;
  const Eigen::Vector3d c = ata.ldlt().solve(atb);
  return std::isfinite(c[1]) ? c[1] : 0.0;
}

const char* GameKindName(GameKind kind) {
  return kind == GameKind::kLeftTurn ? "LT" : "RT";
}

std::optional<GameKind> GameKindOf(const Scenario& scenario) {
  if (scenario.vehicles.size() != 2) return std::nullopt;
  const PathDef* p = scenario.road.FindPath(scenario.vehicles[0].path);
  if (!p) return std::nullopt;
  if (p->kind == PathKind::kLeftTurn) return GameKind::kLeftTurn;
  if (p->kind == PathKind::kRightTurn) return GameKind::kRightTurn;
  return std::nullopt;
}

std::optional<Conflict> FindConflict(GameKind kind, const std::vector<Vec2>& turner_points,
                                     const std::vector<Vec2>& other_points,
                                     const ExtractionOptions& options) {
  return FindConflict(kind, Path(turner_points), Path(other_points), options);
}

std::optional<Conflict> FindConflict(GameKind kind, const Path& turner, const Path& other,
                                     const ExtractionOptions& options) {
  const std::vector<Vec2>& a = turner.points();
  const std::vector<Vec2>& b = other.points();
  // the conflict at fraction w of the turner's segment i, which starts at arc position run
  auto conflict_at = [&](size_t i, double w, double run) {
    Conflict c;
    c.point = a[i - 1] + (a[i] - a[i - 1]) * w;
    c.turner_s_m = run + (a[i] - a[i - 1]).norm() * w;
    c.other_s_m = other.Project(c.point);
    return c;
  };
  if (kind == GameKind::kLeftTurn) {
    // the first crossing along the turner's path
    double run = 0.0;
    for (size_t i = 1; i < a.size(); ++i) {
      const double seg = (a[i] - a[i - 1]).norm();
      double best_t = 2.0;
      for (size_t j = 1; j < b.size(); ++j) {
        double t = 0.0;
        if (SegmentIntersection(a[i - 1], a[i], b[j - 1], b[j], &t)) best_t = std::min(best_t, t);
      }
      if (best_t <= 1.0) return conflict_at(i, best_t, run);
      run += seg;
    }
    return std::nullopt;
  }
  // right turn: where the turner's path first comes within the merge radius of the other's,
  // interpolated between path points (the paths converge at a shallow angle, so the point
  // spacing would otherwise quantise the conflict)
  auto gap = [&](const Vec2& p, double* s_on_other) {
    *s_on_other = other.Project(p);
    if (*s_on_other <= 0.0 || *s_on_other >= other.length())
      return std::numeric_limits<double>::infinity();
    return (other.PoseAt(*s_on_other).position - p).norm();
  };
  double run = 0.0, s_prev = 0.0;
  double d_prev = gap(a[0], &s_prev);
  if (d_prev <= options.merge_radius_m) return Conflict{a[0], 0.0, s_prev};
  for (size_t i = 1; i < a.size(); ++i) {
    const double seg = (a[i] - a[i - 1]).norm();
    double s_other = 0.0;
    const double d = gap(a[i], &s_other);
    if (d <= options.merge_radius_m)
      return conflict_at(i,
                         std::isfinite(d_prev) && d_prev > d
                             ? (d_prev - options.merge_radius_m) / (d_prev - d)
                             : 1.0,
                         run);
    run += seg;
    d_prev = d;
  }
  return std::nullopt;
}

Scenario InstantiateGame(GameKind kind, const GameVehicleSpec& turner, const GameVehicleSpec& other,
                         const ExtractionOptions& options, const std::string& name) {
  const std::optional<Conflict> conflict =
      FindConflict(kind, turner.path_points, other.path_points, options);
  if (!conflict) throw InputError("", "the paths do not meet");
  Scenario s;
  s.name = name;
  s.description =
      std::string(kind == GameKind::kLeftTurn ? "Unprotected left turn" : "Right turn") +
      " game instantiated from observed paths (gdch extract rule, docs/data.md).";
  s.game.dt_p_s = options.dt_p_s;
  s.game.dt_h_s = options.dt_h_s;
  s.game.trajectories.wait = options.wait_trajectories;
  s.game.trajectories.proceed = options.proceed_trajectories;
  const GameVehicleSpec* specs[2] = {&turner, &other};
  const double conflict_s[2] = {conflict->turner_s_m, conflict->other_s_m};
  const char* ids[2] = {"turner", "other"};
  for (int v = 0; v < 2; ++v) {
    const GameVehicleSpec& g = *specs[v];
    const Path full(g.path_points);
    const double half = 0.5 * g.length_m;
    if (g.s0_m + half >= conflict_s[v])
      throw InputError("", Fmt(v == 0 ? "the turner is past the conflict point (%.1f m)"
                                      : "the other vehicle is past the conflict point (%.1f m)",
                               g.s0_m + half - conflict_s[v]));
    // trim the path around the part the game can reach
    const double start = std::max(0.0, g.s0_m - options.path_before_m);
    PathDef path;
    path.id = ids[v];
    path.kind = g.kind;
    path.points =
        PathPiece(full, start, conflict_s[v] + options.path_after_m, options.path_spacing_m);
    path.stop_s_m = conflict_s[v] - start - options.stop_clearance_m;
    s.road.paths.push_back(path);
    VehicleDef d;
    d.id = v + 1;
    d.name = (v == 0 ? "T" : "O") + std::to_string(g.track_id);
    d.path = ids[v];
    // the trimmed path is re-smoothed; positions are projected onto it again
    const Path trimmed(path.points);
    d.s0_m = std::clamp(trimmed.Project(full.PoseAt(g.s0_m).position), 0.0, trimmed.length());
    d.speed_mps = std::clamp(g.speed_mps, 0.0, s.game.limits.max_speed_mps);
    d.accel_mps2 =
        std::clamp(g.accel_mps2, -s.game.limits.max_accel_mps2, s.game.limits.max_accel_mps2);
    d.length_m = g.length_m;
    d.width_m = g.width_m;
    d.model = "l1";
    s.vehicles.push_back(d);
  }
  // the conflict zone, square to the turner's approach
  const Path turner_path(turner.path_points);
  const double h = turner_path.PoseAt(turner.s0_m).heading_rad;
  const Vec2 f(std::cos(h), std::sin(h)), l(-std::sin(h), std::cos(h));
  const double r = options.box_half_m;
  IntersectionBox box;
  box.id = "conflict";
  box.polygon = {conflict->point - r * f - r * l, conflict->point + r * f - r * l,
                 conflict->point + r * f + r * l, conflict->point - r * f + r * l};
  s.road.boxes.push_back(box);
  CheckScenario(s);
  return s;
}

namespace {

// a track long enough to classify: its shape and its path (built once: every pair reads it)
struct TrackInfo {
  const RecordedTrack* track;
  TrackShape shape;
  std::vector<Vec2> points;
  Path path;
};

// the turning and straight tracks whose path can be built (the others skipped with a reason)
std::vector<TrackInfo> ClassifiedTracks(const Recording& recording,
                                        const ExtractionOptions& options,
                                        ExtractionReport* report) {
  std::vector<TrackInfo> infos;
  for (const RecordedTrack& t : recording.tracks) {
    TrackInfo info{&t, ClassifyTrack(t, options.shape), {}, {}};
    if (info.shape.turn == TurnKind::kOther) continue;
    info.points = TrackPolyline(t);
    if (info.points.size() < 2) continue;
    try {
      info.path = Path(info.points);  // a path must be buildable from the track (length, bounds)
    } catch (const std::invalid_argument& e) {
      SkippedPair skip;
      skip.kind = info.shape.turn == TurnKind::kRight ? GameKind::kRightTurn : GameKind::kLeftTurn;
      (info.shape.turn == TurnKind::kStraight ? skip.other_track : skip.turner_track) = t.id;
      skip.reason = SkipReason::kPathNotBuilt;
      skip.detail = static_cast<int32_t>(report->details.size());
      report->details.push_back(e.what());
      report->skipped.push_back(skip);
      continue;
    }
    infos.push_back(std::move(info));
  }
  return infos;
}

// where a game starts: the first common frame with both vehicles within approach_m before the
// conflict; `passed` when a vehicle reached the conflict point first
struct GameStart {
  double t0 = -1.0, s_turner = 0.0, s_other = 0.0;
  bool passed = false;
};

GameStart FindGameStart(const TrackInfo& turner, const TrackInfo& other, const Conflict& conflict,
                        double begin, double end, const ExtractionOptions& options) {
  GameStart start;
  for (const RecordedSample& sample : turner.track->samples) {
    if (sample.t_s < begin - 1e-9) continue;
    if (sample.t_s > end - options.dt_p_s + 1e-9) break;
    Vec2 q;
    if (!TrackPositionAt(*other.track, sample.t_s, &q)) continue;
    const double st = turner.path.Project(Vec2(sample.x_m, sample.y_m)), so = other.path.Project(q);
    const double dt = conflict.turner_s_m - st, d_o = conflict.other_s_m - so;
    if (dt <= 0.5 * turner.track->length_m || d_o <= 0.5 * other.track->length_m) {
      start.passed = true;
      break;
    }
    if (dt <= options.approach_m && d_o <= options.approach_m) {
      start.t0 = sample.t_s;
      start.s_turner = st;
      start.s_other = so;
      break;
    }
  }
  return start;
}

// a vehicle of a game as observed at time t, at arc position s of its path `pts`
GameVehicleSpec ObservedSpec(const Recording& recording, const RecordedTrack& track, double t,
                             double s, const std::vector<Vec2>& pts,
                             const ExtractionOptions& options) {
  GameVehicleSpec g;
  g.track_id = track.id;
  g.path_points = pts;
  g.s0_m = s;
  const auto it = std::lower_bound(track.samples.begin(), track.samples.end(), t - 1e-9,
                                   [](const RecordedSample& a, double v) { return a.t_s < v; });
  const RecordedSample& at = it == track.samples.end() ? track.samples.back() : *it;
  g.speed_mps = at.speed_mps;
  g.accel_mps2 = recording.records_accel
                     ? at.accel_mps2
                     : FittedAcceleration(track, at.t_s, options.accel_fit_half_window_s);
  g.length_m = track.length_m;
  g.width_m = track.width_m;
  return g;
}

// the game's observed tracks from t0 on and the maneuvers they map to, into its scenario;
// InputError when no decision level is observed for both vehicles
void ObserveGame(ExtractedGame& game, const RecordedTrack* tracks[2], const std::string& name,
                 const ExtractionOptions& options) {
  const double t0 = game.t0_s;
  Observed obs;
  obs.source = name;
  for (int v = 0; v < 2; ++v) {
    ObservedTrack ot;
    ot.vehicle = v + 1;
    for (const RecordedSample& rs : tracks[v]->samples)
      if (rs.t_s >= t0 - 1e-9 && rs.t_s <= t0 + 2.0 * options.dt_h_s + 1e-9)
        ot.samples.push_back({rs.t_s - t0, rs.x_m, rs.y_m, rs.heading_rad, rs.speed_mps});
    obs.tracks.push_back(std::move(ot));
  }
  const World world(game.scenario.road);
  const int levels = static_cast<int>(std::lround(options.dt_h_s / options.dt_p_s));
  for (int v = 0; v < 2; ++v) {
    const VehicleLattice lattice(world, game.scenario.vehicles[static_cast<size_t>(v)],
                                 game.scenario.game, levels, 1000000);
    const ObservedPlay play = ObservedLatticePath(
        world, lattice, obs.tracks[static_cast<size_t>(v)], options.dt_p_s, options.nearest);
    obs.maneuvers.push_back({v + 1, play.maneuvers});
    game.plays[v] = play;
  }
  if (obs.maneuvers[0].levels.empty() || obs.maneuvers[1].levels.empty())
    throw InputError("", "no decision level is observed for both vehicles");
  game.scenario.observed = std::move(obs);
}

// one (turner, other) pair: a game added to the report, or skipped with the reason
void ExtractPair(const Recording& recording, const TrackInfo& turner, const TrackInfo& other,
                 GameKind kind, const ExtractionOptions& options, ExtractionReport* report) {
  ++report->candidate_pairs;
  auto skip = [&](SkipReason reason, const char* detail = nullptr) {
    int32_t index = -1;
    if (detail) {
      index = static_cast<int32_t>(report->details.size());
      report->details.push_back(detail);
    }
    report->skipped.push_back({turner.track->id, other.track->id, kind, reason, index});
  };
  // direction: oncoming for LT, the traffic merged into for RT
  const Vec2 reference = kind == GameKind::kLeftTurn ? Vec2(-turner.shape.start_direction)
                                                     : turner.shape.end_direction;
  if (AngleBetween(other.shape.start_direction, reference) > options.direction_tolerance_deg)
    return skip(kind == GameKind::kLeftTurn ? SkipReason::kNotOncoming
                                            : SkipReason::kNotMergedInto);
  // present together
  const double begin =
      std::max(turner.track->samples.front().t_s, other.track->samples.front().t_s);
  const double end = std::min(turner.track->samples.back().t_s, other.track->samples.back().t_s);
  if (end - begin < options.dt_p_s) return skip(SkipReason::kNoTimeOverlap);
  const std::optional<Conflict> conflict = FindConflict(kind, turner.path, other.path, options);
  if (!conflict) return skip(SkipReason::kNoConflict);
  const GameStart start = FindGameStart(turner, other, *conflict, begin, end, options);
  if (start.t0 < 0.0)
    return skip(start.passed ? SkipReason::kPassedConflict : SkipReason::kNeverWithinApproach);
  // instantiate with the observed state at t0
  GameVehicleSpec ts =
      ObservedSpec(recording, *turner.track, start.t0, start.s_turner, turner.points, options);
  ts.kind = kind == GameKind::kLeftTurn ? PathKind::kLeftTurn : PathKind::kRightTurn;
  GameVehicleSpec os =
      ObservedSpec(recording, *other.track, start.t0, start.s_other, other.points, options);
  os.kind = PathKind::kThrough;
  char name[256];
  std::snprintf(name, sizeof name, "%s %s%s%s %s T%lld O%lld t%.2f", recording.dataset.c_str(),
                recording.location.c_str(), recording.location.empty() ? "" : " ",
                recording.id.c_str(), GameKindName(kind), static_cast<long long>(ts.track_id),
                static_cast<long long>(os.track_id), start.t0);
  ExtractedGame game;
  game.kind = kind;
  game.turner_track = turner.track->id;
  game.other_track = other.track->id;
  game.t0_s = start.t0;
  // (what cannot be built from these tracks is a reason; any other failure propagates)
  try {
    game.scenario = InstantiateGame(kind, ts, os, options, name);
  } catch (const InputError& e) {
    return skip(SkipReason::kNotInstantiable, e.what());
  } catch (const std::invalid_argument& e) {
    return skip(SkipReason::kNotInstantiable, e.what());
  }
  try {
    const RecordedTrack* tracks[2] = {turner.track, other.track};
    ObserveGame(game, tracks, name, options);
  } catch (const InputError& e) {
    return skip(SkipReason::kNotObserved, e.what());
  } catch (const std::invalid_argument& e) {
    return skip(SkipReason::kNotObserved, e.what());
  }
  report->games.push_back(std::move(game));
}

}  // namespace

const std::string& ExtractionReport::Detail(const SkippedPair& pair) const {
  static const std::string none;
  return pair.detail < 0 ? none : details[static_cast<size_t>(pair.detail)];
}

const char* SkipReasonName(SkipReason reason) {
  switch (reason) {
    case SkipReason::kPathNotBuilt:
      return "path_not_built";
    case SkipReason::kNotOncoming:
      return "not_oncoming";
    case SkipReason::kNotMergedInto:
      return "not_merged_into";
    case SkipReason::kNoTimeOverlap:
      return "no_time_overlap";
    case SkipReason::kNoConflict:
      return "no_conflict";
    case SkipReason::kPassedConflict:
      return "passed_conflict";
    case SkipReason::kNeverWithinApproach:
      return "never_within_approach";
    case SkipReason::kNotInstantiable:
      return "not_instantiable";
    case SkipReason::kNotObserved:
      return "not_observed";
  }
  return "unknown";
}

const std::vector<SkipReason>& AllSkipReasons() {
  static const std::vector<SkipReason> reasons = {
      SkipReason::kPathNotBuilt,   SkipReason::kNotOncoming,         SkipReason::kNotMergedInto,
      SkipReason::kNoTimeOverlap,  SkipReason::kNoConflict,          SkipReason::kPassedConflict,
      SkipReason::kNeverWithinApproach, SkipReason::kNotInstantiable, SkipReason::kNotObserved};
  return reasons;
}

namespace {

// a part's games, details and skipped pairs appended to `report` (its detail indices moved)
void MergePart(ExtractionReport&& part, ExtractionReport* report) {
  report->candidate_pairs += part.candidate_pairs;
  for (ExtractedGame& g : part.games) report->games.push_back(std::move(g));
  const int32_t offset = static_cast<int32_t>(report->details.size());
  for (std::string& d : part.details) report->details.push_back(std::move(d));
  for (SkippedPair p : part.skipped) {
    if (p.detail >= 0) p.detail += offset;
    report->skipped.push_back(p);
  }
}

// turners taken together: enough to keep both threads busy, few enough that their skipped
// pairs stay small before they are handed on
constexpr size_t kTurnersPerChunk = 64;

}  // namespace

ExtractionReport ExtractGames(const Recording& recording, const ExtractionOptions& options,
                              int threads, const SkippedSink& on_skipped) {
  ExtractionReport report;
  const std::vector<TrackInfo> infos = ClassifiedTracks(recording, options, &report);
  std::vector<const TrackInfo*> turners;
  for (const TrackInfo& t : infos)
    if (t.shape.turn == TurnKind::kLeft || t.shape.turn == TurnKind::kRight) turners.push_back(&t);
  report.turning_tracks = static_cast<int>(turners.size());
  // a chunk of turners at a time, each turner's pairs on a thread of their own, merged in
  // turner order (the same report on any number of threads)
  for (size_t begin = 0; begin < turners.size(); begin += kTurnersPerChunk) {
    const size_t end = std::min(turners.size(), begin + kTurnersPerChunk);
    std::vector<ExtractionReport> parts(end - begin);
    ParallelFor(end - begin, threads, [&](size_t k, int) {
      const TrackInfo& turner = *turners[begin + k];
      const GameKind kind =
          turner.shape.turn == TurnKind::kLeft ? GameKind::kLeftTurn : GameKind::kRightTurn;
      for (const TrackInfo& other : infos)
        if (&other != &turner && other.shape.turn == TurnKind::kStraight)
          ExtractPair(recording, turner, other, kind, options, &parts[k]);
    });
    for (ExtractionReport& part : parts) MergePart(std::move(part), &report);
    // skipped pairs handed on as they come: a recording of n tracks has up to n^2 / 4
    if (on_skipped) {
      on_skipped(report);
      report.skipped.clear();
      report.details.clear();
    }
  }
  // (tracks without a path, when no turner came to hand them on)
  if (on_skipped && !report.skipped.empty()) {
    on_skipped(report);
    report.skipped.clear();
    report.details.clear();
  }
  std::sort(report.games.begin(), report.games.end(),
            [](const ExtractedGame& a, const ExtractedGame& b) {
              if (a.t0_s != b.t0_s) return a.t0_s < b.t0_s;
              if (a.turner_track != b.turner_track) return a.turner_track < b.turner_track;
              return a.other_track < b.other_track;
            });
  return report;
}

}  // namespace gdch
