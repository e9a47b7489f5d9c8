#!/usr/bin/env bash
# instructor_station_faults: the faults that act at physics-proc on one station's link, each
# against a number. One private network namespace, a signed session at time scale 1, station-a's
# scripted console drives the main crane's hook (tests/integration/plans/station_faults.yaml);
# the test plays the instructor:
#   sim 5 s    fault latency --crane main --latency 0.3 (the second hoisting step at 7 s)
#   sim 10 s   fault link --crane main --duration 3       (station-a's commands dropped)
#   sim 16 s   fault lmi --crane main --factor 2 --duration 3
#   sim 21 s   fault stuck --crane main --stick slew --value 0.3 --duration 2
#   sim 27 s   fault stall --crane main --duration 1       (the main crane hoists from 26 s)
# From the log: command -> first world state that moves grows by 0.3 s +- 40 ms; the main crane
# is held as link lost within the watchdog (0.5 s) + 0.1 s of the cut and physics counts the
# dropped commands; the published main hook load reads 2.00 x its value before (+- 1 %) while
# the tail's does not change and the LMI state stays as it was; the slew moves only while stuck
# (and stops after it, once the latency and the slew's deceleration have passed); the stall
# stops the hoisting at once and disarms the crane, which stays still until its station re-arms
# it at neutral after the stall (the scripted console sends neutral sticks while not armed), and
# hoists again after that.
# usage: instructor_station_faults.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly PLAN_TIMEOUT_S=60

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init instructor_station_faults "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
plan="$RIG_SRC/tests/integration/plans/station_faults.yaml"
INSTRUCTOR="$RIG_BIN/instructor-console/instructor-console"
rig_make_session "$url"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
rig_start console_a - "$RIG_CONSOLE" --crane main $(rig_id station-a) --lcm-url "$url" --headless \
  --script "$plan" --scenario "$RIG_SCENARIO" --duration-s "$PLAN_TIMEOUT_S" --summary "$w/console_a.json"
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale 1 --summary "$w/physics_summary.json" $(rig_id physics)

instructor() {  # instructor ACTION...: runs instructor-console, output to instructor.log
  echo "+ instructor-console $*" >>"$w/instructor.log"
  "$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" "$@" >>"$w/instructor.log" 2>&1
}
at() { rig_lcmlog wait-sim "$w/session.lcmlog" "$1" --timeout-s 30 >/dev/null || rig_fail "sim never reached $1 s"; }
at 5; instructor fault latency --crane main --latency 0.3 || rig_fail "fault latency was not confirmed"
at 10; instructor fault link --crane main --duration 3 || rig_fail "fault link was not confirmed"
at 16; instructor fault lmi --crane main --factor 2 --duration 3 || rig_fail "fault lmi was not confirmed"
at 21; instructor fault stuck --crane main --stick slew --value 0.3 --duration 2 || rig_fail "fault stuck was not confirmed"
at 27; instructor fault stall --crane main --duration 1 || rig_fail "fault stall was not confirmed"
at 34
rig_stop console_a
rig_stop physics
rig_stop logger
cat "$w/instructor.log"

python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" "$w/physics_summary.json" >"$w/station_check.txt" 2>&1 <<'PY'
import json, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
states, commands, reports, events = [], [], [], []
for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state", "operator_command", "instructor_events", "events"}):
    {"world_state": states, "operator_command": commands, "instructor_events": reports, "events": events}[ch].append((ts, m))
def armed_ts(sim_s):  # the log time of the first world state at or after sim_s
    return next(ts for ts, ws in states if ws["utime"] * 1e-6 >= sim_s)
summary = json.load(open(sys.argv[4]))
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
def sim(ws):
    return ws["utime"] * 1e-6
def response_delay_s(after_sim_s):
    # the first hoisting command after after_sim_s -> the first world state with the rope moving
    w0 = next(ts for ts, ws in states if sim(ws) >= after_sim_s)
    cmd = next((ts for ts, c in commands if ts > w0 and c["station_id"] == "station-a" and c["hoist_up"] > 0.4), None)
    moved = next((ts for ts, ws in states if cmd and ts > cmd and ws["cranes"][0]["rope_rate_m_s"] < -1e-4), None)
    return None if cmd is None or moved is None else (moved - cmd) * 1e-6
d0, d1 = response_delay_s(1.5), response_delay_s(6.5)
check(d0 is not None and d1 is not None, f"both hoisting steps answered: {d0} s, {d1} s")
if d0 is not None and d1 is not None:
    check(abs((d1 - d0) - 0.3) <= 0.04, f"command -> motion {d0 * 1e3:.0f} ms, then {d1 * 1e3:.0f} ms under the 0.3 s latency (+{(d1 - d0) * 1e3:.0f} ms)")
