// gdch estimate: the mixture of model cells that best explains a set of games.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/cli/data_arguments.h"
#include "app/cli/interrupt.h"
#include "app/cli/scenario_loading.h"
#include "app/cli/verbs.h"
#include "core/api/gdch.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/data/match_rate.h"
#include "core/data/population_estimate.h"
#include "core/io/estimate_files.h"
#include "core/io/match_files.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"
#include "render/plot.h"
#include "render/population_view.h"
#include "render/svg_canvas.h"

namespace gdch::cli {

VerbSpec EstimateSpec() {
  VerbSpec s;
  s.name = "estimate";
  s.usage =
      "gdch estimate GAMES-DIR|DATA --out DIR [--format FORMAT] [--models LIST] "
      "[--roles shared|separate] [--tremble fit|E] [--bootstrap N] [--seed S]";
  s.summary = "fit the mixture of (model, type) cells that best explains the games (EM, bootstrap intervals)";
  s.options = {
      {"models", true, "LIST",
       "candidate models (default: every model; a bare impatient stands for each patience 1 .. levels - 1)"},
      {"roles", true, "HOW", "shared (default: one mixture for every vehicle) or separate (turner and other apart)"},
      {"tremble", true, "fit|E", "the tremble: fitted (default) or a probability in [0, 1)"},
      {"bootstrap", true, "N", "bootstrap resamples of the games for the intervals (default 200; 0: none)"},
      {"seed", true, "S", "seed of the bootstrap (default 1)"},
      {"ambiguous", true, "RULE", "lenient (default), strict or drop, as gdch match"},
      {"counting", true, "HOW", "the counting of the match files written beside (game, vehicle or decision)"},
      {"threads", true, "N", "worker threads (default: all cores)"},
      {"out", true, "DIR",
       "write estimate.json, weights.csv, model_weights.csv, cells.csv, posterior.csv, fits.csv, "
       "weights.svg, weights.png and the match files here (created)"}};
  for (const OptionSpec& o : GameInputOptionSpecs()) s.options.push_back(o);
  s.min_positional = 1;
  s.max_positional = 1;
  s.details =
      "Each game is solved once, on one tree, for the match rate and the likelihoods: every cell's\n"
      "probability of each observed maneuver. The summary is printed on stdout (Markdown).\n"
      "Ctrl-C stops after the games under way; the estimate then covers the finished games (exit 1).\n";
  return s;
}

namespace {

EstimateOptions EstimateFromArgs(const Arguments& args) {
  EstimateOptions o;
  const std::string roles = args.Value("roles", "shared"), tremble = args.Value("tremble", "fit");
  if (!ParseEstimateRoles(roles, &o))
    throw UsageError("--roles: expected shared or separate, got \"" + roles + "\"");
  if (!ParseTremble(tremble, &o))
    throw UsageError("--tremble: expected fit or a probability in [0, 1), got \"" + tremble + "\"");
  const double resamples = args.Number("bootstrap", o.bootstrap_resamples), seed = args.Number("seed", 1);
  if (resamples < 0 || resamples > 100000 || resamples != std::floor(resamples))
    throw UsageError("--bootstrap: expected a whole number in [0, 100000]");
  if (seed < 0 || seed != static_cast<double>(static_cast<uint64_t>(seed)))
    throw UsageError("--seed: expected a whole number >= 0");
  o.bootstrap_resamples = static_cast<int>(resamples);
  o.seed = static_cast<uint64_t>(seed);
  return o;
}

// the figure beside the files, SVG and PNG (a PNG that cannot be drawn here is a warning)
void WriteWeightsFigure(const PopulationEstimate& e, const std::string& dir) {
  const int width = e.roles.size() > 1 ? 1500 : 900, height = 720;
  const render::Scene scene = render::BuildPopulationFigure(e, width, height);
  const render::ViewTransform view = render::FigureView(width, height);
  const render::Palette colors;
  render::SvgCanvas canvas(width, height, colors.background);
  render::DrawScene(scene, view, canvas);
  WriteFileAtomic(dir + "/weights.svg", canvas.Finish());
  try {
    render::OffscreenRenderer renderer;
    WriteFileAtomic(dir + "/weights.png", render::EncodePng(renderer.Render(scene, view, colors.background)));
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "gdch estimate: warning: weights.png not drawn (%s); weights.svg is\n", ex.what());
  }
}

void PrintSummary(const PopulationEstimate& e) {
  std::printf("# Population estimate: %d games, tremble %.3g (%s)\n\n", e.games, e.tremble,
              e.tremble_fitted ? "fitted" : "given");
  for (const RoleMixture& r : e.roles) {
    std::printf("## %s (%d vehicles)\n\n| model | weight | 95 %% interval |\n|---|---|---|\n", r.role.c_str(), r.vehicles);
    for (const ModelWeight& m : r.models)
      std::printf("| %s | %.3f | %.3f to %.3f |\n", m.model.c_str(), m.weight, m.ci_low, m.ci_high);
    if (r.tied_across_models > 0) std::printf("| (tied across models) | %.3f | |\n", r.tied_across_models);
    std::printf("\n| cells | weight | 95 %% interval |\n|---|---|---|\n");
    for (const CellGroup& g : r.groups)
      if (g.weight >= 0.01) std::printf("| %s | %.3f | %.3f to %.3f |\n", GroupLabel(e, g).c_str(), g.weight, g.ci_low, g.ci_high);
    std::printf("\n");
  }
  std::printf("| fit | log-likelihood | parameters | AIC | BIC |\n|---|---|---|---|---|\n");
  std::printf("| mixture | %.2f | %d | %.1f | %.1f |\n", e.log_likelihood, e.parameters, e.aic, e.bic);
  for (const ModelFit& f : e.single_models)
    std::printf("| %s alone | %.2f | %d | %.1f | %.1f |\n", f.model.c_str(), f.log_likelihood, f.parameters, f.aic, f.bic);
}

}  // namespace

