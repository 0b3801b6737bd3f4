"""Command-line front of tools/fleet: parses arguments and dispatches to one command."""

import argparse
import subprocess
import sys

from . import (auth_cmd, bench_cmd, compare_cmd, export_cmd, render_cmd, resim_cmd, run_cmd,
               scenarios_cmd, setup_cmd, spy_cmd, stress_cmd)
from .errors import EXIT_USAGE, FleetError
from .fd_limit import MAX_LANES
from .paths import Paths

# The scenario and flags of `tools/fleet demo` (README: the thesis arena, 4 robots, moving
# obstacles).
DEMO_SCENARIO = "thesis_arena_fleet"
DEMO_ARGS = ["--agents", "4", "--video", "--video-speed", "4"]  # a 6 min run plays in 1.5 min
DEMO_OUT = "runs/demo"  # relative to the project root
CTEST_TIMEOUT_S = 600

OVERVIEW = """\
usage: tools/fleet COMMAND [ARGS]   (tools/fleet COMMAND --help for details)

Fleet: a multi-robot navigation simulator (ODE world, LCM agents, OSMesa renderer).

commands:
  setup       install missing Debian packages, configure CMake (Release, Ninja) into build/, build
  demo        setup, then run the default scenario with 4 robots into runs/demo/ with a video
  test        setup, then run every test with ctest (extra arguments go to ctest, e.g. -R scenario)
  run         one run of a scenario: logger + world + one agent per robot; prints a result table
  render      replay an LCM log to an MP4 video and/or a top-view path picture
  scenarios   list the built-in scenarios
  stress      sweep agents x moving obstacles x seeds: results.csv, a table, stress.png plots
  bench       the benchmarks: world alone, lockstep over LCM, renderer, memory; bench.json
  compare     the navigation benchmark: a suite of scene families x controllers x seeds;
              results.csv, report.md, plots, --baseline regression check
  export      convert a run's LCM log to an MCAP file for Foxglove (3D scene, per-robot plots)
  resim       re-simulate a recorded run from its log and compare frame by frame, or hand a
              robot to another controller from a tick on (the counterfactual)
  spy         lcm-spy on a live run (or lcm-logplayer-gui + lcm-spy on a log), decoding our types
  keygen      create a key file (mode 0600) for run --auth-key: signed messages across hosts

exit status: 0 success, 1 failure, 2 bad input (nothing started), 128+N interrupted by signal N."""

SETUP_HELP = f"""usage: tools/fleet setup [--java]

Makes the tree ready to use, idempotently and quickly when nothing changed:
  1. installs the Debian packages that dpkg does not report installed, with apt-get
     (sudo when not root; apt-get update only when something is missing):
     {' '.join(setup_cmd.PACKAGES)}
  2. configures CMake (Release, Ninja) into the build directory if not configured yet
  3. builds (cmake --build -j<cores>); the full output goes to <build>/{setup_cmd.BUILD_LOG_NAME}
  4. makes <build>/pyenv with the PyPI packages {' '.join(setup_cmd.PYTHON_PACKAGES)}
--java also installs {' '.join(setup_cmd.JAVA_PACKAGES)}
and configures again, so the build makes <build>/lcmtypes/fleet_types.jar for tools/fleet spy.
The build directory is build/ (FLEET_BUILD_DIR overrides it). One line per step; a failure stops
with its message and exit 1."""

TEST_HELP = f"""usage: tools/fleet test [CTEST ARGS...]

Runs setup, then:
  ctest --test-dir build --output-on-failure -j2 --timeout {CTEST_TIMEOUT_S} [CTEST ARGS...]
Extra arguments pass through to ctest, e.g. `tools/fleet test -R scenario` or `-L integration`.
Exit status is non-zero when any test fails (or none is found)."""

DEMO_HELP = f"""usage: tools/fleet demo

Runs setup, then: tools/fleet run {DEMO_SCENARIO} {' '.join(DEMO_ARGS)} --out {DEMO_OUT}
Writes {DEMO_OUT}/run.lcmlog, summary.json, video.mp4, paths.png and logs/, and prints the result
table. An earlier demo's outputs there are replaced."""

