#!/usr/bin/env bash
# scripts/reproduce.sh --small: every table and figure is written, generated from the runs
# (the tables' numbers are the runs' own), the paper's numbers stand beside them, every
# finding has a verdict, and two runs write the same files.
set -uo pipefail
gdch=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

GDCH=$gdch "$root/scripts/reproduce.sh" --small --threads 2 --out "$tmp/a" 2>"$tmp/a.log" || bad "reproduce.sh --small failed: $(tail -5 "$tmp/a.log")"
for f in critical.md critical.csv states.md confusion.md confusion.csv table1-synthetic.md table1-synthetic.csv causes.md \
         verdicts.md fig4.png fig4.svg critical/summary.csv critical/states.csv critical/runs.csv \
         critical-selected/summary.csv confusion/strict/ac/match.csv confusion/lenient/qlk-lambda-20/match.csv \
         qlk-precision.md qlk-precision.csv critical-qlk/summary.csv population-synthetic.md \
         population-synthetic/estimate.json population-synthetic/weights.svg population-synthetic/population.csv; do
  [[ -s $tmp/a/$f ]] && ok || bad "$f missing or empty"
done
grep -q "^== \[[0-9]* s\] critical scenarios" "$tmp/a.log" && ok || bad "no progress shown"

# the critical table's rates are summary.csv's, not copied: compare every row
/usr/bin/python3 - "$tmp/a" <<'PY' && ok || bad "critical.csv does not carry summary.csv's numbers"
import csv, sys
d = sys.argv[1]
summary = {(r["scenario"], r["population"]): r for r in csv.DictReader(open(d + "/critical/summary.csv"))}
table = list(csv.DictReader(open(d + "/critical.csv")))
assert len(table) == len(summary) == 6, (len(table), len(summary))
selected = {(r["scenario"], r["population"]): r for r in csv.DictReader(open(d + "/critical-selected/summary.csv"))}
for r in table:
    s = summary[(r["scenario"], r["model"])]
    for k in ("mean_success", "crash_rate", "crash_rate_avoidable", "sd_success"):
        assert r[k] == s[k], (k, r[k], s[k])
    assert r["selected_mean_success"] == selected[(r["scenario"], r["model"])]["mean_success"]
# the paper's MBI crash rates stand beside ours
mbi = {r["model"]: r["paper_crash_rate"] for r in table if r["scenario"] == "mbi"}
assert mbi == {"l1": "0.052", "robust": "0.053"}, mbi
PY

# QLk's precision on MBI and PP: 0.5 and 20 (and 1, the study's qlk, which the small mode does not run)
[[ $(grep -c "^| \(MBI\|PP\) | QLk (λ = \(0.5\|20\))" "$tmp/a/qlk-precision.md") -eq 4 ]] && ok || bad "qlk-precision.md lacks a precision"
# the confusion matrix: the drivers' own model on the diagonal, every matcher a column
grep -q "| ac (6 games) | \*\*" "$tmp/a/confusion.md" && ok || bad "confusion.md has no ac row with its diagonal marked"
[[ $(grep -c "^| drivers" "$tmp/a/confusion.md") -eq 2 ]] && ok || bad "confusion.md does not show the strict and lenient matrices"
[[ $(grep -m1 "^| drivers" "$tmp/a/confusion.md" | grep -o "|" | wc -l) -eq 14 ]] && ok || bad "confusion.md does not have 12 model columns"
grep -q "| QLk (λ = 20) (6 games) | .*\*\*" "$tmp/a/confusion.md" && ok || bad "confusion.md has no row of drivers named with options"
# Table 1 under the nine counting x ambiguity modes, the paper's rows beside
[[ $(grep -c '^### ' "$tmp/a/table1-synthetic.md") -eq 9 ]] && ok || bad "table1-synthetic.md does not show nine modes"
grep -q "| dLk(A) (l1) | .* | 0.553 (0.19) | 0.654 (0.30) | 0.513 (0.51) | 0.532 (-0.40) |" "$tmp/a/table1-synthetic.md" && ok ||
  bad "table1-synthetic.md lacks the paper's dLk(A) row"
# a verdict for every finding the run can judge
for finding in "MBI crash rate of dLk(A)" "No crashes in PP" "No crashes in IC" "Drivers of ac are matched by ac" \
               "AC + NAC = 1"; do
  grep -q "$finding.* | \(agrees\|\*\*differs\*\*\) |" "$tmp/a/verdicts.md" && ok || bad "no verdict on \"$finding\""
done

# the estimated population: the models' weights from estimate.json, the true weights beside
/usr/bin/python3 - "$tmp/a" <<'PY' && ok || bad "population-synthetic.md does not carry estimate.json's weights"
import json, sys
d = sys.argv[1]
e = json.load(open(d + "/population-synthetic/estimate.json"))
md = open(d + "/population-synthetic.md").read()
ac = [m for m in e["roles"][0]["models"] if m["model"] == "ac"][0]
row = "| ac | %.3f [%.3f, %.3f] | 0.250 |" % (ac["weight"], ac["ci_low"], ac["ci_high"])
assert row in md, (row, md)
PY

# deterministic: a second run writes the same tables; given recordings, it adds their Table 1
"$gdch" synth --format interaction --games 8 --seed 5 --models ac,l1 --out "$tmp/rec" >/dev/null 2>&1 || bad "synth failed"
GDCH=$gdch "$root/scripts/reproduce.sh" --small --threads 1 --out "$tmp/b" --data "$tmp/rec" --format interaction 2>/dev/null ||
  bad "second run (with --data) failed"
[[ $(grep -c '^### ' "$tmp/b/table1-data.md") -eq 10 ]] && ok || bad "table1-data.md does not show nine modes and one game per turner"
[[ ! -e $tmp/a/table1-data.md ]] && ok || bad "a run without --data wrote recordings' tables"
[[ -s $tmp/b/population-data.md && ! -e $tmp/a/population-data.md ]] && ok || bad "the recordings' population is not estimated with --data alone"
for f in critical.csv confusion.csv table1-synthetic.csv critical/runs.csv fig4.svg population-synthetic.md; do
  cmp -s "$tmp/a/$f" "$tmp/b/$f" && ok || bad "$f differs between two runs"
done
# the verdicts too, but for the recordings' (the second run only) and the count
mine() { grep -v -e "^| Recordings" -e " agree\.$" "$1"; }
cmp -s <(mine "$tmp/a/verdicts.md") <(mine "$tmp/b/verdicts.md") && ok || bad "verdicts.md differs between two runs"
grep -q "^| Recordings, game-lenient: AC + NAC" "$tmp/b/verdicts.md" && ok || bad "no verdict on the recordings"

# bad use exits 2 with a message
out=$("$root/scripts/reproduce.sh" --data "$tmp/none" --format interaction 2>&1); [[ $? -eq 2 ]] && grep -q "not a folder" <<<"$out" && ok || bad "--data of a missing folder: $out"
out=$("$root/scripts/reproduce.sh" --data "$tmp" 2>&1); [[ $? -eq 2 ]] && grep -q "needs --format" <<<"$out" && ok || bad "--data without --format: $out"
out=$("$root/scripts/reproduce.sh" --frobnicate 2>&1); [[ $? -eq 2 ]] && grep -q "unknown argument" <<<"$out" && ok || bad "unknown argument: $out"
out=$("$root/scripts/reproduce.sh" --help 2>/dev/null); [[ $? -eq 0 ]] && grep -q "^usage: scripts/reproduce.sh" <<<"$out" && ok || bad "--help: $out"

echo "reproduce: $pass passed, $fail failed"
[[ $fail -eq 0 ]]
