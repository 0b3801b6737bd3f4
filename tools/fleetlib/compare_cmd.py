"""`tools/fleet compare`: runs every scene x controller x seed of a benchmark suite through the
real processes (each a `tools/fleet run` of its own, on an LCM port of its own, up to --jobs at
once), then writes results.csv, report.md and the plots, and compares with a baseline CSV.

Suites (scenarios/suites/*.yaml) are parsed with PyYAML and the plots drawn with matplotlib, both
in build/pyenv (tools/fleet setup installs them): when the interpreter running tools/fleet lacks
them, the command re-runs itself with build/pyenv/bin/python."""

import argparse
import importlib.util
import os
import random
import sys
import time
from pathlib import Path

from . import compare, lcm_util, stress
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError
from .procs import signal_name
from .run_cmd import check_scenario, default_out_dir
from .run_queue import RunQueue
from .summary import load_summary

DEFAULT_CONTROLLERS = "thesis,fleet"
DEFAULT_FAIL_DROP_PCT = 5.0
_REEXEC_ENV = "FLEET_COMPARE_REEXEC"

DESCRIPTION = """Runs every scene x controller x seed of a benchmark suite through the real
processes (fleet-logger, fleet-sim, one fleet-agent per robot: each run is a `tools/fleet run` on
an LCM port of its own), up to --jobs at once, in DIR/runs/<family>/<scene>/<controller>_s<seed>/.
Every scene and seed is checked with fleet-sim --check first (bad input exits 2, nothing started).

Writes DIR/results.csv (one row per run: family, scene, controller, seed, outcome and the run's
per-robot figures), DIR/report.md (one table per family: success rate, SPL, mean time to goal,
collisions per robot-minute by kind and by fault, stuck robots and timeouts; best value per
column in bold) and DIR/success.png, DIR/collisions.png.

--baseline OLD/results.csv prints, per family and controller, what got better or worse (success,
SPL, collisions) with both success rates' 95 % Wilson intervals (overlapping: the runs cannot tell
the two apart; more seeds can), and exits 1 when a success rate fell by more than --fail-drop
points.

Suites: standard (the full benchmark), smoke (small enough for the test suite), or a suite file
(format: docs/scenarios.md, "Benchmark suites"). Seeded scenes run seeds 1..N; a scene marked
`seeded: false` (nothing in it is random) runs seed 1 only.

Exit 0 when every run completed (and no regression), 1 when a run failed or a success rate fell,
2 on bad input, 128+N when interrupted by signal N (what finished is still written)."""


def make_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet compare", description=DESCRIPTION,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=100))
    parser.add_argument("--suite", default="standard", metavar="standard|smoke|tracked|beacons|static_long|FILE",
                        help="a built-in suite (scenarios/suites/NAME.yaml) or a suite file "
                             "(default standard)")
    parser.add_argument("--controllers", default=DEFAULT_CONTROLLERS, metavar="A,B,...",
                        help=f"controllers to compare (default {DEFAULT_CONTROLLERS})")
    parser.add_argument("--seeds", metavar="N",
                        help="seeds 1..N of every seeded scene (default: the suite's seeds)")
    parser.add_argument("--jobs", default=str(os.cpu_count() or 1), metavar="J",
                        help="runs at once (default: the core count)")
    parser.add_argument("--out", metavar="DIR", help="default runs/compare-<timestamp>")
    parser.add_argument("--baseline", metavar="CSV",
                        help="an earlier compare's results.csv to compare with")
    parser.add_argument("--fail-drop", default=str(DEFAULT_FAIL_DROP_PCT), metavar="PCT",
                        help="with --baseline: exit 1 when a family's success rate fell by more "
                             f"than PCT points (default {DEFAULT_FAIL_DROP_PCT:g})")
    parser.add_argument("--inproc", action="store_true",
                        help="run each run's controllers inside its world process (tools/fleet run "
                             "--inproc: the same frames, no agent processes, a faster sweep)")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="controller parameter for every agent; repeatable")
    return parser


def _positive_int(text, name):
    try:
        value = int(text)
    except (TypeError, ValueError):
        value = 0
    if value < 1:
        raise FleetError(f"{name} '{text}': expected an integer >= 1", EXIT_USAGE)
    return value


