#!/usr/bin/env bash
# instructor_session: the instructor's session control over LCM, one private network namespace,
# a signed session at time scale 4, nobody at the consoles (both cranes unclaimed, brakes holding).
#   sim 3 s   snapshot --label "before the gust"        (physics: "snapshot 1 kept ... (step S1)")
#             fault wind --speed 15 --direction 90 --in 2  (acts from about sim 5 s)
#             pause; 1.5 s of wall time; resume
#   sim 9 s   backtrack 1
#   sim 8 s of the new epoch: stop
# From the log: no world state advances while paused and each says "paused by the instructor";
# the first world state after the backtrack carries epoch 1 and the snapshot's step; from there,
# with the same (no) inputs, every world state of epoch 1 equals the one of epoch 0 at the same
# step until the wind began, and differs after it (the wind is gone with the backtrack: the check
# can fail both ways); the input journal holds every input with consecutive indices: the
# snapshot, the wind, the pause, the resume, the backtrack, the automatic snapshots every 5 s;
# physics-proc --resimulate re-runs the log from its journal: identical, with the live final hash.
# usage: instructor_session.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init instructor_session "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
INSTRUCTOR="$RIG_BIN/instructor-console/instructor-console"
rig_make_session "$url"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale 4 --snapshot-every-s 5 --summary "$w/physics_summary.json" $(rig_id physics)

instructor() {  # instructor ACTION...: runs instructor-console, output to instructor.log
  echo "+ instructor-console $*" >>"$w/instructor.log"
  "$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" "$@" >>"$w/instructor.log" 2>&1
}
rig_lcmlog wait-sim "$w/session.lcmlog" 3 --timeout-s 30 || rig_fail "sim never reached 3 s"
instructor snapshot --label "before the gust" || rig_fail "snapshot was not confirmed"
grep -q "snapshot 1 kept at sim" "$w/instructor.log" || rig_fail "the snapshot's number does not reach the instructor"
instructor fault wind --speed 15 --direction 90 --in 2 || rig_fail "fault wind was not confirmed"
instructor pause || rig_fail "pause was not confirmed"
sleep 1.5
instructor resume || rig_fail "resume was not confirmed"
rig_lcmlog wait-sim "$w/session.lcmlog" 9 --timeout-s 30 || rig_fail "sim never reached 9 s"
instructor backtrack 1 || rig_fail "backtrack was not confirmed"
grep -q "session backtracked to snapshot 1" "$w/instructor.log" || rig_fail "the backtrack's report does not reach the instructor"
if instructor backtrack 99; then rig_fail "a backtrack to a snapshot never taken was confirmed"; fi
if grep -q "rig_transport: rejected" "$w/instructor.log"; then
  rig_fail "the instructor's station rejected a message from physics-proc after the backtrack (instructor.log)"
fi
grep -q "backtrack refused: snapshot 99 is not kept" "$w/instructor.log" || rig_fail "the refusal's reason is not shown"
sleep 3  # about 12 s of sim in the new epoch
rig_stop physics
rig_stop logger

# The same session re-run from its journal, headless: identical world states, the live end hash.
"$RIG_PHYSICS" --resimulate "$w/session.lcmlog" --scenario "$RIG_SCENARIO" --roster "$RIG_ROSTER" \
  --summary "$w/resimulate.json" >"$w/resimulate.log" 2>&1
rc=$?
cat "$w/resimulate.log"
((rc == 0)) || rig_fail "the re-simulation did not find the session identical (exit $rc)"
live_hash=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["state_hash"])' "$w/physics_summary.json")
grep -q "final state hash $live_hash" "$w/resimulate.log" || rig_fail "re-run hash differs from the live one ($live_hash)"
# The check can fail: the vessel 1 % heavier diverges as it settles in its saddles (the first
# world states), and 12 rope pieces instead of 10 change the bodies at once.
sed -e "s|scene: scenes/|scene: $RIG_SRC/configs/scenes/|" -e "s|mass_kg: 120000.0|mass_kg: 121200.0|" \
  "$RIG_SCENARIO" >"$w/heavier.yaml"
sed -e "s|scene: scenes/|scene: $RIG_SRC/configs/scenes/|" -e "s|rope_pieces: 10|rope_pieces: 12|" \
  "$RIG_SCENARIO" >"$w/more_pieces.yaml"
for variant in heavier more_pieces; do
  "$RIG_PHYSICS" --resimulate "$w/session.lcmlog" --scenario "$w/$variant.yaml" --roster "$RIG_ROSTER" \
    --summary "$w/resimulate_$variant.json" >"$w/resimulate_$variant.log" 2>&1
  rc=$?
  cat "$w/resimulate_$variant.log"
  ((rc == 6)) || rig_fail "the $variant scenario was not reported as a divergence (exit $rc, expected 6)"
