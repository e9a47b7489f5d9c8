#!/usr/bin/env bash
# Reproduces the "## Render" figures of bench/RESULTS.md: render-proc --headless --bench on the
# paper's scenes (840 / 1937 / 2682 structural elements) and the 10x stress scene (26820), plus a
# reference scene without steel (cranes, load, ground, sky only), at 1280x720 with the default
# orbit camera (the whole site in view), and 2682 once more from 80 m ("2682-close": the nearest
# chunks within the I-beam distance).
#
#   bench/render_bench.sh [BUILD_DIR] [REPEATS] [SECONDS_PER_RUN]      (build-render 5 10)
#
# Runs are interleaved (every round runs every scene once, in a rotated order) because the
# machine's noise (other processes on 2 shared cores) is +-30 % and drifts over minutes; the
# table reports the median over rounds. Each run also records how much CPU other processes used
# while it ran (machine busy time from /proc/stat minus render-proc's own user + system time),
# and a second table keeps only the runs during which others used less than 20 % of the machine.
# With WAIT_IDLE=1 each run first waits (up to 120 s) for the CPUs to be less than 25 % busy.
# Extra render-proc flags can be passed in RENDER_FLAGS (e.g. RENDER_FLAGS="--line-below-px 0").
# OUT (default BUILD_DIR/render-bench) holds the logs and results.jsonl.
set -euo pipefail

BUILD=${1:-build-render}
REPEATS=${2:-5}
SECONDS_PER_RUN=${3:-10}
RENDER_FLAGS=${RENDER_FLAGS:-}
WAIT_IDLE=${WAIT_IDLE:-0}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
RENDER="$BUILD/render-proc/render-proc"
MAKE_LOG="$BUILD/render-proc/make-test-log"
OUT=${OUT:-$BUILD/render-bench}
mkdir -p "$OUT"
[ -x "$RENDER" ] && [ -x "$MAKE_LOG" ] || {
  echo "build first: cmake --build $BUILD -j2 --target render-proc make-test-log" >&2; exit 1; }

# SCENES="ref 2682" runs a subset (names as in the table).
read -r -a SCENES <<< "${SCENES:-ref 840 1937 2682 26820 2682-close}"
"$MAKE_LOG" --out "$OUT/frame_ref.lcm" --no-steel 2>/dev/null
for elements in 840 1937 2682 26820; do
  "$MAKE_LOG" --out "$OUT/frame_$elements.lcm" --scene-file "$ROOT/configs/scenes/frame_$elements.yaml" 2>/dev/null
done
scene_flags() {  # the log and camera of a scene name
  case "$1" in
    2682-close) echo "--log $OUT/frame_2682.lcm --orbit-distance 80" ;;
    *) echo "--log $OUT/frame_$1.lcm" ;;
  esac
}

busy_jiffies() {  # busy USER_HZ ticks of the whole machine since boot
  local a b c d e f g h
  read -r _ a b c d e f g h _ < /proc/stat
  echo $((a + b + c + f + g + h))
}

busy_percent() {  # CPU busy % of the whole machine over 1 s
  local a b c d e f g h t1 i1 t2 i2
  read -r _ a b c d e f g h _ < /proc/stat; t1=$((a+b+c+d+e+f+g+h)); i1=$((d+e))
  sleep 1
  read -r _ a b c d e f g h _ < /proc/stat; t2=$((a+b+c+d+e+f+g+h)); i2=$((d+e))
  echo $(( 100 * ((t2 - t1) - (i2 - i1)) / (t2 - t1) ))
}

RESULTS="$OUT/results.jsonl"
: > "$RESULTS"
echo "render bench: ${REPEATS} rounds x ${#SCENES[@]} scenes x ${SECONDS_PER_RUN} s, flags '${RENDER_FLAGS}'" >&2
for ((round = 0; round < REPEATS; ++round)); do
  n=${#SCENES[@]}
  for ((k = 0; k < n; ++k)); do
    scene=${SCENES[$(( (k + round) % n ))]}
    busy=$(busy_percent)
    if [ "$WAIT_IDLE" = 1 ]; then
      for ((w = 0; w < 120 && busy >= 25; ++w)); do busy=$(busy_percent); done
    fi
    j0=$(busy_jiffies)
    TIMEFORMAT='%R %U %S'
    # shellcheck disable=SC2086
    { time "$RENDER" --headless --width 1280 --height 720 --camera orbit --bench "$SECONDS_PER_RUN" \
        $(scene_flags "$scene") $RENDER_FLAGS > "$OUT/line.json" 2>/dev/null ; } 2> "$OUT/time.txt"
    j1=$(busy_jiffies)
    read -r real user sys < "$OUT/time.txt"
    others=$(python3 -c "print(round(max(0.0, 100 * (($j1 - $j0) / 100 - $user - $sys) / ($real * $(nproc))), 1))")
    line=$(cat "$OUT/line.json")
    echo "{\"scene\":\"$scene\",\"round\":$round,\"busy_before_pct\":$busy,\"others_pct\":$others,\"result\":$line}" >> "$RESULTS"
    echo "  round $round scene $scene (others $others %): $line" >&2
  done
done

python3 - "$RESULTS" <<'PY'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
order = ["ref", "840", "1937", "2682", "26820", "2682-close"]

def table(title, keep):
    print(f"\n{title}\n")
    print("| scene | elements | runs | avg FPS median (min-max) | 1%-low FPS median (min-max) "
          "| CPU ms/frame median | others % median | triangles/frame | chunks (I-beam / line) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for scene in order:
        sel = [r for r in rows if r["scene"] == scene and keep(r)]
        if not sel:
            print(f"| {scene} | | 0 | | | | | | |")
            continue
        rs = [r["result"] for r in sel]
        avg = [r["avg_fps"] for r in rs]; low = [r["low_1pct_fps"] for r in rs]
        cpu = [r["cpu_ms_per_frame"] for r in rs]; oth = [r["others_pct"] for r in sel]
        tri = statistics.median(r["avg_triangles"] for r in rs)
        print(f"| {scene} | {rs[0]['elements']} | {len(rs)} "
              f"| {statistics.median(avg):.1f} ({min(avg):.1f}-{max(avg):.1f}) "
              f"| {statistics.median(low):.1f} ({min(low):.1f}-{max(low):.1f}) | {statistics.median(cpu):.2f} "
              f"| {statistics.median(oth):.0f} | {tri:.0f} "
              f"| {rs[0]['chunks']} ({rs[0]['avg_ibeam_chunks']:.0f} / {rs[0]['avg_line_chunks']:.0f}) |")

table("All runs:", lambda r: True)
table("Runs while other processes used < 20 % of the machine:", lambda r: r["others_pct"] < 20)
PY
