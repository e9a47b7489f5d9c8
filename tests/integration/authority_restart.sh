#!/usr/bin/env bash
# authority_restart: physics-proc dies (SIGKILL) mid-lift and is started again with the same
# roster and key. Private network namespace, signed session, time scale 8. The new physics-proc
# has a new boot id and restarts the world at t = 0 with the rigging untied. Then:
#   - both scripted consoles stop and report their plan interrupted (exit 6, "plan interrupted:
#     physics restarted"): they do not carry on against a reset world;
#   - the renderer draws the new world at once ("physics restarted: drawing the new world from
#     sim t = ..." within 2 s of the restart), instead of freezing until the new sim time
#     passes the old one;
#   - the session log marks the boundary: two physics boots (rig_lcmlog summary physics_boots),
#     each with its own "physics-proc started" event.
# usage: authority_restart.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

readonly TIME_SCALE=8
readonly KILL_AT_SIM_S=40

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init authority_restart "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
rig_make_session "$url"

physics() {
  rig_start "$1" - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" --time-scale "$TIME_SCALE" \
    --end-after-set-down-s 1 --summary "$w/$1_summary.json" $(rig_id physics)
}
rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=main; [[ $s == b ]] && crane=tail
  rig_start "console_$s" - "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" --headless \
    --script "$RIG_PLAN" --scenario "$RIG_SCENARIO" --duration-s 120 --summary "$w/console_$s.json"
done
rig_start render - "$RIG_RENDER" $(rig_id render-station-a) --lcm-url "$url" --headless --camera orbit \
  --screenshot "$w/shot.png" --at 10000 --timeout-s 60 --width 320 --height 180
sleep 1.5
physics physics1
rig_lcmlog wait-sim "$w/session.lcmlog" "$KILL_AT_SIM_S" --timeout-s 30 || rig_fail "sim never reached $KILL_AT_SIM_S s"
rig_kill9 physics1
sleep 1
restart_us=$(rig_now_us)
physics physics2
for s in a b; do rig_wait "console_$s" 20 || { rig_fail "station-$s's console carried on after the restart"; rig_stop "console_$s"; }; done
sleep 2
rig_stop physics2
rig_stop render
rig_stop logger

for s in a b; do
  rig_check "station-$s: plan interrupted by the restart (exit 6), not carried on" \
    's["exit_code"] == 6 and "physics restarted" in s["exit_reason"] and s["physics_restarts"] == 1' "$w/console_$s.json"
done
line="$(grep -m1 "physics restarted: drawing the new world" "$w/render.log")"
[[ -n "$line" ]] && rig_note "PASS: the renderer follows the new world: $line" ||
  rig_fail "the renderer did not report the new physics boot"
rig_lcmlog summary "$w/session.lcmlog" >"$w/log_summary.json"
rig_check "the log holds two physics boots, the second starting near t = 0" \
  'len(s["physics_boots"]) == 2 and s["physics_boots"][0]["last_sim_s"] >= 40 and s["physics_boots"][1]["first_sim_s"] < 2' \
  "$w/log_summary.json"
python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$restart_us" >"$w/render_follow.json" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog
d = rig_lcmlog.Decoder()
starts = [ts for ts, ch, m in rig_lcmlog.messages(sys.argv[2], d, {"events"}) if m["text"].startswith("physics-proc started")]
print(json.dumps({"starts": len(starts), "restart_event_after_us": (starts[-1] - int(sys.argv[3])) if starts else None}))
PY
rig_check "each boot announced itself in the log (physics-proc started events)" 's["starts"] == 2' "$w/render_follow.json"
rig_finish
