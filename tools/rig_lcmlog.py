#!/usr/bin/env python3
"""rig_lcmlog.py: read lcm-logger files and decode the rig's crane_msgs types, stdlib only.

Used by tools/rig_launcher.py (screenshot times) and tests/integration (assertions on the
recorded session). The message layouts are read from lcmtypes/*.lcm at run time, so a field
added there is picked up without editing this file; each type's fingerprint is computed the
way lcm-gen computes it (checked against the generated headers: see `selftest`), so packets of
another type or with a wrong fingerprint are told apart from the rig's own, and a body that
does not decode to exactly its length is dropped (the log of a hostile-packet drill holds many).

Signed sessions: every rig message travels inside an lcmt_envelope (libs/transport/envelope.h);
the decoder opens it and decodes the payload as the channel's type. With a roster (--roster, or
Decoder(roster=...)) every envelope must verify against it (signatures via libsodium, see
rig_trust.py) and anything else is dropped as invalid; without one, envelopes are opened
unverified, and plain messages of logs recorded before signing are read as they are. The sender
and session of each message are in its "_sender" and "_session" keys.

lcm-logger file format: a sequence of events, all big-endian:
    uint32 sync 0xEDA1DA01, int64 event number, int64 timestamp (wall, microseconds),
    int32 channel length, int32 data length, channel bytes, data bytes.
LCM encoding: 8-byte fingerprint, then the fields in order; integers and IEEE floats
big-endian, boolean as int8, string as int32 length (including the NUL) + bytes + NUL, nested
structs without their own fingerprint.

Command line (each prints JSON on stdout):
    rig_lcmlog.py summary LOG          channels, counts, heartbeat senders, command stations
    rig_lcmlog.py timeline LOG         sim times of the lift's phases (for screenshots)
    rig_lcmlog.py hold-latency LOG --station S --crane-index N
                                       last command of S -> first world_state with that crane
                                       not running (control_state != 0), both as logged (wall)
                                       [--before-us US] (only commands logged before US)
    rig_lcmlog.py owners LOG --crane-index N    owner_station values seen in world states
    rig_lcmlog.py wait-sim LOG T [--timeout-s S]
                                       follow a log being written until sim time T; exit 1
                                       if not reached within S seconds
    rig_lcmlog.py selftest [HEADER_DIR] fingerprints vs the generated C++ headers
"""
import argparse
import collections
import glob
import json
import math
import os
import re
import socket
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rig_trust  # noqa: E402

SYNC = 0xEDA1DA01
EVENT_HEADER = struct.Struct(">IqqII")  # sync, event number, timestamp us, channel len, data len
MAX_FIELD_BYTES = 1 << 24  # a sane bound for one logged event (LCM's own limit is far lower)

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_LCMTYPES = os.path.join(HERE, "..", "lcmtypes")

# channel -> message type (libs/transport/channels.h)
CHANNEL_TYPES = {
    "world_state": "lcmt_world_state",
    "scene_description": "lcmt_scene_description",
    "operator_command": "lcmt_operator_command",
    "events": "lcmt_alarm",
    "heartbeat": "lcmt_heartbeat",
    "instructor_command": "lcmt_instructor_command",
    "session_notice": "lcmt_session_notice",
    "instructor_events": "lcmt_alarm",
    "input_journal": "lcmt_input",
}

PRIMITIVES = {
    "int8_t": struct.Struct(">b"), "int16_t": struct.Struct(">h"), "int32_t": struct.Struct(">i"),
    "int64_t": struct.Struct(">q"), "byte": struct.Struct(">B"), "boolean": struct.Struct(">b"),
    "float": struct.Struct(">f"), "double": struct.Struct(">d"),
}


# ---------------------------------------------------------------- log file

