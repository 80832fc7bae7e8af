# Shared by the shell tests: a scratch folder removed on exit, pass/fail counters, and two
# assertions. Source it after setting nothing; it defines tmp, pass, fail.
#   expect CODE PATTERN CMD...   CMD exits with CODE and its stderr+stdout match PATTERN (grep -E)
#   check DESCRIPTION CMD...     CMD succeeds
#   finish NAME                  prints the counts; the script's status is 0 when nothing failed
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0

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

check() {
  local what=$1
  shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $what"; fi
}

finish() {
  echo "$1: $pass passed, $fail failed"
  # (under xvfb_once.sh: the result for the outer run, which xvfb-run's status cannot carry)
  if [[ -n "${GDCH_TEST_STATUS:-}" ]]; then [[ $fail -eq 0 ]] && echo 0 >"$GDCH_TEST_STATUS" || echo 1 >"$GDCH_TEST_STATUS"; fi
  [[ $fail -eq 0 ]]
}
