#!/usr/bin/env python3
"""Writes the results tables and verdicts of scripts/reproduce.sh from its runs.

Usage: scripts/paper_tables.py RESULTS-DIR --paper docs/paper-numbers.json

Reads RESULTS-DIR/critical/{summary,states}.csv (gdch sweep), RESULTS-DIR/confusion/*/match.csv
and RESULTS-DIR/table1-*/*/match.{csv,json} (gdch match), and writes beside them, each as
Markdown and CSV: critical (the critical-scenario table with the paper's crash rates),
states (per initial state), confusion (drivers of each model matched by each model),
table1-synthetic and table1-data (Table 1 under each counting mode and ambiguity rule, the
paper's rows beside), population-synthetic and population-data (the estimated mixture of
models and types, RESULTS-DIR/population-*/estimate.json of gdch estimate, the known
population beside for synthetic drivers), and verdicts.md (each of the paper's findings: agrees or differs, with
the numbers). Only the Python standard library is used.
"""
import csv
import json
import os
import statistics
import sys

DISPLAY = {"l1": "dLk(A) (l1)", "qlk": "QLk (λ = 1)", "qlk:lambda=0.5": "QLk (λ = 0.5)",
           "qlk:lambda=20": "QLk (λ = 20)"}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def num(x, digits=3):
    return "–" if x is None or x == "" else ("%.*f" % (digits, float(x)))


def opt(x):
    return None if x in ("", None) else float(x)


def interval(value, low, high):
    return "–" if value is None else "%s [%s, %s]" % (num(value), num(low), num(high))


def name(model):
    return DISPLAY.get(model, model)


# [SECTION] critical scenarios

