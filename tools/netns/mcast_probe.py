#!/usr/bin/env python3
"""Minimal UDP multicast check for tools/netns (no LCM involved).

  mcast_probe.py recv GROUP PORT TIMEOUT_S [READY_FILE]   exit 0 on the first datagram, 1 on timeout
  mcast_probe.py send GROUP PORT TTL COUNT [IFACE_ADDR]   COUNT datagrams, 50 ms apart

The receiver joins GROUP on every interface route (INADDR_ANY) and prints what it got.
"""
import socket
import struct
import sys
import time


def recv(group, port, timeout_s, ready_file=None):
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind(("", port))
    membership = struct.pack("4s4s", socket.inet_aton(group), socket.inet_aton("0.0.0.0"))
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, membership)
    sock.settimeout(timeout_s)
    if ready_file:
        open(ready_file, "w").close()
    try:
        data, sender = sock.recvfrom(2048)
    except socket.timeout:
        print("timeout: nothing on %s:%d within %.1f s" % (group, port, timeout_s))
        return 1
    print("got %r from %s" % (data.decode(errors="replace"), sender[0]))
    return 0


def send(group, port, ttl, count, iface_addr=None):
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, ttl)
    if iface_addr:
        sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(iface_addr))
    for i in range(count):
        sock.sendto(("probe %d ttl=%d" % (i, ttl)).encode(), (group, port))
        time.sleep(0.05)
    return 0


def main(argv):
    if len(argv) >= 5 and argv[1] == "recv":
        return recv(argv[2], int(argv[3]), float(argv[4]), argv[5] if len(argv) > 5 else None)
    if len(argv) >= 6 and argv[1] == "send":
        return send(argv[2], int(argv[3]), int(argv[4]), int(argv[5]),
                    argv[6] if len(argv) > 6 else None)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
