#!/usr/bin/env bash
# authority_impostors: who may move a crane, tried as a hostile host on the rig's LAN would.
# One private network namespace, time scale 12, a signed session (rig-keys): lcm-logger,
# physics-proc, the scripted consoles of station-a (main) and station-b (tail), a renderer.
# While the main crane hoists (sim 25 s on), rig-forge sends, each as a burst of commands for
# the main crane in station-a's name (dead-man held, hoist up, rigging release edges):
#   unsigned          plain lcmt_operator_command (no envelope)
#   wrong key         sealed with station-b's key, sender station-a
#   huge sequence     the same with sequence 2^63-1 (it must not lock station-a out)
#   other session     station-a's name and key of another session (a second roster)
#   identity          signed by station-c (a roster operator of the tail) as itself, but its
#                     station_id says station-a
#   wrong crane       signed by station-c as station-c, for the main crane
#   replay            station-a's own recorded commands from the session log, sent again
# and forged world states (far-future sim time, run_state finished): unsigned, and signed by
# the renderer's (observer) key. Then the lift must complete exactly as without them (station-a
# keeps the main crane: its owner in the log is station-a throughout), physics must count every
# kind by reason (kUnsigned, kBadSignature, kWrongSession, kNotAllowed, kReplayed), the consoles
# and the renderer must count the forged states and carry on (plans finished, screenshot taken).
# Finally lcm-logplayer plays the recorded session onto a fresh rig of another session (physics
# alone, its own roster): nothing is accepted and no crane moves.
# usage: authority_impostors.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly TIME_SCALE=12
readonly ATTACK_AT_SIM_S=25
readonly LIFT_TIMEOUT_S=180

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init authority_impostors "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
FORGE="$RIG_BIN/tests/integration/rig-forge"
[[ -x "$FORGE" ]] || { rig_fail "$FORGE is not built"; rig_finish; }
# station-c: a second operator of the tail crane in the roster, not running: a member that
# misbehaves with its own valid key (its messages verify; physics must refuse what they ask).
rig_make_session "$url" station-c:operator:tail
other_keys="$(mktemp -d /tmp/crane-rig-other-XXXXXX)"
trap 'rc=$?; rm -rf "$other_keys"; (exit $rc); rig_cleanup' EXIT
"$RIG_KEYGEN" new-session --out "$other_keys" --lcm-url "$url" >/dev/null || rig_fail "rig-keys (other session) failed"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=main; [[ $s == b ]] && crane=tail
  rig_start "console_$s" - "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" --headless \
    --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s "$LIFT_TIMEOUT_S" --summary "$w/console_$s.json"
done
rig_start render - "$RIG_RENDER" $(rig_id render-station-a) --lcm-url "$url" --headless --camera orbit \
  --screenshot "$w/shot_after_attack.png" --at 150 --timeout-s "$LIFT_TIMEOUT_S" --width 480 --height 270
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" \
  --time-scale "$TIME_SCALE" --end-after-set-down-s 1 --summary "$w/physics_summary.json" $(rig_id physics)

rig_lcmlog wait-sim "$w/session.lcmlog" "$ATTACK_AT_SIM_S" --timeout-s 40 || rig_fail "sim never reached $ATTACK_AT_SIM_S s"
attack_start_us=$(rig_now_us)
forge() { "$FORGE" "$@" --lcm-url "$url" >>"$w/forge.log" 2>&1 || rig_fail "rig-forge $1 failed"; }
b_key="$RIG_KEYS/station-b.key"
forge command --as station-a --unsigned --count 40
forge command --as station-a --key "$b_key" --roster "$RIG_ROSTER" --count 40
forge command --as station-a --key "$b_key" --roster "$RIG_ROSTER" --sequence 9223372036854775807 --count 5
forge command --as station-a --key "$other_keys/station-a.key" --roster "$other_keys/roster.yaml" --count 40
c_key="$RIG_KEYS/station-c.key"
forge command --as station-a --sender station-c --key "$c_key" --roster "$RIG_ROSTER" --count 40
forge command --as station-c --sender station-c --key "$c_key" --roster "$RIG_ROSTER" --crane 0 --count 40
forge world-state --unsigned --utime-s 100000 --count 20
forge world-state --key "$RIG_KEYS/render-station-a.key" --roster "$RIG_ROSTER" --sender render-station-a \
  --utime-s 100000 --count 20
