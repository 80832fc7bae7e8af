// Recorded traffic from Python: games extracted from a recording (or read from a folder of
// gdch extract), matched against models, their population estimated; the tables gdch match
// and gdch estimate write, byte for byte.
#include "python/src/opaque.h"

#include <pybind11/stl.h>

#include <atomic>

#include "core/api/gdch.h"
#include "core/data/population_estimate.h"
#include "core/io/estimate_files.h"
#include "core/io/match_files.h"
#include "core/model/model_spec.h"
#include "python/src/bindings.h"
#include "python/src/interruptible.h"

namespace gdch::python {

namespace {

struct PyMatch {
  MatchRun run;
  MatchOptions options;
  bool interrupted = false;
  std::vector<MatchTableRow> Table() const { return SummarizeMatches(run.results, options.models); }
};

MatchOptions ParseMatchOptions(const std::vector<std::string>& models, const std::string& counting,
                               const std::string& ambiguous, const std::string& nearest) {
  MatchOptions o;
  if (!models.empty()) {
    const ModelRegistry registry = BuiltinModels();
    for (const std::string& m : models) ParseModelSpec(m, registry, "models");
    o.models = models;
  }
  if (!ParseMatchCounting(counting, &o.counting))
    throw InputError("counting", "expected \"game\", \"vehicle\" or \"decision\", got \"" + counting + "\"");
  if (!ParseAmbiguityRule(ambiguous, &o.ambiguity))
    throw InputError("ambiguous", "expected \"lenient\", \"strict\" or \"drop\", got \"" + ambiguous + "\"");
  if (!ParseNearestRule(nearest, &o.nearest))
    throw InputError("nearest", "expected \"rms\" or \"length\", got \"" + nearest + "\"");
  return o;
}

struct PyEstimate {
  EstimateRun run;
  EstimateOptions options;
  bool interrupted = false;
};

}  // namespace

void BindData(py::module_& m) {
  m.def("_extract", [](const std::string& path, const std::string& format, int threads, double approach_m) {
    DatasetFormat f;
    if (!ParseDatasetFormat(format, &f))
      throw InputError("format", "expected \"ind\", \"interaction\", \"ngsim\" or \"commonroad\", got \"" + format + "\"");
    ExtractionOptions o;
    o.approach_m = approach_m;
    std::vector<Scenario> games;
    RunInterruptible([&] {
      for (ExtractedGame& g : ExtractGamesFrom(path, f, o, threads)) games.push_back(std::move(g.scenario));
    });
    return games;
  });
  m.def("_one_game_per_turner", &OneGamePerTurner);
  m.def("load_games", [](const std::string& folder) {
    py::gil_scoped_release release;
    return LoadGames(folder);
  }, py::arg("folder"),
     "The naturalistic games of a gdch extract folder (its index.csv, else every *.json; or one game file), "
     "each named by its file's stem; ValueError for a file that is not a turn game.");
  py::class_<PyMatch>(m, "MatchResult", "Games matched against models: the tables gdch match writes.")
      .def("__len__", [](const PyMatch& r) { return r.run.results.size(); }, "The games matched.")
      .def_property_readonly("errors", [](const PyMatch& r) { return r.run.errors; }, "Games left out, with why.")
      .def_readonly("interrupted", &PyMatch::interrupted, "True when Ctrl-C stopped it (the games finished are kept).")
      .def("table_csv", [](const PyMatch& r) { return MatchCsv(r.Table()); }, "match.csv: per model and kind of game.")
      .def("games_csv", [](const PyMatch& r) { return MatchGamesCsv(r.run.results); }, "games.csv: per game and model.")
      .def("markdown", [](const PyMatch& r) { return MatchMarkdown(r.Table()); }, "match.md: the paper's Table 1 layout.")
      .def("json", [](const PyMatch& r) { return MatchJson(r.Table(), r.options, r.run.results); }, "match.json.")
      .def("write", [](const PyMatch& r, const std::string& folder) { WriteMatchFiles(folder, r.run.results, r.options); },
           py::arg("folder"), "Writes the four files of gdch match --out into folder (created).");
  py::class_<PyEstimate>(m, "EstimateResult", "A population estimate: the files gdch estimate writes.")
      .def("__len__", [](const PyEstimate& r) { return r.run.game_names.size(); }, "The games estimated.")
      .def_property_readonly("errors", [](const PyEstimate& r) { return r.run.match.errors; }, "Games left out, with why.")
      .def_readonly("interrupted", &PyEstimate::interrupted, "True when Ctrl-C stopped it (the games finished are estimated).")
      .def_property_readonly("tremble", [](const PyEstimate& r) { return r.run.estimate.tremble; }, "The tremble (fitted or given).")
      .def_property_readonly("log_likelihood", [](const PyEstimate& r) { return r.run.estimate.log_likelihood; },
                             "The mixture's log-likelihood.")
      .def_property_readonly("models", [](const PyEstimate& r) { return r.run.estimate.models; },
                             "The models fitted (a bare impatient expanded into its patiences).")
      .def("weights_csv", [](const PyEstimate& r) { return EstimateWeightsCsv(r.run.estimate); }, "weights.csv: per role and group of tied cells.")
      .def("model_weights_csv", [](const PyEstimate& r) { return EstimateModelWeightsCsv(r.run.estimate); }, "model_weights.csv.")
      .def("cells_csv", [](const PyEstimate& r) { return EstimateCellsCsv(r.run.estimate); }, "cells.csv: each cell's group.")
      .def("posterior_csv", [](const PyEstimate& r) { return EstimatePosteriorCsv(r.run.estimate, r.run.game_names); },
           "posterior.csv: each observed vehicle's posterior over its role's groups.")
      .def("fits_csv", [](const PyEstimate& r) { return EstimateFitsCsv(r.run.estimate); }, "fits.csv: the mixture and each model alone.")
      .def("json", [](const PyEstimate& r) { return EstimateJson(r.run.estimate, r.options); }, "estimate.json.")
      .def("match_csv", [](const PyEstimate& r) { return MatchCsv(SummarizeMatches(r.run.match.results, r.run.match_options.models)); },
           "match.csv of the same models, from the same solves.")
      .def("write", [](const PyEstimate& r, const std::string& folder) {
             WriteEstimateFiles(folder, r.run.estimate, r.options, r.run.game_names);
             WriteMatchFiles(folder, r.run.match.results, r.run.match_options);
           }, py::arg("folder"), "Writes gdch estimate's files but the figure into folder (created).");
  m.def("_estimate", [](const std::vector<Scenario>& games, const std::vector<std::string>& models, const std::string& roles,
                        const std::string& tremble, int bootstrap, uint64_t seed, const std::string& ambiguous, int threads) {
    PyEstimate out;
    const MatchOptions match = ParseMatchOptions(models.empty() ? BuiltinModels().Names() : models, "game", ambiguous, "rms");
    if (!ParseEstimateRoles(roles, &out.options))
      throw InputError("roles", "expected \"shared\" or \"separate\", got \"" + roles + "\"");
    if (!ParseTremble(tremble, &out.options))
      throw InputError("tremble", "expected \"fit\" or a probability in [0, 1), got \"" + tremble + "\"");
    if (bootstrap < 0) throw InputError("bootstrap", "expected a number of resamples >= 0");
    out.options.bootstrap_resamples = bootstrap;
    out.options.seed = seed;
    out.options.threads = threads;
    std::atomic<bool> cancel{false};
    RunInterruptible([&] { out.run = EstimateGames(games, match.models, match, out.options, threads, {}, &cancel); },
                     &cancel, &out.interrupted);
    return out;
  });
  m.def("_match", [](const std::vector<Scenario>& games, const std::vector<std::string>& models, const std::string& counting,
                     const std::string& ambiguous, const std::string& nearest, int threads) {
    PyMatch out;
    out.options = ParseMatchOptions(models, counting, ambiguous, nearest);
    if (games.empty()) throw InputError("games", "no games to match");
    std::atomic<bool> cancel{false};
    RunInterruptible([&] { out.run = Match(games, out.options, threads, {}, &cancel); }, &cancel, &out.interrupted);
    return out;
  });
}

}  // namespace gdch::python
