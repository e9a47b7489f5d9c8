#!/usr/bin/env bash
# evidence_replay: rig-replay against the recorded session's own timestamps, and a render-proc fed
# by it against a live one. One private network namespace; a signed session at time scale 8, both
# scripted consoles running the tailing lift for about 9 s of wall time (to sim 70 s), recorded by
# lcm-logger, while a live render-proc takes its screenshot at sim 60 s.
#  1. Replay = live: a render-proc with --replay, fed by rig-replay from sim 58 s, takes the same
#     screenshot at sim 60 s; at most 0.05 % of the pixels may differ at all (none did when this
#     was written: the same packets, interpolated alike), the HUD's title line left out (the
#     replayed one says REPLAY). The same comparison against the log's
#     picture at sim 61 s must fail (1 s of crane motion and the HUD's figures: 0.6 % differ). A
#     seek from 40 s to 50 s while the renderer waits for 45 s gives no picture (exit 2).
#  2. Each player control, re-recorded by a second lcm-logger on the replay URL and compared with
#     the original log by tests/integration/replay_check.py: 2x and 0.5x (slope of replay time
#     against recorded time within 5 %), pause (a 1 s gap, nothing lost), seek + step (the exact
#     states), loop (whole passes, each as long as the original), channel filter.
#  3. The window: Xvfb, clicks on Play and on the timeline (the terminal reports each command),
#     a screenshot kept as window.png.
#  4. A log cut short: rig-replay says so and plays the readable part.
#  5. An operator console with --replay (no key) listens: headless, fed from sim 20 s, then `seek 10`
#     and played on to about 12 s, its summary shows the replayed sim times (20..25, then 10..12),
#     the seek followed with no packet refused, and a second lcm-logger on the replay URL holds
#     nothing but the original's packets (the console published nothing). Windowed on the Xvfb of
#     step 3: its title and banner say REPLAY with the sim time; the frame kept as
#     console_replay.png (its text in console_replay_figures.txt).
# usage: evidence_replay.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init evidence_replay "$1"
url="$RIG_URL_PRIVATE"
replay_url="udpm://239.255.76.68:7668?ttl=0"
w="$RIG_WORK"
REPLAY="$RIG_BIN/replay/rig-replay"
CHECK="$RIG_SRC/tests/integration/replay_check.py"
[[ -x "$REPLAY" ]] || { rig_fail "$REPLAY is not built"; rig_finish; }
rig_make_session "$url"
shot=(--headless --width 640 --height 360 --camera orbit)

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=main; [[ $s == b ]] && crane=tail
  rig_start "console_$s" - "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" --headless \
    --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s 40 --summary "$w/console_station-$s.json"
done
rig_start live_render - "$RIG_RENDER" $(rig_id render-station-a) --lcm-url "$url" "${shot[@]}" \
  --screenshot "$w/live_60.png" --at 60 --timeout-s 60
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale 8 --summary "$w/physics_summary.json" $(rig_id physics)
rig_lcmlog wait-sim "$w/session.lcmlog" 72 --timeout-s 60 >/dev/null || rig_fail "sim never reached 72 s"
rig_wait live_render 10 && [[ "${RIG_RC[live_render]}" == 0 ]] || rig_fail "the live screenshot at sim 60 s failed"
for name in console_a console_b physics; do rig_stop "$name"; done
rig_stop logger
log="$w/session.lcmlog"

# 1. Replay against live.
rig_start replay_render - "$RIG_RENDER" --replay --roster "$RIG_ROSTER" --lcm-url "$replay_url" "${shot[@]}" \
  --screenshot "$w/replay_60.png" --at 60 --timeout-s 30
sleep 1
"$REPLAY" "$log" --lcm-url "$replay_url" --start 58 --until 62 --no-stdin >"$w/replay_shot.log" 2>&1 ||
  rig_fail "rig-replay for the screenshot failed (replay_shot.log)"
