#!/usr/bin/env bash
# Every file of the bad-input corpus must make `gdch validate` exit 2 with exactly the
# expected message ("FILE: LOCATION: MESSAGE") on stderr and nothing on stdout.
set -u
gdch=$1
dir=$2
fail=0
count=0
while IFS=$'\t' read -r name expected; do
  [[ -z "$name" ]] && continue
  count=$((count + 1))
  file="$dir/$name.json"
  out=$("$gdch" validate "$file" 2>/tmp/gdch-bad-$$.err)
  rc=$?
  err=$(cat /tmp/gdch-bad-$$.err)
  if [[ $rc -ne 2 || "$err" != "$file: $expected" || -n "$out" ]]; then
    echo "FAIL $name: exit $rc"
    echo "  expected: $file: $expected"
    echo "  got:      $err"
    fail=$((fail + 1))
  fi
done < "$dir/expected.tsv"
rm -f /tmp/gdch-bad-$$.err
echo "$((count - fail)) passed, $fail failed"
[[ $count -ge 50 && $fail -eq 0 ]]
