#!/usr/bin/env bash
# authority_tandem: the tandem rule enforced by the LMI, on the live rig. The scenario
# tests/integration/scenarios/weak_tail_chart.yaml cuts the tail crane's chart to 70 t: lifted,
# the tail carries about 63 t (90 % of its chart, allowed alone) but 1.2 x 63 t is above the
# chart. Both scripted consoles (tests/integration/plans/tandem_hoist.yaml) keep hoisting; from
# the log: once the rule breaks, the tail's LMI blocks (lmi_state 2 with its capacity below
# 100 %, the alarm naming the tandem rule) and its rope stops shortening although its stick is
# still up, while the main crane hoists on.
# usage: authority_tandem.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init authority_tandem "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
scenario="$RIG_SRC/tests/integration/scenarios/weak_tail_chart.yaml"
plan="$RIG_SRC/tests/integration/plans/tandem_hoist.yaml"
rig_make_session "$url"
rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
for s in a b; do
  crane=main; [[ $s == b ]] && crane=tail
  rig_start "console_$s" - "$RIG_CONSOLE" --crane "$crane" $(rig_id "station-$s") --lcm-url "$url" --headless \
    --script "$plan" --scenario "$scenario" --duration-s 60 --summary "$w/console_$s.json"
done
rig_start_physics_last physics - "$RIG_PHYSICS" --scenario "$scenario" --lcm-url "$url" --time-scale 2 \
  --summary "$w/physics_summary.json" $(rig_id physics)
for s in a b; do rig_wait "console_$s" 60 || rig_stop "console_$s"; done
rig_stop physics
rig_stop logger
python3 - "$RIG_SRC/tools" "$w/session.lcmlog" "$RIG_ROSTER" >"$w/tandem_check.txt" 2>&1 <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import rig_lcmlog, rig_trust
d = rig_lcmlog.Decoder(roster=rig_trust.Roster(sys.argv[3]))
states = [ws for ts, ch, ws in rig_lcmlog.messages(sys.argv[2], d, {"world_state"})]
fails = 0
def check(ok, text):
    global fails
    print(("PASS: " if ok else "FAIL: ") + text)
    fails += not ok
hoisting = [ws for ws in states if 4.0e6 < ws["utime"] < 13.5e6]
blocked = [ws for ws in hoisting if ws["cranes"][1]["lmi_state"] == 2]
check(len(blocked) > 30, f"the tail's LMI blocked during the hoist ({len(blocked)} world states)")
check(blocked and all(ws["cranes"][1]["capacity_pct"] < 100 for ws in blocked),
      "... with the tail below 100 % of its own chart (the tandem rule, not the chart, blocked it)")
check(blocked and all(ws["cranes"][1]["capacity_pct"] * 1.2 > 100 and not ws["cranes"][1]["tandem_ok"] for ws in blocked),
      "... and 1.2 x its load above the chart")
check(any("tandem rule broken" in a["text"] for ws in blocked for a in ws["alarms"]), "the alarm names the tandem rule")
late = [ws for ws in blocked if ws["utime"] > blocked[0]["utime"] + 2.0e6] if blocked else []
check(late and all(abs(ws["cranes"][1]["rope_rate_m_s"]) < 1e-4 for ws in late), "the tail's hoist stopped while blocked")
check(late and all(ws["cranes"][0]["rope_rate_m_s"] < -0.01 for ws in late), "the main crane hoisted on")
sys.exit(1 if fails else 0)
PY
rc=$?
sed 's/^/  /' "$w/tandem_check.txt"
((rc == 0)) || rig_fail "the tandem checks failed (above)"
rig_finish
