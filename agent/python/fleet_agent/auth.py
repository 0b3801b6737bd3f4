"""Signed Fleet messages, the Python side of protocol/message_auth.h (docs/reliability.md,
"Signed messages"). Pure standard library (hmac, hashlib); no LCM. Agent(auth_key_file=...)
uses it; it stands alone for other tools too (`from fleet_agent import auth`).

A keyed run's every LCM message is its usual encoding followed by a trailer:
``b"FLA1" + HMAC-SHA256(run_key, channel + b"\\0" + payload)`` with
``run_key = HMAC-SHA256(secret, run_id)``. Generated decoders ignore the trailer.

An agent with a key, per message it receives on ``channel`` with bytes ``data``::

    secret = auth.load_key_file(path)        # once; KeyFileError is one line
    key = auth.run_key(secret, announce.run_id)  # from an ANNOUNCE that verifies with it
    payload = auth.verify(key, channel, data)    # None: drop it
    lc.publish(channel, auth.sign(key, channel, msg.encode()))
"""

import hashlib
import hmac
import os
import stat

MAGIC = b"FLA1"
TAG_SIZE = 32
TRAILER_SIZE = len(MAGIC) + TAG_SIZE
MIN_SECRET_BYTES = 32
_HEX = set(b"0123456789abcdefABCDEF")


class KeyFileError(ValueError):
    """A key file that must not be used; its text is one line naming the file."""


def parse_secret(raw):
    """The secret in a key file's bytes: hex digits when it is only that (an even count, surrounding
    whitespace ignored), else the bytes as they are. ValueError when shorter than 32 bytes."""
    text = raw.strip()
    if text and len(text) % 2 == 0 and all(b in _HEX for b in text):
        secret = bytes.fromhex(text.decode("ascii"))
    else:
        secret = bytes(raw)
    if len(secret) < MIN_SECRET_BYTES:
        raise ValueError(f"the secret has {len(secret)} bytes, at least {MIN_SECRET_BYTES} needed "
                         "(tools/fleet keygen FILE makes one)")
    return secret


def key_mode_problem(mode):
    """Why a key file of this st_mode must not be used, or None: group or others may read it."""
    if mode & 0o077 == 0:
        return None
    return f"mode {stat.S_IMODE(mode):04o} lets group or others read it (chmod 600 the file)"


def load_key_file(path):
    """The secret of key file `path`; KeyFileError (one line) when missing, open to others or short."""
    what = f"--auth-key {path}: "
    try:
        info = os.stat(path)
        if not stat.S_ISREG(info.st_mode):
            raise KeyFileError(what + "not a regular file")
        problem = key_mode_problem(info.st_mode)
        if problem:
            raise KeyFileError(what + problem)
        with open(path, "rb") as handle:
            raw = handle.read()
    except OSError as error:
        raise KeyFileError(what + (error.strerror or str(error))) from None
    try:
        return parse_secret(raw)
    except ValueError as error:
        raise KeyFileError(what + str(error)) from None


def new_key_text():
    """A fresh key file's text: 32 random bytes as 64 hex digits and a newline."""
    return os.urandom(MIN_SECRET_BYTES).hex() + "\n"


def run_key(secret, run_id):
    """The run's key: HMAC-SHA256(secret, run_id), so one run's messages do not verify in another."""
    return hmac.new(secret, run_id.encode("utf-8"), hashlib.sha256).digest()


def _tag(key, channel, payload):
    return hmac.new(key, channel.encode("utf-8") + b"\0" + payload, hashlib.sha256).digest()


def sign(key, channel, payload):
    """`payload` (an encoded message) with its trailer, ready for lcm.publish(channel, ...)."""
    return bytes(payload) + MAGIC + _tag(key, channel, bytes(payload))


def verify(key, channel, data):
    """The payload of `data` when its trailer is this run's for `channel`, else None."""
    data = bytes(data)
    if len(data) < TRAILER_SIZE or data[-TRAILER_SIZE:-TAG_SIZE] != MAGIC:
        return None
    payload = data[:-TRAILER_SIZE]
    if not hmac.compare_digest(_tag(key, channel, payload), data[-TAG_SIZE:]):
        return None
    return payload


def has_trailer(data):
    """Whether `data` ends like a signed message (no key needed; the tag is not checked)."""
    return len(data) >= TRAILER_SIZE and bytes(data[-TRAILER_SIZE:-TAG_SIZE]) == MAGIC
