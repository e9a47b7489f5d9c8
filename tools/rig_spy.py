#!/usr/bin/env python3
"""rig_spy.py: what is on the rig's LCM channels, from a recorded log or live.

For every channel: its type, how many messages, their rate (per second of log or wall time),
mean and largest size, how many were refused (not that type, not decodable, or with --roster not
validly signed by a session member), who sent them, and the last message decoded field by field
(the .lcm files' fields; arrays show their first elements and their length).

    rig_spy.py LOG [--roster ROSTER] [--channel NAME]... [--json]
    rig_spy.py --live --lcm-url udpm://GROUP:PORT?ttl=0 [--seconds S] [--roster ROSTER] [--json]
           (receive only; small-message datagrams; fragmented ones are counted, not reassembled)
    rig_spy.py (LOG | --live ...) --stream [--seconds S]
           one JSON object per line on stdout every second, flushed: what --json prints, so far
           (a log that lcm-logger is still writing is followed), plus "stream_line", "elapsed_s",
           "source" and "final"; non-finite numbers as the strings "nan", "inf", "-inf". Until
           --seconds have passed (then a last line with "final": true), stdout is closed or the
           parent process is gone. Read by spy/ (rig-spy-window), which only shows it.

Debian's lcm-spy needs lcm.jar and a Java that accepts -Xincgc (neither is there); this reads the
rig's own types with rig_lcmlog's decoder, stdlib only. Refusals are counted by reason ("refused_reasons"
in the JSON): not a rig channel, unsigned (with --roster), bad signature (with --roster), not decodable.
Exit 0, or 1 when the log cannot be read (the channels read up to the damage are still shown).
"""
import argparse
import collections
import json
import math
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
STREAM_EVERY_S = 1.0   # --stream: one line per this many seconds of wall time
LIVE_SECONDS = 5.0     # --live without --stream: how long to listen unless --seconds says