def read_log(path, channels=None):
    """Yields (timestamp_us, channel, data) for every event of an lcm-logger file.

    A truncated last event (the logger killed mid-write) ends the iteration quietly; a bad sync
    word raises ValueError naming the offset.
    """
    with open(path, "rb") as f:
        offset = 0
        while True:
            head = f.read(EVENT_HEADER.size)
            if len(head) < EVENT_HEADER.size:
                return
            sync, _number, utime, clen, dlen = EVENT_HEADER.unpack(head)
            if sync != SYNC:
                raise ValueError(f"{path}: bad sync word 0x{sync:08x} at byte {offset}")
            if clen > 4096 or dlen > MAX_FIELD_BYTES:
                raise ValueError(f"{path}: implausible event sizes {clen}/{dlen} at byte {offset}")
            channel = f.read(clen)
            data = f.read(dlen)
            if len(channel) < clen or len(data) < dlen:
                return
            offset += EVENT_HEADER.size + clen + dlen
            name = channel.decode("utf-8", "replace")
            if channels is None or name in channels:
                yield utime, name, data


# ---------------------------------------------------------------- .lcm files

class Member:
    def __init__(self, type_name, name, dims):
        self.type_name = type_name  # primitive name or struct name without package
        self.name = name
        self.dims = dims            # list of (mode, size): mode 0 const (size int text), 1 var


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def parse_lcm_dir(directory=DEFAULT_LCMTYPES):
    """{struct name: [Member]} from every .lcm file of directory (the subset of the LCM language
    the rig uses: one package, structs of primitives, strings, nested structs, arrays)."""
    types = {}
    for path in sorted(glob.glob(os.path.join(directory, "*.lcm"))):
        text = _strip_comments(open(path).read())
        for m in re.finditer(r"struct\s+(\w+)\s*\{(.*?)\}", text, flags=re.S):
            members = []
            for decl in m.group(2).split(";"):
                decl = decl.strip()
                if not decl:
                    continue
                if decl.startswith("const "):
                    continue
                dm = re.match(r"([\w.]+)\s+(\w+)\s*((?:\[\s*\w+\s*\]\s*)*)$", decl)
                if not dm:
                    raise ValueError(f"{path}: cannot parse member '{decl}'")
                type_name = dm.group(1).split(".")[-1]
                dims = []
                for size in re.findall(r"\[\s*(\w+)\s*\]", dm.group(3)):
                    dims.append((0 if size.isdigit() else 1, size))
                members.append(Member(type_name, dm.group(2), dims))
            types[m.group(1)] = members
    if not types:
        raise ValueError(f"no .lcm structs under {directory}")
    return types


# ---------------------------------------------------------------- fingerprints (as lcm-gen)

def _s64(v):
    v &= (1 << 64) - 1
    return v - (1 << 64) if v >> 63 else v


def _hash_update(v, c):
    return _s64(((v << 8) ^ (v >> 55)) + c)  # v is signed: >> is arithmetic, as in lcmgen.c


def _hash_string(v, s):
    v = _hash_update(v, len(s))
    for ch in s.encode():
        v = _hash_update(v, ch if ch < 128 else ch - 256)
    return v


def base_hash(members):
    v = 0x12345678
    for m in members:
        v = _hash_string(v, m.name)
        if m.type_name in PRIMITIVES or m.type_name == "string":
            v = _hash_string(v, m.type_name)
        v = _hash_update(v, len(m.dims))
        for mode, size in m.dims:
            v = _hash_update(v, mode)
            v = _hash_string(v, size)
    return v


def fingerprint(types, name, parents=()):
    """The 64-bit fingerprint of struct `name` as unsigned int (getHash() of the C++ code)."""
    if name in parents:
        return 0
    h = base_hash(types[name]) & ((1 << 64) - 1)
    seen = []
    for m in types[name]:
        if m.type_name in types and m.type_name not in seen:
            seen.append(m.type_name)
    for child in seen:
        h = (h + fingerprint(types, child, parents + (name,))) & ((1 << 64) - 1)
    return ((h << 1) + ((h >> 63) & 1)) & ((1 << 64) - 1)


# ---------------------------------------------------------------- decoding

class DecodeError(Exception):
    pass