SCENARIOS_HELP = """usage: tools/fleet scenarios

Lists the built-in scenarios (scenarios/<name>.yaml) with their one-line description, as reported by
fleet-sim --list-scenarios (or read from the files while fleet-sim is not built). Pass a name to
`tools/fleet run`."""

RUN_DESCRIPTION = """\
One run: checks the scenario (fleet-sim --check: bad input exits 2 with nothing started), starts
fleet-logger (the recorder), the world (fleet-sim) and one agent (fleet-agent) per robot, each in its own
process group with its output in DIR/logs/, shows the world's status line, and when the world ends
stops everything (Ctrl-C, a crashed process or the overall timeout stop everything the same way).
Then prints one line per robot from DIR/summary.json. Writes DIR/run.lcmlog and DIR/summary.json
(with --video also DIR/video.mp4 and DIR/paths.png). Exit 0 only when the run completed and every
process behaved."""

RUN_EPILOG = """examples:
  tools/fleet run u_shape
  tools/fleet run circle_8 --controller fleet --seed 3 --out runs/c8
  tools/fleet run swap_2 --param k=20 --video
  tools/fleet run crossing_4 --world-only            # then start the agents elsewhere:
  tools/fleet run crossing_4 --agents-only --lcm-url 'udpm://239.255.76.67:PORT?ttl=0'"""


def _positive_int(text):
    value = _int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got '{text}'")
    return value


def _non_negative_int(text):
    value = _int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected an integer >= 0, got '{text}'")
    return value


def _int(text):
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got '{text}'") from None


def _positive_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got '{text}'")
    return value


def _non_negative_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got '{text}'") from None
    if not 0.0 <= value < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got '{text}'")
    return value


def _lanes(text):
    if text == "auto":
        return text
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected auto or a number 0..{MAX_LANES}, got '{text}'") from None
    if not 0 <= value <= MAX_LANES:
        raise argparse.ArgumentTypeError(f"expected auto or a number 0..{MAX_LANES}, got '{text}' "
                                         "(more lanes would take LCM past 1024 file descriptors)")
    return value


def _run_id(text):
    if not text or any(c not in "0123456789abcdefABCDEF" for c in text):
        raise argparse.ArgumentTypeError(f"expected hex characters, got '{text}'")
    return text


