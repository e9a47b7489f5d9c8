#!/usr/bin/env bash
# evidence_spy_window: rig-spy-window (spy/) on a virtual display (Xvfb) over a recorded log. One
# private network namespace: a signed session at time scale 4 for about 2 s of sim time, with a
# small burst from hostile-sender on heartbeat and world_state (refusals by reason), recorded by
# lcm-logger. Then:
#   the window on that log (1280 x 860 at (0, 0), titled "rig-spy-window test", world_state
#   selected, two levels of its tree open) for 4 s, its last frame as a screenshot and every line
#   it took from `rig_spy.py --stream` copied to stream.jsonl;
#   the same window with --python /bin/false, and with a spy script that is not there;
#   the window without a display.
# Checks: the window opened with its title and exited 0; it took at least 2 lines, numbered in
# order, and its last one has the channels, message counts, refusals and reasons of
# `rig_spy.py LOG --json` (the one decoder); the screenshot is 1280 x 860 and not blank: text in
# the channel table and in the message tree, amber refusals; a dead spy ends the window at once
# (with --duration-s) with exit 1 and says how it died and what it printed on stderr; without a
# display exit 2 and a pointer to tools/rig_spy.py. The screenshots stay in the work folder.
# usage: evidence_spy_window.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init evidence_spy_window "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
WINDOW="$RIG_BIN/spy/rig-spy-window"
[[ -x "$WINDOW" ]] || { echo "SKIP: $WINDOW is not built (RIG_BUILD_GUI=OFF?)"; exit 77; }
log="$w/session.lcmlog"
rig_make_session "$url"

# 1. A short signed session with some refused packets in it.
rig_start logger - lcm-logger "--lcm-url=$url" -q "$log"
rig_start physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" --time-scale 4 \
  --summary "$w/physics_summary.json" $(rig_id physics)
rig_lcmlog wait-sim "$log" 1.5 --timeout-s 30 >/dev/null || rig_fail "sim never reached 1.5 s"
timeout 20 "$RIG_HOSTILE" --lcm-url "$url" --count-per-kind 1 --channel heartbeat --channel world_state \
  --valid-per-channel 1 >"$w/hostile.log" 2>&1 || rig_fail "hostile-sender failed ($(tail -1 "$w/hostile.log"))"
rig_lcmlog wait-sim "$log" 2 --timeout-s 10 >/dev/null || rig_fail "sim never reached 2 s"
rig_stop physics
rig_stop logger
timeout 60 python3 "$RIG_SRC/tools/rig_spy.py" "$log" --roster "$RIG_ROSTER" --json >"$w/spy.json" 2>"$w/spy.err" ||
  rig_fail "rig_spy.py --json failed on the log ($(cat "$w/spy.err"))"

# 2. The window.
rig_x_up 1400x900
rig_start window - "$WINDOW" "$log" --roster "$RIG_ROSTER" --width 1280 --height 860 --window-pos 0,0 \
  --title "rig-spy-window test" --select world_state --open-depth 2 --duration-s 4 \
  --screenshot "$w/spy_window.png" --stream-copy "$w/stream.jsonl"
rig_x_window "rig-spy-window test" 15 >/dev/null || rig_fail "no window titled 'rig-spy-window test' opened"
rig_wait window 20 || rig_fail "the window did not close itself after --duration-s 4"
[[ "${RIG_RC[window]:-}" == 0 ]] || rig_fail "the window exited with ${RIG_RC[window]:-?} ($(tail -3 "$w/window.log"))"
tail -2 "$w/window.log"

