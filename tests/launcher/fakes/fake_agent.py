"""A stand-in for fleet-agent. FAKE_AGENT picks the behavior (normal by default) of the robot ids
in FAKE_AGENT_IDS (comma list; default every id): normal (exits when the fake world's stop file
appears, or on SIGINT), crash (exit 3 at once), deaf (ignores the stop file, exits on SIGINT),
stubborn (ignores SIGINT and SIGTERM)."""

import os
import signal
import sys
import time

from fake_common import option, record, stop_file


def main():
    argv = sys.argv[1:]
    robot_id = option(argv, "--id")
    record(f"agent-{robot_id}", argv)
    print(f"fake agent {robot_id} up", flush=True)
    ids = os.environ.get("FAKE_AGENT_IDS")
    behavior = "normal"
    if ids is None or robot_id in ids.split(","):
        behavior = os.environ.get("FAKE_AGENT", "normal")
    if behavior == "crash":
        return 3
    if behavior == "stubborn":
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        while True:
            time.sleep(0.05)
    stopped = []
    signal.signal(signal.SIGINT, lambda *_: stopped.append(1))
    if behavior == "deaf":
        while not stopped:
            time.sleep(0.02)
        return 0
    while not stopped and not os.path.exists(stop_file()):
        time.sleep(0.02)
    return 0


if __name__ == "__main__":
    sys.exit(main())