rig_wait replay_render 10 && [[ "${RIG_RC[replay_render]}" == 0 ]] || rig_fail "the replayed screenshot at sim 60 s failed"
"$RIG_RENDER" --log "$log" --roster "$RIG_ROSTER" "${shot[@]}" --screenshot "$w/log_61.png" --at 61 \
  >"$w/log_61.log" 2>&1 || rig_fail "the log's screenshot at sim 61 s failed"
/usr/bin/python3 - "$w" <<'PY' || rig_fail "replayed and live screenshots"
import sys
import numpy as np
from PIL import Image
w = sys.argv[1]
def img(n):
    pixels = np.asarray(Image.open(f"{w}/{n}").convert("RGB")).astype(int)
    pixels[:30, :330] = 0  # the HUD's title line: " - REPLAY" in the replayed picture
    return pixels
def differing(a, b):
    return float((np.abs(img(a) - img(b)).max(axis=2) > 0).mean())
same, moved = differing("live_60.png", "replay_60.png"), differing("live_60.png", "log_61.png")
print(f"live 60 s vs replayed 60 s: {100 * same:.3f} % of pixels differ; live 60 s vs log 61 s: {100 * moved:.3f} %")
ok = same <= 0.0005 and moved > 0.002
print(("PASS" if ok else "FAIL") + ": the replayed picture equals the live one (at most 0.05 % differ), and 1 s later"
      " is told apart (over 0.2 %)")
sys.exit(0 if ok else 1)
PY

# A seek across the screenshot's time must not be drawn as an interpolation between the two states
# (a moment that never was): the renderer says the time was passed.
rig_start jump_render - "$RIG_RENDER" --replay --roster "$RIG_ROSTER" --lcm-url "$replay_url" "${shot[@]}" \
  --screenshot "$w/jump_45.png" --at 45 --timeout-s 10
sleep 1
{ sleep 0.5; echo "seek 50"; sleep 0.5; echo quit; } |
  timeout 20 "$REPLAY" "$log" --lcm-url "$replay_url" --start 40 --paused >"$w/replay_jump.log" 2>&1
rig_wait jump_render 12
[[ "${RIG_RC[jump_render]:-}" == 2 && ! -e "$w/jump_45.png" ]] ||
  rig_fail "a seek from 40 s to 50 s gave a picture at 45 s (render-proc exit ${RIG_RC[jump_render]:-none})"

# 2. The controls, re-recorded. replay_run NAME CHECK_ARGS -- RIG_REPLAY_ARGS (stdin: the commands)
replay_run() {
  local name="$1"
  shift
  local -a check=()
  while [[ "$1" != "--" ]]; do check+=("$1"); shift; done
  shift
  rig_start "rec_$name" - lcm-logger "--lcm-url=$replay_url" -q "$w/replay_$name.lcmlog"
  sleep 0.4
  timeout 30 "$REPLAY" "$log" --lcm-url "$replay_url" "$@" >"$w/replay_$name.log" 2>&1 ||
    rig_fail "rig-replay $name: exit $? (replay_$name.log)"
  sleep 0.4
  rig_stop "rec_$name"
  python3 "$CHECK" "$log" "$w/replay_$name.lcmlog" "${check[@]}" 2>&1 | sed "s/^/[$name] /"
  ((PIPESTATUS[0] == 0)) || rig_fail "replay check $name"
}
replay_run fast speed 2 20 30 -- --start 20 --until 30 --speed 2 --no-stdin
replay_run slow speed 0.5 20 24 -- --start 20 --until 24 --speed 0.5 --no-stdin
{ sleep 0.5; echo pause; sleep 1; echo play; } | replay_run pause pause 1.0 -- --start 20 --until 32
{ sleep 0.3; echo next; echo next; echo next; sleep 0.3; echo "seek 50"; sleep 0.3; echo quit; } |
  replay_run seek seek_step 40 3 50 -- --start 40 --paused
