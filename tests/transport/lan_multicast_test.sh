#!/usr/bin/env bash
# Integration test of tools/netns/lan.sh: on a private three-namespace LAN (rig-phys, rig-sta-a,
# rig-sta-b joined by a bridge), a multicast datagram sent with ttl=1 from rig-phys arrives in
# both stations; then a SafeSubscriber in each station counts exactly the hostile packets and
# accepts exactly the valid ones that hostile-sender sends from rig-phys over LCM with ttl=1.
# Also reports (does not assert) whether a ttl=0 datagram crosses the veth on this kernel.
#
# usage: lan_multicast_test.sh LAN_SH MCAST_PROBE_PY HOSTILE_SENDER STORM_RECEIVER
# Exit: 0 pass, 1 fail, 77 skipped (not root, no python3, or no namespaces). Bounded to 20 s.
set -euo pipefail

readonly GROUP=239.255.76.67
readonly PORT=7667
readonly URL="udpm://$GROUP:$PORT?ttl=1"
# The receivers ask for a 4 MiB socket buffer (the kernel's rmem_max here): the storm is about
# 5,000 datagrams in half a second, and a receiver starved by a parallel build or test must not
# lose one to a full 208 KiB default buffer (the count below is exact).
readonly RECEIVER_URL="$URL&recv_buf_size=4194304"
readonly COUNT_PER_KIND=2
readonly VALID_PER_CHANNEL=3

if [[ "${1:-}" != "--inside" ]]; then
  [[ $# -eq 4 ]] || { echo "usage: $0 LAN_SH MCAST_PROBE_PY HOSTILE_SENDER STORM_RECEIVER" >&2; exit 2; }
  [[ "$(id -u)" -eq 0 ]] || { echo "SKIP: lan.sh needs root (ip netns add)"; exit 77; }
  command -v python3 >/dev/null || { echo "SKIP: no python3 for the multicast probe"; exit 77; }
  if ! ip netns add "rigprobe$$" 2>/dev/null; then
    echo "SKIP: cannot create network namespaces here"
    exit 77
  fi
  ip netns del "rigprobe$$"
  # lan.sh run: up, the checks, and down on any exit (trap inside lan.sh).
  exec timeout --kill-after=2 20 "$1" run "$0" --inside "$@"
fi

lan="$2"
probe="$3"
sender="$4"
receiver="$5"
work="$(mktemp -d)"
pids=()
cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
echo "LAN $RIG_LAN_ID: $("$lan" list | tr '\n' ' ')"

wait_for() {  # wait_for FILE...: at most 3 s
  local file
  for _ in $(seq 1 150); do
    local all=1
    for file in "$@"; do [[ -e "$file" ]] || all=0; done
    (( all )) && return 0
    sleep 0.02
  done
  echo "FAIL: not ready: $*"
  exit 1
}

# 1. Plain multicast, ttl=1, rig-phys -> both stations.
for station in rig-sta-a rig-sta-b; do
  "$lan" exec "$station" python3 "$probe" recv "$GROUP" "$PORT" 5 "$work/$station.ready" \
    > "$work/$station.probe" &
  pids+=($!)
done
wait_for "$work/rig-sta-a.ready" "$work/rig-sta-b.ready"
"$lan" exec rig-phys python3 "$probe" send "$GROUP" "$PORT" 1 10
for pid in "${pids[@]}"; do
  wait "$pid" || { echo "FAIL: a station got no ttl=1 datagram"; cat "$work"/*.probe; exit 1; }
done
pids=()
echo "ttl=1: rig-sta-a $(cat "$work/rig-sta-a.probe"); rig-sta-b $(cat "$work/rig-sta-b.probe")"

# 2. For the record: does ttl=0 stay in rig-phys on this kernel? (Linux 6.18: it does not.)
"$lan" exec rig-sta-a python3 "$probe" recv "$GROUP" "$PORT" 1 "$work/ttl0.ready" \
  > "$work/ttl0.probe" &
pids+=($!)
wait_for "$work/ttl0.ready"
"$lan" exec rig-phys python3 "$probe" send "$GROUP" "$PORT" 0 5
wait "${pids[0]}" || true
pids=()
echo "ttl=0 (informational): rig-sta-a $(cat "$work/ttl0.probe")"

# 3. LCM: hostile storm plus valid messages from rig-phys, a SafeSubscriber in each station.
"$sender" --dry-run --count-per-kind "$COUNT_PER_KIND" --valid-per-channel "$VALID_PER_CHANNEL" \
  > "$work/plan"
expected_rejected="$(sed -n 's/^TYPED_HOSTILE=//p' "$work/plan")"
expected_accepted="$(sed -n 's/^TYPED_VALID=//p' "$work/plan")"
for station in rig-sta-a rig-sta-b; do
  "$lan" exec "$station" "$receiver" --lcm-url "$RECEIVER_URL" --expect-rejected "$expected_rejected" \
    --expect-accepted "$expected_accepted" --timeout-ms 8000 \
    --ready-file "$work/$station.lcm.ready" > "$work/$station.lcm" 2> "$work/$station.err" &
  pids+=($!)
done
wait_for "$work/rig-sta-a.lcm.ready" "$work/rig-sta-b.lcm.ready"
"$lan" exec rig-phys "$sender" --allow-lan --lcm-url "$URL" --count-per-kind "$COUNT_PER_KIND" \
  --valid-per-channel "$VALID_PER_CHANNEL" | tail -n 1
failed=0
for i in 0 1; do
  wait "${pids[$i]}" || failed=1
done
pids=()
for station in rig-sta-a rig-sta-b; do echo "$station: $(tail -n 1 "$work/$station.lcm")"; done
if (( failed )); then
  echo "FAIL: a station's SafeSubscriber did not see exactly the expected packets"
  cat "$work"/*.lcm
  exit 1
fi
echo "PASS"
