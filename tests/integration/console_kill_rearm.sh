#!/usr/bin/env bash
# console_kill_rearm: a station dies mid-lift, physics holds its crane within the watchdog, a
# restarted console takes the crane back and finishes the lift; an intruding station is refused.
# All processes in one private network namespace (tools/netns/run_private.sh), time scale 8:
#   1. physics-proc + lcm-logger + scripted consoles main (station-a) and tail (station-b).
#   2. Once the main hoist runs (sim 30 s), station-c (in the roster as a second operator of the
#      main crane) starts a scripted console for it for 4 s while station-a owns it: physics must
#      reject it (commands_rejected.not_owner
#      > 0) and the main crane's owner_station must never be station-c (world states in the log).
#   3. At sim 100 s (mid main hoist) station-a's console is killed with SIGKILL (no goodbye).
#      From the log: the wall time from station-a's last operator_command to the first world_state
#      with the main crane held (control_state not 0) must be at most the watchdog (0.5 s of wall
#      time or 1 s of simulated time, whichever comes first: 0.125 s of wall time at time scale 8)
#      + 16.7 ms (one world-state period at 60 Hz) + 10 ms (physics-proc waits for traffic in
#      slices of <= 5 ms, and the two log timestamps are taken by lcm-logger, after LCM delivery).
#      The physics summary must count the loss (link_losses >= 1, last_link_loss_detect_s in
#      [0.125, 0.175]) and the log
#      must hold exactly one "link to station-a lost" event before the restart.
#   4. 2 s later station-a's console restarts with configs/plans/tailing_lift_resume_main.yaml
#      (the main crane's steps from the big hoist on): it re-claims and re-arms the crane and the
#      lift must complete as in networked_lift (lift_ended, tilt, set-down error, tail released).
# usage: console_kill_rearm.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip (not root / no namespace).
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly TIME_SCALE=8
readonly INTRUDER_AT_SIM_S=30
readonly KILL_AT_SIM_S=100
readonly RESTART_AFTER_S=2
readonly LIFT_TIMEOUT_S=180
readonly WATCHDOG_S=0.125       # min(0.5 s wall, 1.0 s sim / time scale 8)
readonly HOLD_LIMIT_S=0.1517    # 0.125 watchdog + 0.0167 world-state period + 0.010 loop / logging

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init console_kill_rearm "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
rig_make_session "$url" station-c:operator:main  # a second operator roster-entitled to main

console() {  # console NAME CRANE STATION PLAN DURATION_S
  rig_start "$1" - "$RIG_CONSOLE" --crane "$2" $(rig_id "$3") --lcm-url "$url" --headless \
    --script "$4" --scenario "$RIG_SCENARIO" --duration-s "$5" --summary "$w/$1.json"
}

# Logger and consoles first, physics last: both consoles must see the first world states (see
# rig_start_physics_last in lib.sh).
rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
console console_a main station-a "$RIG_PLAN" "$LIFT_TIMEOUT_S"
console console_b tail station-b "$RIG_PLAN" "$LIFT_TIMEOUT_S"
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale "$TIME_SCALE" --end-after-set-down-s 1 --watchdog-ms 500 --watchdog-sim-ms 1000 \
  --summary "$w/physics_summary.json" $(rig_id physics)
t0=$(date +%s.%N)

# 2. The intruder.
rig_lcmlog wait-sim "$w/session.lcmlog" "$INTRUDER_AT_SIM_S" --timeout-s 30 || rig_fail "sim never reached $INTRUDER_AT_SIM_S s"
console console_c main station-c "$RIG_PLAN" 4
rig_wait console_c 15 || { rig_fail "station-c console did not end after its 4 s"; rig_stop console_c; }

# 3. The kill.
rig_lcmlog wait-sim "$w/session.lcmlog" "$KILL_AT_SIM_S" --timeout-s 30 || rig_fail "sim never reached $KILL_AT_SIM_S s"
kill_us=$(rig_now_us)
rig_kill9 console_a
rig_note "killed station-a's console (SIGKILL) at wall $kill_us us"
sleep "$RESTART_AFTER_S"