replay_run loop loop 60 63 3 2 -- --loop 60,63 --speed 2 --duration-s 3 --no-stdin
replay_run only only world_state -- --channels world_state --start 20 --until 22 --no-stdin
# The python check sees these mistakes: the 2x run judged as 1x, the 0.5x one against 20..24 at 2x.
python3 "$CHECK" "$log" "$w/replay_fast.lcmlog" speed 1 20 30 >/dev/null 2>&1 &&
  rig_fail "replay_check.py took the 2x replay for 1x"

# 3. The window.
rig_x_up 1280x720
rig_start window - "$REPLAY" "$log" --lcm-url "$replay_url" --window --paused --start 30 --width 1000 --height 300 \
  --window-pos 0,0 --title "rig-replay test" --duration-s 8 --screenshot "$w/window.png" --no-stdin
wid="$(rig_x_window "rig-replay test" 15)" || rig_fail "the replay window did not open"
if [[ -n "${wid:-}" ]]; then
  sleep 1.5
  xdotool mousemove --window "$wid" 45 72 click 1   # Play
  sleep 1
  xdotool mousemove --window "$wid" 500 36 click 1  # the timeline's middle
  sleep 1
  rig_x_shot "$wid" "$w/window_x.png" || true
fi
rig_wait window 15 || rig_fail "the replay window did not end after --duration-s"
grep -q "rig-replay: playing" "$w/window.log" || rig_fail "a click on Play did not start the replay (window.log)"
grep -q "rig-replay: at session" "$w/window.log" || rig_fail "a click on the timeline did not move the replay (window.log)"
[[ -s "$w/window.png" ]] || rig_fail "no window screenshot"

