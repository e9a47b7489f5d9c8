#!/usr/bin/env bash
# human_keyboard_lift: the whole tailing lift flown by hand, through both consoles' keyboards, in
# the human session (no console runs a script). The launcher's three roles, as a training centre
# runs them on three hosts, here side by side in one private network namespace: the physics host
# (tools/rig_launcher.py --role physics: physics-proc and lcm-logger) and two station hosts
# (--role station-a / station-b), each station with its own display (Xvfb) holding its console
# and its cab view. On each station's display
# rig-key-pilot gives the console window the keys a trainee would press (XTEST: C, Space held,
# the stick keys, T and R), paced from the tailing plan and the world states it sees.
# Checked: physics-proc ended the lift by itself (set down on the foundation within 0.2 m, tilt
# within 2 deg of vertical, the tail's rigging released, nothing exploded); every command in the
# log came from the two human consoles (no script: each console's summary has no plan); the
# launchers' verdicts; both pilots ended their plans. Screenshots of each station's display
# (console and cab view) mid-lift and at the end stay in the work folder.
# TIME_SCALE (a whole number, default 4) runs the sim faster than the wall clock, as an
# instructor may. The pilot decides once a world state (60 Hz of wall time), so a higher scale
# makes its hands coarser in sim time: at 8 one run of three left the vessel swinging after the
# slew (the plan's settle wait timed out); 4 and 6 passed every run.
# usage: human_keyboard_lift.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

readonly TIME_SCALE="${TIME_SCALE:-4}"
[[ "$TIME_SCALE" =~ ^[1-9][0-9]*$ ]] || { echo "TIME_SCALE must be a whole number >= 1" >&2; exit 2; }
readonly LIFT_TIMEOUT_S=$((600 / TIME_SCALE + 120))  # wall: the lift's ~450 s of sim, margin, start-up

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init human_keyboard_lift "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
PILOT="$RIG_BIN/tests/integration/rig-key-pilot"
[[ -x "$PILOT" ]] || { echo "SKIP: $PILOT is not built (needs libxtst-dev)"; exit 77; }
command -v import >/dev/null || { echo "SKIP: no ImageMagick import (screenshots)"; exit 77; }
rig_make_session "$url"
launcher() {  # launcher NAME ROLE [ARGS...]: one host's launcher on the shared network
  local name="$1" role="$2"
  shift 2
  rig_start "$name" - python3 "$RIG_SRC/tools/rig_launcher.py" --role "$role" --lcm-url "$url" \
    --roster "$RIG_ROSTER" --key-dir "$RIG_KEYS" --time-scale "$TIME_SCALE" --timeout-s "$LIFT_TIMEOUT_S" \
    --build-dir "$RIG_BIN" --out "$w/$role" "$@"
}

rig_x_up 1280x720 xvfb_a
display_a="$DISPLAY"
rig_x_up 1280x720 xvfb_b
display_b="$DISPLAY"
unset DISPLAY
DISPLAY="$display_a" launcher host_a station-a
DISPLAY="$display_b" launcher host_b station-b
console_a="$(DISPLAY="$display_a" rig_x_window "station-a - main crane - operator console" 60)" ||
  { rig_fail "no station-a console window"; rig_finish; }
console_b="$(DISPLAY="$display_b" rig_x_window "station-b - tail crane - operator console" 60)" ||
  { rig_fail "no station-b console window"; rig_finish; }
# The cab view maps after its console and, with no window manager, takes the focus when it does:
# both windows first, then the keyboard to the console.
DISPLAY="$display_a" rig_x_window "station-a - main crane - cab-main view" 60 >/dev/null ||
  rig_fail "no station-a cab view window"
DISPLAY="$display_b" rig_x_window "station-b - tail crane - cab-tail view" 60 >/dev/null ||
  rig_fail "no station-b cab view window"
DISPLAY="$display_a" rig_x_focus "$console_a"
DISPLAY="$display_b" rig_x_focus "$console_b"
launcher host_physics physics --no-screenshots
for s in a b; do
  crane=main display="$display_a"
  [[ $s == b ]] && crane=tail display="$display_b"
  DISPLAY="$display" rig_start "pilot_$s" - "$PILOT" --roster "$RIG_ROSTER" --station "station-$s" --crane "$crane" \
    --scenario "$RIG_SCENARIO" --plan "$RIG_PLAN" --lcm-url "$url" --timeout-s "$LIFT_TIMEOUT_S"
done

shoot() {  # shoot TAG: each station's whole display (console above, cab view below)
  DISPLAY="$display_a" import -window root "$w/station-a_$1.png" || rig_fail "no screenshot of station-a's display"
  DISPLAY="$display_b" import -window root "$w/station-b_$1.png" || rig_fail "no screenshot of station-b's display"
}
if rig_lcmlog wait-sim "$w/physics/session.lcmlog" 150 --timeout-s "$LIFT_TIMEOUT_S" >/dev/null; then
  shoot mid_150s
else
  rig_fail "the sim never reached 150 s"
fi
rig_wait host_physics "$LIFT_TIMEOUT_S" || { rig_fail "the physics host did not end"; rig_stop host_physics; }
shoot end
for name in pilot_a pilot_b host_a host_b; do rig_wait "$name" 30 || { rig_fail "$name did not end"; rig_stop "$name"; }; done

for s in a b; do
  [[ "${RIG_RC[pilot_$s]}" == 0 ]] && rig_note "PASS: station-$s's pilot flew its plan until physics finished the lift" ||
    rig_fail "station-$s's pilot exit ${RIG_RC[pilot_$s]} (see its log)"
  [[ "${RIG_RC[host_$s]}" == 0 ]] && rig_note "PASS: station-$s's launcher: OK" ||
    rig_fail "station-$s's launcher exit ${RIG_RC[host_$s]}"
  c="$w/station-$s/console_station-$s.json"
  rig_check "station-$s's console ran no script (the keys drove it) and sent commands" \
    '"plan" not in s and s["commands_sent"] > 100 and s["rejected_packets"] == 0' "$c"
done
[[ "${RIG_RC[host_physics]}" == 0 ]] && rig_note "PASS: the physics host's launcher: OK" ||
  rig_fail "the physics host's launcher exit ${RIG_RC[host_physics]}"
rig_check_lift_completed "$w/physics/physics_summary.json"
rig_check "no link lost, no command refused" \
  's["link_losses"] == 0 and sum(s["commands_rejected"].values()) == 0' "$w/physics/physics_summary.json"
rig_lcmlog summary "$w/physics/session.lcmlog" >"$w/log_summary.json"
rig_check "the log's commands came from station-a and station-b only" \
  'sorted(s["command_stations"]) == ["station-a", "station-b"]' "$w/log_summary.json"
rig_finish
