"""Shared by the fake executables: where to record what they were asked, and the stop file."""

import json
import os

RECORD_DIR = os.environ.get("FAKE_RECORD_DIR", "")


def option(argv, name, default=None):
    """The value after `name` in argv, or default."""
    if name in argv:
        index = argv.index(name)
        if index + 1 < len(argv):
            return argv[index + 1]
    return default


def record(name, argv):
    """Writes <name>.json (argv) and then <name>.pid, so the pid file means 'started'."""
    if not RECORD_DIR:
        return
    with open(os.path.join(RECORD_DIR, f"{name}.json"), "w", encoding="utf-8") as stream:
        json.dump(argv, stream)
    with open(os.path.join(RECORD_DIR, f"{name}.pid"), "w", encoding="utf-8") as stream:
        stream.write(str(os.getpid()))


def stop_file():
    return os.path.join(RECORD_DIR, "stop")

