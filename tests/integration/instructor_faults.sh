#!/usr/bin/env bash
# instructor_faults: faults from the instructor act in the physics, and only the instructor and
# the log hear of them. One private network namespace, a signed session, time scale 4, nobody at
# the consoles (both cranes unclaimed, their brakes holding). The test plays the instructor:
#   sim 3 s   fault slip --crane main --speed 0.05 --duration 8   (physics confirms "fault 0 on")
#   then      fault wind --gust 5 --gust-length 10 --period 5     (refused: gusts overlap)
#   then      fault settle --crane tail --tilt 1 --ramp 2          (taken)
#   sim 14 s  fault-off settle --crane tail
# From the log: the main rope pays out at 0.05 m/s +- 10 % while the slip acts and is still
# before and after it; the tail's rope never moves; the tail's boom tip moves sideways by the
# tilt's geometry (1 deg about world x through its base: h sin(1 deg)); every action and the
# refusal are on instructor_events, signed by physics; the trainees' events channel has none.
# usage: instructor_faults.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init instructor_faults "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
INSTRUCTOR="$RIG_BIN/instructor-console/instructor-console"
rig_make_session "$url"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale 4 --summary "$w/physics_summary.json" $(rig_id physics)

instructor() {  # instructor ACTION...: runs instructor-console, output to instructor.log
  echo "+ instructor-console $*" >>"$w/instructor.log"
  "$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" "$@" >>"$w/instructor.log" 2>&1
}
rig_lcmlog wait-sim "$w/session.lcmlog" 3 --timeout-s 30 || rig_fail "sim never reached 3 s"
instructor fault slip --crane main --speed 0.05 --duration 8 || rig_fail "fault slip was not confirmed"
if instructor fault wind --gust 5 --gust-length 10 --period 5; then
  rig_fail "a wind fault whose gusts overlap was confirmed, not refused"
fi
grep -q "physics-proc refused it: \[seq [0-9]*\] fault refused: fault wind: gust period_s" "$w/instructor.log" ||
  rig_fail "the refusal does not reach the instructor's terminal with its reason"
instructor fault settle --crane tail --tilt 1 --ramp 2 || rig_fail "fault settle was not confirmed"
rig_lcmlog wait-sim "$w/session.lcmlog" 14 --timeout-s 30 || rig_fail "sim never reached 14 s"
instructor fault-off settle --crane tail || rig_fail "fault-off settle was not confirmed"
rig_lcmlog wait-sim "$w/session.lcmlog" 16 --timeout-s 20 || rig_fail "sim never reached 16 s"
rig_stop physics
rig_stop logger

python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" >"$w/faults_check.txt" 2>&1 <<'PY'
import math, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
states, trainee_events, instructor_events = [], [], []
for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state", "events", "instructor_events"}):
    {"world_state": states, "events": trainee_events, "instructor_events": instructor_events}[ch].append(m)
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
texts = [e["text"].split("] ", 1)[-1] for e in instructor_events]  # after the "[seq N]" tag
on = next((e for e, t in zip(instructor_events, texts) if t.startswith("fault 0 on: hoist_brake_slip")), None)
check(on is not None, "physics reports the slip fault on instructor_events: " + (on["text"] if on else str(texts)))
check(all(e["text"].startswith("[seq ") for e in instructor_events
          if ", automatic" not in e["text"] and not e["text"].startswith(("assessment at sim", "faults:"))),
      "every report of an action carries its sequence first (physics' own snapshots, assessments and fault status have none)")
status = [e["text"] for e in instructor_events if e["text"].startswith("faults:")]
check(any("hoist_brake_slip main, 0.050 m/s ON" in s for s in status),
      "the fault status shows the slip acting: " + str(status[:3]))
check(any(t.startswith("fault refused: fault wind: gust period_s") for t in texts), "the overlapping gusts were refused")
check(any(t.startswith("fault 1 on: ground_settlement") for t in texts), "the settlement fault was taken")
check(any(t.startswith("faults off: 1 ground_settlement") for t in texts), "fault-off cleared it")
check(not any("fault" in e["text"] for e in trainee_events), "the trainees' events channel says nothing of faults")
t_on = on["utime"] * 1e-6 if on else 0.0
def at(t):
    return min(states, key=lambda s: abs(s["utime"] * 1e-6 - t))
def rope(s, i):
    return s["cranes"][i]["rope_length_m"]
a, b = at(t_on + 1.0), at(t_on + 7.0)
speed = (rope(b, 0) - rope(a, 0)) / ((b["utime"] - a["utime"]) * 1e-6)
check(abs(speed - 0.05) <= 0.005, f"main rope paid out at {speed:.4f} m/s while slipping (0.05 +- 10 %)")
before = [rope(s, 0) for s in states if s["utime"] * 1e-6 < t_on - 0.1]
after = [rope(s, 0) for s in states if s["utime"] * 1e-6 > t_on + 8.2]
check(before and max(before) - min(before) < 1e-6, "main rope still before the fault")
check(after and max(after) - min(after) < 1e-6, f"main rope still after it ended ({len(after)} states)")
tail = [rope(s, 1) for s in states]
check(max(tail) - min(tail) < 1e-6, "tail rope never moved")
first, last = states[0]["cranes"][1], states[-1]["cranes"][1]
h = first["boom_tip_world_m"][2] - first["base_world_m"][2]
dy = last["boom_tip_world_m"][1] - first["boom_tip_world_m"][1]
expected = -h * math.sin(math.radians(1.0))
check(abs(dy - expected) < 0.01, f"tail tip moved {dy:.3f} m sideways for a 1 deg settlement (h sin 1 deg = {expected:.3f} m)")
sys.exit(1 if fails else 0)
PY
status=$?
cat "$w/faults_check.txt"
((status == 0)) || rig_fail "fault checks failed (faults_check.txt)"
rig_finish
