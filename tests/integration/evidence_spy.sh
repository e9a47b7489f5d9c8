#!/usr/bin/env bash
# evidence_spy: tools/rig_spy.py against LCM's own generated decoders. One private network
# namespace, a signed session at time scale 4 for about 3 s of wall time, an instructor snapshot
# and a wind fault (so that the journal and the instructor's channel carry messages), recorded by
# lcm-logger, while a live spy listens for 2 s. From the log, the spy's last message of every
# channel must equal, field by field, the same message decoded by the Python classes lcm-gen
# makes from lcmtypes/*.lcm (a decoder that shares no code with the spy's); rates and counts
# must match the log's own; the live spy must see world_state at about 60 Hz from physics.
# usage: evidence_spy.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init evidence_spy "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
INSTRUCTOR="$RIG_BIN/instructor-console/instructor-console"
rig_make_session "$url"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale 4 --summary "$w/physics_summary.json" $(rig_id physics)
rig_lcmlog wait-sim "$w/session.lcmlog" 2 --timeout-s 30 >/dev/null || rig_fail "sim never reached 2 s"
python3 "$RIG_SRC/tools/rig_spy.py" --live --lcm-url "$url" --seconds 2 --roster "$RIG_ROSTER" --json \
  >"$w/spy_live.json" 2>"$w/spy_live.err" &
live_pid=$!
"$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" snapshot --label "spy test" >>"$w/instructor.log" 2>&1 ||
  rig_fail "snapshot not confirmed"
"$INSTRUCTOR" $(rig_id instructor) --lcm-url "$url" fault wind --speed 5 >>"$w/instructor.log" 2>&1 ||
  rig_fail "wind not confirmed"
wait "$live_pid" || rig_fail "the live spy failed ($(cat "$w/spy_live.err"))"
sleep 0.5
rig_stop physics
rig_stop logger

python3 "$RIG_SRC/tools/rig_spy.py" "$w/session.lcmlog" --roster "$RIG_ROSTER" --json >"$w/spy.json" 2>"$w/spy.err" ||
  rig_fail "rig_spy.py failed on the log ($(cat "$w/spy.err"))"
python3 "$RIG_SRC/tools/rig_spy.py" "$w/session.lcmlog" --roster "$RIG_ROSTER" >"$w/spy.txt" 2>&1
head -12 "$w/spy.txt"
mkdir -p "$w/lcmgen"
lcm-gen --python --ppath "$w/lcmgen" "$RIG_SRC"/lcmtypes/*.lcm || rig_fail "lcm-gen --python failed"

python3 - "$RIG_SRC/tools" "$w" >"$w/spy_check.txt" 2>&1 <<'PY'
import importlib, json, sys
sys.path.insert(0, sys.argv[1])
sys.path.insert(0, sys.argv[2] + "/lcmgen")
import rig_lcmlog, rig_trust
w = sys.argv[2]
spy = {c["channel"]: c for c in json.load(open(w + "/spy.json"))["channels"]}
live = {c["channel"]: c for c in json.load(open(w + "/spy_live.json"))["channels"]}
roster = rig_trust.Roster(w + "/roster.yaml")
fp = rig_lcmlog.Decoder().fingerprints[rig_trust.ENVELOPE_TYPE]
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
def as_plain(v):  # an lcm-gen object -> dict / list / number / str, field by field
    if hasattr(v, "__slots__"):
        return {k: as_plain(getattr(v, k)) for k in v.__slots__}
    if isinstance(v, (list, tuple)):
        return [as_plain(x) for x in v]
    if isinstance(v, bytes):
        return list(v)
    return v
last, counts = {}, {}
for ts, name, data in rig_lcmlog.read_log(w + "/session.lcmlog"):
    env = rig_trust.parse_envelope(data, fp)
    if env is None or not rig_trust.verify(roster, name, env):
        continue
    last[name], counts[name] = env[3], counts.get(name, 0) + 1
for name in ["world_state", "scene_description", "heartbeat", "events", "instructor_events", "input_journal",
             "instructor_command"]:
    type_name = rig_lcmlog.CHANNEL_TYPES[name]
    check(name in spy and name in last, f"{name} is in the log and in the spy's table")
    if name not in spy or name not in last:
        continue
    mod = importlib.import_module("crane_msgs." + type_name)
    reference = as_plain(getattr(mod, type_name).decode(last[name]))
    mine = {k: v for k, v in spy[name]["last"].items() if not k.startswith("_")}
    differing = [k for k in reference if reference[k] != mine.get(k)]
    check(not differing and set(mine) == set(reference),
          f"{name}: the spy's last {type_name} equals lcm-gen's decode in all {len(reference)} fields"
          + (f" (differs in {differing[:5]})" if differing else ""))
    check(spy[name]["messages"] == counts[name] and spy[name]["refused"] == 0,
          f"{name}: {spy[name]['messages']} messages, as in the log, none refused")
ws = live.get("world_state", {})
check(ws.get("rate_hz") is not None and 45 <= ws["rate_hz"] <= 75 and ws.get("senders") == {"physics": ws["messages"]},
      f"live: world_state at {ws.get('rate_hz')} Hz, all from physics")
sys.exit(1 if fails else 0)
PY
status=$?
cat "$w/spy_check.txt"
((status == 0)) || rig_fail "spy checks failed (spy_check.txt)"
rig_finish