def make_run_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet run", description=RUN_DESCRIPTION, epilog=RUN_EPILOG,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(
            prog, width=100, max_help_position=26))
    parser.add_argument("scenario", metavar="SCENARIO",
                        help="a scenario file, or a built-in name (tools/fleet scenarios)")
    parser.add_argument("--agents", type=_positive_int, metavar="N",
                        help="number of robots (default: the scenario's; more are placed by the "
                             "scenario's rule)")
    parser.add_argument("--seed", type=_non_negative_int, metavar="S",
                        help="re-seed the scenario's generators (default: the file's seed)")
    parser.add_argument("--mode", choices=["lockstep", "realtime"],
                        help="stepping: lockstep (deterministic, the world's default) or realtime")
    parser.add_argument("--max-time", type=_positive_float, metavar="SEC",
                        help="simulated time limit (default: the scenario's)")
    parser.add_argument("--moving", type=_non_negative_int, metavar="M",
                        help="moving obstacles: the scenario's first M, or seeded random walkers "
                             "added up to M")
    parser.add_argument("--obstacle-speed", type=_non_negative_float, metavar="MPS",
                        help="speed of every moving obstacle")
    parser.add_argument("--moving-kind", choices=["blind", "static_aware", "social_force"],
                        help="how every moving obstacle moves: blind (through everything), "
                             "static_aware or social_force (pedestrians); default: the scenario's")
    parser.add_argument("--neighbours", action="store_true",
                        help="turn the neighbour sensor on: every robot hears the others' beacons "
                             "(position, velocity; the scenario's settings or the defaults)")
    parser.add_argument("--track-moving", action="store_true",
                        help="give the robots the neighbour sensor with the moving obstacles and "
                             "pedestrians too (position, velocity, size: what a tracker gives)")
    parser.add_argument("--controller", metavar="NAME",
                        help="controller of every agent: fleet (default), thesis, orca, bug2 or dwa")
    parser.add_argument("--out", metavar="DIR",
                        help="output directory (default: runs/<scenario>-<timestamp>)")
    parser.add_argument("--video", action="store_true",
                        help="afterwards render DIR/video.mp4 and DIR/paths.png")
    parser.add_argument("--video-speed", type=_positive_float, default=1.0, metavar="X",
                        help="with --video: play X times faster than simulated time (default 1)")
    parser.add_argument("--lcm-url", metavar="URL",
                        help="LCM URL (default: a fresh udpm://239.255.76.67:PORT?ttl=0 per run)")
    parser.add_argument("--lanes", type=_lanes, default="auto", metavar="K|auto",
                        help="spread the robots' traffic over K more UDP ports so each agent hears "
                             "only its own robot (auto: one per robot above 4 robots, else 0; above "
                             f"{MAX_LANES} robots several share a lane; at most {MAX_LANES})")
    parser.add_argument("--external", type=_non_negative_int, action="append", default=[],
                        metavar="ID", help="do not start the agent of robot ID (you start it; "
                                           "the command is printed); repeatable")
    parser.add_argument("--agents-only", action="store_true",
                        help="start only the agents, for a world started with --world-only "
                             "(needs --lcm-url)")
    parser.add_argument("--ids", metavar="A-B",
                        help="with --agents-only: start only robots A..B's agents (a fleet spread "
                             "over hosts: each host starts its share)")
    parser.add_argument("--robots-per-agent", type=_positive_int, metavar="K",
                        help="each agent process drives K consecutive robots, with one batched "
                             "sensor and command message per tick (default 1: a process per robot)")
    parser.add_argument("--deadline-ms", type=_positive_float, metavar="MS",
                        help="lockstep: a robot whose command has not come within MS brakes for the "
                             "tick (fleet-sim's default 250; raise it for slow or batched controllers)")
    parser.add_argument("--world-only", action="store_true",
                        help="start only logger + world; prints the agents' command line")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                        help="controller parameter for every agent (fleet-agent --help lists "
                             "them); repeatable")
    parser.add_argument("--record-sensors", action="store_true",
                        help="also record every FLEET_SENSORS_<id> message (left out by default: "
                             "the world recomputes them from the recorded commands)")
    # tools/fleet resim's own: the world replays LOG's commands (fleet-sim --replay).
    parser.add_argument("--replay", metavar="LOG", help=argparse.SUPPRESS)
    parser.add_argument("--takeover-tick", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--takeover-robot", type=int, action="append", default=[],
                        help=argparse.SUPPRESS)
    parser.add_argument("--inproc", action="store_true",
                        help="run every robot's controller inside the world process (no agent "
                             "processes; the same commands, frame for frame, faster sweeps)")
    parser.add_argument("--fault", action="append", default=[], metavar="SPEC",
                        help="inject a fault, drawn from the run's seed (repeatable; after the "
                             "scenario's `faults:`): drop:CHANNEL:P%%, delay:CHANNEL:TICKS:P%%, "
                             "duplicate:CHANNEL:P%%, reorder:CHANNEL:P%% on FLEET_SENSORS_<id> or "
                             "FLEET_COMMAND_<id> (wildcards * ?), e.g. drop:FLEET_COMMAND_3:5%%; "
                             "freeze:ROBOT:A-B (SIGSTOP its agent from tick A to B); "
                             "kill:ROBOT:A[:restart=B] (SIGKILL at tick A, lost at A+7 with the "
                             "default timeouts; the launcher starts a new agent at tick B >= A+8). "
                             "Counted in summary.json `faults`; docs/reliability.md")
    parser.add_argument("--auth-key", metavar="FILE",
                        help="sign every message and drop unsigned or forged ones, with the secret "
                             "in FILE (mode 0600; tools/fleet keygen FILE makes one); every host "
                             "needs the same file (docs/reliability.md, signed messages)")
    parser.add_argument("--run-id", type=_run_id, metavar="HEX",
                        help="run id (default: 12 random hex characters)")
    parser.add_argument("--timeout", type=_positive_float, metavar="SEC",
                        help="overall wall-clock limit (default: 10 x max-time + 60 s)")
    return parser