class Decoder:
    """Decodes the rig's types from the .lcm definitions. decode(type, data) -> dict, or
    raises DecodeError (wrong fingerprint, short or long body, absurd counts, bad string)."""

    MAX_COUNT = 100000

    def __init__(self, lcmtypes_dir=DEFAULT_LCMTYPES, roster=None):
        self.types = parse_lcm_dir(lcmtypes_dir)
        self.fingerprints = {n: fingerprint(self.types, n) for n in self.types}
        self.roster = roster  # rig_trust.Roster: verify every envelope; None: open unverified
        self.unverified = 0   # envelopes refused by the roster

    def decode(self, type_name, data):
        if len(data) < 8:
            raise DecodeError("shorter than a fingerprint")
        (fp,) = struct.unpack_from(">Q", data, 0)
        if fp != self.fingerprints[type_name]:
            raise DecodeError(f"fingerprint 0x{fp:016x} is not {type_name}")
        value, pos = self._struct(type_name, data, 8)
        if pos != len(data):
            raise DecodeError(f"{len(data) - pos} trailing bytes")
        return value

    def decode_channel(self, channel, data):
        """The message of a rig channel (opened from its envelope), or None if it is not a valid
        one of its type (or, with a roster, not validly signed)."""
        type_name = CHANNEL_TYPES.get(channel)
        if type_name is None:
            return None
        envelope = rig_trust.parse_envelope(data, self.fingerprints[rig_trust.ENVELOPE_TYPE])
        if envelope is None and self.roster is not None:
            return None  # unsigned: not part of a signed session
        if envelope is not None:
            if self.roster is not None and not rig_trust.verify(self.roster, channel, envelope):
                self.unverified += 1
                return None
            data = envelope[3]
        try:
            message = self.decode(type_name, data)
        except (DecodeError, struct.error, UnicodeDecodeError, OverflowError):
            return None
        if envelope is not None:
            message["_session"], message["_sender"] = envelope[0], envelope[1]
        return message

    def _struct(self, name, data, pos):
        out = {}
        for m in self.types[name]:
            out[m.name], pos = self._member(m, out, data, pos, 0)
        return out, pos

    def _member(self, m, fields, data, pos, dim):
        if dim < len(m.dims):
            mode, size = m.dims[dim]
            n = int(size) if mode == 0 else fields.get(size)
            if not isinstance(n, int) or n < 0 or n > self.MAX_COUNT:
                raise DecodeError(f"bad count {n} for {m.name}")
            items = []
            for _ in range(n):
                v, pos = self._member(m, fields, data, pos, dim + 1)
                items.append(v)
            return items, pos
        t = m.type_name
        if t == "string":
            (n,) = struct.unpack_from(">i", data, pos)
            pos += 4
            if n < 1 or pos + n > len(data) or data[pos + n - 1] != 0:
                raise DecodeError(f"bad string length {n} for {m.name}")
            return data[pos:pos + n - 1].decode("utf-8"), pos + n
        if t in PRIMITIVES:
            s = PRIMITIVES[t]
            return s.unpack_from(data, pos)[0], pos + s.size
        if t in self.types:
            return self._struct(t, data, pos)
        raise DecodeError(f"unknown type {t}")


def _new_events(f, offset, path):
    """(offset after it, channel, data) of each complete event from `offset` of a log that
    lcm-logger may still be writing (an event cut mid-write is left for the next call)."""
    f.seek(offset)
    while True:
        head = f.read(EVENT_HEADER.size)
        if len(head) < EVENT_HEADER.size:
            return
        sync, _n, _utime, clen, dlen = EVENT_HEADER.unpack(head)
        if sync != SYNC or clen > 4096 or dlen > MAX_FIELD_BYTES:
            raise ValueError(f"{path}: bad event at byte {offset}")
        body = f.read(clen + dlen)
        if len(body) < clen + dlen:
            return
        offset += EVENT_HEADER.size + clen + dlen
        yield offset, body[:clen], body[clen:]