def critical(out, paper, verdicts):
    summary = read_csv(os.path.join(out, "critical", "summary.csv"))
    selected_path = os.path.join(out, "critical-selected", "summary.csv")
    selected = {(r["scenario"], r["population"]): r for r in read_csv(selected_path)} if os.path.exists(selected_path) else {}
    paper_crash = paper["critical"]["crash_rate"]
    header = ["scenario", "model", "mean_success", "success_ci_low", "success_ci_high", "sd_success",
              "crash_rate", "crash_ci_low", "crash_ci_high", "crash_rate_avoidable", "crash_avoidable_ci_low",
              "crash_avoidable_ci_high", "states", "unavoidable_states", "rollouts", "paper_crash_rate",
              "selected_mean_success", "selected_success_ci_low", "selected_success_ci_high", "selected_crash_rate",
              "selected_crash_ci_low", "selected_crash_ci_high"]
    rows, md = [], []
    md.append("Uniform play: every member of a solution with its probability. Selected play: each model's one "
              "representative choice (`--play selected`).\n")
    md.append("| scenario | model | mean success [95 % CI] | SD across types | crash rate [95 % CI] | "
              "crash rate, avoidable states [95 % CI] | unavoidable states | paper's crash rate | "
              "selected play: success / crash | rollouts |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in summary:
        p = paper_crash.get(r["scenario"], {}).get(r["population"])
        sel = selected.get((r["scenario"], r["population"]))
        sel_cols = ["", "", "", "", "", ""] if not sel else [
            sel["mean_success"], sel["success_ci_low"], sel["success_ci_high"], sel["crash_rate"], sel["crash_ci_low"],
            sel["crash_ci_high"]]
        rows.append([r["scenario"], r["population"], r["mean_success"], r["success_ci_low"], r["success_ci_high"],
                     r["sd_success"], r["crash_rate"], r["crash_ci_low"], r["crash_ci_high"],
                     r["crash_rate_avoidable"], r["crash_avoidable_ci_low"], r["crash_avoidable_ci_high"],
                     r["states"], r["unavoidable_states"], r["count"], "" if p is None else p] + sel_cols)
        md.append("| %s | %s | %s | %s | %s | %s | %s of %s | %s | %s | %s |" % (
            r["scenario"].upper(), name(r["population"]),
            interval(r["mean_success"], r["success_ci_low"], r["success_ci_high"]), num(r["sd_success"]),
            interval(r["crash_rate"], r["crash_ci_low"], r["crash_ci_high"]),
            interval(opt(r["crash_rate_avoidable"]), r["crash_avoidable_ci_low"], r["crash_avoidable_ci_high"]),
            r["unavoidable_states"], r["states"], "–" if p is None else num(p),
            "–" if not sel else "%s / %s" % (num(sel["mean_success"]), num(sel["crash_rate"])), r["count"]))
    write_csv(os.path.join(out, "critical.csv"), header, rows)
    with open(os.path.join(out, "critical.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    qlk_precision(out, summary)
    critical_verdicts(summary, paper_crash, verdicts)
    if selected:
        selected_verdicts(list(selected.values()), paper_crash, verdicts)
    states_table(out)


def qlk_precision(out, summary):
    """QLk's success and crash at each precision: lambda 1 from the study, the others from critical-qlk."""
    path = os.path.join(out, "critical-qlk", "summary.csv")
    if not os.path.exists(path):
        return
    rows = [r for r in summary if r["population"] == "qlk" and r["scenario"] in ("mbi", "pp")] + read_csv(path)
    rows.sort(key=lambda r: (r["scenario"], r["population"]))
    md = ["QLk at the paper's two precisions (λ = 1, the study's `qlk`, and λ = 0.5) and a sharp one (λ = 20), "
          "uniform play.\n", "| scenario | model | mean success [95 % CI] | SD across types | crash rate [95 % CI] |",
          "|---|---|---|---|---|"]
    for r in rows:
        md.append("| %s | %s | %s | %s | %s |" % (
            r["scenario"].upper(), name(r["population"]), interval(r["mean_success"], r["success_ci_low"], r["success_ci_high"]),
            num(r["sd_success"]), interval(r["crash_rate"], r["crash_ci_low"], r["crash_ci_high"])))
    write_csv(os.path.join(out, "qlk-precision.csv"),
              ["scenario", "model", "mean_success", "success_ci_low", "success_ci_high", "sd_success", "crash_rate",
               "crash_ci_low", "crash_ci_high"],
              [[r["scenario"], r["population"], r["mean_success"], r["success_ci_low"], r["success_ci_high"],
                r["sd_success"], r["crash_rate"], r["crash_ci_low"], r["crash_ci_high"]] for r in rows])
    with open(os.path.join(out, "qlk-precision.md"), "w") as f:
        f.write("\n".join(md) + "\n")


def by_scenario(summary):
    out = {}
    for r in summary:
        out.setdefault(r["scenario"], {})[r["population"]] = r
    return out


def critical_verdicts(summary, paper_crash, verdicts):
    scen = by_scenario(summary)
    ranked, others = ["robust", "l1"], ["sspe", "mspe", "qlk"]
    for s, models in sorted(scen.items()):
        have = [m for m in ranked if m in models]
        rest = [m for m in others if m in models]
        if not have or not rest:
            continue
        low = min(float(models[m]["mean_success"]) for m in have)
        high = max(float(models[m]["mean_success"]) for m in rest)
        text = ", ".join("%s %s" % (name(m), num(models[m]["mean_success"])) for m in have + rest)
        verdicts.append(("Robust and dLk(A) succeed more often than SSPE, MSPE and QLk (%s)" % s.upper(),
                         low > high, text))
    for s in ("pp", "mbi"):
        models = scen.get(s, {})
        if not all(m in models for m in ranked) or len(models) < 3:
            continue
        means = statistics.median(float(r["mean_success"]) for r in models.values())
        sds = statistics.median(float(r["sd_success"]) for r in models.values())
        ok = all(float(models[m]["mean_success"]) >= means and float(models[m]["sd_success"]) <= sds for m in ranked)
        text = "; ".join("%s mean %s, SD %s" % (name(m), num(models[m]["mean_success"]), num(models[m]["sd_success"]))
                         for m in ranked) + " (medians over models: mean %s, SD %s)" % (num(means), num(sds))
        verdicts.append(("Robust and dLk(A) in the high-mean, low-SD corner (%s)" % s.upper(), ok, text))
    ic = scen.get("ic", {})
    if len(ic) >= 3:
        means = [float(r["mean_success"]) for r in ic.values()]
        sds = [float(r["sd_success"]) for r in ic.values()]
        rho = statistics.correlation(means, sds) if len(set(means)) > 1 and len(set(sds)) > 1 else 0.0
        verdicts.append(("IC: mean success and its SD across types rise together", rho > 0.5,
                         "correlation over models %s; SDs %s to %s" % (num(rho, 2), num(min(sds)), num(max(sds)))))
    for s in ("pp", "ic"):
        models = scen.get(s, {})
        if not models:
            continue
        worst = max(models.values(), key=lambda r: float(r["crash_rate"]))
        verdicts.append(("No crashes in %s" % s.upper(), float(worst["crash_rate"]) == 0.0,
                         "highest crash rate %s (%s), over avoidable states %s" % (
                             num(worst["crash_rate"]), name(worst["population"]), num(opt(worst["crash_rate_avoidable"])))))
    mbi = scen.get("mbi", {})
    for m, p in sorted(paper_crash.get("mbi", {}).items()):
        if m not in mbi:
            continue
        r = mbi[m]
        inside = float(r["crash_ci_low"]) <= p <= float(r["crash_ci_high"])
        verdicts.append(("MBI crash rate of %s is the paper's %s" % (name(m), num(p)), inside,
                         "ours %s; over avoidable states %s" % (
                             interval(r["crash_rate"], r["crash_ci_low"], r["crash_ci_high"]),
                             interval(opt(r["crash_rate_avoidable"]), r["crash_avoidable_ci_low"], r["crash_avoidable_ci_high"]))))
    if all(m in mbi for m in ("sspe", "mspe", "l1", "robust")):
        eq = max(float(mbi[m]["crash_rate"]) for m in ("sspe", "mspe"))
        other = min(float(mbi[m]["crash_rate"]) for m in ("l1", "robust"))
        verdicts.append(("MBI: the equilibrium models crash less than dLk(A) and Robust", eq < other,
                         ", ".join("%s %s" % (name(m), num(mbi[m]["crash_rate"])) for m in ("sspe", "mspe", "l1", "robust"))))
    if "qlk" in mbi and "robust" in mbi:
        verdicts.append(("MBI: QLk crashes less than Robust", float(mbi["qlk"]["crash_rate"]) < float(mbi["robust"]["crash_rate"]),
                         "QLk %s, Robust %s" % (num(mbi["qlk"]["crash_rate"]), num(mbi["robust"]["crash_rate"]))))


def selected_verdicts(summary, paper_crash, verdicts):
    """The crash findings again, each model playing its selected choice (--play selected)."""
    scen = by_scenario(summary)
    for s in ("pp", "ic"):
        models = scen.get(s, {})
        if not models:
            continue
        crashing = sorted((m for m, r in models.items() if float(r["crash_rate"]) > 0), key=name)
        verdicts.append(("No crashes in %s (selected play)" % s.upper(), not crashing,
                         "crashing: " + (", ".join("%s %s" % (name(m), num(models[m]["crash_rate"])) for m in crashing)
                                         if crashing else "none")))
    mbi = scen.get("mbi", {})
    for m, p in sorted(paper_crash.get("mbi", {}).items()):
        if m in mbi:
            r = mbi[m]
            inside = float(r["crash_ci_low"]) <= p <= float(r["crash_ci_high"])
            verdicts.append(("MBI crash rate of %s is the paper's %s (selected play)" % (name(m), num(p)), inside,
                             "ours %s" % interval(r["crash_rate"], r["crash_ci_low"], r["crash_ci_high"])))


def states_table(out):
    rows = read_csv(os.path.join(out, "critical", "states.csv"))
    # the swept fields of each initial state, in the sweep's order (state_values.csv)
    values = {}
    for v in read_csv(os.path.join(out, "critical", "state_values.csv")):
        values.setdefault((v["scenario"], int(v["state"])), []).append((v["field"], v["value"]))
    models = sorted({r["population"] for r in rows})
    states = {}
    for r in rows:
        states.setdefault((r["scenario"], int(r["state"])), {"r": r})[r["population"]] = r
    md = ["Initial speeds by the vehicle's index in the scenario file (from 0). A state is avoidable when some "
          "joint path of its tree is crash-free; the gap is that best path's smallest footprint gap.\n",
          "| scenario | state | initial speeds | avoidable | best path's smallest gap [m] | " +
          " | ".join("%s success / crash" % name(m) for m in models) + " |",
          "|---|---:|---|---|---:|" + "---|" * len(models)]
    for (s, k), cells in sorted(states.items()):
        r = cells["r"]
        # "/vehicles/1/speed_mps" = 10 as "#1 10": the file's vehicle index and its speed
        speeds = ", ".join("#%s %s" % (field.split("/")[2], value) for field, value in values.get((s, k), []))
        md.append("| %s | %d | %s | %s | %s | %s |" % (
            s.upper(), k, speeds + " m/s" if speeds else "–",
            "yes" if r["avoidable"] == "1" else "**no**", num(r["best_min_gap_m"], 2),
            " | ".join("%s / %s" % (num(cells[m]["mean_success"], 2), num(cells[m]["crash_rate"], 2)) if m in cells else "–"
                       for m in models)))
    with open(os.path.join(out, "states.md"), "w") as f:
        f.write("\n".join(md) + "\n")


# [SECTION] match rates

def pooled(rows):
    """Rate over LT and RT together, from the per-kind scores."""
    games = sum(int(r["games"]) for r in rows)
    score = sum(float(r["score"]) for r in rows)
    return (score / games if games else None), games


def confusion_matrix(root):
    """{driver label: {model: [match.csv rows]}}, the drivers in folder order, the models in column order."""
    table, models, drivers = {}, [], []
    for folder in sorted(os.listdir(root)):
        path = os.path.join(root, folder)
        if not os.path.isfile(os.path.join(path, "match.csv")):
            continue
        with open(os.path.join(path, "driver.txt")) as f:
            driver = f.read().strip()
        drivers.append(driver)
        for r in read_csv(os.path.join(path, "match.csv")):
            table.setdefault(driver, {}).setdefault(r["model"], []).append(r)
            if r["model"] not in models:
                models.append(r["model"])
    return table, drivers, models


def confusion(out, verdicts):
    long_rows, md, diagonal = [], [], {}
    for rule in ("strict", "lenient"):
        root = os.path.join(out, "confusion", rule)
        if not os.path.isdir(root):
            continue
        table, drivers, models = confusion_matrix(root)
        for d in drivers:
            for m in models:
                for r in table[d].get(m, []):
                    long_rows.append([rule, d, m, r["kind"], r["games"], r["score"], r["match_rate"],
                                      r["match_rate_ci_low"], r["match_rate_ci_high"]])
        md.append("### `--ambiguous %s`\n" % rule)
        md.append("| drivers ↓ matched by → | " + " | ".join(name(m) for m in models) + " |")
        md.append("|---|" + "---:|" * len(models))
        for d in drivers:
            cells = []
            for m in models:
                rate, _ = pooled(table[d].get(m, []))
                cells.append("**%s**" % num(rate, 2) if m == d else num(rate, 2))
            md.append("| %s (%d games) | %s |" % (name(d), pooled(table[d][models[0]])[1], " | ".join(cells)))
            if d in table[d]:
                diagonal.setdefault(d, {})[rule] = pooled(table[d][d])
        md.append("")
    write_csv(os.path.join(out, "confusion.csv"),
              ["ambiguous", "driver_model", "model", "kind", "games", "score", "match_rate", "match_rate_ci_low",
               "match_rate_ci_high"], long_rows)
    with open(os.path.join(out, "confusion.md"), "w") as f:
        f.write("LT and RT games pooled; the diagonal (bold) is the drivers' own model.\n\n" + "\n".join(md))
    for d, rules in diagonal.items():
        if "strict" not in rules:
            continue
        rate, games = rules["strict"]
        lenient = rules.get("lenient", (None, 0))[0]
        verdicts.append(("Drivers of %s are matched by %s (≥ 0.95, strict ambiguity)" % (name(d), name(d)),
                         rate is not None and rate >= 0.95,
                         "%s of %d games (lenient ambiguity: %s)" % (num(rate), games, num(lenient))))


def table1(out, folder, paper, verdicts, label):
    root = os.path.join(out, folder)
    if not os.path.isdir(root):
        return
    modes = sorted(m for m in os.listdir(root) if os.path.isfile(os.path.join(root, m, "match.csv")))
    prow = paper["table1"]["rows"]
    long_rows, md = [], []
    md.append("Each rate with its 95 % bootstrap interval over games and, in parentheses, the mean matched type; "
              "then the rate over moderate types only (every type within [-0.5, 0.5]; SSPE at type -1 admits every "
              "action by its definition); the paper's WMA and inD rates beside (its mean types in parentheses).\n")
    for mode in modes:
        meta = json.load(open(os.path.join(root, mode, "match.json")))
        rows = read_csv(os.path.join(root, mode, "match.csv"))
        per = {}
        for r in rows:
            per.setdefault(r["model"], {})[r["kind"]] = r
            p = prow.get(r["model"])
            col = 0 if r["kind"] == "LT" else 1
            long_rows.append([mode, r["model"], r["kind"], r["games"], r["match_rate"], r["match_rate_ci_low"],
                              r["match_rate_ci_high"], r["mean_matched_type"], r["moderate_rate"],
                              "" if not p else p["rate"][col], "" if not p else p["rate"][col + 2]])
        md.append("### %s: `--counting %s --ambiguous %s`%s\n" % (
            label, *mode.split("-")[:2], " (one game per turner)" if mode.endswith("one-per-vehicle") else ""))
        md.append("%d games; %s of the games and %s of the decision levels are ambiguous; %d games dropped.\n" % (
            meta["games"], num(meta["ambiguous_games_share"], 2), num(meta["ambiguous_levels_share"], 2), meta["dropped_games"]))
        md.append("| model | LT | LT, moderate types | RT | RT, moderate types | paper WMA LT | paper WMA RT | "
                  "paper inD LT | paper inD RT |")
        md.append("|---|---|---|---|---|---|---|---|---|")
        for model, kinds in per.items():
            cells = []
            for k in ("LT", "RT"):
                r = kinds.get(k)
                cells.append("–" if not r else "%s (%s)" % (interval(r["match_rate"], r["match_rate_ci_low"], r["match_rate_ci_high"]),
                                                           num(opt(r["mean_matched_type"]), 2)))
                cells.append("–" if not r else num(opt(r["moderate_rate"])))
            p = prow.get(model)
            pc = ["–"] * 4 if not p else ["%s (%s)" % (num(p["rate"][c]), num(p["mean_type"][c], 2)) for c in (0, 1, 2, 3)]
            md.append("| %s | %s | %s |" % (name(model), " | ".join(cells), " | ".join(pc)))
        if "ac" in per and "nac" in per:
            sums = {k: float(per["ac"][k]["match_rate"]) + float(per["nac"][k]["match_rate"]) for k in ("LT", "RT") if k in per["ac"]}
            md.append("\nAC + NAC: " + ", ".join("%s %s" % (k, num(v)) for k, v in sums.items()) + " (the paper: 1 in every column).\n")
            verdicts.append(("%s, %s: AC + NAC = 1 (within 0.05)" % (label, mode), all(abs(v - 1) <= 0.05 for v in sums.values()),
                             ", ".join("%s %s" % (k, num(v)) for k, v in sums.items())))
    write_csv(os.path.join(out, folder + ".csv"),
              ["mode", "model", "kind", "games", "match_rate", "match_rate_ci_low", "match_rate_ci_high",
               "mean_matched_type", "moderate_rate", "paper_wma_rate", "paper_ind_rate"], long_rows)
    with open(os.path.join(out, folder + ".md"), "w") as f:
        f.write("\n".join(md) + "\n")


def causes(out, folder, label):
    """One table of what moves a rate: the default (game counting, lenient ambiguity), then
    one change at a time: strict ambiguity, vehicle or decision counting, moderate types."""
    root = os.path.join(out, folder)
    if not os.path.isdir(os.path.join(root, "game-lenient")):
        return []
    def rates(mode, key="match_rate"):
        path = os.path.join(root, mode, "match.csv")
        return {(r["model"], r["kind"]): r[key] for r in read_csv(path)} if os.path.exists(path) else {}
    base, strict, vehicle, decision = (rates(m) for m in ("game-lenient", "game-strict", "vehicle-lenient",
                                                           "decision-lenient"))
    moderate = rates("game-lenient", "moderate_rate")
    lines = ["### %s\n" % label,
             "| model | kind | game counting, lenient (default) | strict ambiguity | vehicle counting | "
             "decision counting | moderate types only |", "|---|---|---:|---:|---:|---:|---:|"]
    for (model, kind), rate in base.items():
        lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            name(model), kind, num(rate), num(strict.get((model, kind))), num(vehicle.get((model, kind))),
            num(decision.get((model, kind))), num(opt(moderate.get((model, kind))))))
    return lines + [""]


# [SECTION] the estimated population (gdch estimate)

def population(out, folder, label):
    """The models' weights with their intervals (and the true weights, when the folder holds
    the population the drivers were drawn from), the groups of cells above 1 %, the fits."""
    root = os.path.join(out, folder)
    if not os.path.exists(os.path.join(root, "estimate.json")):
        return
    with open(os.path.join(root, "estimate.json")) as f:
        e = json.load(f)
    truth = {}
    truth_path = os.path.join(root, "population.csv")
    if os.path.exists(truth_path):
        rows = read_csv(truth_path)
        total = sum(float(r["weight"]) for r in rows)
        for r in rows:
            truth[r["model"]] = truth.get(r["model"], 0.0) + float(r["weight"]) / total
    md = ["# %s: the estimated population\n" % label,
          "%d games; tremble %s (%s); %d bootstrap resamples of the games; files in `%s/`.\n" % (
              e["games"], "%.3g" % e["tremble"], "fitted" if e["tremble_fitted"] else "given",
              e["bootstrap_resamples"], folder)]
    for role in e["roles"]:
        md += ["## %s (%d vehicles)\n" % (role["role"], role["vehicles"]),
               "| model | weight [95 %% interval] |%s" % (" true weight |" if truth else ""),
               "|---|---:|%s" % ("---:|" if truth else "")]
        for m in role["models"]:
            # a bare impatient is one model per patience: its true weight is the named patience's
            if m["weight"] < 0.005 and m["ci_high"] < 0.005 and truth.get(m["model"], 0) == 0:
                continue
            md.append("| %s | %s |%s" % (name(m["model"]), interval(m["weight"], m["ci_low"], m["ci_high"]),
                                          " %s |" % num(truth.get(m["model"], 0.0)) if truth else ""))
        if role["tied_across_models"] > 0:
            md.append("| (cells of several models tied on the data) | %s |%s" % (num(role["tied_across_models"]),
                                                                                 " |" if truth else ""))
        md += ["", "| cells (tied cells share one weight) | weight [95 % interval] |", "|---|---:|"]
        for g in sorted(role["groups"], key=lambda g: -g["weight"]):
            if g["weight"] >= 0.01:
                md.append("| %s | %s |" % (g["label"], interval(g["weight"], g["ci_low"], g["ci_high"])))
        md.append("")
    md += ["| fit | log-likelihood | parameters | AIC | BIC |", "|---|---:|---:|---:|---:|",
           "| mixture | %.2f | %d | %.1f | %.1f |" % (e["log_likelihood"], e["parameters"], e["aic"], e["bic"])]
    for f in e["single_model_fits"]:
        md.append("| %s alone | %.2f | %d | %.1f | %.1f |" % (name(f["model"]), f["log_likelihood"], f["parameters"],
                                                              f["aic"], f["bic"]))
    md.append("\n![weights](%s/weights.svg)" % folder)
    with open(os.path.join(out, folder + ".md"), "w") as f:
        f.write("\n".join(md) + "\n")


# [SECTION] verdicts

def write_verdicts(out, verdicts):
    lines = ["| finding | verdict | numbers |", "|---|---|---|"]
    for finding, ok, text in verdicts:
        lines.append("| %s | %s | %s |" % (finding, "agrees" if ok else "**differs**", text))
    agree = sum(1 for _, ok, _ in verdicts if ok)
    lines.append("\n%d of %d agree." % (agree, len(verdicts)))
    with open(os.path.join(out, "verdicts.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def main(argv):
    if len(argv) != 4 or argv[2] != "--paper":
        sys.stderr.write(__doc__.strip().splitlines()[2] + "\n")
        return 2
    out = argv[1]
    with open(argv[3]) as f:
        paper = json.load(f)
    verdicts = []
    critical(out, paper, verdicts)
    confusion(out, verdicts)
    table1(out, "table1-synthetic", paper, verdicts, "Synthetic AC/NAC drivers")
    table1(out, "table1-data", paper, verdicts, "Recordings")
    lines = causes(out, "table1-synthetic", "Synthetic AC/NAC drivers") + causes(out, "table1-data", "Recordings")
    with open(os.path.join(out, "causes.md"), "w") as f:
        f.write("Each match rate under gdch's defaults and with one choice changed at a time: how much of a rate "
                "comes from reading ambiguous levels leniently, from the counting, and from the freedom of very low "
                "or very high types.\n\n" + "\n".join(lines))
    population(out, "population-synthetic", "Synthetic drivers of a known mixture")
    population(out, "population-data", "Recordings")
    write_verdicts(out, verdicts)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
