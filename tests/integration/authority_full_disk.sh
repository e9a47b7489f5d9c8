#!/usr/bin/env bash
# authority_full_disk: the session is recorded onto a filesystem that fills up. The README's
# launcher runs the headless rig (signed session, scripted consoles, time scale 8) with --out on
# a 2 MiB tmpfs (a private mount namespace) inside a private network namespace; this test keeps
# its own lcm-logger, on a normal disk, as the witness of what the stations were told. Then:
#   - the launcher reports the recording failure (lcm-logger dead or its log no longer growing),
#     with the sim time up to which the session is recorded, and stops the session (the default
#     policy), exit 1, no Python traceback;
#   - every station was told: physics raised "RECORDING FAILED ..." as an event and as an active
#     alarm in the world states (in the witness log);
#   - physics-proc's own summary cannot be written there either: it says so and exits 1.
# usage: authority_full_disk.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init authority_full_disk "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
command -v unshare >/dev/null || { echo "SKIP: no unshare"; exit 77; }
mkdir -p "$w/small"
rig_start witness - lcm-logger "--lcm-url=$url" -q "$w/witness.lcmlog"
sleep 0.5
rig_start launcher - unshare -m -- bash -c "mount -t tmpfs -o size=2m tmpfs '$w/small' && exec python3 \
  '$RIG_SRC/tools/rig_launcher.py' --lcm-url '$url' --headless --no-render --time-scale 8 --timeout-s 120 \
  --build-dir '$RIG_BIN' --out '$w/small/session'"
rig_wait launcher 150 || { rig_fail "the launcher did not end"; rig_stop launcher; }
rig_stop witness
out="$w/launcher.log"
[[ "${RIG_RC[launcher]}" == 1 ]] || rig_fail "launcher exit ${RIG_RC[launcher]} after a recording failure (want 1)"
grep -q "Traceback" "$out" && rig_fail "the launcher crashed with a traceback"
grep -q "RECORDING FAILED at .* nothing is recorded after sim t = " "$out" &&
  rig_note "PASS: $(grep -m1 "RECORDING FAILED at" "$out" | cut -c1-200)" || rig_fail "the launcher did not report the recording failure with its time"
grep -q "the stations are told; policy: stop" "$out" || rig_fail "the launcher did not tell the stations / apply the policy"
grep -q "session ends: recording failed" "$out" || rig_fail "the session did not stop on the recording failure"
grep -q "session FAILED" "$out" || rig_fail "the launcher did not call the session FAILED"
grep -q "cannot write the summary" "$w/small/session/physics-proc.log" 2>/dev/null ||
  grep -q "physics-proc exited with 1" "$out" || rig_fail "physics-proc did not report its unwritable summary"
python3 - "$RIG_SRC/tools" "$w/witness.lcmlog" >"$w/witness.json" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog
d = rig_lcmlog.Decoder()
events = [m["text"] for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"events"}) if "RECORDING FAILED" in m["text"]]
alarms = sum(1 for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"world_state"})
             if any("RECORDING FAILED" in a["text"] for a in m["alarms"]))
print(json.dumps({"events": events[:3], "alarm_states": alarms}))
PY
rig_check "physics told every station: a RECORDING FAILED event and active alarm in the world states" \
  'len(s["events"]) >= 1 and s["alarm_states"] >= 1' "$w/witness.json"
rig_finish