def wait_for_sim_time(path, decoder, target_s, timeout_s, poll_s=0.1):
    """Follows a log that lcm-logger is still writing until a world_state with sim time >=
    target_s is in it. Returns (sim time of that world state or the latest one seen, reached)."""
    import time
    deadline = time.monotonic() + timeout_s
    offset, latest = 0, None
    while True:
        if os.path.exists(path):
            with open(path, "rb") as f:
                for offset, channel, data in _new_events(f, offset, path):
                    if channel != b"world_state":
                        continue
                    msg = decoder.decode_channel("world_state", data)
                    if msg is None:
                        continue
                    t = msg["utime"] * 1e-6
                    latest = t if latest is None else max(latest, t)
                    if t >= target_s:
                        return t, True
        if time.monotonic() > deadline:
            return latest, False
        time.sleep(poll_s)


class LogFollower:
    """Follows a log that lcm-logger is still writing: poll() reads what was added since the
    last call (the event headers only) and decodes the newest world_state of it, or returns None
    if no new one came."""

    def __init__(self, path, decoder):
        self.path, self.decoder, self.offset = path, decoder, 0

    def poll(self):
        if not os.path.exists(self.path):
            return None
        newest = None
        with open(self.path, "rb") as f:
            for self.offset, channel, data in _new_events(f, self.offset, self.path):
                if channel == b"world_state":
                    newest = data
        return None if newest is None else self.decoder.decode_channel("world_state", newest)


def lift_phase(w):
    """The phase of the tailing lift a world state shows, in words."""
    cranes = w.get("cranes", [])
    tied = [c.get("rigging_attached", 0) > 0 for c in cranes]
    supported = w.get("load_supported_fraction", 1.0)
    tilt = w.get("load_tilt_rad", 0.0) * 57.29577951308232
    if w.get("run_state") == 1:
        return "paused"
    if len(tied) >= 2 and all(tied):
        if supported > 0.9:
            return "rigged, on the saddles"
        return "lift-off" if tilt < 5.0 else "tailing"
    if tied and tied[0] and tilt > 60.0:
        return "set down" if supported > 0.9 else "tail released, main holds"
    return "rigging"


def progress_line(w):
    """sim time, phase, tilt and both cranes' loads of a world state, one line with units."""
    parts = [f"sim {w['utime'] * 1e-6:6.1f} s (x{w.get('real_time_factor', 0):.1f})", lift_phase(w),
             f"tilt from horizontal {w.get('load_tilt_rad', 0.0) * 57.29577951308232:5.1f} deg"]
    for c in w.get("cranes", []):
        parts.append(f"{c['name']} {c['hook_load_n'] / 9806.65:5.1f} t {c['capacity_pct']:3.0f} % of chart")
    parts.append(f"load {w.get('load_clearance_m', 0.0):.2f} m above ground")
    return " | ".join(parts)


def printable(text):
    """text with every byte outside printable ASCII shown as \\xNN: nothing from a packet or a
    child's output reaches a terminal or a log raw."""
    return "".join(c if " " <= c <= "~" else f"\\x{ord(c):02x}" for c in str(text))


def publish_udpm(url, channel, payload):
    """Sends one small LCM message (LC02 datagram) to a udpm:// URL's group and port, with the
    URL's ttl (0 if none)."""
    m = re.match(r"udpm://([0-9.]+):(\d+)", url)
    if not m:
        raise ValueError(f"not a udpm URL: {url}")
    ttl = re.search(r"[?&]ttl=(\d+)", url)
    datagram = struct.pack(">II", 0x4C433032, 0) + channel.encode() + b"\0" + payload
    if len(datagram) > 65000:
        raise ValueError("message too large for one datagram")
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    try:
        sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, int(ttl.group(1)) if ttl else 0)
        sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
        sock.sendto(datagram, (m.group(1), int(m.group(2))))
    finally:
        sock.close()


def messages(path, decoder, channels=None):
    """Yields (timestamp_us, channel, message dict) for every valid rig message in the log."""
    for utime, channel, data in read_log(path, channels):
        msg = decoder.decode_channel(channel, data)
        if msg is not None:
            yield utime, channel, msg


