#!/usr/bin/env bash
# The studio driven as a user drives it: a real window under Xvfb, keys and clicks from
# xdotool, the screen grabbed with ffmpeg. Unsaved edits survive New and Quit (Cancel keeps
# them), Discard replaces the document, a panel hidden from the View menu stays hidden in the
# next start until View > Reset layout, and Export through its dialog writes the proposed
# file. Run serially (ctest RUN_SERIAL): keystrokes must not race other windows.
# Usage: window_test.sh STUDIO ROOT   (runs itself under xvfb-run when there is no display)
set -u
studio=$1
root=$2
source "$(dirname "$0")/xvfb_once.sh" 1400x900 "$0" "$@"
source "$(dirname "$0")/../cli/test_lib.sh"
export XDG_CONFIG_HOME=$tmp/config  # never touch the user's settings

# [SECTION] helpers
# where the View menu and its items are at the default font (menu bar 20 px, rows 19 px)
view_menu=(161 10)
inspector_item=(175 135)
reset_item=(175 329)

# the window's title, after waiting up to 10 s for it to match PATTERN (grep -E)
title_matches() {
  local pattern=$1
  for _ in $(seq 100); do
    xdotool getwindowname "$wid" 2>/dev/null | grep -qE -- "$pattern" && return 0
    sleep 0.1
  done
  echo "title: $(xdotool getwindowname "$wid" 2>/dev/null)"
  return 1
}
# the mean grey level (0-255) of the screen
mean_grey() {
  ffmpeg -loglevel error -f x11grab -video_size 1400x900 -i "$DISPLAY" -frames:v 1 -f rawvideo -pix_fmt gray - |
    python3 -c 'import sys; d = sys.stdin.buffer.read(); print(sum(d) / len(d))'
}
darker() { python3 -c "import sys; sys.exit(0 if $1 < 0.9 * $2 else 1)"; }
about_same() { python3 -c "import sys; sys.exit(0 if abs($1 - $2) < 0.02 * $2 else 1)"; }
click() { xdotool mousemove "$1" "$2" click 1; sleep 0.5; }
# a key or combination held for 0.1 s: ImGui 1.86 reads key state once a frame, so a press
# and release within one frame (xdotool's default) would go unseen
key() {
  local keys=(${1//+/ })
  xdotool keydown "${keys[@]}"
  sleep 0.1
  xdotool keyup "${keys[@]}"
  sleep 1
}
# starts the studio on doc.json with a script (its last action hands the window over)
start() {
  "$studio" "$tmp/doc.json" --script "$1" 2>>"$tmp/err.txt" &
  pid=$!
  wid=$(xdotool search --sync --name "doc.json" | head -1)
  xdotool windowfocus --sync "$wid"
  xdotool mousemove 700 400
}
# true when the studio ended within 10 s
ended() {
  for _ in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  return 1
}

cp "$root/scenarios/lt.json" "$tmp/doc.json"
cp "$tmp/doc.json" "$tmp/original.json"

# [SECTION] first start: an unsaved edit survives New and Quit; the Inspector hidden; Export
printf 'move 1 14.5\ninteractive\n' >"$tmp/edit.script"
start "$tmp/edit.script"
check "the edit marks the title" title_matches 'doc\.json \*$'
sleep 1
before=$(mean_grey)
key ctrl+n
asked=$(mean_grey)
check "New with unsaved edits asks first (the question dims the window: $asked < $before)" darker "$asked" "$before"
key Escape
after=$(mean_grey)
check "Cancel closes the question ($after ~ $before)" about_same "$after" "$before"
check "Cancel keeps the document and its edit mark" title_matches 'doc\.json \*$'
check "the file on disk is unchanged" cmp -s "$tmp/doc.json" "$tmp/original.json"
key ctrl+q
check "Quit with unsaved edits asks first" darker "$(mean_grey)" "$before"
key Escape
check "Cancel keeps the studio running" kill -0 "$pid"
click "${view_menu[@]}"
click "${inspector_item[@]}"
key ctrl+e
key Return
for _ in $(seq 50); do [[ -s $tmp/doc-scene.png ]] && break; sleep 0.1; done
check "Export through its dialog writes the proposed doc-scene.png beside the scenario" test -s "$tmp/doc-scene.png"
check "the export is a PNG" test "$(head -c 4 "$tmp/doc-scene.png" 2>/dev/null | tail -c 3)" = PNG
key ctrl+s
check "Save clears the mark" title_matches 'doc\.json$'
key ctrl+q
check "Quit with nothing unsaved ends at once" ended
check "the saved file holds the edit" grep -q '"s0_m": 14.5' "$tmp/doc.json"
check "the layout is saved with the Inspector hidden" grep -qx 'hidden=Inspector' "$tmp/config/gdch/layout.txt"

# [SECTION] second start: the layout as left; Discard replaces the document
cp "$tmp/doc.json" "$tmp/saved.json"
printf 'move 1 16\ninteractive\n' >"$tmp/edit2.script"
start "$tmp/edit2.script"
check "the second edit marks the title" title_matches 'doc\.json \*$'
key ctrl+n
key d
check "Discard starts the new document" title_matches '\(unsaved\)$'
check "the discarded edit never reached the file" cmp -s "$tmp/doc.json" "$tmp/saved.json"
key ctrl+q
check "Quit ends at once (the new document has no edits)" ended
check "the hidden Inspector came back hidden and stays so" grep -qx 'hidden=Inspector' "$tmp/config/gdch/layout.txt"

# [SECTION] third start: View > Reset layout
printf 'interactive\n' >"$tmp/idle.script"
start "$tmp/idle.script"
click "${view_menu[@]}"
click "${reset_item[@]}"
key ctrl+q
check "Quit ends at once (nothing edited)" ended
check "Reset layout shows every panel again" test -z "$(grep '^hidden=' "$tmp/config/gdch/layout.txt")"

kill "$pid" 2>/dev/null
check "no errors on stderr ($(head -c 300 "$tmp/err.txt"))" test ! -s "$tmp/err.txt"
finish "studio window"
