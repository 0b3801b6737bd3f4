"""LCM URLs and run ids."""

import os
import random
import secrets
import time
import urllib.parse

LCM_GROUP = "239.255.76.67"
# Below Linux's ephemeral range (32768-60999): an LCM port there can collide with a send socket's
# ephemeral port (bind: Address already in use). Room above for a run's lanes (up to 1024 + 2,
# fd_limit.MAX_LANES).
PORT_RANGE = (10000, 28000)


# The kernel receive buffer every Fleet process asks for: the default (about 200 KB) overflows in
# a lockstep burst and the recorder loses frames (docs/reliability.md).
RECV_BUF_SIZE = 8388608


def fresh_lcm_url(rng=None):
    """A host-local udpm URL on a port of its own, so parallel runs never hear each other."""
    if rng is None:
        rng = random.Random(os.getpid() * 1_000_003 ^ time.time_ns())
    port = rng.randrange(*PORT_RANGE)
    return f"udpm://{LCM_GROUP}:{port}?ttl=0&recv_buf_size={RECV_BUF_SIZE}"


def with_receive_buffer(url):
    """A udpm URL with recv_buf_size set as the launcher's own URLs have it (a socket option of
    each receiver: the processes still share the group and port); other URLs unchanged."""
    parsed = urllib.parse.urlsplit(url)
    if parsed.scheme != "udpm" or "recv_buf_size" in urllib.parse.parse_qs(parsed.query):
        return url
    query = f"{parsed.query}&recv_buf_size={RECV_BUF_SIZE}" if parsed.query else f"recv_buf_size={RECV_BUF_SIZE}"
    return urllib.parse.urlunsplit(parsed._replace(query=query))


def new_run_id():
    """12 random hex characters."""
    return secrets.token_hex(6)


def udpm_endpoint(url):
    """(group, port, ttl) of a udpm:// URL, or None for another provider."""
    parsed = urllib.parse.urlsplit(url)
    if parsed.scheme != "udpm":
        return None
    host, _, port = parsed.netloc.partition(":")
    try:
        port_number = int(port) if port else 7667
        ttl = int(urllib.parse.parse_qs(parsed.query).get("ttl", ["0"])[0])
    except ValueError as error:
        raise ValueError(f"bad LCM URL '{url}': {error}") from error
    return (host or LCM_GROUP, port_number, ttl)


def check_lcm_url(url):
    """Raises ValueError with a reason when url is not an LCM URL the launcher can use."""
    parsed = urllib.parse.urlsplit(url)
    if not parsed.scheme or "://" not in url:
        raise ValueError(f"bad LCM URL '{url}': expected e.g. udpm://{LCM_GROUP}:7667?ttl=0")
    if parsed.scheme == "memq":
        raise ValueError(f"LCM URL '{url}' is in-process only (memq): processes cannot share it")
    endpoint = udpm_endpoint(url)
    if endpoint and not 0 < endpoint[1] < 65536:
        raise ValueError(f"bad LCM URL '{url}': port must be in 1..65535")
