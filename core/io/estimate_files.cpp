#include "core/io/estimate_files.h"

#include <cmath>
#include <filesystem>

#include "core/base/atomic_file.h"
#include "core/data/text_table.h"
#include "core/io/json_reader.h"

namespace gdch {

using io::Json;

namespace {

Json NumOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
std::string Num(double v) { return std::isfinite(v) ? TextTable::Num(v) : std::string(); }

}  // namespace

std::string EstimateJson(const PopulationEstimate& e, const EstimateOptions& options) {
  Json root;
  root["format"] = "gdch-estimate";
  root["version"] = 1;
  root["games"] = e.games;
  root["separate_roles"] = options.separate_roles;
  root["tremble"] = e.tremble;
  root["tremble_fitted"] = e.tremble_fitted;
  root["bootstrap_resamples"] = e.bootstrap_resamples;
  root["seed"] = options.seed;
  root["log_likelihood"] = NumOrNull(e.log_likelihood);
  root["parameters"] = e.parameters;
  root["aic"] = NumOrNull(e.aic);
  root["bic"] = NumOrNull(e.bic);
  root["models"] = e.models;
  root["type_grid"] = e.type_grid;
  root["cells"] = Json::array();
  for (const LikelihoodCell& c : e.cells) {
    Json j;
    j["model"] = c.model;
    j["own_type"] = c.own_type;
    j["other_type"] = c.other_type >= 0 ? Json(c.other_type) : Json(nullptr);
    root["cells"].push_back(j);
  }
  root["roles"] = Json::array();
  for (const RoleMixture& r : e.roles) {
    Json jr;
    jr["role"] = r.role;
    jr["vehicles"] = r.vehicles;
    jr["log_likelihood"] = NumOrNull(r.log_likelihood);
    jr["iterations"] = r.iterations;
    jr["converged"] = r.converged;
    jr["tied_across_models"] = r.tied_across_models;
    jr["groups"] = Json::array();
    for (const CellGroup& g : r.groups) {
      Json jg;
      jg["label"] = GroupLabel(e, g);
      jg["cells"] = g.cells;
      jg["weight"] = g.weight;
      jg["ci_low"] = g.ci_low;
      jg["ci_high"] = g.ci_high;
      jr["groups"].push_back(jg);
    }
    jr["models"] = Json::array();
    for (const ModelWeight& m : r.models)
      jr["models"].push_back({{"model", m.model}, {"weight", m.weight}, {"ci_low", m.ci_low}, {"ci_high", m.ci_high}});
    root["roles"].push_back(jr);
  }
  root["single_model_fits"] = Json::array();
  for (const ModelFit& f : e.single_models)
    root["single_model_fits"].push_back({{"model", f.model},
                                         {"tremble", f.tremble},
                                         {"log_likelihood", NumOrNull(f.log_likelihood)},
                                         {"parameters", f.parameters},
                                         {"aic", NumOrNull(f.aic)},
                                         {"bic", NumOrNull(f.bic)}});
  return root.dump(2) + "\n";
}

std::string EstimateWeightsCsv(const PopulationEstimate& e) {
  TextTable t({"role", "group", "label", "cells", "weight", "ci_low", "ci_high"});
  for (const RoleMixture& r : e.roles)
    for (size_t g = 0; g < r.groups.size(); ++g)
      t.Row({r.role, std::to_string(g), TextTable::Quoted(GroupLabel(e, r.groups[g])),
             std::to_string(r.groups[g].cells.size()), Num(r.groups[g].weight),
             Num(r.groups[g].ci_low), Num(r.groups[g].ci_high)});
  return t.str();
}

std::string EstimateModelWeightsCsv(const PopulationEstimate& e) {
  TextTable t({"role", "model", "weight", "ci_low", "ci_high"});
  for (const RoleMixture& r : e.roles) {
    for (const ModelWeight& m : r.models)
      t.Row({r.role, TextTable::Quoted(m.model), Num(m.weight), Num(m.ci_low), Num(m.ci_high)});
    t.Row({r.role, "tied", Num(r.tied_across_models), "", ""});
  }
  return t.str();
}

std::string EstimateCellsCsv(const PopulationEstimate& e) {
  TextTable t({"role", "cell", "model", "own_gamma", "other_gamma", "group"});
  for (const RoleMixture& r : e.roles) {
    std::vector<int> group(e.cells.size(), -1);
    for (size_t g = 0; g < r.groups.size(); ++g)
      for (int c : r.groups[g].cells) group[size_t(c)] = static_cast<int>(g);
    for (size_t c = 0; c < e.cells.size(); ++c) {
      const LikelihoodCell& cell = e.cells[c];
      t.Row({r.role, std::to_string(c), TextTable::Quoted(e.models[size_t(cell.model)]),
             Num(e.type_grid[size_t(cell.own_type)]),
             cell.other_type >= 0 ? Num(e.type_grid[size_t(cell.other_type)]) : "",
             group[c] >= 0 ? std::to_string(group[c]) : ""});
    }
  }
  return t.str();
}

std::string EstimatePosteriorCsv(const PopulationEstimate& e, const std::vector<std::string>& names) {
  TextTable t({"game", "vehicle", "role", "group", "posterior"});
  for (const VehiclePosterior& p : e.posterior)
    for (size_t g = 0; g < p.groups.size(); ++g) {
      if (p.groups[g] < kPosteriorFloor) continue;
      t.Row({TextTable::Quoted(p.game < names.size() ? names[p.game] : std::to_string(p.game)),
             p.vehicle == 0 ? "turner" : "other", e.roles[size_t(p.role)].role, std::to_string(g),
             Num(p.groups[g])});
    }
  return t.str();
}

std::string EstimateFitsCsv(const PopulationEstimate& e) {
  TextTable t({"fit", "tremble", "log_likelihood", "parameters", "aic", "bic"});
  t.Row({"mixture", Num(e.tremble), Num(e.log_likelihood), std::to_string(e.parameters), Num(e.aic), Num(e.bic)});
  for (const ModelFit& f : e.single_models)
    t.Row({TextTable::Quoted(f.model), Num(f.tremble), Num(f.log_likelihood),
           std::to_string(f.parameters), Num(f.aic), Num(f.bic)});
  return t.str();
}

void WriteEstimateFiles(const std::string& dir, const PopulationEstimate& e,
                        const EstimateOptions& options, const std::vector<std::string>& names) {
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir + "/estimate.json", EstimateJson(e, options));
  WriteFileAtomic(dir + "/weights.csv", EstimateWeightsCsv(e));
  WriteFileAtomic(dir + "/model_weights.csv", EstimateModelWeightsCsv(e));
  WriteFileAtomic(dir + "/cells.csv", EstimateCellsCsv(e));
  WriteFileAtomic(dir + "/posterior.csv", EstimatePosteriorCsv(e, names));
  WriteFileAtomic(dir + "/fits.csv", EstimateFitsCsv(e));
}