texts = [m["text"] for ts, m in reports]
cut = next((ts for ts, m in reports if "on: link_loss" in m["text"]), None)
held = next((ts for ts, ws in states if cut and ts > cut and ws["cranes"][0]["control_state"] == 3), None)
check(cut is not None and held is not None and (held - cut) * 1e-6 <= 0.6,
      f"main held as link lost {((held or 0) - (cut or 0)) * 1e-3:.0f} ms after the cut (watchdog 500 ms)")
check(summary["commands_dropped_by_link_loss_fault"] > 50, f"{summary['commands_dropped_by_link_loss_fault']} commands dropped")
def window(a, b):
    return [ws for ts, ws in states if a <= sim(ws) < b]
lmi_on = next((sim(m) for ts, m in reports if "on: lmi_sensor" in m["text"]), None)
check(lmi_on is not None, "the LMI sensor fault was taken")
if lmi_on is not None:
    start = float(next(t for t in texts if "on: lmi_sensor" in t).split("from sim ")[1].split(" s")[0])
    before, during = window(start - 1.0, start - 0.05), window(start + 0.1, start + 2.9)
    mean = lambda xs: sum(xs) / len(xs)
    main0, main1 = mean([w["cranes"][0]["hook_load_n"] for w in before]), mean([w["cranes"][0]["hook_load_n"] for w in during])
    tail0, tail1 = mean([w["cranes"][1]["hook_load_n"] for w in before]), mean([w["cranes"][1]["hook_load_n"] for w in during])
    check(abs(main1 / main0 - 2.0) <= 0.02, f"main hook load reads {main1 / 1e3:.1f} kN under the fault, {main0 / 1e3:.1f} kN before (x{main1 / main0:.3f})")
    check(abs(tail1 / tail0 - 1.0) <= 0.01, f"tail hook load unchanged: {tail0 / 1e3:.1f} -> {tail1 / 1e3:.1f} kN")
    check({w["cranes"][0]["lmi_state"] for w in before} == {w["cranes"][0]["lmi_state"] for w in during},
          "the LMI's own state is not changed by the display fault")
    after = window(start + 3.2, start + 4.5)
    check(after and abs(mean([w["cranes"][0]["hook_load_n"] for w in after]) / main0 - 1.0) <= 0.01, "the reading is true again after it")
stuck = next((t for t in texts if "on: stuck_control" in t), None)
check(stuck is not None, "the stuck-control fault was taken")
if stuck:
    start = float(stuck.split("from sim ")[1].split(" s")[0])
    slew = lambda a, b: [w["cranes"][0]["slew_rad"] for w in window(a, b)]
    # After it: the neutral stick still waits out the 0.3 s latency (never cleared), then the slew
    # ramps down at its acceleration limit (about 1.6 s from this rate).
    pre, mid, post = slew(start - 1.5, start - 0.05), slew(start, start + 2.0), slew(start + 4.5, start + 5.5)
    check(pre and max(pre) - min(pre) < 1e-9, "slew still before the stuck control")
    check(mid and max(mid) - min(mid) > 1e-3, f"slew moved {max(mid) - min(mid):.4f} rad while the stick was stuck at 0.3")
    check(post and max(post) - min(post) < 1e-9, "slew still again after the fault")
stall = next((t for t in texts if "on: engine_stall" in t), None)
check(stall is not None, "the engine stall was taken")
if stall:
    start = float(stall.split("from sim ")[1].split(" s")[0])
    rate = lambda a, b: [abs(w["cranes"][0]["rope_rate_m_s"]) for w in window(a, b)]
    armed = next((sim(m) for ts, m in events if sim(m) > start and m["text"] == "main armed by station-a"), None)
    before, during, restarted = rate(start - 0.4, start - 0.1), rate(start + 0.05, start + 1.0), rate(31.7, 32.0)
    check(before and min(before) > 0.01, "the main crane hoisted before the stall")
    check(during and max(during) == 0.0, "every motion stopped while stalled")
    check(armed is not None and armed >= start + 1.0, f"re-armed at sim {armed} s, after the stall ended at {start + 1.0:.2f} s")
    if armed is not None:
        still = rate(start + 0.05, armed)
        check(still and max(still) == 0.0, "no motion from the stall until the re-arm")
        last = [c for ts, c in commands if c["station_id"] == "station-a" and ts <= armed_ts(armed)][-1:]
        check(last and all(abs(last[0][k]) < 0.05 for k in ("travel_forward", "slew_left", "boom_up", "hoist_up")),
              "the restart came with the controls at neutral (the console's re-arm)")
    check(restarted and min(restarted) > 0.01, "hoisting again after the restart")
sys.exit(1 if fails else 0)
PY
status=$?
cat "$w/station_check.txt"
((status == 0)) || rig_fail "station fault checks failed (station_check.txt)"
rig_finish
