"""`tools/fleet keygen FILE` and the launcher's side of `run --auth-key FILE`: the key file rules
are the Python SDK's (agent/python/fleet_agent/auth.py, the same as fleet-sim's and fleet-agent's)."""

import importlib.util
import os
import shlex

from .errors import EXIT_USAGE, FleetError
from .paths import PROJECT_ROOT

KEYGEN_HELP = """usage: tools/fleet keygen FILE

Creates FILE (mode 0600, it must not exist) holding a fresh 32-byte secret as 64 hex digits, for
`tools/fleet run --auth-key FILE` (and fleet-sim / fleet-agent --auth-key FILE): every message of
the run is then signed (HMAC-SHA256 under a per-run key) and unsigned or forged ones are dropped
(docs/reliability.md, "Signed messages"). Every host of the fleet needs the same file; it prints
how to copy it."""


def fleet_auth():
    """The SDK's auth module, loaded from this tree by its path: the launcher runs before (and
    without) the SDK's installation, and the module needs only the standard library."""
    path = PROJECT_ROOT / "agent" / "python" / "fleet_agent" / "auth.py"
    spec = importlib.util.spec_from_file_location("fleet_auth", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check_key_file(path):
    """Raises a one-line FleetError (exit 2) when `path` is no usable key file."""
    auth = fleet_auth()
    try:
        auth.load_key_file(path)
    except auth.KeyFileError as error:
        raise FleetError(str(error), EXIT_USAGE) from None


def write_key_file(path):
    """Creates `path` with mode 0600 and a fresh secret; never overwrites."""
    text = fleet_auth().new_key_text()
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:
        raise FleetError(f"{path} exists: keygen never overwrites a key (remove it first)",
                         EXIT_USAGE) from None
    except OSError as error:
        raise FleetError(f"cannot create {path}: {error.strerror}", EXIT_USAGE) from None
    with os.fdopen(fd, "w") as out:
        out.write(text)
    os.chmod(path, 0o600)  # whatever the umask


def copy_hint(path):
    """How to give the key to another host, one line per step."""
    quoted = shlex.quote(str(path))
    return [f"copy it to each host of the fleet: scp -p {quoted} HOST:{quoted}",
            f"and there: chmod 600 {quoted}; then run with --auth-key {quoted} on every host"]


def keygen_command(_paths, argv):
    if argv and argv[0] in ("-h", "--help"):
        print(KEYGEN_HELP)
        return 0
    if not argv:
        raise FleetError("needs FILE (usage: tools/fleet keygen FILE)", EXIT_USAGE)
    if len(argv) != 1:
        raise FleetError(f"keygen takes one FILE (got {' '.join(argv)})", EXIT_USAGE)
    path = argv[0]
    write_key_file(path)
    print(f"keygen: wrote {path} (32-byte secret, mode 0600)")
    for line in copy_hint(path):
        print(f"keygen: {line}")
    return 0