# ---------------------------------------------------------------- analyses

def summarize(path, decoder):
    """Counts per channel (all events and valid ones), heartbeat senders, command stations."""
    events = collections.Counter()
    valid = collections.Counter()
    heartbeats = collections.Counter()
    commands = collections.Counter()
    first_us = last_us = None
    world_sim = [None, None]
    boots = []  # each run of physics-proc in the log: a restart starts a new segment
    for utime, channel, data in read_log(path):
        events[channel] += 1
        first_us = utime if first_us is None else first_us
        last_us = utime
        msg = decoder.decode_channel(channel, data)
        if msg is None:
            continue
        valid[channel] += 1
        if channel == "heartbeat":
            heartbeats[f"{msg['process']}/{msg['station_id']}"] += 1
        elif channel == "operator_command":
            commands[msg["station_id"]] += 1
        elif channel == "world_state":
            t = msg["utime"] * 1e-6
            world_sim[0] = t if world_sim[0] is None else world_sim[0]
            world_sim[1] = t
            if not boots or boots[-1]["boot_id_int"] != msg["boot_id"]:
                boots.append({"boot_id": f"{msg['boot_id']:016x}", "first_wall_us": utime, "first_sim_s": t})
                boots[-1]["boot_id_int"] = msg["boot_id"]
            boots[-1]["last_sim_s"] = t
    return {
        "events": dict(events), "valid": dict(valid), "heartbeats": dict(heartbeats),
        "command_stations": dict(commands),
        "wall_span_s": (last_us - first_us) * 1e-6 if first_us is not None else 0.0,
        "world_sim_span_s": world_sim,
        "physics_boots": [{k: v for k, v in b.items() if k != "boot_id_int"} for b in boots],
    }


def timeline(path, decoder):
    """Sim times of the lift's phases, from the world states:
    first/last: first and last world state; vertical: first tilt above 88 deg;
    before_slew: the last world state before the main crane's slew starts after vertical
    (|slew rate| > 0.002 rad/s), else the last vertical one; set_down: first time the load stands
    (tilt > 80 deg) with more than 90 % of its weight on supports; released: tail's rigging 0."""
    out = {"first": None, "last": None, "vertical": None, "before_slew": None,
           "set_down": None, "released": None, "max_tilt_deg": 0.0}
    last_vertical_still = None
    slewing_seen = False
    previous = None
    for _, _, ws in messages(path, decoder, {"world_state"}):
        t = ws["utime"] * 1e-6
        tilt = math.degrees(ws["load_tilt_rad"])
        if not math.isfinite(t) or not math.isfinite(tilt):
            continue
        # A hostile-packet drill logs well-formed world states of its own (NaN poses, samples):
        # keep only those that continue physics-proc's sim clock.
        if previous is not None and not (previous <= t < previous + 30.0):
            continue
        previous = t
        out["first"] = t if out["first"] is None else out["first"]
        out["last"] = t
        out["max_tilt_deg"] = max(out["max_tilt_deg"], tilt)
        cranes = {c["crane_index"]: c for c in ws["cranes"]}
        main, tail = cranes.get(0), cranes.get(1)
        if tilt > 88.0 and out["vertical"] is None:
            out["vertical"] = t
        if out["vertical"] is not None and main is not None and not slewing_seen:
            if abs(main["slew_rate_rad_s"]) > 0.002:
                slewing_seen = True
                out["before_slew"] = last_vertical_still
            else:
                last_vertical_still = t
        if tail is not None and out["vertical"] is not None and out["released"] is None:
            if tail["rigging_attached"] == 0:
                out["released"] = t
        if out["set_down"] is None and tilt > 80.0 and ws["load_supported_fraction"] > 0.9:
            out["set_down"] = t
    if out["before_slew"] is None:
        out["before_slew"] = last_vertical_still
    return out


