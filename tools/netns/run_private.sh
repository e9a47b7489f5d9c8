#!/usr/bin/env bash
# run_private.sh CMD [ARG...]
#
# Runs CMD inside a new, private network namespace that has only a loopback interface, brought
# up, multicast enabled, with a route for 224.0.0.0/4 on it, so that LCM's udpm provider (any
# ttl) works and no packet can reach a real interface. The namespace disappears when CMD exits.
#
# As root it uses `unshare -n`; otherwise `unshare -rn` (a user namespace in which we are root),
# which needs unprivileged user namespaces. Exit status: CMD's, or 1 if the namespace could not
# be made (message on stderr). Tests treat a failure of `run_private.sh true` as "skip".
#
# Example: tools/netns/run_private.sh build/libs/transport/tools/hostile-sender --count-per-kind 4
set -euo pipefail

if [[ $# -eq 0 ]]; then
  echo "usage: $0 CMD [ARG...]" >&2
  exit 2
fi

if [[ "${RIG_PRIVATE_NETNS_INNER:-}" == "1" ]]; then
  unset RIG_PRIVATE_NETNS_INNER
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
  exec "$@"
fi

self="$(readlink -f "$0")"
if [[ "$(id -u)" -eq 0 ]]; then
  flags=(-n)
else
  flags=(-r -n)
fi
if ! command -v unshare >/dev/null || ! command -v ip >/dev/null; then
  echo "run_private.sh: needs unshare (util-linux) and ip (iproute2)" >&2
  exit 1
fi
RIG_PRIVATE_NETNS_INNER=1 exec unshare "${flags[@]}" -- "$self" "$@"
