#!/usr/bin/env bash
# networked_lift: the scripted 120 t tailing lift with every process on its own host of a
# private three-host LAN (tools/netns/lan.sh: namespaces joined by a bridge, LCM over
# udpm://239.255.76.67:7667?ttl=1), as the rig runs on separate station machines:
#   rig-phys   physics-proc (time scale 12) + lcm-logger
#   rig-sta-a  operator-console main (station-a, scripted) + render-proc (live, headless,
#              one orbit screenshot at sim t = 250 s: the vessel hangs vertical from the main
#              crane after the tail let go, before the slew)
#   rig-sta-b  operator-console tail (station-b, scripted)
# Proves: the lift completes over the network (physics summary lift_ended, final tilt within
# 2 deg of 90, set-down error < 0.2 m, exploded false, tail released); the live screenshot shows
# the vessel vertical (orange pixels of render/palette.h, bounding box at least twice as tall as
# wide); the log recorded on the physics host holds every channel, operator_command from both
# stations and heartbeats from physics-proc, both consoles and render-proc.
# usage: networked_lift.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip (not root / no namespaces).
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly TIME_SCALE=12
readonly SHOT_AT_S=250        # sim s: tail released at ~235 s, slew starts at ~262 s
readonly LIFT_TIMEOUT_S=180   # wall; the lift takes ~37 s at time scale 12

rig_require_root
rig_init networked_lift "$1"
rig_lan_up
url="$RIG_URL_LAN"
w="$RIG_WORK"
rig_make_session "$url"

rig_start logger rig-phys lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
rig_start console_a rig-sta-a "$RIG_CONSOLE" --crane main $(rig_id station-a) --lcm-url "$url" \
  --headless --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s "$LIFT_TIMEOUT_S" \
  --summary "$w/console_station-a.json"
rig_start render_a rig-sta-a "$RIG_RENDER" $(rig_id render-station-a) --lcm-url "$url" --headless --camera orbit \
  --screenshot "$w/shot_vertical.png" --at "$SHOT_AT_S" --timeout-s "$LIFT_TIMEOUT_S"
rig_start console_b rig-sta-b "$RIG_CONSOLE" --crane tail $(rig_id station-b) --lcm-url "$url" \
  --headless --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s "$LIFT_TIMEOUT_S" \
  --summary "$w/console_station-b.json"
rig_start_physics_last physics rig-phys "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale "$TIME_SCALE" --end-after-set-down-s 1 --watchdog-ms 500 \
  --summary "$w/physics_summary.json" $(rig_id physics)

t0=$(date +%s.%N)
rig_wait_lift physics "$LIFT_TIMEOUT_S" console_a console_b || rig_stop physics
rig_note "lift wall time (physics-proc start to end): $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f s", b - a }')"
# The consoles end when their plans end (exit 0), which may be just before or just after
# physics-proc ends the lift; without world states a plan waits for ever, so consoles still
# running 3 s after physics-proc are stopped (exit 5, plan unfinished) -- see rig_check_console.
rig_wait render_a 10 || { rig_fail "render-proc still running after the lift"; rig_stop render_a; }
for name in console_a console_b; do rig_wait "$name" 3 || rig_stop "$name"; done
rig_stop logger

rig_check_lift_completed "$w/physics_summary.json"
rig_check "physics-proc exit status 0" "${RIG_RC[physics]} == 0"
rig_check_console station-a "${RIG_RC[console_a]}" "$w/console_station-a.json"
rig_check_console station-b "${RIG_RC[console_b]}" "$w/console_station-b.json"
rig_check "render-proc took its live screenshot (exit 0)" "${RIG_RC[render_a]} == 0"

if [[ -s "$w/shot_vertical.png" ]]; then
  box="$(python3 "$RIG_SRC/tests/integration/png_vessel.py" "$w/shot_vertical.png" --expect vertical)"
  echo "  vessel in the screenshot: $box"
  echo "$box" >"$w/shot_vertical.json"
  rig_check "screenshot shows the vessel (>= 200 orange pixels)" 's["orange_pixels"] >= 200' "$w/shot_vertical.json"
  rig_check "vessel vertical: box at least twice as tall as wide" 's["height"] >= 2 * s["width"]' "$w/shot_vertical.json"
else
  rig_fail "no screenshot $w/shot_vertical.png"
fi

rig_lcmlog summary "$w/session.lcmlog" >"$w/log_summary.json"
python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print("  log:", json.dumps({k: s[k] for k in ("valid", "heartbeats", "command_stations", "wall_span_s")}))' "$w/log_summary.json"
for channel in world_state scene_description operator_command events heartbeat; do
  rig_check "log holds valid $channel messages" "s['valid'].get('$channel', 0) > 0" "$w/log_summary.json"
done
for station in station-a station-b; do
  rig_check "log holds operator_command from $station" "s['command_stations'].get('$station', 0) > 0" "$w/log_summary.json"
done
for sender in physics-proc/physics operator-console/station-a operator-console/station-b; do
  rig_check "log holds heartbeats of $sender" "s['heartbeats'].get('$sender', 0) > 0" "$w/log_summary.json"
done
# World states come at a regular period of steps (60 Hz of wall time: 200 steps at time scale
# 12): the renderers' interpolation and the replays' seek detection count on it.
python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" >"$w/state_gaps.json" 2>&1 <<'PY'
import json, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
steps = sorted(m["step"] for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state"})
               if m["run_state"] == 0 and m["epoch"] == 0)
gaps = sorted(b - a for a, b in zip(steps, steps[1:]))
print(json.dumps({"states": len(steps), "gap_min": gaps[0] if gaps else 0, "gap_max": gaps[-1] if gaps else 0}))
PY
echo "  world-state gaps (steps): $(cat "$w/state_gaps.json")"
rig_check "world states every 200 steps, none in between (60 Hz of wall time at time scale 12)" \
  's["states"] > 1000 and s["gap_min"] == 200 and s["gap_max"] == 200' "$w/state_gaps.json"
# render-proc has no station flag: its heartbeat carries the host name.
rig_check "log holds heartbeats of render-proc" \
  "any(k.startswith('render-proc/') for k in s['heartbeats'])" "$w/log_summary.json"
rig_finish
