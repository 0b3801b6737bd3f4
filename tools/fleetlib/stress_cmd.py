"""`tools/fleet stress`: sweeps agents x moving obstacles x seeds, each a `tools/fleet run` of its
own (so each tears its processes down itself), up to --jobs at once; writes results.csv, prints
the table and draws stress.png."""

import argparse
import os
import signal
import sys
import time
from datetime import datetime
from pathlib import Path

from . import stress
from .display import StatusLine
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError
from .procs import Supervisor, signal_name
from .run_cmd import check_scenario
from .summary import load_summary

LAUNCHER_STOP_GRACE_S = 30.0  # a launcher's own teardown takes up to ~20 s

DESCRIPTION = """Sweeps robots x moving obstacles x seeds on a generated stress arena (a walled 60 m
square, two crossing robots plus those fleet-sim's --agents rule places, N random-walking
obstacles). Every combination is one `tools/fleet run` with its own LCM port, up to --jobs at
once, each in DIR/runs/a<A>_m<M>_s<S>/. Writes DIR/results.csv (one row per run), prints one line
per (agents, moving) cell over the seeds, and draws DIR/stress.png (success rate heat map).
Exit 0 when every run completed, 1 when any failed, 2 on bad input (nothing started)."""


def make_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet stress", description=DESCRIPTION,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=100))
    parser.add_argument("--agents", default="2,4,8", metavar="LIST",
                        help="robot counts, comma-separated (default 2,4,8)")
    parser.add_argument("--moving", default="0,10,20", metavar="LIST",
                        help="moving-obstacle counts, comma-separated (default 0,10,20)")
    parser.add_argument("--seeds", type=int, default=3, metavar="N",
                        help="seeds 1..N per combination (default 3)")
    parser.add_argument("--out", metavar="DIR", help="default runs/stress-<timestamp>")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, metavar="J",
                        help="runs at once (default: the core count)")
    parser.add_argument("--max-time", type=float, default=120.0, metavar="SEC",
                        help="simulated time limit of each run (default 120)")
    parser.add_argument("--mode", choices=["lockstep", "realtime"])
    parser.add_argument("--controller", metavar="NAME")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE")
    return parser


def parse_args(argv):
    args = make_parser().parse_args(argv)
    try:
        args.agents = stress.parse_count_list(args.agents, "--agents", 1)
        args.moving = stress.parse_count_list(args.moving, "--moving", 0)
    except ValueError as error:
        raise FleetError(str(error), EXIT_USAGE) from None
    if args.seeds < 1 or args.jobs < 1:
        raise FleetError("--seeds and --jobs must be >= 1", EXIT_USAGE)
    if not 0 < args.max_time < float("inf"):
        raise FleetError("--max-time must be a positive number of seconds", EXIT_USAGE)
    return args


class Sweep:
    """The runs of one sweep: a queue, the launchers running, the rows collected."""

    def __init__(self, paths, args, out_dir, scenario_files):
        self.paths = paths
        self.args = args
        self.out_dir = out_dir
        self.scenario_files = scenario_files
        self.sup = Supervisor()
        self.status = StatusLine()
        self.stop_signal = None
        self.abort = False
        self.rows = []

    def _on_signal(self, signum, _frame):
        if self.stop_signal is None:
            self.stop_signal = signum
        else:
            self.abort = True

    def launcher_argv(self, agents, moving, seed, run_dir):
        args = self.args
        argv = [sys.executable, str(self.paths.root / "tools" / "fleet"), "run",
                str(self.scenario_files[moving]), "--agents", str(agents), "--seed", str(seed),
                "--max-time", f"{args.max_time:g}", "--out", str(run_dir)]
        if args.mode:
            argv += ["--mode", args.mode]
        if args.controller:
            argv += ["--controller", args.controller]
        for param in args.param:
            argv += ["--param", param]
        return argv

    def finish(self, child, spec):
        agents, moving, seed, run_dir = spec
        try:
            summary = load_summary(run_dir / "summary.json")
        except ValueError:
            summary = None
        self.rows.append(stress.result_row(agents, moving, seed, child.returncode, summary,
                                           str(run_dir)))
        if child.returncode != 0:
            self.status.message(f"stress: {run_dir.name} failed ({child.describe()}), see "
                                f"{run_dir / 'launcher.log'}")

    def run(self, plan):
        for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(signum, self._on_signal)
        queue = list(plan)
        running = {}
        total = len(queue)
        while (queue or running) and self.stop_signal is None:
            while queue and len(running) < self.args.jobs:
                agents, moving, seed = queue.pop(0)
                run_dir = self.out_dir / "runs" / stress.run_name(agents, moving, seed)
                run_dir.mkdir(parents=True, exist_ok=True)
                child = self.sup.start(run_dir.name,
                                       self.launcher_argv(agents, moving, seed, run_dir),
                                       run_dir / "launcher.log")
                running[child] = (agents, moving, seed, run_dir)
            for child in [c for c in running if not c.running()]:
                self.finish(child, running.pop(child))
            failed = sum(1 for r in self.rows if r["exit_code"] != 0)
            self.status.update(f"stress: {len(self.rows)}/{total} done ({failed} failed), "
                               f"{len(running)} running")
            time.sleep(0.1)
        self.status.finish()
        if running:
            print(f"stress: {signal_name(self.stop_signal)} received: stopping "
                  f"{len(running)} run(s)", flush=True)
            self.sup.teardown([list(running)], LAUNCHER_STOP_GRACE_S, lambda: self.abort)
            for child, spec in running.items():
                self.finish(child, spec)


def stress_command(paths, argv):
    args = parse_args(argv)
    sim_exe = paths.require(paths.sim_exe)
    paths.require(paths.agent_exe)
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    out_dir = Path(args.out).resolve() if args.out else paths.runs_dir / f"stress-{stamp}"
    (out_dir / "scenarios").mkdir(parents=True, exist_ok=True)
    scenario_files = {}
    for moving in args.moving:
        path = out_dir / "scenarios" / f"stress_m{moving}.yaml"
        path.write_text(stress.scenario_yaml(moving, args.max_time))
        scenario_files[moving] = path
    for moving, path in scenario_files.items():
        for agents in args.agents:
            check_scenario(sim_exe, path, agents, None)  # bad combination: exit 2, none started
    plan = stress.plan_runs(args.agents, args.moving, args.seeds)
    print(f"stress: {len(plan)} runs ({len(args.agents)} agent counts x {len(args.moving)} "
          f"moving counts x {args.seeds} seeds), {args.jobs} at once, out {out_dir}", flush=True)

    sweep = Sweep(paths, args, out_dir, scenario_files)
    sweep.run(plan)
    rows = sorted(sweep.rows, key=lambda r: (r["agents"], r["moving"], r["seed"]))
    (out_dir / "results.csv").write_text(stress.csv_text(rows))
    cells = stress.aggregate(rows)
    for line in stress.format_table(cells):
        print(line)
    (out_dir / "stress.png").write_bytes(
        stress.plot(cells, args.agents, args.moving).to_png())
    print(f"stress: results {out_dir / 'results.csv'}  plot {out_dir / 'stress.png'}")
    if sweep.stop_signal is not None:
        return 128 + sweep.stop_signal
    failed = [r for r in rows if r["exit_code"] != 0]
    if failed:
        print(f"stress: FAILED: {len(failed)} of {len(rows)} runs did not complete",
              file=sys.stderr)
        return EXIT_FAILED
    print("stress: ok")
    return EXIT_OK