def wants_help_only(argv, name, help_text):
    """For commands without arguments: True (help printed) for -h/--help, False for none;
    anything else is a usage error."""
    if not argv:
        return False
    if argv[0] in ("-h", "--help"):
        print(help_text)
        return True
    raise FleetError(f"{name} takes no arguments (got {' '.join(argv)})", EXIT_USAGE)


def cmd_setup(paths, argv):
    java = argv == ["--java"]
    if argv and argv[0] in ("-h", "--help"):
        print(SETUP_HELP)
        return 0
    if argv and not java:
        raise FleetError(f"setup takes only --java (got {' '.join(argv)})", EXIT_USAGE)
    setup_cmd.run_setup(paths, java=java)
    return 0


def cmd_test(paths, argv):
    if argv and argv[0] in ("-h", "--help"):
        print(TEST_HELP)
        return 0
    setup_cmd.run_setup(paths)
    command = ["ctest", "--test-dir", str(paths.build_dir), "--output-on-failure", "-j2",
               "--timeout", str(CTEST_TIMEOUT_S), "--no-tests=error", *argv]
    print("test: " + " ".join(command), flush=True)
    code = subprocess.run(command, stdin=subprocess.DEVNULL, check=False).returncode
    print("test: all passed" if code == 0 else f"test: FAILED (ctest exit {code})", flush=True)
    return 0 if code == 0 else 1


def cmd_demo(paths, argv):
    if wants_help_only(argv, "demo", DEMO_HELP):
        return 0
    setup_cmd.run_setup(paths)
    out = str(paths.root / DEMO_OUT)
    args = make_run_parser().parse_args([DEMO_SCENARIO, *DEMO_ARGS, "--out", out])
    return run_cmd.run_command(paths, args)


def cmd_run(paths, argv):
    args = make_run_parser().parse_args(argv)
    return run_cmd.run_command(paths, args)


def cmd_scenarios(paths, argv):
    if wants_help_only(argv, "scenarios", SCENARIOS_HELP):
        return 0
    return scenarios_cmd.scenarios_command(paths)


def cmd_render(paths, argv):
    return render_cmd.render_command(paths, argv)


COMMANDS = {
    "setup": cmd_setup,
    "demo": cmd_demo,
    "test": cmd_test,
    "run": cmd_run,
    "render": cmd_render,
    "scenarios": cmd_scenarios,
    "stress": stress_cmd.stress_command,
    "bench": bench_cmd.bench_command,
    "compare": compare_cmd.compare_command,
    "export": export_cmd.export_command,
    "spy": spy_cmd.spy_command,
    "resim": resim_cmd.resim_command,
    "keygen": auth_cmd.keygen_command,
}


def main(argv):
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(OVERVIEW)
        return 0 if argv else EXIT_USAGE
    name, rest = argv[0], argv[1:]
    command = COMMANDS.get(name)
    if command is None:
        print(f"fleet: unknown command '{name}'; commands: {', '.join(COMMANDS)}",
              file=sys.stderr)
        return EXIT_USAGE
    try:
        return command(Paths(), rest)
    except FleetError as error:
        message = str(error)
        # Multi-line messages (a failed build's output) already end with their own summary line.
        print(message if "\n" in message or message.startswith(name) else f"{name}: {message}",
              file=sys.stderr)
        return error.code
    except KeyboardInterrupt:
        print(f"\n{name}: interrupted", file=sys.stderr)
        return 130
