#!/usr/bin/env bash
# human_keyboard: the windowed human session as two trainees use it, on a virtual display.
# The README's rig (tools/rig_launcher.py, windowed, no --scripted: physics-proc, two consoles,
# two renderers, lcm-logger in the launcher's private network namespace) runs under Xvfb; xdotool
# gives each console's window the keyboard focus and holds real keys in it (XTEST, as a keyboard
# would). Checked from the session log (human_check.py) and the launcher's output:
#   1. station-a claims (C), arms (SPACE) and slews (A), hoists (W) and booms up (Up) the main
#      crane; station-b claims and slews (D), hoists down (S), booms down (Down) the tail crane:
#      each motion on its own crane only, the command lasting as long as the key (within 0.15 s)
#      and the joint travelling as far as the axis's acceleration ramp allows for that time
#      (within 10 % of the trapezoid profile), the other crane not moving at all.
#   2. Zero-position interlock: station-a releases the dead-man with S (hoist down) held, then
#      grips it again: the rope does not move until S is released and pressed again.
#   3. E-stop: E latches it, a second E, a release (X) and a re-claim (C) leave it latched and
#      the crane unmoved under SPACE + W; BACKSPACE held 0.5 s does not reset it, held 1.5 s
#      does; the crane then needs neutral + SPACE before it moves again.
#   4. Esc at station-b asks first (the console stays, N keeps it), F1 opens the help; Esc + Y
#      closes it, which releases the tail crane's claim; the session goes on for station-a.
#   5. Ctrl-C of the launcher: "session ended by the operators", exit 0, what each crane did.
# Screenshots of both consoles (rates, state labels, help, close prompt) stay in the work folder.
# usage: human_keyboard.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip (no root, Xvfb or xdotool).
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

rig_require_root
rig_init human_keyboard "$1"
w="$RIG_WORK"
phases="$w/phases.txt"
: >"$phases"
phase() {  # phase NAME DOWN_US UP_US
  echo "$1 $2 $3" >>"$phases"
  rig_note "phase $1: $(( ($3 - $2) / 1000 )) ms"
}

rig_x_up 1920x1080
rig_start launcher - python3 "$RIG_SRC/tools/rig_launcher.py" --build-dir "$RIG_BIN" --out "$w/session"
a="$(rig_x_window "station-a - main crane - operator console" 30)" || { rig_fail "no station-a console window"; rig_finish; }
b="$(rig_x_window "station-b - tail crane - operator console" 30)" || { rig_fail "no station-b console window"; rig_finish; }
rig_x_window "station-a - main crane - cab-main view" 30 >/dev/null || rig_fail "no station-a render window"
rig_x_window "station-b - tail crane - cab-tail view" 30 >/dev/null || rig_fail "no station-b render window"
rig_lcmlog wait-sim "$w/session/session.lcmlog" 2 --timeout-s 30 || rig_fail "physics never reached sim 2 s"
rig_x_shot root "$w/screen_start.png"

# station-b claims its crane first (not armed: no dead-man in its window), so that any key that
# leaked into its window while station-a types would arm and move the tail crane.
rig_x_focus "$b"
rig_x_tap "$b" c
sleep 0.3

# 1. station-a drives the main crane.
rig_x_focus "$a"
rig_x_tap "$a" c
sleep 0.5
xdotool keydown space
sleep 0.5
phase main_slew_left $(rig_x_hold "$a" a 2.0)
sleep 5.5
phase main_hoist_up $(rig_x_hold "$a" w 2.0)
sleep 0.6
rig_x_shot "$a" "$w/console_a_moving.png"
sleep 1.5
phase main_boom_up $(rig_x_hold "$a" Up 2.0)
sleep 3.0
xdotool keyup space
phase main_done $(rig_now_us) $(rig_now_us)

# ... and station-b the tail crane.
rig_x_focus "$b"
rig_x_tap "$b" c
sleep 0.5
xdotool keydown space
sleep 0.5
phase tail_slew_right $(rig_x_hold "$b" d 3.0)
sleep 6.5
phase tail_hoist_down $(rig_x_hold "$b" s 2.0)
sleep 2.2
phase tail_boom_down $(rig_x_hold "$b" Down 1.5)
sleep 2.5
xdotool keyup space
rig_x_shot "$b" "$w/console_b_after_motions.png"
phase tail_done $(rig_now_us) $(rig_now_us)

