#!/usr/bin/env bash
# gdch simulate, sweep and merge: determinism, shards through GNU parallel, interruption.
set -u
gdch=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# a small study: PP with two speeds, three models
study=(sweep "$root/scenarios/pp.json" --speeds 8:12:2 --models l1,sspe,qlk)

# simulate
out=$("$gdch" simulate "$root/scenarios/lt.json" 2>&1) && grep -q "enumerated, [0-9]* outcomes" <<<"$out" && ok || bad "simulate: $out"
"$gdch" simulate "$root/scenarios/mbi.json" --choice sample --samples 50 --seed 3 --json "$tmp/a.json" >/dev/null &&
  "$gdch" simulate "$root/scenarios/mbi.json" --choice sample --samples 50 --seed 3 --json "$tmp/b.json" >/dev/null &&
  cmp -s "$tmp/a.json" "$tmp/b.json" && grep -q '"mode": "sampled"' "$tmp/a.json" && ok || bad "simulate is not deterministic for a seed"
out=$("$gdch" simulate "$root/scenarios/lt.json" --choice maybe 2>&1); [[ $? -eq 2 ]] && grep -q "expected enumerate or sample" <<<"$out" && ok || bad "simulate --choice maybe"
out=$("$gdch" simulate "$root/scenarios/lt.json" --model sspe --types -1,-1 --play selected 2>&1) && grep -q "enumerated, 1 outcomes" <<<"$out" && ok || bad "simulate --play selected: $out"
# the motion as a tidy table: LT's two vehicles from t = 0 to the 6 s horizon every 0.1 s
"$gdch" simulate "$root/scenarios/lt.json" --trajectories "$tmp/tr/most.csv" >/dev/null &&
  "$gdch" simulate "$root/scenarios/lt.json" --choice sample --samples 5 --seed 2 --trajectories "$tmp/tr/all.csv" --all-outcomes >/dev/null &&
  python3 - "$tmp/tr/most.csv" "$tmp/tr/all.csv" "$root/scenarios/lt.json" <<'PY' && ok || bad "simulate --trajectories"
import csv, json, math, sys
most = list(csv.DictReader(open(sys.argv[1])))
assert list(most[0].keys()) == ["scenario", "outcome", "weight", "vehicle", "t_s", "x_m", "y_m", "heading_rad", "speed_mps"]
assert len(most) == 2 * 61, len(most)
assert len({r["outcome"] for r in most}) == 1
scenario = json.load(open(sys.argv[3]))
for v in scenario["vehicles"]:
    rows = [r for r in most if r["vehicle"] == str(v["id"])]
    times = [float(r["t_s"]) for r in rows]
    assert all(abs(t - 0.1 * k) < 1e-9 for k, t in enumerate(times)), times[:5]
    assert float(rows[0]["speed_mps"]) == v["speed_mps"]
    # consecutive samples are as far apart as the speed allows over 0.1 s
    for a, b in zip(rows, rows[1:]):
        step = math.hypot(float(b["x_m"]) - float(a["x_m"]), float(b["y_m"]) - float(a["y_m"]))
        assert step <= 0.1 * max(float(a["speed_mps"]), float(b["speed_mps"])) + 0.05, (a, b)
every = list(csv.DictReader(open(sys.argv[2])))
outcomes = {r["outcome"] for r in every}
assert len(every) == len(outcomes) * 2 * 61, (len(every), len(outcomes))
assert abs(sum(float(next(r for r in every if r["outcome"] == o)["weight"]) for o in outcomes) - 1.0) < 1e-9
PY
out=$("$gdch" simulate "$root/scenarios/lt.json" --all-outcomes 2>&1); [[ $? -eq 2 ]] && grep -q "all-outcomes goes with --trajectories" <<<"$out" && ok || bad "simulate --all-outcomes alone: $out"
out=$("$gdch" simulate "$root/scenarios/lt.json" --trajectories "$tmp/t.txt" 2>&1); [[ $? -eq 2 ]] && grep -q "expected a file ending in .csv" <<<"$out" && ok || bad "simulate --trajectories t.txt: $out"
out=$("$gdch" simulate "$root/scenarios/lt.json" --play first 2>&1); [[ $? -eq 2 ]] && grep -q "expected uniform or selected" <<<"$out" && ok || bad "simulate --play first: $out"
"$gdch" sweep "$root/scenarios/mbi.json" --speeds 8:8:1 --models l1,qlk --play selected --out "$tmp/sel" 2>/dev/null &&
  [[ $(awk -F, 'NR > 1 && $6 != 1' "$tmp/sel/runs.csv" | wc -l) -eq 0 ]] && ok || bad "sweep --play selected: rows with more than one outcome"

# the same seed with one and two threads: identical files
"$gdch" "${study[@]}" --threads 1 --out "$tmp/t1" 2>/dev/null && "$gdch" "${study[@]}" --threads 2 --out "$tmp/t2" 2>/dev/null || bad "sweep failed"
for f in runs.csv runs_vehicles.csv state_values.csv summary.csv summary.json states.csv; do
  [[ $(sha256sum <"$tmp/t1/$f") == $(sha256sum <"$tmp/t2/$f") ]] && ok || bad "$f differs between thread counts"