namespace {

using io::Bounds;
using io::ObjectReader;

double NumberOrNaN(ObjectReader& r, const std::string& key) {
  const Json& v = r.Require(key);
  if (v.is_null()) return std::nan("");
  return io::ExpectNumber(v, r.PointerOf(key), Bounds::Any());
}

RoleMixture ReadRole(const Json& value, const std::string& pointer, const PopulationEstimate& e) {
  ObjectReader r(value, pointer);
  RoleMixture m;
  m.role = r.Choice("role", "all", {"all", "turner", "other"});
  m.vehicles = r.Integer("vehicles", 0, 0, 1L << 30);
  m.log_likelihood = NumberOrNaN(r, "log_likelihood");
  m.iterations = r.Integer("iterations", 0, 0, 1L << 30);
  m.converged = r.Bool("converged", false);
  m.tied_across_models = r.Number("tied_across_models", 0.0, Bounds::Closed(0, 1 + 1e-9));
  const std::string groups = r.PointerOf("groups");
  const Json& gs = io::ExpectArray(r.Require("groups"), groups);
  for (size_t g = 0; g < gs.size(); ++g) {
    ObjectReader gr(gs[g], io::JoinPointer(groups, g));
    CellGroup group;
    gr.String("label", "");
    const std::string cells = gr.PointerOf("cells");
    const Json& cs = io::ExpectArray(gr.Require("cells"), cells);
    if (cs.empty()) throw InputError(cells, "a group without cells");
    for (size_t c = 0; c < cs.size(); ++c)
      group.cells.push_back(io::ExpectInteger(cs[c], io::JoinPointer(cells, c), 0,
                                              static_cast<long>(e.cells.size()) - 1));
    group.weight = gr.Number("weight", 0.0, Bounds::Closed(0, 1 + 1e-9));
    group.ci_low = gr.Number("ci_low", 0.0, Bounds::Closed(0, 1 + 1e-9));
    group.ci_high = gr.Number("ci_high", 0.0, Bounds::Closed(0, 1 + 1e-9));
    gr.Finish();
    m.groups.push_back(group);
  }
  const std::string models = r.PointerOf("models");
  const Json& ms = io::ExpectArray(r.Require("models"), models);
  for (size_t k = 0; k < ms.size(); ++k) {
    ObjectReader mr(ms[k], io::JoinPointer(models, k));
    ModelWeight w;
    w.model = mr.String("model", "");
    w.weight = mr.Number("weight", 0.0, Bounds::Closed(0, 1 + 1e-9));
    w.ci_low = mr.Number("ci_low", 0.0, Bounds::Closed(0, 1 + 1e-9));
    w.ci_high = mr.Number("ci_high", 0.0, Bounds::Closed(0, 1 + 1e-9));
    mr.Finish();
    m.models.push_back(w);
  }
  r.Finish();
  return m;
}

}  // namespace