def hold_latency(path, decoder, station, crane_index, before_us=None):
    """Last operator_command of `station` (logged before `before_us`, wall microseconds, if
    given: a console restarted later sends again) and the first world_state after it in which
    crane `crane_index` is no longer running (control_state not 0: not armed, e-stop, held by
    the watchdog, free or dead-man released), by the logger's wall timestamps."""
    last_cmd_us = None
    for utime, _, cmd in messages(path, decoder, {"operator_command"}):
        if cmd["station_id"] == station and (before_us is None or utime < before_us):
            last_cmd_us = utime
    if last_cmd_us is None:
        return {"error": f"no operator_command from {station}"}
    out = {"last_command_us": last_cmd_us, "held_us": None, "held_sim_s": None}
    for utime, _, ws in messages(path, decoder, {"world_state"}):
        if utime <= last_cmd_us:
            continue
        for c in ws["cranes"]:
            if c["crane_index"] == crane_index and c["control_state"] != 0:
                out["held_us"] = utime
                out["held_sim_s"] = ws["utime"] * 1e-6
                out["latency_s"] = (utime - last_cmd_us) * 1e-6
                return out
    out["error"] = "crane never held after the last command"
    return out


def owners(path, decoder, crane_index):
    """{owner_station: number of world states} for one crane."""
    seen = collections.Counter()
    for _, _, ws in messages(path, decoder, {"world_state"}):
        for c in ws["cranes"]:
            if c["crane_index"] == crane_index:
                seen[c["owner_station"]] += 1
    return dict(seen)


def selftest(header_dir, decoder):
    """Compares each computed base hash with the constant lcm-gen wrote into the header."""
    result = {}
    ok = True
    for name, members in decoder.types.items():
        path = os.path.join(header_dir, name + ".hpp")
        if not os.path.exists(path):
            continue
        m = re.search(r"uint64_t hash = (0x[0-9a-f]+)LL", open(path).read())
        if not m:
            continue
        expected = int(m.group(1), 16)
        got = base_hash(members) & ((1 << 64) - 1)
        result[name] = expected == got
        ok = ok and expected == got
    return ok, result


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--lcmtypes", default=DEFAULT_LCMTYPES, help="folder of the .lcm files")
    p.add_argument("--roster", help="verify every envelope against this session roster")
    sub = p.add_subparsers(dest="command", required=True)
    for name in ("summary", "timeline"):
        sub.add_parser(name).add_argument("log")
    h = sub.add_parser("hold-latency")
    h.add_argument("log")
    h.add_argument("--station", required=True)
    h.add_argument("--crane-index", type=int, default=0)
    h.add_argument("--before-us", type=int)
    o = sub.add_parser("owners")
    o.add_argument("log")
    o.add_argument("--crane-index", type=int, default=0)
    w = sub.add_parser("wait-sim")
    w.add_argument("log")
    w.add_argument("sim_time_s", type=float)
    w.add_argument("--timeout-s", type=float, default=60.0)
    s = sub.add_parser("selftest")
    s.add_argument("header_dir", nargs="?")
    args = p.parse_args(argv)
    decoder = Decoder(args.lcmtypes, rig_trust.Roster(args.roster) if args.roster else None)
    if args.command == "summary":
        out = summarize(args.log, decoder)
    elif args.command == "timeline":
        out = timeline(args.log, decoder)
    elif args.command == "hold-latency":
        out = hold_latency(args.log, decoder, args.station, args.crane_index, args.before_us)
    elif args.command == "wait-sim":
        t, reached = wait_for_sim_time(args.log, decoder, args.sim_time_s, args.timeout_s)
        print(json.dumps({"sim_time_s": t, "reached": reached}))
        return 0 if reached else 1
    elif args.command == "owners":
        out = owners(args.log, decoder, args.crane_index)
    else:
        header_dir = args.header_dir or next(iter(sorted(glob.glob(
            os.path.join(HERE, "..", "build*", "lcmtypes", "include", "crane_msgs")))), None)
        if header_dir is None:
            print("selftest: no generated headers found; pass HEADER_DIR", file=sys.stderr)
            return 2
        ok, out = selftest(header_dir, decoder)
        print(json.dumps(out, indent=1))
        return 0 if ok and out else 1
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
