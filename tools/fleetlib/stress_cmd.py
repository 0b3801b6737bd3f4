"""`tools/fleet stress`: sweeps agents x moving obstacles x obstacle speeds x seeds over one
scenario, each run a `tools/fleet run` of its own (so each tears its processes down itself) on an
LCM port of its own, up to --jobs at once; writes results.csv, prints the table per cell and
draws stress.png."""

import argparse
import os
import random
import sys
import time
from pathlib import Path

from . import lcm_util, pyenv, stress
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError
from .procs import signal_name
from .run_cmd import check_scenario, default_out_dir
from .run_queue import Progress, RunQueue  # noqa: F401 (Progress: stress's own progress line)
from .summary import load_summary

DEFAULT_SCENARIO = "crowd"

DESCRIPTION = """Sweeps robots x moving obstacles (x obstacle speeds) x seeds over one scenario
(default crowd). Every combination is one `tools/fleet run SCENARIO --agents A --moving M
[--obstacle-speed V] --seed S` on an LCM port of its own, up to --jobs at once, each in
DIR/runs/a<A>_m<M>[_v<V>]_s<S>/ (with its output in launcher.log there). Every combination is
checked with fleet-sim --check first, so bad input fails before anything starts.

Writes DIR/results.csv (one row per run: the fields of its summary.json, collisions per kind
also split into at fault and struck), prints one line per (agents, moving, speed) cell over its
seeds (success = runs where every robot reached its goal, reached = share of robots that did,
hits/robot-min = collisions of all kinds per robot and simulated minute, at-fault/robot-min =
the same for the collisions a robot drove into, mean time to goal, mean real-time factor) and
draws DIR/stress.png (success rate and collisions per robot-minute against the moving-obstacle
count, a line per agent count and speed, error bars over the seeds; matplotlib, from build/pyenv).
A progress bar shows on a terminal, a line per finished run otherwise.

Exit 0 when every run completed, 1 when any failed, 2 on bad input (nothing started), 128+N
when interrupted by signal N (Ctrl-C stops every run; what finished is still written)."""


def make_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet stress", description=DESCRIPTION,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=100))
    parser.add_argument("--scenario", default=DEFAULT_SCENARIO, metavar="NAME|FILE",
                        help=f"a built-in scenario name or a file (default {DEFAULT_SCENARIO})")
    parser.add_argument("--agents", default="1,2,4", metavar="LIST",
                        help="robot counts, comma-separated (default 1,2,4)")
    parser.add_argument("--moving", default="0,10,20", metavar="LIST",
                        help="moving-obstacle counts, comma-separated (default 0,10,20)")
    parser.add_argument("--speed", metavar="LIST",
                        help="moving-obstacle speeds in m/s, comma-separated (default: the "
                             "scenario's own speeds)")
    parser.add_argument("--moving-kind", metavar="LIST",
                        help="how the moving obstacles move, comma-separated: blind, static_aware, "
                             "social_force (default: the scenario's own; docs/scenarios.md)")
    parser.add_argument("--seeds", default="3", metavar="N",
                        help="seeds 1..N per combination (default 3)")
    parser.add_argument("--jobs", default=str(os.cpu_count() or 1), metavar="J",
                        help="runs at once (default: the core count)")
    parser.add_argument("--out", metavar="DIR", help="default runs/stress-<timestamp>")
    parser.add_argument("--max-time", metavar="SEC",
                        help="simulated time limit of each run (default: the scenario's)")
    parser.add_argument("--mode", choices=["lockstep", "realtime"],
                        help="stepping of every run (default: the world's, lockstep)")
    parser.add_argument("--controller", metavar="NAME",
                        help="controller of every agent: fleet (default), thesis, orca, bug2 or dwa")
    parser.add_argument("--inproc", action="store_true",
                        help="run each run's controllers inside its world process (tools/fleet run "
                             "--inproc: the same frames, no agent processes, a faster sweep)")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="controller parameter for every agent; repeatable")
    return parser


def _positive_int(text, name):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise FleetError(f"{name} '{text}': expected an integer >= 1", EXIT_USAGE)
    return value


def parse_args(argv):
    args = make_parser().parse_args(argv)
    try:
        args.agents = stress.parse_count_list(args.agents, "--agents", 1)
        args.moving = stress.parse_count_list(args.moving, "--moving", 0)
        args.speeds = [None] if args.speed is None else stress.parse_speed_list(args.speed)
        args.kinds = ([None] if args.moving_kind is None
                      else stress.parse_kind_list(args.moving_kind))
    except ValueError as error:
        raise FleetError(str(error), EXIT_USAGE) from None
    args.seeds = _positive_int(args.seeds, "--seeds")
    args.jobs = _positive_int(args.jobs, "--jobs")
    if args.max_time is not None:
        text = args.max_time
        try:
            args.max_time = float(text)
        except ValueError:
            args.max_time = -1.0
        if not 0 < args.max_time < float("inf"):
            raise FleetError(f"--max-time '{text}': expected a positive number of seconds",
                             EXIT_USAGE)
    for param in args.param:
        name, sep, value = param.partition("=")
        if not sep or not name or not value:
            raise FleetError(f"--param '{param}': expected NAME=VALUE", EXIT_USAGE)
    return args