# 4. A log damaged in the middle (a world state's header overwritten) plays past the damage; one
#    cut short says so and plays the readable part.
python3 - "$log" "$w/damaged.lcmlog" <<'PY'
import sys
data = bytearray(open(sys.argv[1], "rb").read())
at = data.find(b"\xed\xa1\xda\x01" + bytes(8), len(data) // 2)  # an event header (its number's high bytes are 0)
data[at:at + 40] = bytes(40)
open(sys.argv[2], "wb").write(data)
PY
timeout 20 "$REPLAY" "$w/damaged.lcmlog" --lcm-url "$replay_url" --start 20 --speed 10 --exit-at-end --no-stdin \
  >"$w/damaged.log" 2>&1 || rig_fail "rig-replay on a damaged log: exit $?"
grep -q "WARNING: only .* bytes are readable" "$w/damaged.log" || rig_fail "rig-replay did not report the damage (damaged.log)"
grep -q "end of the log: .* at sim 7[0-9]\." "$w/damaged.log" || rig_fail "rig-replay did not play past the damage to the end (damaged.log)"
tail -1 "$w/damaged.log"
head -c $(( $(stat -c %s "$log") / 2 + 77 )) "$log" >"$w/cut.lcmlog"
timeout 20 "$REPLAY" "$w/cut.lcmlog" --lcm-url "$replay_url" --start 10 --until 12 --no-stdin >"$w/cut.log" 2>&1 ||
  rig_fail "rig-replay on a log cut short: exit $?"
grep -q "WARNING: only .* bytes are readable" "$w/cut.log" || rig_fail "rig-replay did not say the log is cut short (cut.log)"
cat "$w/cut.log" | head -3

# 5. The operator console in replay mode: it only listens.
rig_start console_replay - "$RIG_CONSOLE" --replay --crane main --roster "$RIG_ROSTER" --lcm-url "$replay_url" \
  --headless --summary "$w/console_replay.json"
rig_start rec_console - lcm-logger "--lcm-url=$replay_url" -q "$w/replay_console.lcmlog"
sleep 0.5
# Recorded at time scale 8, played at 0.5: 4 sim s per wall s. 20 -> 25 s, then 10 -> 12 s.
{ sleep 1.25; echo "seek 10"; sleep 0.5; echo pause; sleep 0.3; echo quit; } |
  timeout 20 "$REPLAY" "$log" --lcm-url "$replay_url" --start 20 --speed 0.5 >"$w/replay_console_feed.log" 2>&1 ||
  rig_fail "rig-replay for the replay console: exit $? (replay_console_feed.log)"
sleep 0.3
rig_stop console_replay
rig_stop rec_console
[[ "${RIG_RC[console_replay]:-}" == 0 ]] || rig_fail "the replay console exited with ${RIG_RC[console_replay]:-none}"
grep -q "replay moved to sim 9\.[89] s\|replay moved to sim 10\.0 s" "$w/console_replay.log" ||
  rig_fail "the replay console did not report the seek to 10 s (console_replay.log)"
python3 - "$w/console_replay.json" <<'PY' || rig_fail "the replay console's summary (console_replay.json)"
import json, sys
j = json.load(open(sys.argv[1]))
seen = j.get("replay_seen", {})
checks = [
    (j.get("replay") is True, "the summary says replay"),
    (j["world_states_received"] > 20, f"{j['world_states_received']} world states received"),
    (21.0 <= seen.get("highest_sim_time_s", 0) <= 26.0, f"highest sim time {seen.get('highest_sim_time_s')} s (20..25 played)"),
    (9.8 <= seen.get("lowest_sim_time_s", 0) <= 10.05, f"lowest sim time {seen.get('lowest_sim_time_s')} s (the seek to 10)"),
    (11.3 <= j["last_sim_time_s"] <= 12.7, f"ends at sim {j['last_sim_time_s']} s (about 12)"),
    (seen.get("seeks") == 1, f"{seen.get('seeks')} seek followed (one: 25 -> 10)"),
    (seen.get("counter_resets", 0) >= 1 and seen.get("verified") is True,
     f"signatures verified, counters forgotten {seen.get('counter_resets')} time(s) for the seek"),
    (j["rejected_packets"] == 0 and j["refused_time_jumps"] == 0, f"{j['rejected_packets']} packets refused"),
    (j["commands_sent"] == 0 and j["heartbeats_sent"] == 0 and j["signed"] is False, "nothing sent, nothing signed"),
]
for ok, text in checks:
    print(("PASS: " if ok else "FAIL: ") + text)
sys.exit(0 if all(ok for ok, _ in checks) else 1)
PY
python3 - "$log" "$w/replay_console.lcmlog" "$RIG_SRC/tools" <<'PY' || rig_fail "the replay console published something"
import hashlib, sys
sys.path.insert(0, sys.argv[3])
import rig_lcmlog
key = lambda channel, data: hashlib.sha1(channel.encode() + b"\0" + data).digest()
original = {key(c, d) for _, c, d in rig_lcmlog.read_log(sys.argv[1])}
heard = [(c, key(c, d)) for _, c, d in rig_lcmlog.read_log(sys.argv[2])]
new = sorted({c for c, k in heard if k not in original})
ok = len(heard) > 100 and not new
print(("PASS" if ok else "FAIL") + f": {len(heard)} packets on the replay URL, every one the original's"
      f" (new ones on: {new or 'none'}; no heartbeat or operator_command of the console's)")
sys.exit(0 if ok else 1)
PY

# The window: REPLAY in its title (with the sim time) and banner; the frame kept.
rig_start console_window - "$RIG_CONSOLE" --replay --crane tail --roster "$RIG_ROSTER" --lcm-url "$replay_url" \
  --scenario "$RIG_SCENARIO" --window 1280x720 --window-pos 0,0 --duration-s 4 \
  --screenshot "$w/console_replay.png" --dump-figures "$w/console_replay_figures.txt"
sleep 0.7
rig_start feed_window - "$REPLAY" "$log" --lcm-url "$replay_url" --start 40 --speed 0.5 --duration-s 5 --no-stdin
rig_x_window "REPLAY sim [0-9]+ s - tail crane - operator console" 4 >/dev/null ||
  rig_fail "no window titled 'REPLAY sim T s - tail crane - operator console'"
rig_wait console_window 8 && [[ "${RIG_RC[console_window]}" == 0 ]] ||
  rig_fail "the windowed replay console failed (console_window.log)"
rig_stop feed_window
[[ -s "$w/console_replay.png" ]] || rig_fail "no replay console screenshot"
python3 - "$w/console_replay_figures.txt" <<'PY' || rig_fail "the replay console's frame (console_replay_figures.txt)"
import re, sys
text = open(sys.argv[1]).read()
banner = re.search(r"^banner \| replay \| REPLAY - sim ([0-9.]+) s - a recorded session, read only", text, re.M)
checks = [
    (banner is not None and 40.0 <= float(banner.group(1)) <= 62.0,
     "the REPLAY banner with the replayed sim time" + (f" ({banner.group(1)} s)" if banner else "")),
    ("footer | replay | REPLAY of the tail crane" in text, "the footer says REPLAY"),
    (not re.search(r"NOT CLAIMED|press C|Commands sent|DEAD-MAN", text), "no claim, key or command in the frame"),
]
for ok, what in checks:
    print(("PASS: " if ok else "FAIL: ") + what)
sys.exit(0 if all(ok for ok, _ in checks) else 1)
PY
# 6. The stations' replay (tools/rig_replay_session.py, run_rig.sh --replay): the session folder's
#    log and roster, on the Xvfb screen: six windows titled "replay - ..." (two consoles, three
#    views, the timeline), none overlapping another, each on the screen; exit 0 after its bound.
python3 "$RIG_SRC/tools/rig_replay_session.py" "$w" --build-dir "$RIG_BIN" --start 30 --duration-s 6 \
  --screen 1280x720 >"$w/replay_session.log" 2>&1 &
session_pid=$!
sleep 4.5
python3 - >"$w/replay_session_windows.txt" 2>&1 <<'PY' || rig_fail "the stations' replay windows (replay_session_windows.txt)"
import re, subprocess, sys
ids = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "replay"], capture_output=True, text=True).stdout.split()
wins = []
for wid in ids:
    name = subprocess.run(["xdotool", "getwindowname", wid], capture_output=True, text=True).stdout.strip()
    geo = subprocess.run(["xdotool", "getwindowgeometry", wid], capture_output=True, text=True).stdout
    m = re.search(r"Position: (-?\d+),(-?\d+).*?Geometry: (\d+)x(\d+)", geo, re.S)
    if m and (name.startswith("replay - ") or name.startswith("REPLAY sim")):
        wins.append((name, *map(int, m.groups())))
for w in wins:
    print(w)
ok = len(wins) == 6
overlap = [(a[0], b[0]) for i, a in enumerate(wins) for b in wins[i + 1:]
           if a[1] < b[1] + b[3] and b[1] < a[1] + a[3] and a[2] < b[2] + b[4] and b[2] < a[2] + a[4]]
off = [w[0] for w in wins if w[1] < 0 or w[2] < 0 or w[1] + w[3] > 1280 or w[2] + w[4] > 720]
print(("PASS" if ok and not overlap and not off else "FAIL") +
      f": {len(wins)} replay windows (want 6), overlapping {overlap or 'none'}, off the screen {off or 'none'}")
sys.exit(0 if ok and not overlap and not off else 1)
PY
cat "$w/replay_session_windows.txt"
import -window root "PNG24:$w/replay_session.png" 2>/dev/null || true
wait "$session_pid"
rc=$?
tail -2 "$w/replay_session.log"
((rc == 0)) || rig_fail "rig_replay_session.py exit $rc (replay_session.log)"
rig_finish
