#!/usr/bin/env bash
# instructor_window: the instructor's window on a virtual display (Xvfb), one private network
# namespace, a signed session at time scale 4 with both trainees scripted (headless consoles).
#   command line: fault slip --crane main (until fault-off); snapshot --label "window test"
#   the window opens at (0, 0), 1440 x 900, titled "instructor-console - instructor"
#   a click on the window's Pause button; 1.5 s; a click on the same button (now Resume)
#   a click on E-STOP ALL, then on Reset e-stops; a click on Set time scale (the slider at 1.00x)
#   the window closes itself after 16 s and writes its last frame
# Checks: the journal holds the window's pause, resume (origin: the instructor's roster id) and
# the e-stop and its reset reach the world state (both cranes latched, then not); the time scale is
# journalled (1.0) and the world states' real-time factor goes from about 4 to about 1; the screenshot
# (kept in the test's work folder) shows both cranes' colours in the site overview, the green
# foundation outline, and physics' fault status line (amber) naming the slip as ON.
# usage: instructor_window.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init instructor_window "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
INSTRUCTOR="$RIG_BIN/instructor-console/instructor-console"
rig_x_up 1600x1000
rig_make_session "$url"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=$([[ $s == a ]] && echo main || echo tail)
  rig_start "console_$s" - "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" \
    --headless --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s 60
done
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale 4 --snapshot-every-s 10 --summary "$w/physics_summary.json" $(rig_id physics)

instructor() {  # instructor ACTION...: the command line, output to instructor.log
  echo "+ instructor-console $*" >>"$w/instructor.log"
  "$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" "$@" >>"$w/instructor.log" 2>&1
}
rig_lcmlog wait-sim "$w/session.lcmlog" 8 --timeout-s 30 || rig_fail "sim never reached 8 s"
# The command line first, then the window: one roster key signs from one process at a time (a
# process's signature counters must keep rising; a second one would have its own).
instructor fault slip --crane main --speed 0.05 || rig_fail "fault slip was not confirmed"
instructor snapshot --label "window test" || rig_fail "snapshot was not confirmed"
rig_start window - "$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" window --x 0 --y 0 --width 1440 \
  --height 900 --screenshot "$w/instructor_window.png" --duration-s 18
wid="$(rig_x_window "instructor-console - instructor" 15)" || { rig_fail "the instructor window did not open"; rig_finish; }
sleep 2
# The controls panel's first row (panels.cc: banner 58 px, upper panels 60 % of the rest, then the
# panel's title bar): Pause/Resume at x 8..98, E-STOP ALL after it, Reset e-stops after that.
row_y=$((58 + (900 - 58) * 60 / 100 + 19 + 4 + 9))
# Each click waits for the window to say physics confirmed it (the buttons are disabled meanwhile).
click() {  # click X WORDS: clicks at (X, row_y), waits up to 6 s for "instructor-console: WORDS: done"
  local before
  before=$(grep -c ": $2: done" "$w/window.log")
  xdotool mousemove --window "$wid" "$1" "$row_y" click 1
  for _ in $(seq 60); do
    (($(grep -c ": $2: done" "$w/window.log") > before)) && return 0
    sleep 0.1
  done
  rig_fail "the window's $2 (click at x $1) was not confirmed: $(tail -2 "$w/window.log" | tr '\n' ' ')"
}
click 50 pause; sleep 1.5; click 50 resume
click 160 estop; sleep 1.5; click 265 reset
sleep 2; click 533 "time-scale 1"  # Set time scale: the slider's default, 1.00x (the session runs at 4x)
rig_wait window 30 || rig_fail "the window did not close itself after --duration-s"
rig_stop physics
rig_stop console_a
rig_stop console_b
rig_stop logger
[[ -s "$w/instructor_window.png" ]] || { rig_fail "no screenshot of the instructor window"; rig_finish; }

python3 - "$RIG_SRC" "$w/session.lcmlog" "$w/instructor_window.png" "$RIG_ROSTER" <<'PY' || rig_fail "window checks (above)"
import sys
sys.path.insert(0, sys.argv[1] + "/tools")
sys.path.insert(0, sys.argv[1] + "/tests/integration")
import rig_lcmlog, rig_trust
from png_vessel import read_png
failures = 0
def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[4]))
journal, states = [], []
for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state", "input_journal"}):
    (journal if ch == "input_journal" else states).append(m)
kinds = [(m["kind"], m["origin"]) for m in journal if m["kind"] in (8, 9)]
check((8, "instructor") in kinds and (9, "instructor") in kinds,
      "the window's Pause and Resume are in the journal as the instructor's: " + str(kinds))
scale = [m for m in journal if m["kind"] == 10]
check(len(scale) == 1 and scale[0]["applied"] and abs(scale[0]["fault_values"][0] - 1.0) < 1e-6
      and scale[0]["origin"] == "instructor", "the window's time scale 1.00x is journalled: " + str(scale))
if scale:
    t_scale = scale[0]["utime"]
    before = [s["real_time_factor"] for s in states if s["utime"] < t_scale - 2e6 and s["run_state"] == 0][-20:]
    after = [s["real_time_factor"] for s in states if s["utime"] > t_scale + 2e6]
    check(bool(before) and 3.0 < sum(before) / len(before) < 5.0, f"about 4x before it: {before[-3:]}")
    check(bool(after) and 0.6 < after[-1] < 1.4, f"about 1x after it: {after[-3:]}")
latched = [all(c["control_state"] == 2 for c in s["cranes"]) for s in states]
first = latched.index(True) if True in latched else -1
check(first >= 0, "the window's E-STOP ALL latched both cranes")
check(first >= 0 and not latched[-1], "the window's Reset e-stops released them")
width, height, channels, rows = read_png(sys.argv[3])
def count(x0, y0, x1, y1, test):
    n = 0
    for y in range(y0, min(y1, height)):
        row = rows[y]
        for x in range(x0, min(x1, width)):
            p = row[x * channels:x * channels + 3]
            n += test(p[0], p[1], p[2])
    return n
site = (0, 80, 600, 560)  # the site overview panel (left, upper)
main = count(*site, lambda r, g, b: r > 200 and 150 < g < 215 and b < 60)       # main crane (0.95, 0.75, 0.10)
tail = count(*site, lambda r, g, b: r < 110 and 150 < g < 200 and b > 220)      # tail crane (0.30, 0.70, 1.00)
found = count(*site, lambda r, g, b: r < 90 and g > 200 and b < 120)            # foundation (60, 220, 90)
check(main > 200, f"the main crane is drawn in the site overview ({main} px)")
check(tail > 200, f"the tail crane is drawn in the site overview ({tail} px)")
check(found > 50, f"the foundation outline is drawn ({found} px)")
amber = count(0, 575, 720, 900, lambda r, g, b: r > 220 and 140 < g < 190 and b < 40)
check(amber > 100, f"the controls show an amber fault status (the slip is ON) ({amber} px)")
sys.exit(1 if failures else 0)
PY
rig_note "screenshot kept: $w/instructor_window.png"
rig_finish