def parse_args(argv):
    args = make_parser().parse_args(argv)
    try:
        args.controllers = compare.parse_controllers(args.controllers)
    except ValueError as error:
        raise FleetError(str(error), EXIT_USAGE) from None
    if args.seeds is not None:
        args.seeds = _positive_int(args.seeds, "--seeds")
    args.jobs = _positive_int(args.jobs, "--jobs")
    try:
        args.fail_drop = float(args.fail_drop)
    except ValueError:
        args.fail_drop = -1.0
    if not 0.0 <= args.fail_drop <= 100.0:
        raise FleetError(f"--fail-drop '{args.fail_drop}': expected points in [0, 100]",
                         EXIT_USAGE)
    for param in args.param:
        name, sep, value = param.partition("=")
        if not sep or not name or not value:
            raise FleetError(f"--param '{param}': expected NAME=VALUE", EXIT_USAGE)
    return args


def ensure_libraries(paths, argv):
    """PyYAML and matplotlib: here, or re-run under build/pyenv/bin/python, or say how to get
    them."""
    wanted = ("yaml", "matplotlib")
    if all(importlib.util.find_spec(name) for name in wanted):
        return
    if os.environ.get(_REEXEC_ENV) != "1" and paths.python.exists():
        env = dict(os.environ, **{_REEXEC_ENV: "1"})
        os.execve(str(paths.python), [str(paths.python), str(paths.root / "tools" / "fleet"),
                                      "compare", *argv], env)
    raise FleetError(f"compare needs PyYAML and matplotlib in {paths.python.parent.parent}: "
                     "run tools/fleet setup", EXIT_USAGE)


def resolve_suite(paths, name_or_path):
    builtin = paths.scenarios_dir / "suites" / f"{name_or_path}.yaml"
    if "/" not in name_or_path and not name_or_path.endswith((".yaml", ".yml")):
        if builtin.is_file():
            return builtin
        names = sorted(p.stem for p in (paths.scenarios_dir / "suites").glob("*.yaml"))
        raise FleetError(f"suite '{name_or_path}' not found; built-in suites: "
                         f"{', '.join(names) or '(none)'}", EXIT_USAGE)
    path = Path(name_or_path)
    if not path.is_file():
        raise FleetError(f"suite file '{name_or_path}' not found", EXIT_USAGE)
    return path.resolve()


def resolve_scene(paths, suite_file, entry):
    """A scene of a suite: a built-in name, or a file relative to the suite file."""
    scene = entry.scene
    if "/" in scene or scene.endswith((".yaml", ".yml")):
        path = Path(scene)
        if not path.is_absolute():
            path = suite_file.parent / path
        if not path.is_file():
            raise FleetError(f"{suite_file}:{entry.line}: {entry.family}/{entry.label}: scene "
                             f"file '{scene}' not found", EXIT_USAGE)
        return path.resolve()
    try:
        return paths.resolve_scenario(scene)
    except FleetError as error:
        raise FleetError(f"{suite_file}:{entry.line}: {entry.family}/{entry.label}: {error}",
                         EXIT_USAGE) from None


def scene_overrides(entry):
    """tools/fleet run / fleet-sim flags of a suite entry (besides the seed)."""
    argv = []
    if entry.moving is not None:
        argv += ["--moving", str(entry.moving)]
    if entry.obstacle_speed_mps is not None:
        argv += ["--obstacle-speed", f"{entry.obstacle_speed_mps:g}"]
    if entry.max_time_s is not None:
        argv += ["--max-time", f"{entry.max_time_s:g}"]
    if entry.neighbours:
        argv += ["--neighbours"]
    if entry.track_moving:
        argv += ["--track-moving"]
    return argv


def check_plan(sim_exe, files, plan):
    """fleet-sim --check of every scene and seed once; returns the largest robot count."""
    checked = {}
    for spec in plan:
        key = (spec.entry.family, spec.entry.label, spec.seed)
        if key in checked:
            continue
        entry = spec.entry
        extra = [a for a in scene_overrides(entry) if a]
        try:
            robots, _ = check_scenario(sim_exe, files[(entry.family, entry.label)], entry.agents,
                                       spec.seed, extra)
        except FleetError as error:
            raise FleetError(f"{entry.family}/{entry.label} seed {spec.seed}: {error}",
                             error.code) from None
        checked[key] = robots
    return max(checked.values(), default=1)


class Benchmark(RunQueue):
    """The runs of one compare: one `tools/fleet run` per scene, controller and seed."""

    command = "compare"

    def __init__(self, paths, args, out_dir, files, base_port, port_stride):
        super().__init__(paths, args, out_dir, base_port, port_stride)
        self.files = files

    def run_dir(self, spec):
        return self.out_dir / "runs" / compare.run_name(spec)

    def run_name(self, spec):
        return compare.run_name(spec)

    def launcher_args(self, spec, run_dir):
        entry = spec.entry
        argv = [str(self.files[(entry.family, entry.label)]), "--controller", spec.controller,
                "--seed", str(spec.seed), "--out", str(run_dir)]
        if entry.agents is not None:
            argv += ["--agents", str(entry.agents)]
        argv += scene_overrides(entry)
        for param in self.args.param:
            argv += ["--param", param]
        if self.args.inproc:
            argv += ["--inproc"]
        return argv

    def row(self, spec, child, run_dir):
        try:
            summary = load_summary(run_dir / "summary.json")
        except ValueError:
            summary = None
        return compare.result_row(spec, child.returncode, summary, str(run_dir))


