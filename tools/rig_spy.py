#!/usr/bin/env python3
"""rig_spy.py: what is on the rig's LCM channels, from a recorded log or live.

For every channel: its type, how many messages, their rate (per second of log or wall time),
mean and largest size, how many were refused (not that type, not decodable, or with --roster not
validly signed by a session member), who sent them, and the last message decoded field by field
(the .lcm files' fields; arrays show their first elements and their length).

    rig_spy.py LOG [--roster ROSTER] [--channel NAME]... [--json]
    rig_spy.py --live --lcm-url udpm://GROUP:PORT?ttl=0 [--seconds S] [--roster ROSTER] [--json]
           (receive only; small-message datagrams; fragmented ones are counted, not reassembled)

Debian's lcm-spy needs lcm.jar and a Java that accepts -Xincgc (neither is there); this reads the
rig's own types with rig_lcmlog's decoder, stdlib only. Exit 0, or 1 when the log cannot be read
(the channels read up to the damage are still shown).
"""
import argparse
import collections
import json
import os
import re
import socket
import struct
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rig_lcmlog  # noqa: E402
import rig_trust  # noqa: E402

ARRAY_SHOWN = 8        # numbers of an array shown
STRUCTS_SHOWN = 3      # elements of an array of structs shown


class Channel:
    def __init__(self, name):
        self.name = name
        self.type = rig_lcmlog.CHANNEL_TYPES.get(name, "?")
        self.count = self.refused = self.bytes = self.largest = 0
        self.first_us = self.last_us = None
        self.senders = collections.Counter()
        self.last = None

    def add(self, utime_us, data, message):
        self.bytes += len(data)
        self.largest = max(self.largest, len(data))
        if message is None:
            self.refused += 1
            return
        self.count += 1
        self.first_us = utime_us if self.first_us is None else self.first_us
        self.last_us = utime_us
        self.senders[message.get("_sender", "unsigned")] += 1
        self.last = message

    def summary(self):
        span_s = (self.last_us - self.first_us) * 1e-6 if self.count > 1 else 0.0
        return {"channel": self.name, "type": self.type, "messages": self.count, "refused": self.refused,
                "rate_hz": (self.count - 1) / span_s if span_s > 0 else None,
                "mean_bytes": self.bytes / max(1, self.count + self.refused), "largest_bytes": self.largest,
                "senders": dict(self.senders), "last": self.last}


def shown(value):
    """A decoded value for a terminal: long arrays cut to their first elements."""
    if isinstance(value, list):
        head = [shown(v) for v in value[:ARRAY_SHOWN]]
        return head + [f"... ({len(value)} in all)"] if len(value) > ARRAY_SHOWN else head
    if isinstance(value, dict):
        return {k: shown(v) for k, v in value.items()}
    if isinstance(value, float):
        return float(f"{value:.6g}")
    return value


def fields(prefix, value, out):
    """Flattens a decoded message into (path, value) rows, field by field."""
    if isinstance(value, dict):
        for k, v in value.items():
            fields(f"{prefix}.{k}" if prefix else k, v, out)
    elif isinstance(value, list) and value and isinstance(value[0], (dict, list)):
        for i, v in enumerate(value[:STRUCTS_SHOWN]):
            fields(f"{prefix}[{i}]", v, out)
        if len(value) > STRUCTS_SHOWN:
            out.append((f"{prefix}[...]", f"{len(value)} in all"))
    else:
        out.append((prefix, shown(value)))


def print_table(channels, out=sys.stdout):
    print(f"{'channel':<19} {'type':<24} {'msgs':>7} {'Hz':>7} {'mean B':>7} {'max B':>7} {'refused':>7}  senders",
          file=out)
    for c in sorted(channels.values(), key=lambda c: c.name):
        s = c.summary()
        rate = f"{s['rate_hz']:.1f}" if s["rate_hz"] is not None else "-"
        senders = ", ".join(f"{k} {v}" for k, v in sorted(s["senders"].items()))
        print(f"{c.name:<19} {c.type:<24} {c.count:>7} {rate:>7} {s['mean_bytes']:>7.0f} {c.largest:>7} "
              f"{c.refused:>7}  {senders}", file=out)
    for c in sorted(channels.values(), key=lambda c: c.name):
        if c.last is None:
            continue
        print(f"\n== {c.name} ({c.type}): last message", file=out)
        rows = []
        fields("", c.last, rows)
        for path, value in rows:
            print(f"  {path:<40} {value}", file=out)


def from_log(path, decoder, wanted):
    channels, error = {}, None
    try:
        for utime, name, data in rig_lcmlog.read_log(path):
            if wanted and name not in wanted:
                continue
            c = channels.setdefault(name, Channel(name))
            c.add(utime, data, decoder.decode_channel(name, data))
    except (OSError, ValueError) as e:
        error = str(e)
    return channels, error


def live(url, decoder, seconds, wanted):
    m = re.match(r"udpm://([0-9.]+):(\d+)", url)
    if not m:
        raise SystemExit(f"rig_spy: not a udpm URL: {url}")
    group, port = m.group(1), int(m.group(2))
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    if hasattr(socket, "SO_REUSEPORT"):
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
    sock.bind(("", port))
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                    struct.pack("4s4s", socket.inet_aton(group), socket.inet_aton("0.0.0.0")))
    sock.settimeout(0.2)
    channels, fragments = {}, 0
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        try:
            data = sock.recv(65536)
        except socket.timeout:
            continue
        if data[:4] == b"LC03":
            fragments += 1
            continue
        if len(data) < 9 or data[:4] != b"LC02":
            continue
        nul = data.find(b"\0", 8)
        if nul < 0:
            continue
        name = data[8:nul].decode("utf-8", "replace")
        if wanted and name not in wanted:
            continue
        payload = data[nul + 1:]
        c = channels.setdefault(name, Channel(name))
        c.add(int(time.time() * 1e6), payload, decoder.decode_channel(name, payload))
    return channels, fragments


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("log", nargs="?", help="an lcm-logger file")
    p.add_argument("--live", action="store_true", help="listen to the LCM network instead of a log")
    p.add_argument("--lcm-url", default=os.environ.get("LCM_DEFAULT_URL", "udpm://239.255.76.67:7667?ttl=0"))
    p.add_argument("--seconds", type=float, default=5.0, help="--live: how long to listen")
    p.add_argument("--roster", help="verify every message against this session roster")
    p.add_argument("--channel", action="append", default=[], help="only this channel (repeatable)")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    a = p.parse_args(argv)
    if bool(a.log) == a.live:
        p.error("give a LOG or --live")
    decoder = rig_lcmlog.Decoder(roster=rig_trust.Roster(a.roster) if a.roster else None)
    error, fragments = None, 0
    if a.live:
        channels, fragments = live(a.lcm_url, decoder, a.seconds, set(a.channel))
    else:
        channels, error = from_log(a.log, decoder, set(a.channel))
    if a.json:
        json.dump({"channels": [c.summary() for c in sorted(channels.values(), key=lambda c: c.name)],
                   "fragments_not_reassembled": fragments, "error": error}, sys.stdout, indent=1)
        print()
    else:
        print_table(channels)
        if fragments:
            print(f"\n{fragments} fragmented datagrams seen (large messages; not reassembled live)")
    if error:
        print(f"rig_spy: {error} (the channels above are what was read before it)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
