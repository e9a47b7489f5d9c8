#!/usr/bin/env bash
# instructor_lesson: a lesson script run end to end on the four-host LAN (tools/netns/lan.sh),
# the instructor on a host of its own:
#   rig-phys   physics-proc (time scale 8) + lcm-logger
#   rig-sta-a  operator-console main (station-a, scripted tailing lift)
#   rig-sta-b  operator-console tail (station-b, scripted)
#   rig-inst   instructor-console lesson configs/lessons/gusts_link_backtrack.yaml
# The lesson: snapshot at sim 5 s, gusting wind at 12 s, a 4 s link loss of station-b once the
# vessel has tilted 10 deg, a backtrack to the snapshot 8 s later, the wind again.
# From the lesson's output and the log: every step confirmed in order; the tail crane held as
# link lost within the sim watchdog (1 s) + 0.2 s of the cut, and physics counted the dropped
# commands; the backtrack starts epoch 1 at the snapshot's step; the journal holds each action;
# physics-proc --resimulate re-runs the whole two-station session from the journal: identical,
# with the live final state hash.
# usage: instructor_lesson.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip (not root / no namespaces).
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly TIME_SCALE=8
readonly RUN_TIMEOUT_S=120

rig_require_root
rig_init instructor_lesson "$1"
rig_lan_up
url="$RIG_URL_LAN"
w="$RIG_WORK"
lesson="$RIG_SRC/configs/lessons/gusts_link_backtrack.yaml"
INSTRUCTOR="$RIG_BIN/instructor-console/instructor-console"
rig_make_session "$url"

rig_start logger rig-phys lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=main; [[ $s == b ]] && crane=tail
  rig_start "console_$s" "rig-sta-$s" "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" \
    --headless --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s "$RUN_TIMEOUT_S" \
    --summary "$w/console_station-$s.json"
done
rig_start instructor rig-inst "$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" lesson "$lesson"
rig_start_physics_last physics rig-phys "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale "$TIME_SCALE" --summary "$w/physics_summary.json" $(rig_id physics)

rig_wait instructor "$RUN_TIMEOUT_S" || { rig_fail "the lesson did not end"; rig_stop instructor; }
cat "$w/instructor.log"
rig_check "the lesson ran to its end (instructor-console exit 0)" "${RIG_RC[instructor]} == 0"
steps=$(grep -c "^instructor-console: lesson step [0-9]/5 at sim" "$w/instructor.log")
rejected=$(grep -c "rig_transport: rejected" "$w/instructor.log")
rig_check "the instructor's station rejected nothing physics-proc sent (a backtrack once made world states invalid)" "$rejected == 0"
rig_check "five lesson steps taken and confirmed" "$steps == 5"
sleep 2
for name in console_a console_b; do rig_stop "$name"; done
rig_stop physics
rig_stop logger

"$RIG_PHYSICS" --resimulate "$w/session.lcmlog" --scenario "$RIG_SCENARIO" --roster "$RIG_ROSTER" \
  --summary "$w/resimulate.json" >"$w/resimulate.log" 2>&1
rc=$?
cat "$w/resimulate.log"
rig_check "the two-station session re-runs identically from its journal (exit 0)" "$rc == 0"
live_hash=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' "$w/physics_summary.json")
grep -q "final state hash $live_hash" "$w/resimulate.log" || rig_fail "re-run hash differs from the live one ($live_hash)"

python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" "$w/physics_summary.json" "$w/instructor.log" \
  >"$w/lesson_check.txt" 2>&1 <<'PY'
import json, re, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
states, journal, reports = [], [], []
for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state", "input_journal", "instructor_events"}):
    {"world_state": states, "input_journal": journal, "instructor_events": reports}[ch].append(m)
summary = json.load(open(sys.argv[4]))
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
faults = [j for j in journal if j["kind"] == 4]
check([f["argument"] for f in faults] == [1, 5, 1] and all(f["applied"] for f in faults),
      f"journal: wind, link loss, wind again, each applied ({[f['argument'] for f in faults]})")
link = next((f for f in faults if f["argument"] == 5), None)
cut_s = link["fault_timing_s"][0] if link else 0
held = next((s for s in states if s["epoch"] == 0 and s["utime"] * 1e-6 >= cut_s and s["cranes"][1]["control_state"] == 3), None)
check(held is not None and held["utime"] * 1e-6 - cut_s <= 1.2,
      f"tail held as link lost at sim {held['utime'] * 1e-6 if held else 0:.2f} s, cut at {cut_s:.2f} s")
check(summary["commands_dropped_by_link_loss_fault"] > 0, f"{summary['commands_dropped_by_link_loss_fault']} of station-b's commands dropped")
check(link is not None and link["origin"] == "instructor", "the link loss came from the instructor's station")
snap = next((j for j in journal if j["kind"] == 6 and not j["automatic"]), None)
back = next((j for j in journal if j["kind"] == 7), None)
check(snap is not None and snap["result"] == 1 and snap["text"] == "rigs tied", "snapshot 1 'rigs tied' journalled")
check(back is not None and back["applied"] and back["result"] == 1, "backtrack to snapshot 1 applied")
e1 = [s for s in states if s["epoch"] == 1]
check(bool(e1) and snap is not None and snap["step"] <= e1[0]["step"] <= snap["step"] + 200,
      f"epoch 1 starts at the snapshot's step {snap['step'] if snap else None}: {e1[0]['step'] if e1 else None}")
check(all(r["text"].startswith("[seq ") for r in reports
          if ", automatic" not in r["text"] and not r["text"].startswith(("assessment at sim", "faults:"))),
      "each report names its action (physics' own snapshots, assessments and fault status aside)")
check(any(r["text"].startswith("faults: #") and "wind site" in r["text"] and " ON" in r["text"] for r in reports),
      "the fault status shows the lesson's gusts acting")
check(any(r["text"].startswith("assessment at sim") for r in reports), "the live assessment reaches the instructor")
taken = {int(m.group(1)): float(m.group(2)) for m in
         re.finditer(r"lesson step (\d)/5 at sim ([0-9.]+) s", open(sys.argv[5]).read())}
print("lesson steps taken at sim:", taken)
check(len(taken) == 5 and taken[4] > taken[3] and snap is not None and
      snap["utime"] * 1e-6 + 2.0 <= taken[5] <= snap["utime"] * 1e-6 + 4.0,
      "the step 2 s after the backtrack came 2 s after the restored time (the new timeline's clock)")
sys.exit(1 if fails else 0)
PY
status=$?
cat "$w/lesson_check.txt"
((status == 0)) || rig_fail "lesson checks failed (lesson_check.txt)"
rig_finish
