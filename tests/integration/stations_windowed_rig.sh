#!/usr/bin/env bash
# stations_windowed_rig: the whole rig windowed on a virtual display (Xvfb 1280x720), as the
# README's main command runs it with a display: tools/rig_launcher.py --scripted (the consoles
# follow the plan in their windows) --instructor-station, time scale 8, one private network
# namespace. Six windows: two operator consoles, two cab views, the instructor window and its
# orbit view. Checks: every window is there with its own title, on the screen and overlapping no
# other; a screenshot of each at sim 150 s (mid-tail) shows content (kept in the work folder: look
# at them); the launcher ends with the lift completed and "session OK", and the physics summary has
# the vessel set down within 0.5 m of its foundation.
# usage: stations_windowed_rig.sh BUILD_DIR   Exit 0 pass, 1 fail, 77 skip.
set -uo pipefail
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/x_display.sh"

rig_require_root
rig_in_private_netns "$0" "$@"
rig_init stations_windowed_rig "$1"
url="$RIG_URL_PRIVATE"
w="$RIG_WORK"
rig_x_up 1280x720
timeout 230 python3 "$RIG_SRC/tools/rig_launcher.py" --lcm-url "$url" --scripted --time-scale 8 --instructor-station \
  --build-dir "$RIG_BIN" --timeout-s 200 --no-screenshots --out "$w/session" >"$w/launcher.out" 2>&1 &
launcher=$!
rig_lcmlog wait-sim "$w/session/session.lcmlog" 150 --timeout-s 120 || rig_fail "the windowed session never reached sim 150 s"
xdotool search --onlyvisible --name '.' 2>/dev/null | while read -r wid; do
  name="$(xdotool getwindowname "$wid" 2>/dev/null)"
  [[ -n "$name" ]] || continue
  eval "$(xdotool getwindowgeometry --shell "$wid")"
  echo "$wid|$name|$X|$Y|$WIDTH|$HEIGHT"
  import -window "$wid" "PNG24:$w/shot_$(echo "$name" | tr -c 'A-Za-z0-9-' '_').png" 2>/dev/null  # RGB, as png_vessel reads
done >"$w/windows.txt"
wait "$launcher"
rc=$?
cat "$w/launcher.out" | grep -v "^\[ *[0-9]*%\]" | tail -25
cat "$w/windows.txt"
rig_check "the windowed session's launcher exits 0" "$rc == 0"
grep -q "lift COMPLETED" "$w/launcher.out" || rig_fail "the launcher does not report the lift completed"
grep -q "session OK" "$w/launcher.out" || rig_fail "the verdict is not OK"

python3 - "$w" "$RIG_SRC/tests/integration" <<'PY' || rig_fail "window checks (above)"
import glob, json, os, sys
sys.path.insert(0, sys.argv[2])
from png_vessel import read_png
w = sys.argv[1]
failures = 0
def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1
wins = []
for line in open(os.path.join(w, "windows.txt")):
    wid, name, x, y, width, height = line.rstrip("\n").rsplit("|", 5)
    wins.append((name.split("|", 1)[-1], int(x), int(y), int(width), int(height)))
expected = ["station-a - main crane - operator console", "station-b - tail crane - operator console",
            "station-a - main crane - cab-main view", "station-b - tail crane - cab-tail view",
            "instructor - site overview and controls", "instructor - orbit view"]
names = [n for n, *_ in wins]
for title in expected:
    check(names.count(title) == 1, f"one window titled '{title}'")
shown = [v for v in wins if v[0] in expected]
for i, (a, ax, ay, aw, ah) in enumerate(shown):
    check(ax >= 0 and ay >= 0 and ax + aw <= 1280 and ay + ah <= 720, f"'{a}' lies on the 1280x720 screen ({ax},{ay} {aw}x{ah})")
    for b, bx, by, bw, bh in shown[i + 1:]:
        overlap = min(ax + aw, bx + bw) - max(ax, bx) > 0 and min(ay + ah, by + bh) - max(ay, by) > 0
        check(not overlap, f"'{a}' and '{b}' do not overlap")
for title in expected:
    path = os.path.join(w, "shot_" + "".join(c if c.isalnum() or c == "-" else "_" for c in title) + "_.png")
    path = path if os.path.exists(path) else path[:-5] + ".png"
    if not os.path.exists(path):
        check(False, f"a screenshot of '{title}'")
        continue
    width, height, channels, rows = read_png(path)
    colours = set()
    for y in range(0, height, 4):
        row = rows[y]
        for x in range(0, width, 4):
            colours.add(bytes(row[x * channels:x * channels + 3]))
    check(len(colours) > 40, f"'{title}': {width}x{height}, {len(colours)} colours (not blank)")
    if title.startswith("instructor - site"):  # the site overview draws the main crane yellow
        yellow = sum(1 for y in range(height) for x in range(width)
                     if (lambda p: p[0] > 200 and 150 < p[1] < 215 and p[2] < 60)(rows[y][x * channels:x * channels + 3]))
        check(yellow > 20, f"the instructor's site overview shows the main crane ({yellow} yellow px)")
s = json.load(open(os.path.join(w, "session", "physics_summary.json")))
err = (s.get("load") or {}).get("set_down_error_m")
check(err is not None and err < 0.5, f"the vessel is set down within 0.5 m of its foundation ({err} m)")
sys.exit(1 if failures else 0)
PY
rig_finish