PopulationEstimate ParseEstimateJson(const std::string& text, const std::string& file) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const std::exception& ex) {
    throw InputError(file, std::string("not JSON: ") + ex.what());
  }
  try {
    ObjectReader r(root, "");
    PopulationEstimate e;
    if (r.String("format", "") != "gdch-estimate")
      throw InputError("/format", "expected \"gdch-estimate\" (the estimate.json of gdch estimate)");
    r.Integer("version", 1, 1, 1);
    e.games = r.Integer("games", 0, 0, 1L << 30);
    r.Bool("separate_roles", false);
    e.tremble = r.Number("tremble", 0.0, Bounds::Closed(0, 1));
    e.tremble_fitted = r.Bool("tremble_fitted", false);
    e.bootstrap_resamples = r.Integer("bootstrap_resamples", 0, 0, 1L << 30);
    r.Get("seed");
    e.log_likelihood = NumberOrNaN(r, "log_likelihood");
    e.parameters = r.Integer("parameters", 0, 0, 1L << 30);
    e.aic = NumberOrNaN(r, "aic");
    e.bic = NumberOrNaN(r, "bic");
    const Json& models = io::ExpectArray(r.Require("models"), "/models");
    for (size_t k = 0; k < models.size(); ++k)
      e.models.push_back(io::ExpectString(models[k], io::JoinPointer("/models", k)));
    const Json& grid = io::ExpectArray(r.Require("type_grid"), "/type_grid");
    for (size_t k = 0; k < grid.size(); ++k)
      e.type_grid.push_back(io::ExpectNumber(grid[k], io::JoinPointer("/type_grid", k), Bounds::Any()));
    const Json& cells = io::ExpectArray(r.Require("cells"), "/cells");
    for (size_t c = 0; c < cells.size(); ++c) {
      ObjectReader cr(cells[c], io::JoinPointer("/cells", c));
      LikelihoodCell cell;
      const long types = static_cast<long>(e.type_grid.size()) - 1;
      cell.model = cr.Integer("model", 0, 0, static_cast<long>(e.models.size()) - 1);
      cell.own_type = cr.Integer("own_type", 0, 0, types);
      const Json* other = cr.Get("other_type");
      cell.other_type = other && !other->is_null()
                            ? io::ExpectInteger(*other, cr.PointerOf("other_type"), 0, types)
                            : -1;
      cr.Finish();
      e.cells.push_back(cell);
    }
    const Json& roles = io::ExpectArray(r.Require("roles"), "/roles");
    for (size_t k = 0; k < roles.size(); ++k)
      e.roles.push_back(ReadRole(roles[k], io::JoinPointer("/roles", k), e));
    const Json& fits = io::ExpectArray(r.Require("single_model_fits"), "/single_model_fits");
    for (size_t k = 0; k < fits.size(); ++k) {
      ObjectReader fr(fits[k], io::JoinPointer("/single_model_fits", k));
      ModelFit f;
      f.model = fr.String("model", "");
      f.tremble = fr.Number("tremble", 0.0, Bounds::Closed(0, 1));
      f.log_likelihood = NumberOrNaN(fr, "log_likelihood");
      f.parameters = fr.Integer("parameters", 0, 0, 1L << 30);
      f.aic = NumberOrNaN(fr, "aic");
      f.bic = NumberOrNaN(fr, "bic");
      fr.Finish();
      e.single_models.push_back(f);
    }
    r.Finish();
    return e;
  } catch (const InputError& ex) {
    throw InputError(file + (ex.location().empty() ? "" : ": " + ex.location()), ex.message());
  }
}

}  // namespace gdch