class Channel:
    def __init__(self, name):
        self.name = name
        self.type = rig_lcmlog.CHANNEL_TYPES.get(name, "?")
        self.count = self.refused = self.bytes = self.largest = 0
        self.first_us = self.last_us = None
        self.senders = collections.Counter()
        self.reasons = collections.Counter()
        self.last = None

    def add(self, utime_us, data, message, reason=None):
        self.bytes += len(data)
        self.largest = max(self.largest, len(data))
        if message is None:
            self.refused += 1
            self.reasons[reason or "not decodable"] += 1
            return
        self.count += 1
        self.first_us = utime_us if self.first_us is None else self.first_us
        self.last_us = utime_us
        self.senders[message.get("_sender", "unsigned")] += 1
        self.last = message

    def summary(self):
        span_s = (self.last_us - self.first_us) * 1e-6 if self.count > 1 else 0.0
        return {"channel": self.name, "type": self.type, "messages": self.count, "refused": self.refused,
                "refused_reasons": dict(self.reasons),
                # A rate needs a second of messages: two close together (a burst) are no rate.
                "rate_hz": (self.count - 1) / span_s if span_s >= 1.0 else None,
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


def refusal(decoder, name, data, unverified_before):
    """Why decode_channel refused an event (it answers only None), judged from what the decoder
    counted and from the envelope, so that decoding stays rig_lcmlog's alone."""
    if name not in rig_lcmlog.CHANNEL_TYPES:
        return "not a rig channel"
    if decoder.unverified > unverified_before:
        return "bad signature"
    if decoder.roster is not None and rig_trust.parse_envelope(
            data, decoder.fingerprints[rig_trust.ENVELOPE_TYPE]) is None:
        return "unsigned"
    return "not decodable"


def take(channels, decoder, name, utime_us, data):
    """One event of channel `name` into its Channel (made at its first event)."""
    c = channels.get(name)
    if c is None:
        c = channels[name] = Channel(name)
    unverified = decoder.unverified
    message = decoder.decode_channel(name, data)
    c.add(utime_us, data, message, None if message is not None else refusal(decoder, name, data, unverified))


def table(channels, fragments, error):
    """What --json prints (and each --stream line holds)."""
    return {"channels": [c.summary() for c in sorted(channels.values(), key=lambda c: c.name)],
            "fragments_not_reassembled": fragments, "error": error}


def from_log(path, decoder, wanted):
    channels, error = {}, None
    try:
        for utime, name, data in rig_lcmlog.read_log(path):
            if wanted and name not in wanted:
                continue
            take(channels, decoder, name, utime, data)
    except (OSError, ValueError) as e:
        error = str(e)
    return channels, error


class LogTail:
    """The events of an lcm-logger file as they are written (--stream follows a log that a logger
    may still be writing; rig_lcmlog.read_log reads a finished one from its start). events()
    yields (timestamp_us, channel, data) for each complete event after the last one it yielded;
    an event cut mid-write is left for the next call. A file that cannot be opened, a bad sync
    word or implausible sizes set .error (read_log's words) and end the reading for good."""

    def __init__(self, path):
        self.path, self.offset, self.error = path, 0, None

    def events(self):
        if self.error is not None:
            return
        try:
            f = open(self.path, "rb")
        except OSError as e:
            self.error = str(e)
            return
        header = rig_lcmlog.EVENT_HEADER
        with f:
            f.seek(self.offset)
            while True:
                head = f.read(header.size)
                if len(head) < header.size:
                    return
                sync, _number, utime, clen, dlen = header.unpack(head)
                if sync != rig_lcmlog.SYNC:
                    self.error = f"{self.path}: bad sync word 0x{sync:08x} at byte {self.offset}"
                    return
                if clen > 4096 or dlen > rig_lcmlog.MAX_FIELD_BYTES:
                    self.error = f"{self.path}: implausible event sizes {clen}/{dlen} at byte {self.offset}"
                    return
                body = f.read(clen + dlen)
                if len(body) < clen + dlen:
                    return
                self.offset += header.size + clen + dlen
                yield utime, body[:clen].decode("utf-8", "replace"), body[clen:]


def finite(value):
    """value with every non-finite float as the string "nan", "inf" or "-inf" (strict JSON has no
    NaN, and a hostile-packet drill's world states carry them)."""
    if isinstance(value, float) and not math.isfinite(value):
        return "nan" if value != value else ("inf" if value > 0 else "-inf")
    if isinstance(value, list):
        return [finite(v) for v in value]
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    return value


class Stream:
    """--stream: the table so far as one JSON line on `out`, flushed, at most every STREAM_EVERY_S
    (wall time); over() once --seconds have passed or the parent process is gone."""

    def __init__(self, source, seconds, out=sys.stdout):
        self.source, self.out = source, out
        self.start_s = time.monotonic()
        self.end_s = None if seconds is None else self.start_s + seconds
        self.next_s = self.start_s
        self.lines = 0
        self.parent = os.getppid()

    def due(self):
        """True when a line is due or --seconds are up (then over() says which)."""
        now = time.monotonic()
        return now >= self.next_s or (self.end_s is not None and now >= self.end_s)

    def over(self):
        return (self.end_s is not None and time.monotonic() >= self.end_s) or os.getppid() != self.parent

    def left_s(self):
        return None if self.end_s is None else max(0.0, self.end_s - time.monotonic())

    def write(self, channels, fragments, error, final=False):
        now = time.monotonic()
        self.lines += 1
        line = {"stream_line": self.lines, "elapsed_s": round(now - self.start_s, 3), "source": self.source,
                **table(channels, fragments, error), "final": final}
        self.out.write(json.dumps(finite(line), allow_nan=False, separators=(",", ":")) + "\n")
        self.out.flush()
        self.next_s = now + STREAM_EVERY_S


def stream_log(path, decoder, wanted, stream):
    """--stream of a log: what is in it, then what a logger adds. Returns None, or why the log
    cannot be read further (the last line says it too, and is "final")."""
    channels, tail, first = {}, LogTail(path), True
    stream.next_s = stream.start_s + STREAM_EVERY_S  # the first line once the log is read, or 1 s into it
    while True:
        for utime, name, data in tail.events():
            if not wanted or name in wanted:
                take(channels, decoder, name, utime, data)
            if stream.due():  # a long log: lines while it is read
                if stream.over():
                    break
                stream.write(channels, 0, None)
        if tail.error is not None:
            stream.write(channels, 0, tail.error, final=True)
            return tail.error
        if stream.over():
            stream.write(channels, 0, None, final=True)
            return None
        if first or stream.due():
            stream.write(channels, 0, None)
            first = False
        left = stream.left_s()
        time.sleep(0.1 if left is None else min(0.1, left))


def live(url, decoder, seconds, wanted, stream=None):
    """Listens for `seconds` (None: until the stream is over); with a Stream, writes it as it goes
    and a last "final" line."""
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
    end = None if seconds is None else time.monotonic() + seconds
    while end is None or time.monotonic() < end:
        if stream is not None and stream.due():
            if stream.over():
                break
            stream.write(channels, fragments, None)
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
        take(channels, decoder, name, int(time.time() * 1e6), data[nul + 1:])
    if stream is not None:
        stream.write(channels, fragments, None, final=True)
    return channels, fragments


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("log", nargs="?", help="an lcm-logger file")
    p.add_argument("--live", action="store_true", help="listen to the LCM network instead of a log")
    p.add_argument("--lcm-url", default=os.environ.get("LCM_DEFAULT_URL", "udpm://239.255.76.67:7667?ttl=0"))
    p.add_argument("--seconds", type=float,
                   help=f"--live: how long to listen (default {LIVE_SECONDS:g}); --stream: how long to stream "
                        "(default: until stopped)")
    p.add_argument("--roster", help="verify every message against this session roster")
    p.add_argument("--channel", action="append", default=[], help="only this channel (repeatable)")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    p.add_argument("--stream", action="store_true",
                   help="one JSON line (the --json table so far) every second, flushed; a log is followed")
    a = p.parse_args(argv)
    if bool(a.log) == a.live:
        p.error("give a LOG or --live")
    if a.seconds is not None and not (a.seconds >= 0 and math.isfinite(a.seconds)):
        p.error(f"--seconds {a.seconds}: a time in seconds, 0 or more")
    decoder = rig_lcmlog.Decoder(roster=rig_trust.Roster(a.roster) if a.roster else None)
    if a.stream:
        return run_stream(a, decoder)
    error, fragments = None, 0
    if a.live:
        channels, fragments = live(a.lcm_url, decoder, LIVE_SECONDS if a.seconds is None else a.seconds,
                                   set(a.channel))
    else:
        channels, error = from_log(a.log, decoder, set(a.channel))
    if a.json:
        json.dump(table(channels, fragments, error), sys.stdout, indent=1)
        print()
    else:
        print_table(channels)
        if fragments:
            print(f"\n{fragments} fragmented datagrams seen (large messages; not reassembled live)")
    if error:
        print(f"rig_spy: {error} (the channels above are what was read before it)", file=sys.stderr)
        return 1
    return 0


def run_stream(a, decoder):
    stream = Stream(f"live {a.lcm_url}" if a.live else f"log {a.log}", a.seconds)
    try:
        if a.live:
            live(a.lcm_url, decoder, a.seconds, set(a.channel), stream)
            return 0
        error = stream_log(a.log, decoder, set(a.channel), stream)
    except BrokenPipeError:  # the reader has gone: nothing more to say, to anyone
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except KeyboardInterrupt:
        return 0
    if error:
        print(f"rig_spy: {error} (the last line holds the channels read before it)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
