#!/usr/bin/env bash
# console_figures: the operator console's erection information window against the world states
# it was drawn from. In a private network namespace, on a virtual display (Xvfb, 1280x720):
#   rig-figures-feed (tests/integration/figures_feed.cc) publishes a known tandem lift, every
#   world state different from the one before, signed with physics' key; lcm-logger records it;
#   the main crane's console (station-a, windowed 1280x720, the shipped scenario with a tandem
#   factor per crane, 1.25 and 1.4, and the vessel's centre of mass 1.5 m toward its top) runs
#   3.5 s and writes its last captured frame (--screenshot) and the text that frame drew
#   (--dump-figures).
# Checks (console_figures_check.py): every figure of the own crane, the partner, the load and the
# motion panel against the same world state in the log, recomputed in Python; the neighbouring
# world states must not pass; the screenshot is not blank and its panels hold text and the
# colours the figures call for. The screenshot, the dump and figures_check.json stay in the
# test's work folder (build/tests/integration/work/console_figures/).
# usage: console_figures.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init console_figures "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
FEED="$RIG_BIN/tests/integration/rig-figures-feed"
[[ -x "$FEED" ]] || { rig_fail "$FEED is not built"; rig_finish; }
rig_x_up 1280x720
rig_make_session "$url"
# A tandem factor per crane (the first is the main crane's) and an off-centre centre of mass: a
# console that mixed up the cranes or ignored the centre of mass shows it.
sed -e "s|scene: scenes/|scene: $RIG_SRC/configs/scenes/|" -e "0,/tandem_factor: 1.2}/s//tandem_factor: 1.25}/" \
  -e "s/tandem_factor: 1.2}/tandem_factor: 1.4}/" -e "s/cog_m: \[0.0, 0.0, 0.0\]/cog_m: [0.0, 0.0, 1.5]/" \
  "$RIG_SCENARIO" >"$w/scenario.yaml"

rig_start logger - lcm-logger "--lcm-url=$url" -q "$w/session.lcmlog"
sleep 0.3
rig_start feed - "$FEED" $(rig_id physics) --lcm-url "$url" --seconds 12
rig_start console - "$RIG_CONSOLE" --crane main $(rig_id station-a) --lcm-url "$url" --scenario "$w/scenario.yaml" \
  --window 1280x720 --window-pos 0,0 --duration-s 3.5 --screenshot "$w/console_figures.png" \
  --dump-figures "$w/console_figures.txt" --summary "$w/console.json"
rig_wait console 20 || rig_fail "the console did not end after --duration-s"
rig_stop feed 2
rig_stop logger 2
rig_check "the console ran its 3.5 s and wrote its files (exit 0)" "${RIG_RC[console]:-1} == 0"
[[ -s "$w/console_figures.png" && -s "$w/console_figures.txt" ]] ||
  { rig_fail "no screenshot or figures dump: $(tail -3 "$w/console.log" | tr '\n' ' ')"; rig_finish; }

python3 "$RIG_SRC/tests/integration/console_figures_check.py" "$RIG_SRC" "$w" || rig_fail "figure checks (above)"
rig_note "kept: $w/console_figures.png, console_figures.txt, figures_check.json"
rig_finish