done
python3 - "$w" <<'PY' || rig_fail "divergences not where they belong"
import json, sys
heavier = json.load(open(sys.argv[1] + "/resimulate_heavier.json"))["first_divergence"]
pieces = json.load(open(sys.argv[1] + "/resimulate_more_pieces.json"))["first_divergence"]
print("heavier:", heavier, "\nmore pieces:", pieces)
ok = heavier["sim_time_s"] < 1.0 and heavier["by_m"] > 0 and heavier["epoch"] == 0
ok = ok and pieces["what"] == "the number of bodies differs" and pieces["step"] <= 100
sys.exit(0 if ok else 1)
PY

python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" >"$w/session_check.txt" 2>&1 <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
states, journal, reports = [], [], []
for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state", "input_journal", "instructor_events"}):
    {"world_state": states, "input_journal": journal, "instructor_events": reports}[ch].append(m)
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
kinds = {1: "drive", 2: "tie", 3: "release", 4: "fault on", 5: "fault off", 6: "snapshot", 7: "backtrack",
         8: "pause", 9: "resume"}
seq = [kinds[j["kind"]] for j in journal if j["kind"] != 1]
print("journal (drives left out):", seq)
check([j["journal_index"] for j in journal] == list(range(len(journal))), f"{len(journal)} journal entries, no gap")
manual = [j for j in journal if j["kind"] == 6 and not j["automatic"]]
check(len(manual) == 1 and manual[0]["result"] == 1 and manual[0]["text"] == "before the gust",
      "the instructor's snapshot is journalled as number 1 with its label")
s1 = manual[0]["step"] if manual else -1
wind = [j for j in journal if j["kind"] == 4]
check(len(wind) == 1 and wind[0]["argument"] == 1 and abs(wind[0]["fault_values"][0] - 15) < 1e-9,
      "the wind fault is journalled with its magnitude")
wind_start_s = wind[0]["fault_timing_s"][0] if wind else 0
back = [j for j in journal if j["kind"] == 7]
check(len(back) == 2 and back[0]["applied"] and back[0]["result"] == 1 and not back[1]["applied"],
      "one backtrack to 1 applied, the one to 99 journalled as refused")
check(seq.index("pause") < seq.index("resume") < seq.index("backtrack") if {"pause", "resume", "backtrack"} <= set(seq)
      else False, "pause, resume, backtrack in that order")
autos = [j for j in journal if j["kind"] == 6 and j["automatic"]]
check(len(autos) >= 2 and all(abs((j["utime"] * 1e-6) % 5.0) < 2e-3 or abs((j["utime"] * 1e-6) % 5.0 - 5) < 2e-3
                              for j in autos), f"automatic snapshots every 5 s of sim: {[j['utime'] * 1e-6 for j in autos]}")
paused = [s for s in states if s["run_state"] == 1]
check(len(paused) >= 10, f"{len(paused)} world states while paused")
check(len({s["step"] for s in paused}) == 1, "no step advances while paused")
check(all(any("paused by the instructor" in a["text"] for a in s["alarms"]) for s in paused),
      "every paused world state says 'paused by the instructor'")
e0 = {s["step"]: s for s in states if s["epoch"] == 0 and s["run_state"] == 0}
e1 = [s for s in states if s["epoch"] == 1 and s["run_state"] == 0]
check(len(e1) > 100, f"{len(e1)} world states in epoch 1")
check(bool(e1) and s1 <= e1[0]["step"] <= s1 + 100, f"epoch 1 starts at the snapshot's step {s1}: {e1[0]['step'] if e1 else None}")
def pose(s):
    return [round(v, 12) for b in s["bodies"] for v in b["position_m"]]
same = [s for s in e1 if s["step"] in e0 and s["utime"] * 1e-6 < wind_start_s - 0.01]
equal = sum(pose(s) == pose(e0[s["step"]]) for s in same)
check(len(same) > 20 and equal == len(same), f"{equal}/{len(same)} states of epoch 1 equal epoch 0's at the same step before the wind")
later = [s for s in e1 if s["step"] in e0 and s["utime"] * 1e-6 > wind_start_s + 2.0]
diff = [max(abs(a - b) for a, b in zip(pose(s), pose(e0[s["step"]]))) for s in later]
check(len(later) > 20 and min(diff) > 1e-4, f"after the wind began they differ (least {min(diff) if diff else 0:.2e} m): the wind went with the backtrack")
check(not any("paused" in a["text"] for s in e1 for a in s["alarms"]), "epoch 1 runs unpaused")
sys.exit(1 if fails else 0)
PY
status=$?
cat "$w/session_check.txt"
((status == 0)) || rig_fail "session checks failed (session_check.txt)"
rig_finish