# 2. Interlock on the main hoist.
rig_x_focus "$a"
xdotool keydown space
sleep 0.3
xdotool keydown s
t_s_down=$(rig_now_us)
sleep 1.0
xdotool keyup space          # dead-man released with the stick held over
t_release=$(rig_now_us)
sleep 2.0
xdotool keydown space        # gripped again, S still down
t_regrip=$(rig_now_us)
sleep 2.0
rig_x_shot "$a" "$w/console_a_interlock.png"
xdotool keyup s
t_s_up=$(rig_now_us)
sleep 0.4
phase main_interlock "$t_s_down" "$t_release"
phase main_interlock_regrip "$t_regrip" "$t_s_up"
phase main_after_interlock $(rig_x_hold "$a" s 1.0)
sleep 1.5
xdotool keyup space

# 3. E-stop latch and its deliberate reset.
rig_x_tap "$a" e
sleep 0.5
t_estop=$(rig_now_us)
rig_x_tap "$a" e             # a second press
sleep 0.5
rig_x_tap "$a" x             # release the claim ...
sleep 0.7
rig_x_tap "$a" c             # ... and claim again
sleep 0.7
xdotool keydown space
phase main_estop_hoist $(rig_x_hold "$a" w 1.0)
rig_x_shot "$a" "$w/console_a_estop.png"
xdotool keyup space
sleep 0.3
phase main_reset_short $(rig_x_hold "$a" BackSpace 0.5)
sleep 0.5
phase main_reset_long $(rig_x_hold "$a" BackSpace 1.5)
sleep 0.5
xdotool keydown space
sleep 0.5
phase main_after_reset $(rig_x_hold "$a" w 1.0)
sleep 1.5
xdotool keyup space
phase main_estop_window "$t_estop" $(rig_now_us)

# 4. The close prompt and the help at station-b.
rig_x_focus "$b"
rig_x_tap "$b" Escape
sleep 1.0
rig_x_shot "$b" "$w/console_b_close_prompt.png"
rig_x_tap "$b" n
sleep 0.5
rig_x_tap "$b" F1
sleep 1.0
rig_x_shot "$b" "$w/console_b_help.png"
rig_x_tap "$b" F1
sleep 0.3
rig_x_focus "$a"
rig_x_tap "$a" F1
sleep 1.0
rig_x_shot "$a" "$w/console_a_help.png"
rig_x_tap "$a" F1
rig_x_shot root "$w/screen_all.png"
rig_x_focus "$b"
t_close=$(rig_now_us)
rig_x_tap "$b" Escape
sleep 0.5
rig_x_tap "$b" y
sleep 3.0
phase tail_closed "$t_close" $(rig_now_us)
xdotool search --name "^station-b - tail crane - operator console\$" >/dev/null 2>&1 &&
  rig_fail "station-b's console window is still open after Esc + Y"
rig_alive launcher || rig_fail "closing one console ended the session"

# 5. Ctrl-C ends the session.
kill -INT "${RIG_PID[launcher]}"
rig_wait launcher 30 || { rig_fail "the launcher did not end within 30 s of Ctrl-C"; rig_stop launcher; }
[[ "${RIG_RC[launcher]}" == 0 ]] || rig_fail "launcher exit ${RIG_RC[launcher]} after Ctrl-C of a human session (want 0)"
grep -q "session ended by the operators" "$w/launcher.log" || rig_fail "the launcher did not report the session as ended by the operators"
grep -q "session FAILED" "$w/launcher.log" && rig_fail "the launcher reported a human session ended by Ctrl-C as FAILED"
grep -E "main:|tail:" "$w/launcher.log" | sed 's/^/  /'

python3 "$RIG_SRC/tests/integration/human_check.py" "$w/session/session.lcmlog" "$phases" "$RIG_SCENARIO" \
  >"$w/human_check.txt" 2>&1
rc=$?
sed 's/^/  /' "$w/human_check.txt"
((rc == 0)) || rig_fail "human_check.py found failures (above)"
rig_note "screenshots: $(ls "$w"/*.png | xargs -n1 basename | tr '\n' ' ')"
((RIG_FAILURES == 0)) && rm -f "$w/session/session.lcmlog"  # large; kept for a post-mortem
rig_finish
