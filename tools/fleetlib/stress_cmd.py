"""`tools/fleet stress`: sweeps agents x moving obstacles x obstacle speeds x seeds over one
scenario, each run a `tools/fleet run` of its own (so each tears its processes down itself) on an
LCM port of its own, up to --jobs at once; writes results.csv, prints the table per cell and
draws stress.png."""

import argparse
import os
import random
import signal
import sys
import time
from pathlib import Path

from . import lcm_util, pyenv, stress
from .display import StatusLine
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError
from .procs import Supervisor, signal_name
from .run_cmd import check_scenario, default_out_dir
from .summary import load_summary

LAUNCHER_STOP_GRACE_S = 30.0  # a launcher's own teardown takes up to ~20 s
DEFAULT_SCENARIO = "crowd"
_POLL_S = 0.1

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


class Progress:
    """A progress bar on one \\r line on a terminal, else one line per finished run; `command`
    prefixes every line (stress, compare)."""

    def __init__(self, total, stream=None, clock=time.monotonic, command="stress"):
        self.total = total
        self.command = command
        self.clock = clock
        self.start = clock()
        self.line = StatusLine(stream)
        self.tty = self.line.tty

    def text(self, done, failed, running):
        return f"{self.command}: " + stress.progress_text(done, self.total, failed, running,
                                                          self.clock() - self.start)

    def tick(self, done, failed, running):
        if self.tty:
            self.line.update(self.text(done, failed, running))

    def finished(self, row, done, failed, running, name=None):
        """name: the run's name in the line (default: its directory's)."""
        if self.tty:
            return
        name = name or Path(row["run_dir"]).name
        self.line.message(f"{self.command}: {name} {row['outcome']} "
                          f"(exit {row['exit_code']}); " +
                          stress.progress_text(done, self.total, failed, running,
                                               self.clock() - self.start, width=0))

    def message(self, text):
        self.line.message(text)

    def finish(self):
        self.line.finish()


class Sweep:
    """The runs of one sweep: a queue, the launchers running, the rows collected."""

    def __init__(self, paths, args, out_dir, scenario_file, base_port):
        self.paths = paths
        self.args = args
        self.out_dir = out_dir
        self.scenario_file = scenario_file
        self.base_port = base_port
        self.port_stride = max(args.agents) + 2
        self.sup = Supervisor()
        self.stop_signal = None
        self.abort = False
        self.rows = []
        self.progress = None

    def _on_signal(self, signum, _frame):
        if self.stop_signal is None:
            self.stop_signal = signum
        else:
            self.abort = True

    def lcm_url(self, index):
        # Each run owns its port and the lanes above it (one per robot above 4 robots).
        return (f"udpm://{lcm_util.LCM_GROUP}:{self.base_port + index * self.port_stride}"
                "?ttl=0&recv_buf_size=8388608")

    def launcher_argv(self, spec, index, run_dir):
        args = self.args
        argv = [sys.executable, str(self.paths.root / "tools" / "fleet"), "run",
                str(self.scenario_file), "--agents", str(spec.agents),
                "--moving", str(spec.moving)]
        if spec.speed_mps is not None:
            argv += ["--obstacle-speed", f"{spec.speed_mps:g}"]
        if spec.moving_kind is not None:
            argv += ["--moving-kind", spec.moving_kind]
        argv += ["--seed", str(spec.seed), "--out", str(run_dir), "--lcm-url",
                 self.lcm_url(index)]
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

    def failed(self):
        return sum(1 for r in self.rows if r["exit_code"] != 0)

    def finish(self, child, spec, run_dir, running):
        try:
            summary = load_summary(run_dir / "summary.json")
        except ValueError:
            summary = None
        row = stress.result_row(spec, child.returncode, summary, str(run_dir),
                                self.scenario_file.stem)
        self.rows.append(row)
        if child.returncode != 0 and self.stop_signal is None:
            self.progress.message(f"stress: {run_dir.name} failed ({child.describe()}), see "
                                  f"{run_dir / 'launcher.log'}")
        self.progress.finished(row, len(self.rows), self.failed(), running)

    def run(self, plan):
        for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(signum, self._on_signal)
        self.progress = Progress(len(plan))
        queue = list(enumerate(plan))
        running = {}
        while (queue or running) and self.stop_signal is None:
            while queue and len(running) < self.args.jobs:
                index, spec = queue.pop(0)
                run_dir = self.out_dir / "runs" / stress.run_name(spec)
                run_dir.mkdir(parents=True, exist_ok=True)
                child = self.sup.start(run_dir.name, self.launcher_argv(spec, index, run_dir),
                                       run_dir / "launcher.log")
                running[child] = (spec, run_dir)
            for child in [c for c in running if not c.running()]:
                spec, run_dir = running.pop(child)
                self.finish(child, spec, run_dir, len(running))
            self.progress.tick(len(self.rows), self.failed(), len(running))
            time.sleep(_POLL_S)
        self.progress.finish()
        if running:
            print(f"stress: {signal_name(self.stop_signal)} received: stopping "
                  f"{len(running)} run(s)", flush=True)
            self.sup.teardown([list(running)], LAUNCHER_STOP_GRACE_S, lambda: self.abort)
            for child, (spec, run_dir) in running.items():
                self.finish(child, spec, run_dir, 0)
            self.progress.finish()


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
    span = len(plan) * (max(args.agents) + 2)
    base_port = random.Random(os.getpid() ^ time.time_ns()).randrange(low, max(low + 1, high - span))
    sweep = Sweep(paths, args, out_dir, scenario_file, base_port)
    sweep.run(plan)
    title = f"stress: {scenario_file.stem}, {args.seeds} seed{'s' if args.seeds > 1 else ''}"
    for line in write_outputs(out_dir, sweep.rows, title):
        print(line)
    print(f"stress: results {out_dir / 'results.csv'}  plot {out_dir / 'stress.png'}")
    if sweep.stop_signal is not None:
        print(f"stress: interrupted by {signal_name(sweep.stop_signal)}: {len(sweep.rows)} of "
              f"{len(plan)} runs recorded", file=sys.stderr)
        return 128 + sweep.stop_signal
    failed = sweep.failed()
    if failed:
        print(f"stress: FAILED: {failed} of {len(plan)} runs did not complete",
              file=sys.stderr)
        return EXIT_FAILED
    print("stress: ok")
    return EXIT_OK
