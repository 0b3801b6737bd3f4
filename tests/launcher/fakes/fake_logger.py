"""A stand-in for fleet-logger: subscribes nothing, creates the ready file and the log, and
leaves by itself once the fake world has written its summary (the real one leaves once the
run's end is logged), or on SIGINT / SIGTERM."""

import os
import signal
import sys
import time

import json

from fake_common import RECORD_DIR, option


def main():
    argv = sys.argv[1:]
    if RECORD_DIR:  # its arguments only: the tests count the world's and agents' pid files
        with open(os.path.join(RECORD_DIR, "logger.json"), "w", encoding="utf-8") as stream:
            json.dump(argv, stream)
    log_path = argv[-1]
    summary = os.path.join(os.path.dirname(log_path), "summary.json")
    with open(log_path, "wb") as log:
        log.write(b"fake log")  # the tests check that the launcher keeps it
    ready = option(argv, "--ready-file")
    if ready:
        with open(ready, "w", encoding="utf-8"):
            pass
    stopping = []
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stopping.append(True))
    while not stopping and not os.path.exists(summary):
        time.sleep(0.02)
    return 0


if __name__ == "__main__":
    sys.exit(main())
