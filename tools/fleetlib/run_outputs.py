"""Where a run's outputs go: an --out directory checked writable before anything starts, and a
summary that is never lost (written to DIR/summary.json, else to a fallback path that is named)."""

import json
import os
import tempfile
from pathlib import Path

from .errors import EXIT_USAGE, FleetError


def check_writable(directory):
    """Raises FleetError (exit 2) naming the directory and the cause when a file cannot be
    created in it (read-only file system, no permission, not a directory)."""
    try:
        handle, probe = tempfile.mkstemp(prefix=".fleet-write-check-", dir=directory)
        os.close(handle)
        os.unlink(probe)
    except OSError as error:
        raise FleetError(f"output directory {directory} is not writable: "
                         f"{error.strerror or error}", EXIT_USAGE) from None


def fallback_summary_path(run_id):
    """$TMPDIR/fleet-summary-<run id>.json."""
    return Path(tempfile.gettempdir()) / f"fleet-summary-{run_id}.json"


def write_json_atomically(path, document):
    """PATH.tmp then rename; the temporary file is removed when the write fails."""
    tmp = Path(str(path) + ".tmp")
    try:
        tmp.write_text(json.dumps(document, indent=2) + "\n", encoding="utf-8")
        tmp.replace(path)
    except OSError:
        try:
            tmp.unlink()
        except OSError:
            pass
        raise


def store_summary(summary, path, fallback):
    """Writes summary to path, else to fallback. Returns (where it is, or None, and a one-line
    note when it is not at path)."""
    try:
        write_json_atomically(path, summary)
        return path, None
    except OSError as error:
        cause = f"cannot write {path}: {error.strerror or error}"
    try:
        write_json_atomically(fallback, summary)
        return fallback, f"{cause}; the summary is in {fallback}"
    except OSError as error:
        return None, f"{cause}; nor {fallback}: {error.strerror or error}"
