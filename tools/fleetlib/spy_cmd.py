"""`tools/fleet spy`: LCM's own viewers with Fleet's message types on their classpath.

  tools/fleet spy [RUN_DIR|URL] [--lane world|control|ID] [--lanes K]   lcm-spy on a live run
  tools/fleet spy --log LOG                     lcm-logplayer-gui on LOG + lcm-spy listening to it

The types are build/lcmtypes/fleet_types.jar (lcm-gen --java, built when `tools/fleet setup
--java` installed a JDK and LCM's jar); build/lcmtypes/spy_classpath.txt lists the jars. The
viewers are started as `java ... lcm.spy.Spy` and `java ... lcm.logging.LogPlayer` rather than
through Debian's lcm-spy scripts: those pass -Xincgc, which Java 9 and later refuse, and set their
own -cp, which hides CLASSPATH. Each runs in its own process group; closing either window, Ctrl-C
or the launcher's death stops both."""

import argparse
import os
import re
import shutil
import signal
import sys
import urllib.parse
from pathlib import Path

from . import lcm_util
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError
from .procs import Supervisor

CLASSPATH_FILE = "spy_classpath.txt"  # in <build>/lcmtypes, written by lcmtypes/CMakeLists.txt
JAVA_FLAGS = ["-Djava.net.preferIPv4Stack=true", "-Xmx256m"]
SPY_CLASS, LOGPLAYER_CLASS = "lcm.spy.Spy", "lcm.logging.LogPlayer"
# fleet-sim's first line: "fleet-sim: run ID, scenario S, N robots, MODE, lcm URL, K robot lanes"
SIM_LINE = re.compile(r"fleet-sim: run \S+, .* lcm (\S+), (\d+) robot lanes")
STOP_GRACE_S = 3.0

DESCRIPTION = """\
Starts lcm-spy (LCM's message inspector) with Fleet's Java message types, so it decodes every
channel: FLEET_WORLD (fleet.world_state_t), FLEET_SENSORS_<id>, FLEET_COMMAND_<id>, ...

TARGET is a run's output directory (its URL and lane count are read from DIR/logs/sim.log, so
the run must be live or at least started), or an LCM URL; without one, the newest run in runs/.
A run of more than 4 robots spreads its traffic over lanes (ports P, P+1, P+2+(id mod K); see
docs/architecture.md): lcm-spy listens to one port, chosen with --lane:
  world     P+1: FLEET_WORLD (the default; P itself when the run has no lanes)
  control   P:   FLEET_CONTROL, FLEET_EVENTS (and the hellos of agents that know no lanes)
  ID        P+2+(ID mod K): robot ID's FLEET_HELLO, its WELCOME, FLEET_SENSORS_<ID> and
            FLEET_COMMAND_<ID>
Without lanes every channel is on P, whatever --lane says.

--log LOG plays a log with lcm-logplayer-gui onto a private URL and starts lcm-spy on it.
Needs `tools/fleet setup --java` (a JDK, LCM's jar, a JRE with a display)."""


def make_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet spy", description=DESCRIPTION,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=100))
    parser.add_argument("target", nargs="?", metavar="RUN_DIR|URL",
                        help="a run's output directory or an LCM URL (default: newest run)")
    parser.add_argument("--lane", default="world", metavar="world|control|ID",
                        help="which of a run's lanes to watch (default: world)")
    parser.add_argument("--lanes", type=int, metavar="K",
                        help="with a URL: the run's lane count (default 0: no lanes)")
    parser.add_argument("--log", metavar="LOG",
                        help="play LOG with lcm-logplayer-gui and watch it with lcm-spy")
    return parser


def lane_url(base_url, offset):
    """protocol/lanes.h's lane_url: the udpm URL with `offset` added to its port."""
    parts = urllib.parse.urlsplit(base_url)
    endpoint = lcm_util.udpm_endpoint(base_url)
    if endpoint is None or offset == 0:
        return base_url
    group, port, _ = endpoint
    return urllib.parse.urlunsplit(parts._replace(netloc=f"{group}:{port + offset}"))


def watched_url(base_url, lanes, lane):
    """The URL of `lane` (world, control or a robot id) of a run on base_url with `lanes`."""
    if lane not in ("world", "control"):
        try:
            robot_id = int(lane)
        except ValueError:
            raise FleetError(f"--lane '{lane}': expected world, control or a robot id",
                             EXIT_USAGE) from None
        if robot_id < 0:
            raise FleetError(f"--lane '{lane}': robot ids are >= 0", EXIT_USAGE)
    if lanes <= 0 or lane == "control":
        return base_url
    return lane_url(base_url, 1 if lane == "world" else 2 + int(lane) % lanes)