# 4. The restart.
restart_us=$(rig_now_us)
console console_a2 main station-a "$RIG_RESUME_PLAN" "$LIFT_TIMEOUT_S"
rig_wait_lift physics "$LIFT_TIMEOUT_S" console_a2 console_b || rig_stop physics
rig_note "lift wall time (physics-proc start to end): $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f s", b - a }')"
for name in console_a2 console_b; do rig_wait "$name" 3 || rig_stop "$name"; done
rig_stop logger

# --- checks
s="$w/physics_summary.json"
rig_check_lift_completed "$s"
rig_check "physics-proc counted the intruder: commands_rejected.not_owner > 0" \
  's["commands_rejected"]["not_owner"] > 0' "$s"
rig_check "physics-proc counted the link loss: link_losses >= 1" 's["link_losses"] >= 1' "$s"
rig_check "watchdog detected it within 0.115..0.175 s (1 s of sim time at 8x, steps run in batches) of the last command" \
  '0.115 <= s["last_link_loss_detect_s"] <= 0.175' "$s"
rig_check_console station-a "${RIG_RC[console_a2]}" "$w/console_a2.json" "$RIG_RESUME_PLAN"
rig_check_console station-b "${RIG_RC[console_b]}" "$w/console_b.json"
rig_check "station-c's console ran (sent commands) and exited without a crash" \
  's["commands_sent"] > 0 and s["exit_code"] in (0, 5)' "$w/console_c.json"

rig_lcmlog hold-latency "$w/session.lcmlog" --station station-a --crane-index 0 --before-us "$restart_us" \
  >"$w/hold.json"
python3 - "$w/hold.json" "$kill_us" <<'PY'
import json, sys
h = json.load(open(sys.argv[1]))
kill_us = int(sys.argv[2])
if h.get("held_us"):
    print(f"  hold: last station-a command -> main held {h['latency_s'] * 1000:.1f} ms "
          f"(kill -> held {(h['held_us'] - kill_us) / 1000:.1f} ms, last command "
          f"{(kill_us - h['last_command_us']) / 1000:.1f} ms before the kill), held at sim {h['held_sim_s']:.2f} s")
else:
    print(f"  hold: {h}")
PY
rig_check "main crane held within $HOLD_LIMIT_S s of station-a's last command" \
  "s.get('latency_s') is not None and s['latency_s'] <= $HOLD_LIMIT_S" "$w/hold.json"
rig_check "kill happened during the main hoist (sim 20..200 s)" \
  "s.get('held_sim_s') is not None and 20 < s['held_sim_s'] < 200" "$w/hold.json"

# Owners of the main crane and the link-loss events, from the log.
python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$restart_us" >"$w/log_checks.json" <<'PY'
import collections, json, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog as r
d = r.Decoder()
restart_us = int(sys.argv[3])
owners = collections.Counter()
losses_before_restart = []
owner_after_restart = collections.Counter()
for utime, channel, m in r.messages(sys.argv[2], d, {"world_state", "events"}):
    if channel == "world_state":
        for c in m["cranes"]:
            if c["crane_index"] == 0:
                owners[c["owner_station"]] += 1
                if utime > restart_us:
                    owner_after_restart[c["owner_station"]] += 1
    elif m["code"] == 5 and "station-a" in m["text"] and utime < restart_us:
        losses_before_restart.append(m["text"])
print(json.dumps({"main_owners": owners, "main_owners_after_restart": owner_after_restart,
                  "station_a_losses_before_restart": losses_before_restart}))
PY
echo "  log: $(cat "$w/log_checks.json")"
rig_check "main crane never owned by station-c (owner_station in world states)" \
  'set(s["main_owners"]) <= {"", "station-a"}' "$w/log_checks.json"
rig_check "exactly one 'link to station-a lost' event before the restart" \
  'len(s["station_a_losses_before_restart"]) == 1' "$w/log_checks.json"
rig_check "restarted station-a owned the main crane again" \
  's["main_owners_after_restart"].get("station-a", 0) > 0' "$w/log_checks.json"
rig_finish
