// Recorded traffic from Python: games extracted from a recording (or read from a folder of
// gdch extract), matched against models; the tables gdch match writes, byte for byte.
#include "python/src/opaque.h"

#include <pybind11/stl.h>

#include <atomic>

#include "core/api/gdch.h"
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
