#!/usr/bin/env python3
"""rig_trust.py: the rig's signed envelopes for the Python tools (launcher, log reader).

The same format as libs/transport/envelope.h: an lcmt_envelope carries one inner message,
signed with Ed25519 by its sender's roster key over
    b"crane-rig envelope v1\\0" + channel + b"\\0" + session_id + b"\\0" + sender + b"\\0"
    + counter (8 bytes big-endian) + utime (8 bytes big-endian, the signed wall time) + payload.
The signatures themselves are libsodium's (crypto_sign_detached / crypto_sign_verify_detached,
called through ctypes from Debian's libsodium23): no cryptography is written here.

Rosters and key files are the ones rig-keys writes (libs/transport/roster.h, keys.h); they are
read with patterns for exactly that format (stdlib only, no YAML library).
"""
import ctypes
import ctypes.util
import os
import re
import stat
import struct
import time

DOMAIN = b"crane-rig envelope v1\0"
ENVELOPE_TYPE = "lcmt_envelope"
SIGNATURE_BYTES = 64
MAX_PAYLOAD = 131072


class TrustError(Exception):
    pass


_sodium = None


def sodium():
    """libsodium through ctypes, initialised once. TrustError if it is not installed."""
    global _sodium
    if _sodium is None:
        name = ctypes.util.find_library("sodium") or "libsodium.so.23"
        try:
            lib = ctypes.CDLL(name)
        except OSError as e:
            raise TrustError(f"libsodium is not available ({e}); install libsodium23") from e
        if lib.sodium_init() < 0:
            raise TrustError("libsodium could not be initialised")
        lib.crypto_sign_detached.argtypes = [ctypes.c_char_p, ctypes.c_void_p, ctypes.c_char_p,
                                             ctypes.c_ulonglong, ctypes.c_char_p]
        lib.crypto_sign_verify_detached.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_ulonglong,
                                                    ctypes.c_char_p]
        _sodium = lib
    return _sodium


def signed_bytes(channel, session_id, sender, counter, utime, payload):
    return (DOMAIN + channel.encode() + b"\0" + session_id.encode() + b"\0" + sender.encode() + b"\0" +
            struct.pack(">qq", counter, utime) + payload)


class Roster:
    """session_id, lcm_url and members {id: {"role", "crane", "public_key" (bytes)}}."""

    MEMBER = re.compile(r"\s*-\s*\{id:\s*([^,\s]+),\s*role:\s*(\w+)(?:,\s*crane:\s*([^,\s]+))?,"
                        r"\s*public_key:\s*([0-9a-fA-F]{64})\}\s*$")

    def __init__(self, path):
        self.path = path
        self.members = {}
        self.session_id = self.lcm_url = None
        with open(path) as f:
            for number, line in enumerate(f, 1):
                m = re.match(r"\s*session_id:\s*(\S+)\s*$", line)
                if m:
                    self.session_id = m.group(1)
                    continue
                m = re.match(r"\s*lcm_url:\s*(\S+)\s*$", line)
                if m:
                    self.lcm_url = m.group(1)
                    continue
                m = self.MEMBER.match(line)
                if m:
                    self.members[m.group(1)] = {"role": m.group(2), "crane": m.group(3),
                                                "public_key": bytes.fromhex(m.group(4))}
        if not self.session_id or not self.members:
            raise TrustError(f"{path}: not a roster (session_id and members expected)")


def load_key(path):
    """(id, secret key bytes) of a rig-keys private key file; refuses group/other access."""
    st = os.lstat(path)
    if not stat.S_ISREG(st.st_mode):
        raise TrustError(f"{path}: the private key must be a regular file (not a link)")
    if st.st_mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise TrustError(f"{path}: private key file has mode {stat.S_IMODE(st.st_mode):04o}: it must be 0600")
    if st.st_uid != os.geteuid():
        raise TrustError(f"{path}: private key file is owned by another user")
    ident = secret = None
    with open(path) as f:
        for line in f:
            if line.startswith("id: "):
                ident = line[4:].strip()
            elif line.startswith("secret_key: "):
                secret = bytes.fromhex(line[12:].strip())
    if not ident or secret is None or len(secret) != 64:
        raise TrustError(f"{path}: needs 'id' and a 128-hex-digit 'secret_key'")
    return ident, secret


def parse_envelope(data, fingerprint):
    """(session_id, sender, counter, payload, signature, utime) of an lcmt_envelope packet, or
    None if it is not one (wrong fingerprint, bad lengths)."""
    try:
        if len(data) < 8 or struct.unpack_from(">Q", data, 0)[0] != fingerprint:
            return None
        (utime,) = struct.unpack_from(">q", data, 8)
        pos = 16
        strings = []
        for _ in range(2):
            (n,) = struct.unpack_from(">i", data, pos)
            pos += 4
            if n < 1 or n > 65 or pos + n > len(data) or data[pos + n - 1] != 0:
                return None
            strings.append(data[pos:pos + n - 1].decode("ascii"))
            pos += n
        counter, size = struct.unpack_from(">qi", data, pos)
        pos += 12
        if size < 0 or size > MAX_PAYLOAD or pos + size + SIGNATURE_BYTES != len(data):
            return None
        payload = bytes(data[pos:pos + size])
        signature = bytes(data[pos + size:])
        return strings[0], strings[1], counter, payload, signature, utime
    except (struct.error, UnicodeDecodeError):
        return None


# What each role may publish (libs/transport/roster.cc, MayPublish); heartbeats: everyone.
MAY_PUBLISH = {
    "physics": {"world_state", "scene_description", "events", "instructor_events", "input_journal"},
    "operator": {"operator_command"},
    "instructor": {"instructor_command"},
    "supervisor": {"session_notice"},
    "observer": set(),
}


def verify(roster, channel, envelope):
    """True if the envelope is this roster's session, its sender's role may publish on
    `channel`, and it is signed by the sender's key."""
    session_id, sender, counter, payload, signature, utime = envelope
    member = roster.members.get(sender)
    if session_id != roster.session_id or member is None:
        return False
    if channel != "heartbeat" and channel not in MAY_PUBLISH.get(member["role"], set()):
        return False
    message = signed_bytes(channel, session_id, sender, counter, utime, payload)
    return sodium().crypto_sign_verify_detached(signature, message, len(message), member["public_key"]) == 0


class Signer:
    """Seals messages as one roster member (the launcher: session notices)."""

    def __init__(self, roster, key_file, fingerprint):
        self.sender, self.secret = load_key(key_file)
        if self.sender not in roster.members:
            raise TrustError(f"{key_file}: '{self.sender}' is not in the roster {roster.path}")
        self.session_id = roster.session_id
        self.fingerprint = fingerprint
        self.counter = int(time.time() * 1e6)

    def seal(self, channel, payload):
        self.counter += 1
        utime = int(time.time() * 1e6)
        message = signed_bytes(channel, self.session_id, self.sender, self.counter, utime, payload)
        signature = ctypes.create_string_buffer(SIGNATURE_BYTES)
        sodium().crypto_sign_detached(signature, None, message, len(message), self.secret)

        def lcm_string(text):
            raw = text.encode() + b"\0"
            return struct.pack(">i", len(raw)) + raw

        return (struct.pack(">Qq", self.fingerprint, utime) + lcm_string(self.session_id) +
                lcm_string(self.sender) + struct.pack(">qi", self.counter, len(payload)) + payload +
                signature.raw)