int RunEstimate(const Arguments& args) {
  InstallInterruptHandler();
  if (!args.Has("out")) throw UsageError("--out DIR is required");
  EstimateOptions eo = EstimateFromArgs(args);
  MatchOptions mo;
  if (args.Has("counting") && !ParseMatchCounting(args.Value("counting"), &mo.counting))
    throw UsageError("--counting: expected game, vehicle or decision, got \"" + args.Value("counting") + "\"");
  if (args.Has("ambiguous") && !ParseAmbiguityRule(args.Value("ambiguous"), &mo.ambiguity))
    throw UsageError("--ambiguous: expected lenient, strict or drop, got \"" + args.Value("ambiguous") + "\"");
  const std::vector<std::string> named =
      args.Has("models") ? ParseModelList(args.Value("models"), "--models") : BuiltinModels().Names();
  const int threads = args.Threads();
  eo.threads = threads;
  const std::vector<Scenario> games = GamesFromArgs(args, threads);
  std::atomic<bool> cancel{false};
  EstimateRun er;
  {
    CancelOnInterrupt watcher(&cancel);
    Progress progress("estimate", static_cast<long>(games.size()));
    er = EstimateGames(games, named, mo, eo, threads, [&](size_t done) { progress.Step(static_cast<long>(done)); },
                       &cancel);
    progress.Finish();
  }
  const MatchRun& run = er.match;
  const PopulationEstimate& estimate = er.estimate;
  for (const std::string& e : run.errors) std::fprintf(stderr, "gdch estimate: skipped %s\n", e.c_str());
  const std::string out = args.Value("out");
  WriteEstimateFiles(out, estimate, eo, er.game_names);
  WriteMatchFiles(out, run.results, er.match_options);
  WriteWeightsFigure(estimate, out);
  PrintSummary(estimate);
  std::fprintf(stderr, "%sestimated %zu of %zu games, %zu failed; files in %s\n",
               run.cancelled ? "interrupted: " : "", er.game_names.size(), games.size(), run.errors.size(),
               out.c_str());
  if (run.cancelled) return kExitRuntime;
  return run.errors.empty() ? kExitOk : kExitRuntime;
}

}  // namespace gdch::cli
