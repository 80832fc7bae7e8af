#!/usr/bin/env bash
# Exit codes and messages of the gdch verbs.
set -u
gdch=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0

# expect CODE PATTERN CMD...: CMD exits with CODE and its stderr+stdout match PATTERN (grep -E)
expect() {
  local code=$1 pattern=$2
  shift 2
  local out
  out=$("$@" 2>&1)
  local rc=$?
  if [[ $rc -eq $code ]] && grep -qE -- "$pattern" <<<"$out"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL: $* -> exit $rc (expected $code), output:"
    echo "$out" | head -5
  fi
}

# help and usage
expect 0 "verbs:" "$gdch" --help
expect 2 "usage: gdch VERB" "$gdch"
expect 2 'unknown verb "frobnicate"' "$gdch" frobnicate
for verb in new validate tree; do
  expect 0 "^usage: gdch $verb" "$gdch" $verb --help
done
expect 2 "gdch tree: unknown option --colour" "$gdch" tree "$root/scenarios/lt.json" --colour
expect 2 "gdch tree: missing argument; usage: gdch tree FILE" "$gdch" tree
expect 2 'gdch tree: unexpected argument "b.json"' "$gdch" tree a.json b.json
expect 2 "gdch tree: --budget-mib needs a value" "$gdch" tree "$root/scenarios/lt.json" --budget-mib

# validate
expect 0 "lt.json: ok \(2 vehicles" "$gdch" validate "$root"/scenarios/lt.json
expect 0 "ic.json: ok \(3 vehicles" "$gdch" validate "$root"/scenarios/ic.json
expect 2 "nothing-here.json: cannot read: No such file or directory" "$gdch" validate "$tmp/nothing-here.json"
# one bad file among good ones still fails the whole call, and the good ones are reported
expect 2 "syntax-empty-file.json: line 1, column 1" "$gdch" validate "$root/scenarios/lt.json" "$root/tests/data/bad/syntax-empty-file.json"

# new
expect 0 "four_way" "$gdch" new --list
expect 0 "wrote $tmp/a.json" "$gdch" new --template lt --oncoming_speed_mps 12 --out "$tmp/a.json"
expect 0 "a.json: ok" "$gdch" validate "$tmp/a.json"
grep -q '"speed_mps": 12' "$tmp/a.json" && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: --oncoming_speed_mps 12 not in the file"; }
expect 2 "exists; pass --force" "$gdch" new --template lt --out "$tmp/a.json"
expect 0 "wrote" "$gdch" new --template lt --out "$tmp/a.json" --force
expect 2 'gdch new: --template: unknown template "roundabout"' "$gdch" new --template roundabout --out "$tmp/b.json"
expect 2 "gdch new: --lanes_per_direction: expected an integer in \[1, 3\], got 7" "$gdch" new --template four_way --lanes_per_direction 7 --out "$tmp/b.json"
expect 2 "gdch new: --lanes: unknown parameter of template four_way" "$gdch" new --template four_way --lanes 2 --out "$tmp/b.json"
expect 2 'gdch new: --lane_width_m: expected a number, got "wide"' "$gdch" new --template four_way --lane_width_m wide --out "$tmp/b.json"
expect 2 "gdch new: --out FILE is required" "$gdch" new --template four_way
expect 1 "cannot create a temporary file beside" "$gdch" new --template four_way --out "$tmp/no/such/dir.json"
[[ ! -e "$tmp/b.json" ]] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: a refused new wrote a file"; }

# tree
expect 0 "total joint actions" "$gdch" tree "$root/scenarios/lt.json"
expect 0 '"joint_actions_per_level"' "$gdch" tree "$root/scenarios/lt.json" --json
expect 1 "would need .* MiB .* more than the memory budget of 1 MiB; reduce game.trajectories" "$gdch" tree "$root/scenarios/ic.json" --budget-mib 1
expect 2 "syntax-empty-file.json: line 1, column 1" "$gdch" tree "$root/tests/data/bad/syntax-empty-file.json"
"$gdch" tree "$root/scenarios/lt.json" --json --out "$tmp/t.json" && grep -q '"levels": 3' "$tmp/t.json" \
  && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL: tree --out"; }

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
