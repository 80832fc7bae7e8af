# Runs the calling test script again under one Xvfb server when there is no display, then
# exits with the script's own result, which `finish` (test_lib.sh) writes: xvfb-run's own
# status is 5 when its cleanup races a busy machine, whatever ran under it, and every
# xvfb-run -a started beside others races them for a display number.
# Usage, first thing in a script: source xvfb_once.sh WIDTHxHEIGHT "$0" "$@"
if [[ -z "${DISPLAY:-}" ]]; then
  xvfb_screen=$1
  shift
  xvfb_status=$(mktemp)
  GDCH_TEST_STATUS=$xvfb_status xvfb-run -a -s "-screen 0 ${xvfb_screen}x24" bash "$@"
  xvfb_code=$(cat "$xvfb_status" 2>/dev/null)
  rm -f "$xvfb_status"
  exit "${xvfb_code:-1}"
fi
