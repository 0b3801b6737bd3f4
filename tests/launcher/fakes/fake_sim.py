"""A stand-in for fleet-sim. FAKE_SIM picks the behavior of a run: complete (default), abort,
hang (until SIGINT), stubborn (ignores SIGINT and SIGTERM), crash, nosummary, badinput.
FAKE_SIM_CHECK=bad makes --check refuse the scenario."""

import json
import os
import signal
import sys
import time

from fake_common import option, record, stop_file

BEHAVIOR = os.environ.get("FAKE_SIM", "complete")


def write_summary(path, robots, outcome):
    summary = {
        "scenario": "fake", "seed": int(option(sys.argv, "--seed", "1")), "mode": "lockstep",
        "run_id": option(sys.argv, "--run-id"), "controller": "thesis", "ticks": 600,
        "sim_time_s": 10.0, "wall_time_s": 0.5, "real_time_factor": 20.0, "outcome": outcome,
        "robots": [{"id": i, "status": "reached" if outcome == "all_reached" else "running",
                    "reached_goal": outcome == "all_reached", "time_to_goal_s": 8.5 + i,
                    "path_length_m": 21.25, "straight_line_m": 20.0, "min_clearance_m": 0.75,
                    "collisions": {"static": 0, "moving": 1, "robot": 2},
                    "collisions_at_fault": {"static": 0, "moving": 0, "robot": 1},
                    "collisions_struck": {"static": 0, "moving": 1, "robot": 1},
                    "missed_deadlines": 0} for i in range(robots)],
    }
    with open(path, "w", encoding="utf-8") as stream:
        json.dump(summary, stream)


def main():
    argv = sys.argv[1:]
    # Handlers first: a launcher that stops everything at once (an agent died
    # early) may signal before this fake has printed its first line, and a
    # SIGINT then was a KeyboardInterrupt with no summary (a flaky test).
    stopped = []
    if BEHAVIOR == "stubborn":
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
    elif BEHAVIOR == "hang":
        signal.signal(signal.SIGINT, lambda *_: stopped.append(1))
    if "--list-scenarios" in argv:
        print("empty\tAn empty arena, one robot")
        print("u_shape\tA U-shaped trap in front of the goal")
        return 0
    robots = int(option(argv, "--agents", os.environ.get("FAKE_SIM_ROBOTS", "2")))
    if "--check" in argv:
        if os.environ.get("FAKE_SIM_CHECK") == "bad":
            print("fake.yaml:3: robots[0].goal: goal (3, 4) lies inside static box 7",
                  file=sys.stderr)
            return 2
        print(f"robots={robots} max_time_s=30")
        return 0
    record("sim", argv)
    summary_path = option(argv, "--summary")
    if BEHAVIOR == "badinput":
        print("fake: bad input", file=sys.stderr)
        return 2
    for tick in (60, 120, 180):
        print(f"status tick={tick} sim_time_s={tick / 60:.2f} rtf=20.0 reached=0/{robots}",
              flush=True)
    print("agent 0 joined", flush=True)
    if BEHAVIOR == "crash":
        os.abort()
    if BEHAVIOR in ("hang", "stubborn"):
        while not stopped:
            time.sleep(0.02)
        write_summary(summary_path, robots, "aborted")
        open(stop_file(), "w").close()
        print("error: run aborted by SIGINT", flush=True)
        return 1
    if BEHAVIOR == "abort":
        write_summary(summary_path, robots, "aborted")
        open(stop_file(), "w").close()
        print("error: world aborted", flush=True)
        return 1
    if BEHAVIOR != "nosummary":
        write_summary(summary_path, robots, "all_reached")
    open(stop_file(), "w").close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