cp "$w/session.lcmlog" "$w/so_far.lcmlog"
forge replay "$w/so_far.lcmlog" --channel operator_command --speed 20
attack_end_us=$(rig_now_us)
rig_note "attack over ($(( (attack_end_us - attack_start_us) / 1000 )) ms)"

rig_wait_lift physics "$LIFT_TIMEOUT_S" console_a console_b || rig_stop physics
# The consoles run their plan until stopped (its last steps wait on a landed vessel) and the
# renderer until its timeout: once physics has ended the lift they are stopped, as the launcher does.
for name in console_a console_b render; do rig_wait "$name" 3 || rig_stop "$name"; done
rig_stop logger

s="$w/physics_summary.json"
rig_check_lift_completed "$s"
for reason in kUnsigned kBadSignature kWrongSession kNotAllowed kReplayed; do
  rig_check "physics counted $reason packets" "s['rejected_by_reason'].get('$reason', 0) > 0" "$s"
done
rig_check "physics accepted no forged rigging release (the main crane's rigging was never let go)" \
  '[c for c in s["cranes"] if c["name"] == "main"][0]["released_at_s"] is None' "$s"
rig_check_console station-a "${RIG_RC[console_a]}" "$w/console_a.json"
rig_check_console station-b "${RIG_RC[console_b]}" "$w/console_b.json"
for s2 in a b; do
  rig_check "station-$s2's console refused the forged world states" \
    's["channels"]["world_state"]["rejected"] >= 40' "$w/console_$s2.json"
done
[[ -s "$w/shot_after_attack.png" ]] && rig_note "PASS: the renderer took its screenshot at sim 150 s after the attack" ||
  rig_fail "the renderer took no screenshot after the forged world states"
grep -q "rejected packet on 'world_state'" "$w/render.log" && rig_note "PASS: the renderer logged the rejected world states" ||
  rig_fail "the renderer did not report the forged world states"

python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" "$attack_start_us" "$attack_end_us" >"$w/owners.json" 2>&1 <<'PY'
import collections, json, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
start, end = int(sys.argv[4]), int(sys.argv[5])
owners = collections.Counter()
for ts, ch, ws in rig_lcmlog.messages(sys.argv[2], d, {"world_state"}):
    if start - 1000000 < ts < end + 1000000:
        owners[ws["cranes"][0]["owner_station"]] += 1
print(json.dumps({"owners": dict(owners), "unverified": d.unverified}))
PY
rig_check "the main crane's owner was station-a throughout the attack" \
  'set(s["owners"]) == {"station-a"} and sum(s["owners"].values()) > 50' "$w/owners.json"

# A recorded session played onto a fresh rig of another session moves nothing.
rig_make_session "$url"
rig_start physics2 - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" --time-scale 4 \
  --duration-s 12 --summary "$w/physics2_summary.json" $(rig_id physics)
sleep 1
timeout 15 lcm-logplayer -s 4 "--lcm-url=$url" "$w/session.lcmlog" >"$w/logplayer.log" 2>&1 || true
rig_wait physics2 20 || rig_stop physics2
s="$w/physics2_summary.json"
rig_check "lcm-logplayer onto another session: no command got through verification" \
  's["commands_received"] == 0 and s["rejected_by_reason"].get("kWrongSession", 0) > 100' "$s"
rig_check "... and no crane moved" \
  'all(abs(c["final_joints"][k] - c["initial_joints"][k]) < 1e-9 for c in s["cranes"] for k in c["final_joints"])' "$s"
rm -f "$w/so_far.lcmlog"
rig_finish
