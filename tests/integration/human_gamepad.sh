#!/usr/bin/env bash
# human_gamepad: the gamepad path without hardware. An operator-console window (under Xvfb)
# attaches an SDL virtual game controller (--virtual-gamepad) and plays a timeline on it: claim
# (y), dead-man (right shoulder), left stick forward (hoist down), left stick left (slew left),
# the e-stop button (back), the stick again under the e-stop, the reset button (start) held
# 1.5 s, then the stick again. Everything goes through SDL's game-controller layer and the
# shipped mapping file (configs/input/gamepad.yaml: deadzone, expo, signs), to a real
# physics-proc over LCM in a private network namespace, recorded by lcm-logger.
# human_gamepad_check.py asserts on the log: the command values equal the mapping's shaping of
# the virtual axis values (computed independently), each motion moves its joint as far as the
# axis's ramp allows, the e-stop holds the crane against the stick, the reset releases it.
# usage: human_gamepad.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init human_gamepad "$1"
w="$RIG_WORK"
url="$RIG_URL_PRIVATE"
rig_make_session "$url"
cat >"$w/pad.yaml" <<'PAD'
virtual_gamepad:
  - {at_s: 1.0, buttons: {y: 1}}
  - {at_s: 1.3, buttons: {y: 0}}
  - {at_s: 1.8, buttons: {rightshoulder: 1}}
  - {at_s: 2.5, axes: {lefty: 0.8}}
  - {at_s: 4.5, axes: {lefty: 0.0}}
  - {at_s: 6.5, axes: {leftx: -1.0}}
  - {at_s: 8.5, axes: {leftx: 0.0}}
  - {at_s: 14.0, buttons: {back: 1}}
  - {at_s: 14.3, buttons: {back: 0}}
  - {at_s: 15.0, axes: {lefty: -0.8}}
  - {at_s: 16.5, axes: {lefty: 0.0}}
  - {at_s: 16.6, buttons: {start: 1}}
  - {at_s: 16.9, buttons: {start: 0}}
  - {at_s: 17.0, buttons: {start: 1}}
  - {at_s: 18.5, buttons: {start: 0}}
  - {at_s: 19.0, axes: {lefty: -0.5}}
  - {at_s: 21.0, axes: {lefty: 0.0}}
PAD

rig_x_up 1280x720
rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
rig_start console - "$RIG_CONSOLE" --crane main $(rig_id station-a) --lcm-url "$url" --scenario "$RIG_SCENARIO" \
  --mapping "$RIG_SRC/configs/input/gamepad.yaml" --virtual-gamepad "$w/pad.yaml" --duration-s 25 \
  --window 960x540 --window-pos 0,0 --summary "$w/console.json" --screenshot "$w/console_gamepad.png"
rig_start physics - "$RIG_PHYSICS" --scenario "$RIG_SCENARIO" --lcm-url "$url" --summary "$w/physics_summary.json" \
  $(rig_id physics)
rig_wait console 40 || { rig_fail "the console did not end after its 25 s"; rig_stop console; }
[[ "${RIG_RC[console]:-}" == 0 ]] || rig_fail "console exit ${RIG_RC[console]:-?}"
grep -q "gamepad 'rig virtual gamepad'" "$w/console.log" || rig_fail "the console did not open the virtual gamepad"
rig_stop physics
rig_stop logger
python3 "$RIG_SRC/tests/integration/human_gamepad_check.py" "$w/session.lcmlog" "$RIG_SRC/configs/input/gamepad.yaml" \
  "$w/physics_summary.json" >"$w/check.txt" 2>&1
rc=$?
sed 's/^/  /' "$w/check.txt"
((rc == 0)) || rig_fail "human_gamepad_check.py found failures (above)"
rig_finish