def command_line(args, suite_file):
    parts = ["tools/fleet compare", f"--suite {args.suite}",
             f"--controllers {','.join(args.controllers)}", f"--seeds {args.seeds}"]
    parts += [f"--param {p}" for p in args.param]
    return " ".join(parts)


def load_baseline(path_text):
    path = Path(path_text)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise FleetError(f"--baseline {path_text}: {error.strerror}", EXIT_USAGE) from None
    try:
        return compare.read_csv(text, path_text)
    except ValueError as error:
        raise FleetError(f"--baseline {error}", EXIT_USAGE) from None


def compare_command(paths, argv):
    args = parse_args(argv)
    ensure_libraries(paths, argv)
    from . import compare_plots, suite as suite_format  # need PyYAML and matplotlib

    suite_file = resolve_suite(paths, args.suite)
    try:
        suite = suite_format.load_suite(suite_file)
    except suite_format.SuiteError as error:
        raise FleetError(str(error), EXIT_USAGE) from None
    if args.seeds is None:
        args.seeds = suite.seeds
    baseline = load_baseline(args.baseline) if args.baseline else None
    sim_exe = paths.require(paths.sim_exe)
    paths.require(paths.agent_exe)
    files = {(e.family, e.label): resolve_scene(paths, suite_file, e)
             for family in suite.families for e in family.scenes}
    plan = compare.plan_runs(suite, args.controllers, args.seeds)
    max_robots = check_plan(sim_exe, files, plan)
    out_dir = Path(args.out).resolve() if args.out else default_out_dir(paths.runs_dir, "compare")
    try:
        (out_dir / "runs").mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise FleetError(f"cannot create output directory {out_dir}: {error.strerror}",
                         EXIT_USAGE) from None
    jobs = min(args.jobs, len(plan))
    print(f"compare: suite {suite.name}: {len(plan)} runs ({sum(len(f.scenes) for f in suite.families)} "
          f"scenes in {len(suite.families)} families x {len(args.controllers)} controllers, "
          f"seeds 1..{args.seeds} of seeded scenes), {jobs} at once, out {out_dir}", flush=True)

    stride = max_robots + 2  # a run's port, its world port and one lane per robot
    low, high = lcm_util.PORT_RANGE
    base_port = random.Random(os.getpid() ^ time.time_ns()).randrange(
        low, max(low + 1, high - stride * max(1, jobs)))
    bench = Benchmark(paths, args, out_dir, files, base_port, stride)
    rows = bench.run(plan)

    (out_dir / "results.csv").write_text(compare.csv_text(rows))
    report = compare.report_markdown(rows, suite, args.controllers, args.seeds,
                                     command_line(args, suite_file))
    (out_dir / "report.md").write_text(report)
    plots = compare_plots.write_plots(rows, out_dir, suite.name) if rows else []
    cells = compare.aggregate(rows)
    for line in compare.overview_table(cells):
        print(line)
    print(f"compare: results {out_dir / 'results.csv'}  report {out_dir / 'report.md'}  plots "
          + " ".join(str(p.name) for p in plots))

    code = EXIT_OK
    if baseline is not None:
        lines, regressions = compare.compare_with_baseline(baseline, rows, args.fail_drop)
        text = "\n".join([f"baseline {args.baseline}:"] + lines) + "\n"
        (out_dir / "baseline.txt").write_text(text)
        print(text, end="")
        for regression in regressions:
            print(f"compare: REGRESSION {regression}", file=sys.stderr)
        if regressions:
            code = EXIT_FAILED
    if bench.stop_signal is not None:
        print(f"compare: interrupted by {signal_name(bench.stop_signal)}: {len(rows)} of "
              f"{len(plan)} runs recorded", file=sys.stderr)
        return 128 + bench.stop_signal
    failed = bench.failed()
    if failed:
        print(f"compare: FAILED: {failed} of {len(plan)} runs did not complete", file=sys.stderr)
        return EXIT_FAILED
    print("compare: ok" if code == EXIT_OK else "compare: success fell against the baseline")
    return code