def world_overrides(spec):
    """fleet-sim flags of a run's moving obstacles (the same ones `tools/fleet run` passes)."""
    argv = ["--moving", str(spec.moving)]
    if spec.speed_mps is not None:
        argv += ["--obstacle-speed", f"{spec.speed_mps:g}"]
    if spec.moving_kind is not None:
        argv += ["--moving-kind", spec.moving_kind]
    return argv


def check_plan(sim_exe, scenario_file, plan):
    """fleet-sim --check of every run (cheap: no world is stepped); the first refusal raises
    FleetError (exit 2) with the world's message and the run it was for."""
    for spec in plan:
        try:
            check_scenario(sim_exe, scenario_file, spec.agents, spec.seed, world_overrides(spec))
        except FleetError as error:
            raise FleetError(f"{stress.run_name(spec)}: {error}", error.code) from None


class Sweep(RunQueue):
    """The runs of one sweep: one `tools/fleet run` per agent count, moving count, speed, kind
    and seed."""

    command = "stress"

    def __init__(self, paths, args, out_dir, scenario_file, base_port):
        super().__init__(paths, args, out_dir, base_port, max(args.agents) + 2)
        self.scenario_file = scenario_file

    def run_dir(self, spec):
        return self.out_dir / "runs" / stress.run_name(spec)

    def launcher_args(self, spec, run_dir):
        args = self.args
        argv = [str(self.scenario_file), "--agents", str(spec.agents), "--moving", str(spec.moving)]
        if spec.speed_mps is not None:
            argv += ["--obstacle-speed", f"{spec.speed_mps:g}"]
        if spec.moving_kind is not None:
            argv += ["--moving-kind", spec.moving_kind]
        argv += ["--seed", str(spec.seed), "--out", str(run_dir)]
        if args.max_time is not None:
            argv += ["--max-time", f"{args.max_time:g}"]
        if args.mode:
            argv += ["--mode", args.mode]
        if args.controller:
            argv += ["--controller", args.controller]
        for param in args.param:
            argv += ["--param", param]
        if args.inproc:
            argv += ["--inproc"]
        return argv

    def row(self, spec, child, run_dir):
        try:
            summary = load_summary(run_dir / "summary.json")
        except ValueError:
            summary = None
        return stress.result_row(spec, child.returncode, summary, str(run_dir),
                                 self.scenario_file.stem)


def write_outputs(out_dir, rows, title):
    """results.csv, the printed table and stress.png; returns the table's lines."""
    rows = sorted(rows, key=lambda r: stress.sort_key(stress.cell_key(r)) + (r["seed"],))
    (out_dir / "results.csv").write_text(stress.csv_text(rows))
    from . import stress_plot  # needs matplotlib (stress_command checked it is there)
    stress_plot.write_plot(rows, out_dir / "stress.png", title)
    return stress.format_table(stress.aggregate(rows))


def stress_command(paths, argv):
    args = parse_args(argv)
    sim_exe = paths.require(paths.sim_exe)
    paths.require(paths.agent_exe)
    pyenv.ensure_modules(paths, "stress", argv, ["matplotlib"])  # for the plot
    scenario_file = paths.resolve_scenario(args.scenario)
    plan = stress.plan_runs(args.agents, args.moving, args.speeds, args.seeds, args.kinds)
    check_plan(sim_exe, scenario_file, plan)
    out_dir = Path(args.out).resolve() if args.out else default_out_dir(paths.runs_dir, "stress")
    try:
        (out_dir / "runs").mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise FleetError(f"cannot create output directory {out_dir}: {error.strerror}",
                         EXIT_USAGE) from None
    speeds = "" if args.speeds == [None] else f" x {len(args.speeds)} speeds"
    speeds += "" if args.kinds == [None] else f" x {len(args.kinds)} moving kinds"
    print(f"stress: {scenario_file.stem}: {len(plan)} runs ({len(args.agents)} agent counts x "
          f"{len(args.moving)} moving counts{speeds} x {args.seeds} seeds), "
          f"{min(args.jobs, len(plan))} at once, out {out_dir}", flush=True)

    low, high = lcm_util.PORT_RANGE
    span = min(args.jobs, len(plan)) * (max(args.agents) + 2)  # a port slot per run at once
    base_port = random.Random(os.getpid() ^ time.time_ns()).randrange(low, max(low + 1, high - span))
    sweep = Sweep(paths, args, out_dir, scenario_file, base_port)
    rows = sweep.run(plan)
    title = f"stress: {scenario_file.stem}, {args.seeds} seed{'s' if args.seeds > 1 else ''}"
    for line in write_outputs(out_dir, rows, title):
        print(line)
    print(f"stress: results {out_dir / 'results.csv'}  plot {out_dir / 'stress.png'}")
    if sweep.stop_signal is not None:
        print(f"stress: interrupted by {signal_name(sweep.stop_signal)}: {len(rows)} of "
              f"{len(plan)} runs recorded", file=sys.stderr)
        return 128 + sweep.stop_signal
    failed = sweep.failed()
    if failed:
        print(f"stress: FAILED: {failed} of {len(plan)} runs did not complete",
              file=sys.stderr)
        return EXIT_FAILED
    print("stress: ok")
    return EXIT_OK