# 3. A dead spy: at once (--duration-s 10 is the bound, not the wait), exit 1, the reason said.
dead() {  # dead NAME GREP_TEXT WINDOW_ARGS...: runs the window, checks its exit and its words
  local name="$1" text="$2" start_us
  shift 2
  start_us=$(rig_now_us)
  rig_start "$name" - "$WINDOW" "$log" --width 900 --height 300 --window-pos 0,0 --title "rig-spy-window $name" \
    --duration-s 10 --screenshot "$w/$name.png" "$@"
  rig_wait "$name" 15 || rig_fail "$name: the window did not end"
  local took_ms=$((($(rig_now_us) - start_us) / 1000))
  [[ "${RIG_RC[$name]:-}" == 1 ]] || rig_fail "$name: exit ${RIG_RC[$name]:-?}, not 1"
  ((took_ms < 5000)) || rig_fail "$name: the window stayed ${took_ms} ms after its spy died"
  grep -q -- "$text" "$w/$name.log" || rig_fail "$name: the window did not say '$text' ($(head -3 "$w/$name.log"))"
  rig_note "$name: exit ${RIG_RC[$name]:-?} after ${took_ms} ms: $(grep -m1 -- "$text" "$w/$name.log")"
}
dead spy_false "the spy exited with status 1 before its first line" --python /bin/false
dead spy_missing "can't open file .*no_such_spy.py" --spy-script "$w/no_such_spy.py"

# 4. No display.
env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER timeout 10 "$WINDOW" "$log" >"$w/no_display.log" 2>&1
rc=$?
((rc == 2)) || rig_fail "without a display: exit $rc, not 2 ($(head -2 "$w/no_display.log"))"
grep -q "no display" "$w/no_display.log" && grep -q "tools/rig_spy.py" "$w/no_display.log" ||
  rig_fail "without a display the window did not point to tools/rig_spy.py ($(head -2 "$w/no_display.log"))"

timeout 60 python3 - "$RIG_SRC" "$w" >"$w/spy_window_check.txt" 2>&1 <<'PY'
import json, sys
sys.path.insert(0, sys.argv[1] + "/tests/integration")
from png_vessel import read_png
w = sys.argv[2]
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
reference = {c["channel"]: c for c in json.load(open(w + "/spy.json"))["channels"]}
lines = [json.loads(l) for l in open(w + "/stream.jsonl") if l.strip()]
numbers = [l["stream_line"] for l in lines]
check(len(lines) >= 2 and numbers == list(range(1, len(lines) + 1)),
      f"the window took {len(lines)} lines of rig_spy.py --stream, numbered {numbers}")
last = {c["channel"]: c for c in lines[-1]["channels"]} if lines else {}
check(set(last) == set(reference), f"its last line has the channels of rig_spy.py --json: {sorted(last)}")
for name in sorted(reference):
    mine, ref = last.get(name, {}), reference[name]
    same = all(mine.get(k) == ref[k] for k in ("type", "messages", "refused", "refused_reasons", "senders"))
    check(same, f"{name}: {mine.get('messages')} messages, {mine.get('refused')} refused {mine.get('refused_reasons')}"
          f" (--json: {ref['messages']}, {ref['refused']} {ref['refused_reasons']})")
check(any(c["refused"] > 0 for c in reference.values()), "the log holds refused packets (hostile-sender's)")
check(lines and lines[-1]["error"] is None, "the spy read the log to its end")

width, height, channels, rows = read_png(w + "/spy_window.png")
check((width, height) == (1280, 860), f"the screenshot is {width} x {height}")
def count(x0, y0, x1, y1, test):
    n = 0
    for y in range(y0, min(y1, height)):
        row = rows[y]
        for x in range(x0, min(x1, width)):
            p = row[x * channels:x * channels + 3]
            n += test(p[0], p[1], p[2])
    return n
bright = lambda r, g, b: r > 170 and g > 170 and b > 170
table = count(0, 0, width, 200, bright)   # the status line and the channel table
tree = count(0, 260, width, height, bright)  # the message tree
amber = count(0, 0, width, 260, lambda r, g, b: r > 200 and 140 < g < 210 and b < 110)
check(table > 1500, f"text in the channel table ({table} bright px)")
check(tree > 3000, f"text in the message tree ({tree} bright px)")
check(amber > 30, f"refusals in amber in the table ({amber} px)")
sys.exit(1 if fails else 0)
PY
status=$?
cat "$w/spy_window_check.txt"
((status == 0)) || rig_fail "window checks failed (spy_window_check.txt)"
rig_note "screenshots kept: $w/spy_window.png, $w/spy_false.png, $w/spy_missing.png"
rig_finish