def run_endpoint(run_dir):
    """(base URL, lanes) of a run, from the world's first line in RUN_DIR/logs/sim.log."""
    sim_log = run_dir / "logs" / "sim.log"
    try:
        with open(sim_log, encoding="utf-8", errors="replace") as stream:
            for line in stream:
                match = SIM_LINE.search(line)
                if match:
                    return match.group(1), int(match.group(2))
    except FileNotFoundError:
        raise FleetError(f"{run_dir} is not a run directory ({sim_log} missing)",
                         EXIT_USAGE) from None
    raise FleetError(f"{sim_log} does not name the run's LCM URL yet (is the world started?)",
                     EXIT_USAGE)


def newest_run(runs_dir):
    runs = [p.parent.parent for p in runs_dir.glob("*/logs/sim.log")] if runs_dir.is_dir() else []
    if not runs:
        raise FleetError(f"no run in {runs_dir}: give a RUN_DIR or an LCM URL", EXIT_USAGE)
    return max(runs, key=lambda p: (p / "logs" / "sim.log").stat().st_mtime)


def resolve_url(paths, args):
    """The URL lcm-spy listens to, and a phrase saying where it came from."""
    target = args.target
    if target and "://" in target:
        try:
            lcm_util.check_lcm_url(target)
        except ValueError as error:
            raise FleetError(str(error), EXIT_USAGE) from None
        return watched_url(target, args.lanes or 0, args.lane), "the URL given"
    if args.lanes is not None:
        raise FleetError("--lanes goes with a URL (a run directory says its own)", EXIT_USAGE)
    run_dir = Path(target) if target else newest_run(paths.runs_dir)
    if not run_dir.is_dir():
        raise FleetError(f"'{target}' is neither a run directory nor an LCM URL", EXIT_USAGE)
    base, lanes = run_endpoint(run_dir)
    return watched_url(base, lanes, args.lane), f"run {run_dir} ({lanes} lanes)"


def classpath(paths):
    """The jars lcm-spy needs (LCM's, Fleet's types, the chart library) as a classpath."""
    listing = paths.build_dir / "lcmtypes" / CLASSPATH_FILE
    if not listing.is_file():
        raise FleetError(f"the Java message types are not built ({listing} missing): run "
                         "tools/fleet setup --java", EXIT_USAGE)
    jars = [line.strip() for line in listing.read_text().splitlines() if line.strip()]
    missing = [jar for jar in jars if not Path(jar).is_file()]
    if missing:
        raise FleetError(f"{missing[0]} missing: run tools/fleet setup --java", EXIT_USAGE)
    return os.pathsep.join(jars)


def java_argv(java, cp, main_class, *args):
    return [java, *JAVA_FLAGS, "-cp", cp, main_class, *args]


def spy_command(paths, argv):
    args = make_parser().parse_args(argv)
    if args.log and args.target:
        raise FleetError("give a RUN_DIR/URL or --log, not both", EXIT_USAGE)
    if args.log and not Path(args.log).is_file():
        raise FleetError(f"log '{args.log}' not found", EXIT_USAGE)
    if args.log:
        url = lcm_util.fresh_lcm_url()
        origin = f"log {args.log}"
    else:
        url, origin = resolve_url(paths, args)
    java = shutil.which("java")
    if not java:
        raise FleetError("java not found: run tools/fleet setup --java", EXIT_USAGE)
    cp = classpath(paths)
    if not os.environ.get("DISPLAY"):
        raise FleetError("no DISPLAY: lcm-spy is a window (ssh -X, or Xvfb for a headless run)",
                         EXIT_USAGE)
    if args.log:
        commands = [("lcm-logplayer-gui", java_argv(java, cp, LOGPLAYER_CLASS,
                                                    f"--lcm-url={url}", str(Path(args.log)))),
                    ("lcm-spy", java_argv(java, cp, SPY_CLASS, f"--lcm-url={url}"))]
    else:
        commands = [("lcm-spy", java_argv(java, cp, SPY_CLASS, f"--lcm-url={url}"))]
    print(f"spy: {' and '.join(name for name, _ in commands)} on {url} ({origin}); close the "
          "window or Ctrl-C to stop", flush=True)
    return supervise(commands)


def supervise(commands):
    """Starts every command; returns when one of them ends (or on a signal), stopping the rest."""
    sup = Supervisor()
    stop = []
    previous = {s: signal.signal(s, lambda signum, _f: stop.append(signum))
                for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)}
    try:
        children = [sup.start(name, argv) for name, argv in commands]
        while len(sup.running(children)) == len(children) and not stop:
            sup.wait(children, 0.2, lambda: bool(stop) or len(sup.running(children)) <
                     len(children))
        ended = [c for c in children if not c.running()]
        sup.teardown([sup.running(children)], STOP_GRACE_S)
    except OSError as error:
        sup.kill_all()
        raise FleetError(str(error), EXIT_FAILED) from None
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    if stop:
        print(f"spy: stopped by signal {stop[0]}", file=sys.stderr)
        return 128 + stop[0]
    first = ended[0]
    print(f"spy: {first.name} ended ({first.describe()})", flush=True)
    return EXIT_OK if first.returncode == 0 else EXIT_FAILED
