#!/usr/bin/env bash
# lan.sh up | down | exec NAME CMD... | run CMD... | list
#
# A private four-host LAN made of network namespaces, for multi-station tests of the rig:
#
#   <id>-rig-phys   10.213.0.1/24  (physics-proc)     \
#   <id>-rig-sta-a  10.213.0.2/24  (station A)         \ veth pairs to bridge br0 in <id>-rig-hub
#   <id>-rig-sta-b  10.213.0.3/24  (station B)         /
#   <id>-rig-inst   10.213.0.4/24  (instructor)       /
#
# Each host namespace has lo up and the veth "eth0" with its address and a 224.0.0.0/4 route,
# so LCM with ttl=1 (udpm://239.255.76.67:7667?ttl=1) reaches the others. Nothing is created
# in the caller's namespace: every interface and address lives inside the namespaces, which are
# prefixed by a run id so that parallel runs do not clash.
#
#   up              create the LAN; prints "export RIG_LAN_ID=<id>" (eval it). The id is $RIG_LAN_ID if
#                   set, else a fresh one. If anything fails half way, what was made is removed.
#   down            delete the namespaces of $RIG_LAN_ID (idempotent: absent ones are skipped)
#   exec NAME CMD   run CMD in host NAME (rig-phys, rig-sta-a, rig-sta-b, rig-inst, rig-hub) of $RIG_LAN_ID
#   run CMD         up, run CMD with RIG_LAN_ID exported, then down (also on error or signal)
#   list            the rig namespaces that exist (to find leftovers of a killed run)
#
# Needs root (ip netns add). Example:
#   tools/netns/lan.sh run bash -c 'tools/netns/lan.sh exec rig-sta-a ip addr'
set -euo pipefail

readonly HOSTS=(rig-phys rig-sta-a rig-sta-b rig-inst)
readonly HUB=rig-hub
readonly SUBNET_PREFIX=10.213.0
self="$(readlink -f "$0")"

die() { echo "lan.sh: $*" >&2; exit 1; }

need_id() {
  [[ -n "${RIG_LAN_ID:-}" ]] || die "RIG_LAN_ID is not set (eval the output of 'lan.sh up')"
  [[ "$RIG_LAN_ID" =~ ^[A-Za-z0-9_]{1,24}$ ]] || die "bad RIG_LAN_ID '$RIG_LAN_ID'"
}

ns() { echo "${RIG_LAN_ID}-$1"; }

down() {
  need_id
  local name
  for name in "${HOSTS[@]}" "$HUB"; do
    if ip netns list | awk '{print $1}' | grep -qx "$(ns "$name")"; then
      ip netns del "$(ns "$name")" || true
    fi
  done
}

up() {
  if [[ -z "${RIG_LAN_ID:-}" ]]; then
    RIG_LAN_ID="rl$$$(printf '%04x' $((RANDOM)))"
  fi
  need_id
  [[ "$(id -u)" -eq 0 ]] || die "needs root (ip netns add)"
  trap 'rc=$?; if (( rc != 0 )); then down; fi' EXIT
  local hub i name
  hub="$(ns "$HUB")"
  ip netns add "$hub"
  ip -n "$hub" link set lo up
  ip -n "$hub" link add br0 type bridge
  # No IGMP querier on this LAN: with snooping on, the bridge could prune the group.
  ip -n "$hub" link set br0 type bridge mcast_snooping 0
  ip -n "$hub" link set br0 up
  for i in "${!HOSTS[@]}"; do
    name="$(ns "${HOSTS[$i]}")"
    ip netns add "$name"
    # Both ends are created inside namespaces: the caller's namespace never sees them.
    ip -n "$hub" link add "port$i" type veth peer name eth0 netns "$name"
    ip -n "$hub" link set "port$i" master br0
    ip -n "$hub" link set "port$i" up
    ip -n "$name" link set lo up
    ip -n "$name" addr add "${SUBNET_PREFIX}.$((i + 1))/24" dev eth0
    ip -n "$name" link set eth0 multicast on
    ip -n "$name" link set eth0 up
    ip -n "$name" route add 224.0.0.0/4 dev eth0
  done
  trap - EXIT
  echo "export RIG_LAN_ID=$RIG_LAN_ID"
}

case "${1:-}" in
  up) up ;;
  down) down ;;
  exec)
    [[ $# -ge 3 ]] || die "usage: lan.sh exec NAME CMD..."
    need_id
    name="$2"
    shift 2
    case "$name" in rig-phys | rig-sta-a | rig-sta-b | rig-inst | rig-hub) ;; *) die "unknown host '$name'" ;; esac
    exec ip netns exec "$(ns "$name")" "$@"
    ;;
  run)
    [[ $# -ge 2 ]] || die "usage: lan.sh run CMD..."
    shift
    eval "$("$self" up)"
    export RIG_LAN_ID
    trap '"$self" down' EXIT
    trap 'exit 130' INT TERM
    "$@"
    ;;
  list) ip netns list | awk '{print $1}' | grep -E -- '-rig-(phys|sta-a|sta-b|inst|hub)$' || true ;;
  *) die "usage: lan.sh up | down | exec NAME CMD... | run CMD... | list" ;;
esac
