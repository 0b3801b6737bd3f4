"""A stand-in for fleet-logcheck: records its arguments and judges every log complete."""

import json
import sys

from fake_common import record


def main():
    record("logcheck", sys.argv[1:])
    print(json.dumps({"world_frames": 1, "first_tick": 0, "last_tick": 0, "missing_ticks": 0,
                      "repeated_ticks": 0, "first_gaps": [], "run_end_seen": True,
                      "continuous": True, "foreign_frames": 0, "read_problem": ""}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
