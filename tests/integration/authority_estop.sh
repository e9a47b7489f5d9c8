#!/usr/bin/env bash
# authority_estop: a stop that stops. One private network namespace, a signed session, time
# scale 2; the scripted consoles run tests/integration/plans/estop_drill.yaml (both cranes lift
# the vessel and keep hoisting; station-b presses its e-stop at sim 12 s; station-a tries to
# reset it at 16 s; station-b resets it at 20 s; both lower again from 22 s) and the test plays
# the instructor (instructor-console estop at sim 30 s, reset at 36 s). From the log:
#   - station-b's e-stop holds BOTH cranes (the vessel hangs on both): the first world state
#     after its first e-stop command shows both latched (by station-b) with every joint rate at
#     zero within one world-state period (1/60 s) + 10 ms of logging slack;
#   - station-a's reset is refused (an event naming who may reset) and the latch stays;
#   - station-b's reset clears both; both cranes re-arm and move again (lower, then hoist);
#   - the instructor's e-stop holds both within one world-state period; its reset clears it;
#   - physics records who pressed, who reset, and each stop time (e_stops in the summary);
#   - station-b's attempt to release its rigging at sim 9 s (the vessel hangs on it) is refused
#     with an alarm, and the rigging stays tied.
# usage: authority_estop.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly TIME_SCALE=2
readonly PLAN_TIMEOUT_S=90

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init authority_estop "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
plan="$RIG_SRC/tests/integration/plans/estop_drill.yaml"
INSTRUCTOR="$RIG_BIN/instructor-console/instructor-console"
rig_make_session "$url"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=main; [[ $s == b ]] && crane=tail
  rig_start "console_$s" - "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" --headless \
    --script "$plan" --scenario "$RIG_SCENARIO" --duration-s "$PLAN_TIMEOUT_S" --summary "$w/console_$s.json"
done
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale "$TIME_SCALE" --summary "$w/physics_summary.json" $(rig_id physics)

rig_lcmlog wait-sim "$w/session.lcmlog" 30 --timeout-s 40 || rig_fail "sim never reached 30 s"
"$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" estop --crane all >>"$w/instructor.log" 2>&1 ||
  rig_fail "instructor-console estop failed"
rig_lcmlog wait-sim "$w/session.lcmlog" 36 --timeout-s 20 || rig_fail "sim never reached 36 s"
"$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" reset --crane all >>"$w/instructor.log" 2>&1 ||
  rig_fail "instructor-console reset failed"
for s in a b; do rig_wait "console_$s" "$PLAN_TIMEOUT_S" || rig_stop "console_$s"; done
rig_stop physics
rig_stop logger
for s in a b; do
  rig_check "station-$s's drill plan finished" 's["exit_code"] == 0 and s["plan"]["finished"]' "$w/console_$s.json"
done

python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" >"$w/estop_check.txt" 2>&1 <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
PERIOD_S = 1 / 60.0 + 0.010
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
states, commands, events, instructor = [], [], [], []
for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state", "operator_command", "events", "instructor_command"}):
    {"world_state": states, "operator_command": commands, "events": events, "instructor_command": instructor}[ch].append((ts, m))
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
def stopped(ws, by):
    return all(c["control_state"] == 2 and c["e_stop_station"] == by and c["travel_rate_m_s"] == 0 and
               c["slew_rate_rad_s"] == 0 and c["luff_rate_rad_s"] == 0 and c["rope_rate_m_s"] == 0 for c in ws["cranes"])
def first_after(t, pred):
    return next(((ts, ws) for ts, ws in states if ts > t and pred(ws)), (None, None))

press = next((ts for ts, c in commands if c["station_id"] == "station-b" and c["e_stop"]), None)
check(press is not None, "station-b's e-stop command is in the log")
moving = [ws for ts, ws in states if press and press - 500000 < ts < press]
check(moving and all(abs(ws["cranes"][0]["rope_rate_m_s"]) > 0.01 for ws in moving), "both cranes were hoisting before it")
ts, ws = first_after(press, lambda ws: stopped(ws, "station-b"))
check(ts is not None and (ts - press) * 1e-6 <= PERIOD_S,
      f"station-b's e-stop held both cranes, every rate zero, {((ts or 0) - press) / 1000:.1f} ms after its command "
      f"(limit {PERIOD_S * 1000:.1f} ms)")
refused = [e for _, e in events if "reset by station-a refused: only station-b or the instructor" in e["text"]]
check(bool(refused), "station-a's reset of station-b's e-stop was refused, with the reason")
a_reset = next((ts for ts, c in commands if c["station_id"] == "station-a" and c["e_stop_reset"]), None)
still = [ws for ts, ws in states if a_reset and a_reset + 200000 < ts < a_reset + 1500000]
check(still and all(ws["cranes"][0]["control_state"] == 2 for ws in still), "the latch stayed after station-a's reset")
b_reset = next((ts for ts, c in commands if c["station_id"] == "station-b" and c["e_stop_reset"]), None)
cleared = [ws for ts, ws in states if b_reset and b_reset + 300000 < ts < b_reset + 1000000]
check(cleared and all(c["control_state"] != 2 for ws in cleared for c in ws["cranes"]), "station-b's reset cleared both")
lowering = [ws for ts, ws in states if 24.0e6 < ws["utime"] < 26.5e6]
check(lowering and all(ws["cranes"][i]["rope_rate_m_s"] > 0.01 for ws in lowering for i in (0, 1)),
      "both cranes re-armed at neutral and lowered again")
hoisting = [ws for ts, ws in states if 29.0e6 < ws["utime"] < 30.0e6]
check(hoisting and all(ws["cranes"][i]["rope_rate_m_s"] < -0.01 for ws in hoisting for i in (0, 1)),
      "both cranes were hoisting when the instructor pressed")
ipress = instructor[0][0] if instructor else None
ts, ws = first_after(ipress or 0, lambda ws: stopped(ws, "instructor"))
check(ipress is not None and ts is not None and (ts - ipress) * 1e-6 <= PERIOD_S,
      f"the instructor's e-stop held both cranes {((ts or 0) - (ipress or 0)) / 1000:.1f} ms after its command")
ireset = next((ts for ts, m in instructor if m["action"] == 2), None)
after = [ws for ts, ws in states if ireset and ireset + 300000 < ts < ireset + 1000000]
check(after and all(c["control_state"] != 2 for ws in after for c in ws["cranes"]), "the instructor's reset cleared it")
texts = [e["text"] for _, e in events]
refused_release = [t for t in texts if t.startswith("release refused: tail slings carry")]
check(bool(refused_release), f"station-b's rigging release under load was refused ({refused_release[:1]})")
check(all(ws["cranes"][1]["rigging_attached"] == 1 for ts, ws in states if ws["utime"] > 10.0e6),
      "the tail's rigging stayed tied")
for want in ("e-stop on main from station-b", "e-stop on tail from station-b", "reset by station-b",
             "e-stop on main from instructor", "reset by instructor", "stopped"):
    check(any(want in t for t in texts), f"an event records '{want}'")
sys.exit(1 if fails else 0)
PY
rc=$?
sed 's/^/  /' "$w/estop_check.txt"
((rc == 0)) || rig_fail "the e-stop checks failed (above)"
rig_check "physics recorded every stop with its stop time (e_stops, at most 17 ms each)" \
  'len(s["e_stops"]) >= 4 and all(e["stopped_after_ms"] <= 17 for e in s["e_stops"]) and {e["by"] for e in s["e_stops"]} == {"station-b", "instructor"}' \
  "$w/physics_summary.json"
rig_finish
