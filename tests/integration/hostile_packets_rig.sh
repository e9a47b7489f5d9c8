#!/usr/bin/env bash
# hostile_packets_rig: the whole rig, started by tools/rig_launcher.py (scripted lift, time
# scale 12, headless, replay screenshots at the end), runs in a private network namespace while
# hostile-sender floods every rig channel with malformed packets (the corpus of
# libs/transport/testing: bad counts and lengths, truncations, wrong fingerprints, garbage,
# oversize packets, NaN poses, out-of-range commands), ROUNDS rounds of COUNT_PER_KIND per kind.
# Proves: no process crashes or stalls (after every round physics-proc, both consoles and the
# logger are still running; heartbeats of physics-proc and both consoles go on after the flood;
# no gap of a second or more between logged world states), the lift still completes (physics
# summary as in networked_lift, launcher exit 0), every receiver counted rejections (physics
# summary rejected_packets > 0, each console's summary rejected_packets > 0), and render-proc
# replays the log, hostile packets included, into a screenshot that shows the vessel vertical.
# usage: hostile_packets_rig.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip (not root / no namespace).
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly ROUNDS=6
readonly COUNT_PER_KIND=4     # ~2,450 packets per round on the six channels
readonly FLOOD_FROM_SIM_S=10
readonly LAUNCHER_TIMEOUT_S=200

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init hostile_packets_rig "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
out="$w/session"

# The launcher joins this namespace (--lcm-url) instead of making its own.
rig_start launcher - python3 "$RIG_SRC/tools/rig_launcher.py" --lcm-url "$url" --headless \
  --time-scale 12 --build-dir "$RIG_BIN" --out "$out" --timeout-s "$LAUNCHER_TIMEOUT_S" --plan "$RIG_PLAN"

children_of() {  # process names (comm) of the launcher's children
  local pid
  for pid in $(cat /proc/"${RIG_PID[launcher]}"/task/*/children 2>/dev/null); do
    cat "/proc/$pid/comm" 2>/dev/null
  done | sort | tr '\n' ' '
}

rig_lcmlog wait-sim "$out/session.lcmlog" "$FLOOD_FROM_SIM_S" --timeout-s 40 ||
  rig_fail "sim never reached $FLOOD_FROM_SIM_S s"
sent=0
for ((round = 1; round <= ROUNDS; round++)); do
  rig_start "hostile_$round" - "$RIG_HOSTILE" --lcm-url "$url" --count-per-kind "$COUNT_PER_KIND" --seed "$round"
  if rig_wait "hostile_$round" 60; then
    n=$(sed -n 's/^TOTAL=//p' "$w/hostile_$round.log")
    sent=$((sent + ${n:-0}))
    [[ "${RIG_RC[hostile_$round]}" == 0 ]] || rig_fail "hostile-sender round $round exited ${RIG_RC[hostile_$round]}"
  else
    rig_fail "hostile-sender round $round did not end"
    rig_stop "hostile_$round"
  fi
  alive="$(children_of)"
  rig_note "after round $round ($sent packets so far) the launcher's children are: $alive"
  for proc in physics-proc lcm-logger; do
    [[ " $alive " == *" $proc "* ]] || rig_fail "$proc is gone after round $round"
  done
  [[ "$(grep -o operator-consol <<<"$alive" | wc -l)" -eq 2 ]] || rig_fail "a console is gone after round $round"
  sleep 2
done
flood_end_us=$(rig_now_us)
rig_note "flood over: $sent hostile packets in $ROUNDS rounds"

if ! rig_wait launcher "$LAUNCHER_TIMEOUT_S"; then
  rig_fail "launcher still running"
  rig_stop launcher 15
fi
tail -n 12 "$w/launcher.log" | sed 's/^/  launcher: /'

rig_check "launcher exit 0 (lift ended, not exploded)" "${RIG_RC[launcher]} == 0"
s="$out/physics_summary.json"
rig_check_lift_completed "$s"
rig_check "physics-proc rejected hostile packets (rejected_packets > 0)" 's["rejected_packets"] > 0' "$s"
for station in station-a station-b; do
  c="$out/console_$station.json"
  rc=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["children"]["console_" + sys.argv[2]])' \
    "$out/launcher_summary.json" "$station")
  rig_check_console "$station" "$rc" "$c"
  rig_check "$station console rejected hostile packets (rejected_packets > 0)" 's["rejected_packets"] > 0' "$c"
done
rig_check "both render-procs took their live screenshots through the flood (exit 0)" \
  's["children"]["render_station-a"] == 0 and s["children"]["render_station-b"] == 0' "$out/launcher_summary.json"

python3 - "$RIG_SRC/tools" "$out/session.lcmlog" "$flood_end_us" >"$w/log_checks.json" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog as r
d = r.Decoder()
flood_end_us = int(sys.argv[3])
last_hb, world_gap, prev_world, invalid = {}, 0.0, None, 0
for utime, channel, data in r.read_log(sys.argv[2]):
    m = d.decode_channel(channel, data)
    if m is None:
        invalid += 1
        continue
    if channel == "heartbeat":
        last_hb[f"{m['process']}/{m['station_id']}"] = utime
    elif channel == "world_state" and m["step"] > 0:
        if prev_world is not None:
            world_gap = max(world_gap, (utime - prev_world) * 1e-6)
        prev_world = utime
print(json.dumps({"invalid_packets_in_log": invalid, "max_world_state_gap_s": world_gap,
                  "heartbeat_after_flood_s": {k: (v - flood_end_us) * 1e-6 for k, v in last_hb.items()}}))
PY
echo "  log: $(cat "$w/log_checks.json")"
rig_check "the log holds the hostile packets (undecodable events)" 's["invalid_packets_in_log"] > 0' "$w/log_checks.json"
rig_check "no stall: world states never paused for 1 s or more" 's["max_world_state_gap_s"] < 1.0' "$w/log_checks.json"
for sender in physics-proc/physics operator-console/station-a operator-console/station-b; do
  rig_check "$sender heartbeats went on after the flood" \
    "s['heartbeat_after_flood_s'].get('$sender', -1) > 0" "$w/log_checks.json"
done

# Replay screenshots from the log with the hostile packets in it.
shot="$(python3 -c 'import json,sys; t=json.load(open(sys.argv[1]))["before_slew"]; print(f"shot_orbit_{t:.0f}.png" if t else "")' \
  "$out/timeline.json" 2>/dev/null)"
if [[ -n "$shot" && -s "$out/$shot" ]]; then
  python3 "$RIG_SRC/tests/integration/png_vessel.py" "$out/$shot" --expect vertical >"$w/shot.json"
  echo "  replay screenshot: $(cat "$w/shot.json")"
  rig_check "replay screenshot before the slew shows the vessel vertical" 's["ok"]' "$w/shot.json"
else
  rig_fail "no replay screenshot before the slew in $out (timeline: $(cat "$out/timeline.json" 2>/dev/null))"
fi
rig_finish