done
[[ $(wc -l <"$tmp/t1/runs.csv") -eq $((1 + 2 * 3 * 25)) ]] && ok || bad "runs.csv has $(wc -l <"$tmp/t1/runs.csv") lines"

# shards through GNU parallel, merged: byte for byte the unsharded output
parallel --will-cite --jobs 2 "$gdch" "${study[@]}" --threads 1 --shard {}/3 --out "$tmp/shard-{}" ::: 1 2 3 2>/dev/null || bad "parallel shards failed"
"$gdch" merge "$tmp/shard-1" "$tmp/shard-2" "$tmp/shard-3" --out "$tmp/merged" 2>/dev/null || bad "merge failed"
for f in runs.csv runs_vehicles.csv state_values.csv summary.csv summary.json states.csv; do
  cmp -s "$tmp/t1/$f" "$tmp/merged/$f" && ok || bad "merged $f differs from the unsharded run"
done
out=$("$gdch" merge "$tmp/shard-1" "$tmp/shard-1" --out "$tmp/twice" 2>&1); [[ $? -eq 2 ]] && grep -q "appears twice" <<<"$out" && ok || bad "merge of a shard twice: $out"
out=$("$gdch" merge "$tmp/nothing" --out "$tmp/x" 2>&1); [[ $? -eq 2 ]] && grep -q "nothing/runs.csv: cannot read" <<<"$out" && ok || bad "merge of a missing folder: $out"
# --trajectories: each rollout's most probable outcome's motion, its shards merged byte for byte
"$gdch" "${study[@]}" --threads 2 --trajectories --out "$tmp/tw" 2>/dev/null || bad "sweep --trajectories failed"
[[ $(head -1 "$tmp/tw/trajectories.csv") == "run,outcome,weight,vehicle,t_s,x_m,y_m,heading_rad,speed_mps" ]] && ok || bad "trajectories.csv header"
# (every rollout: 2 vehicles x (1 + 3 levels x 20 samples) rows)
[[ $(wc -l <"$tmp/tw/trajectories.csv") -eq $((1 + 2 * 3 * 25 * 2 * 61)) ]] && ok || bad "trajectories.csv has $(wc -l <"$tmp/tw/trajectories.csv") lines"
cmp -s "$tmp/tw/runs.csv" "$tmp/t1/runs.csv" && ok || bad "--trajectories changed runs.csv"
for k in 1 2; do "$gdch" "${study[@]}" --threads 1 --trajectories --shard $k/2 --out "$tmp/tshard-$k" 2>/dev/null; done
"$gdch" merge "$tmp/tshard-1" "$tmp/tshard-2" --out "$tmp/tmerged" 2>/dev/null || bad "merge with trajectories failed"
cmp -s "$tmp/tw/trajectories.csv" "$tmp/tmerged/trajectories.csv" && ok || bad "merged trajectories.csv differs from the unsharded run"
out=$("$gdch" merge "$tmp/tshard-1" "$tmp/shard-2" --out "$tmp/x" 2>&1); [[ $? -eq 2 ]] && grep -q "has no trajectories.csv" <<<"$out" && ok || bad "merge of shards with and without trajectories: $out"
"$gdch" "${study[@]}" --threads 2 --out "$tmp/tw" 2>/dev/null
[[ ! -e "$tmp/tw/trajectories.csv" ]] && ok || bad "a sweep without --trajectories left an earlier trajectories.csv"
out=$("$gdch" "${study[@]}" --shard 4/3 --out "$tmp/x" 2>&1); [[ $? -eq 2 ]] && grep -q "expected K/N with 1 <= K <= N" <<<"$out" && ok || bad "--shard 4/3: $out"
out=$("$gdch" sweep "$root/scenarios/lt.json" --speeds 5:9:3 --out "$tmp/x" 2>&1); [[ $? -eq 2 ]] && grep -q "lt has no speed axis" <<<"$out" && ok || bad "--speeds on lt: $out"

# Ctrl-C keeps the finished rows
"$gdch" sweep "$root/scenarios/pp.json" --models l1,sspe,mspe,qlk,robust --threads 1 --out "$tmp/int" 2>"$tmp/int.err" &
pid=$!
for _ in $(seq 600); do grep -q "sweep:" "$tmp/int.err" 2>/dev/null && break; sleep 0.1; done
kill -INT $pid
wait $pid
rc=$?
rows=$(($(wc -l <"$tmp/int/runs.csv" 2>/dev/null || echo 1) - 1))
[[ $rc -eq 1 ]] && grep -q "interrupted; [0-9]* finished rows written" "$tmp/int.err" && [[ $rows -gt 0 && $rows -lt 625 ]] && ok ||
  bad "interrupted sweep: exit $rc, $rows rows: $(cat "$tmp/int.err" | tail -1)"

# --out under folders that do not exist yet: created with their parents
"$gdch" sweep "$root/scenarios/pp.json" --speeds 8:8:1 --models l1 --out "$tmp/deep/study/one" 2>/dev/null &&
  [[ -s "$tmp/deep/study/one/runs.csv" ]] && ok || bad "sweep --out with missing parents"

# the Slurm wrapper parses (no Slurm here)
bash -n "$root/scripts/slurm-sweep.sh" && ok || bad "slurm-sweep.sh syntax"

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
