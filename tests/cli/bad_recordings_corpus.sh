#!/usr/bin/env bash
# Every case of the bad-recording corpus must make `gdch extract` exit 2 with exactly the
# expected message on stderr, print only printable text, and leave no output folder behind.
set -u
gdch=$1
dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
count=0
while IFS=$'\t' read -r name format first expected; do
  [[ -z "$name" ]] && continue
  count=$((count + 1))
  file="$dir/$first"
  meta="${file%_tracks.csv}_tracksMeta.csv"
  want="gdch extract: ${expected//FILE/$file}"
  want="${want//META/$meta}"
  out="$tmp/out-$name/results"
  "$gdch" extract "$file" --format "$format" --out "$out" >"$tmp/stdout" 2>"$tmp/stderr"
  rc=$?
  err=$(cat "$tmp/stderr")
  problems=""
  [[ $rc -eq 2 ]] || problems+=" exit $rc;"
  [[ "$err" == "$want" ]] || problems+=" message;"
  [[ ! -s "$tmp/stdout" ]] || problems+=" stdout not empty;"
  [[ ! -e "$tmp/out-$name" ]] || problems+=" output folder left behind;"
  # only printable text (tab, newline and printable ASCII here: the messages are ASCII)
  if LC_ALL=C grep -q '[^[:print:][:space:]]' "$tmp/stderr"; then problems+=" unprintable bytes;"; fi
  if [[ -n "$problems" ]]; then
    echo "FAIL $name:$problems"
    echo "  expected: $want"
    echo "  got:      $err"
    fail=$((fail + 1))
  fi
done <"$dir/expected.tsv"
echo "$((count - fail)) passed, $fail failed"
[[ $count -ge 30 && $fail -eq 0 ]]
