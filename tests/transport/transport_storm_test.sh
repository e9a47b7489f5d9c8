#!/usr/bin/env bash
# Integration test: a SafeSubscriber process (transport-storm-receiver) takes a storm of
# hostile-sender packets plus valid ones over real UDP multicast, inside a private network
# namespace made by tools/netns/run_private.sh. It must stay alive, count every hostile packet
# as rejected, and accept every valid packet sent after the storm. Bounded to 10 s.
#
# usage: transport_storm_test.sh HOSTILE_SENDER STORM_RECEIVER RUN_PRIVATE_SH
# Exit: 0 pass, 1 fail, 77 skipped (not root, or no network namespace could be made).
set -euo pipefail

readonly URL='udpm://239.255.76.67:7667?ttl=0'
readonly RECEIVER_URL="$URL&recv_buf_size=4194304"  # no datagram lost to a full socket buffer under load
readonly COUNT_PER_KIND=8
readonly VALID_PER_CHANNEL=5

if [[ "${1:-}" != "--inside" ]]; then
  [[ $# -eq 3 ]] || { echo "usage: $0 HOSTILE_SENDER STORM_RECEIVER RUN_PRIVATE_SH" >&2; exit 2; }
  if [[ "$(id -u)" -ne 0 ]]; then
    echo "SKIP: needs root to make a private network namespace (unshare -n)"
    exit 77
  fi
  if ! "$3" true 2>/dev/null; then
    echo "SKIP: unshare -n failed: no private network namespace on this machine"
    exit 77
  fi
  exec timeout --kill-after=2 10 "$3" "$0" --inside "$1" "$2"
fi

sender="$2"
receiver="$3"
work="$(mktemp -d)"
receiver_pid=""
cleanup() {
  if [[ -n "$receiver_pid" ]]; then kill "$receiver_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# Refuse to run anywhere but a namespace with loopback only.
if ip -o link show | awk -F': ' '{print $2}' | grep -vqx lo; then
  echo "FAIL: not in a private namespace: $(ip -o link show | awk -F': ' '{print $2}' | tr '\n' ' ')"
  exit 1
fi

"$sender" --dry-run --count-per-kind "$COUNT_PER_KIND" --valid-per-channel "$VALID_PER_CHANNEL" \
  > "$work/plan"
expected_rejected="$(sed -n 's/^TYPED_HOSTILE=//p' "$work/plan")"
expected_accepted="$(sed -n 's/^TYPED_VALID=//p' "$work/plan")"
echo "plan: $expected_rejected hostile packets on typed channels, $expected_accepted valid"

"$receiver" --lcm-url "$RECEIVER_URL" --expect-rejected "$expected_rejected" \
  --expect-accepted "$expected_accepted" --timeout-ms 8000 --ready-file "$work/ready" \
  > "$work/receiver.out" 2> "$work/receiver.err" &
receiver_pid=$!
for _ in $(seq 1 100); do  # at most 2 s
  [[ -e "$work/ready" ]] && break
  sleep 0.02
done
[[ -e "$work/ready" ]] || { echo "FAIL: receiver not ready"; cat "$work/receiver.err"; exit 1; }

"$sender" --lcm-url "$URL" --count-per-kind "$COUNT_PER_KIND" \
  --valid-per-channel "$VALID_PER_CHANNEL" > "$work/sender.out"
tail -n 1 "$work/sender.out"

status=0
wait "$receiver_pid" || status=$?
receiver_pid=""
cat "$work/receiver.out"
echo "receiver log: $(wc -l < "$work/receiver.err") lines, first 3:"
head -n 3 "$work/receiver.err"
if [[ "$status" -ne 0 ]]; then
  echo "FAIL: receiver exit status $status"
  exit 1
fi
# Rate limit: at most one line per channel per second, plus LCM's own notices.
lines="$(grep -c '^rig_transport: rejected' "$work/receiver.err" || true)"
if (( lines > 5 * 10 )); then
  echo "FAIL: $lines rejection lines: the rate limit did not hold"
  exit 1
fi
echo "PASS"
