"""`tools/fleet run`: validate, start logger + world + agents, watch, tear down, report.

Pipeline: fleet-sim --check -> lanes, RLIMIT_NOFILE and a writable DIR (else exit 2, nothing
started) -> fleet-logger (ready file) -> fleet-sim + fleet-agent x N (own process groups, logs in
DIR/logs) -> status line -> world exits -> agents exit on its STOP -> the logger exits once the
run's end is logged -> fleet-logcheck verdict into summary.json -> result table -> optional
fleet-render.

The world's and the logger's output come through pipes (the launcher copies them to DIR/logs), so
their last words reach the screen even when DIR's disk is full. A logger that dies stops the run at
once. The summary is the world's summary.json, or the `summary {...}` line it prints when it cannot
write one; the launcher stores it in DIR or, failing that, in a fallback file it names.

The recorder is fleet-logger, not lcm-logger: lcm-logger 1.3.1 keeps LCM's default queue of 30
messages and drops messages when a lockstep world bursts (docs/reliability.md).
"""

import collections
import json
import shlex
import shutil
import signal
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

from . import auth_cmd, lcm_util
from .child_output import ChildOutput, OutputPump
from .display import StatusLine
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError
from .fd_limit import busiest_process_fds, ensure_fd_limit, lanes_for
from .procs import Supervisor, signal_name
from .run_outputs import check_writable, fallback_summary_path, store_summary
from .summary import format_summary, load_summary

LOGGER_READY_TIMEOUT_S = 10.0
AGENT_EXIT_GRACE_S = 5.0  # agents leave by themselves on the world's STOP
LOGGER_NICENESS = 10
LOGGER_EXIT_GRACE_S = 10.0  # the logger leaves by itself once the run's end is logged
STOP_GRACE_S = 5.0  # per SIGINT step of a teardown
DEFAULT_MAX_TIME_S = 600.0  # when neither --max-time nor fleet-sim --check tells
CHECK_TIMEOUT_S = 120.0
_POLL_S = 0.1
_NOTEWORTHY = ("error", "warn", "abort", "lost", "refuse", "fail", "cannot")


def say(message, stream=None):
    print(f"run: {message}", file=stream or sys.stdout, flush=True)


def parse_check_output(text):
    """key=value tokens of `fleet-sim --check` (robots=N at least) as a dict of strings."""
    info = {}
    for token in text.split():
        key, sep, value = token.partition("=")
        if sep:
            info[key] = value
    return info


def scenario_overrides(args):
    """fleet-sim flags that change the scenario's moving obstacles and sensors (run --moving, --obstacle-speed,
    --moving-kind, --neighbours, --track-moving)."""
    argv = []
    if getattr(args, "moving", None) is not None:
        argv += ["--moving", str(args.moving)]
    if getattr(args, "obstacle_speed", None) is not None:
        argv += ["--obstacle-speed", f"{args.obstacle_speed:g}"]
    if getattr(args, "moving_kind", None) is not None:
        argv += ["--moving-kind", args.moving_kind]
    if getattr(args, "neighbours", False):
        argv += ["--neighbours"]
    if getattr(args, "track_moving", False):
        argv += ["--track-moving"]
    for fault in getattr(args, "fault", None) or []:  # checked by fleet-sim --check too
        argv += ["--fault", fault]
    return argv


def check_scenario(sim_exe, scenario_file, agents, seed, extra=()):
    """Runs fleet-sim --check; returns (robot count, info dict) or raises FleetError (exit 2 for
    bad input, with the world's own one-line error)."""
    argv = [sim_exe, "--scenario", str(scenario_file)]
    if agents is not None:
        argv += ["--agents", str(agents)]
    if seed is not None:
        argv += ["--seed", str(seed)]
    argv += list(extra)
    argv.append("--check")
    try:
        result = subprocess.run(argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, errors="replace",
                                timeout=CHECK_TIMEOUT_S, check=False)
    except subprocess.TimeoutExpired:
        raise FleetError(f"fleet-sim --check did not answer within {CHECK_TIMEOUT_S:.0f} s")
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    error = lines[-1] if lines else f"fleet-sim --check failed (exit {result.returncode})"
    if result.returncode == EXIT_USAGE:
        raise FleetError(error, EXIT_USAGE)
    if result.returncode != 0:
        raise FleetError(f"fleet-sim --check failed (exit {result.returncode}): {error}")
    info = parse_check_output(result.stdout)
    try:
        robots = int(info["robots"])
    except (KeyError, ValueError):
        raise FleetError("fleet-sim --check printed no robots=N "
                         f"(stdout: {result.stdout.strip()[:200]!r})") from None
    if robots < 1:
        raise FleetError(f"scenario {scenario_file} has no robots", EXIT_USAGE)
    return robots, info


def id_batches(ids, size):
    """(first, last) of runs of at most `size` consecutive ids: one batched agent each."""
    batches = []
    for robot_id in ids:
        if batches and robot_id == batches[-1][1] + 1 and robot_id - batches[-1][0] < size:
            batches[-1][1] = robot_id
        else:
            batches.append([robot_id, robot_id])
    return [tuple(b) for b in batches]


NOT_SENSORS_REGEX = "(?!FLEET_SENSORS_).*"  # LCM anchors it: every channel but the sensors


def default_out_dir(runs_dir, scenario_name, now=None):
    """runs/<scenario>-<YYYYmmdd-HHMMSS>, with -2, -3 ... when taken."""
    stamp = (now or datetime.now()).strftime("%Y%m%d-%H%M%S")
    candidate = Path(runs_dir) / f"{scenario_name}-{stamp}"
    suffix = 2
    while candidate.exists():
        candidate = Path(runs_dir) / f"{scenario_name}-{stamp}-{suffix}"
        suffix += 1
    return candidate


def prepare_out_dir(out_dir):
    """Creates DIR and DIR/logs, checks both take files, and removes outputs of an earlier run
    there so none is mistaken for this run's. Raises FleetError (exit 2) naming the cause."""
    try:
        (out_dir / "logs").mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise FleetError(f"cannot create output directory {error.filename or out_dir}: "
                         f"{error.strerror}", EXIT_USAGE) from None
    check_writable(out_dir)
    check_writable(out_dir / "logs")
    for name in ("summary.json", "run.lcmlog", "video.mp4", "paths.png"):
        try:
            (out_dir / name).unlink()
        except FileNotFoundError:
            pass
        except OSError as error:
            raise FleetError(f"cannot remove {out_dir / name}: {error.strerror}",
                             EXIT_USAGE) from None


def validate_args(args):
    if args.agents_only and args.world_only:
        raise FleetError("--agents-only and --world-only exclude each other", EXIT_USAGE)
    if args.agents_only and not args.lcm_url:
        raise FleetError("--agents-only needs the world's --lcm-url (printed by --world-only)",
                         EXIT_USAGE)
    if args.agents_only and args.video:
        raise FleetError("--video needs the log: use it with the world, not --agents-only",
                         EXIT_USAGE)
    if args.lcm_url:
        try:
            lcm_util.check_lcm_url(args.lcm_url)
        except ValueError as error:
            raise FleetError(str(error), EXIT_USAGE) from None
    for param in args.param:
        name, sep, value = param.partition("=")
        if not sep or not name or not value:
            raise FleetError(f"--param '{param}': expected NAME=VALUE", EXIT_USAGE)
    per_agent = getattr(args, "robots_per_agent", None) or 1
    process_faults = [f for f in getattr(args, "fault", None) or []
                      if f.startswith(("freeze:", "kill:"))]
    if process_faults and per_agent > 1:
        raise FleetError(f"--fault {process_faults[0]}: freeze and kill need one agent process per "
                         f"robot (--robots-per-agent {per_agent} batches them)", EXIT_USAGE)
    if getattr(args, "auth_key", None):
        if getattr(args, "inproc", False):
            raise FleetError("--auth-key signs the messages of agent processes: not with --inproc",
                             EXIT_USAGE)
        auth_cmd.check_key_file(args.auth_key)


def tail(path, count=5):
    try:
        with open(path, encoding="utf-8", errors="replace") as stream:
            lines = [line.rstrip() for line in stream if line.strip()]
    except OSError:
        return []
    return lines[-count:]


class Run:
    """One launch: its children, the signals received and what went wrong."""

    def __init__(self, paths, args):
        self.paths = paths
        self.args = args
        self.sup = Supervisor()
        self.status = StatusLine()
        self.stop_signal = None  # first SIGINT/SIGTERM/SIGHUP received
        self.abort = False  # a second one: skip the graceful steps
        self.failures = []
        self.warnings = []
        self.reported = set()  # children whose failure is already in failures
        self.logger = None
        self.lanes = 0
        self.sim = None
        self.agents = []
        self.pump = OutputPump()  # the world's and the logger's output
        self.outputs = {}  # child name -> ChildOutput
        self.world_summary = None  # the summary the world printed when it could not write it
        self.agent_exe = None  # for restarts (--fault kill:ROBOT:A:restart=B)
        self.logs_dir = None
        self.agent_ids = []

    # Signals -------------------------------------------------------------------------------

    def install_signal_handlers(self):
        for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
            signal.signal(signum, self._on_signal)

    def _on_signal(self, signum, _frame):
        if self.stop_signal is None:
            self.stop_signal = signum
        else:
            self.abort = True

    def stopping(self):
        return self.stop_signal is not None

    # Children ------------------------------------------------------------------------------

    def start_logger(self, url, log_path, logs_dir):
        exe = self.paths.require(self.paths.logger_exe)
        ready = logs_dir / "logger.ready"
        if ready.exists():
            ready.unlink()
        argv = [exe, "--lcm-url", url, "--lanes", str(self.lanes), "--ready-file", str(ready),
                "--until-run-end", str(log_path)]
        if not getattr(self.args, "record_sensors", False):
            # The world re-computes every sensor message from the recorded commands (resim):
            # without them a tick costs a third less log (docs/BENCHMARKS.md, log bytes per tick).
            argv[1:1] = ["--channel", NOT_SENSORS_REGEX]
        # The recorder yields the CPU to the world and the agents and catches up from its
        # unbounded queue and kernel buffers (a lockstep tick waits for them, not for it): 10
        # agents on 2 cores run ~30% faster. fleet-logcheck still proves nothing was lost.
        nice = shutil.which("nice")
        if nice:
            argv = [nice, "-n", str(LOGGER_NICENESS)] + argv
        self.logger = self.sup.start("logger", argv, stdout_pipe=True)
        self.watch_output(self.logger, logs_dir / "logger.log")
        self.wait_logger_ready(url, ready)

    def watch_output(self, child, log_path, on_line=None):
        child.log_path = log_path
        output = ChildOutput(child, log_path, on_line)
        self.outputs[child.name] = output
        self.pump.add(output)

    def wait_logger_ready(self, url, ready):
        """Handshake: fleet-logger creates the ready file once it is subscribed."""
        deadline = time.monotonic() + LOGGER_READY_TIMEOUT_S
        while not self.stopping() and not ready.exists():
            if not self.logger.running():
                self.pump.drain(1.0, [self.outputs["logger"]])
                last = " | ".join(self.last_lines(self.logger, 2))
                raise FleetError(f"fleet-logger exited ({self.logger.describe()}): {last}")
            if time.monotonic() > deadline:
                raise FleetError(f"fleet-logger did not subscribe on {url} within "
                                 f"{LOGGER_READY_TIMEOUT_S:.0f} s (is multicast routed? "
                                 f"see {self.logger.log_path})")
            self.pump.pump(0.02)

    def sim_argv(self, sim_exe, scenario_file, robots, summary_path):
        args = self.args
        argv = [sim_exe, "--scenario", str(scenario_file), "--agents", str(robots)]
        if args.seed is not None:
            argv += ["--seed", str(args.seed)]
        if args.mode:
            argv += ["--mode", args.mode]
        if args.max_time is not None:
            argv += ["--max-time", f"{args.max_time:g}"]
        argv += scenario_overrides(args)
        argv += ["--lcm-url", self.url, "--run-id", self.run_id, "--lanes", str(self.lanes)]
        if robots > 100:  # starting N agent processes takes about 40 ms each on 2 cores
            argv += ["--hello-timeout", f"{30.0 + 0.1 * robots:g}"]
        if getattr(args, "deadline_ms", None) is not None:
            argv += ["--deadline-ms", f"{args.deadline_ms:g}"]
        argv += self.auth_argv()
        if args.controller:
            argv += ["--controller", args.controller]
        replay = getattr(args, "replay", None)
        if getattr(args, "inproc", False) or replay:  # the agents' own flags, for the agents inside
            if replay:
                argv += ["--replay", replay]
                if args.takeover_tick is not None:
                    argv += ["--takeover-tick", str(args.takeover_tick)]
                for robot in args.takeover_robot:
                    argv += ["--takeover-robot", str(robot)]
            else:
                argv += ["--inproc"]
            if args.controller:
                argv += ["--agent-controller", args.controller]
            for param in args.param:
                argv += ["--param", param]
        argv += ["--summary", str(summary_path)]
        stdbuf = shutil.which("stdbuf")  # line-buffered status lines even through a pipe
        return ([stdbuf, "-oL"] if stdbuf else []) + argv

    def agent_argv(self, agent_exe, robot_id, with_run_id=True, with_lanes=True):
        argv = [agent_exe, "--id", str(robot_id), "--lcm-url", self.url]
        if with_run_id:
            argv += ["--run-id", self.run_id]
        if with_lanes:  # the world's layout: fleet-agent's first hello goes on its robot's lane at once
            argv += ["--lanes", str(self.lanes)]
        argv += self.auth_argv()
        if self.args.controller:
            argv += ["--controller", self.args.controller]
        for param in self.args.param:
            argv += ["--param", param]
        return argv

    def auth_argv(self):
        key = getattr(self.args, "auth_key", None)
        return ["--auth-key", str(Path(key).resolve())] if key else []

    def start_sim(self, argv, logs_dir):
        self.sim = self.sup.start("sim", argv, stdout_pipe=True)
        self.watch_output(self.sim, logs_dir / "sim.log", self._sim_line)

    def start_agents(self, agent_exe, ids, logs_dir, with_run_id):
        self.agent_exe, self.logs_dir, self.agent_ids = agent_exe, logs_dir, list(ids)
        per_agent = getattr(self.args, "robots_per_agent", None) or 1
        if per_agent == 1:
            for robot_id in ids:
                argv = self.agent_argv(agent_exe, robot_id, with_run_id)
                self.agents.append(
                    self.sup.start(f"agent-{robot_id}", argv, logs_dir / f"agent-{robot_id}.log"))
                self.agents[-1].robot_id = robot_id
            return
        for first, last in id_batches(ids, per_agent):
            argv = self.agent_argv(agent_exe, first, with_run_id)
            argv[argv.index("--id"):argv.index("--id") + 2] = ["--ids", f"{first}-{last}"]
            name = f"agent-{first}-{last}"
            self.agents.append(self.sup.start(name, argv, logs_dir / f"{name}.log"))

    # The world's output --------------------------------------------------------------------

    def _agent_of(self, robot_id):
        """The newest agent child the launcher started for robot_id, or None."""
        for child in reversed(self.agents):
            if getattr(child, "robot_id", None) == robot_id:
                return child
        return None

    def _fault_line(self, line):
        """`fault kill robot=I tick=A` (printed before the world kills that agent): its end is
        no crash; `fault restart robot=I tick=B`: start a new agent for robot I."""
        words = dict(token.partition("=")[::2] for token in line.split()[2:])
        try:
            robot_id = int(words["robot"])
        except (KeyError, ValueError):
            return
        child = self._agent_of(robot_id)
        if line.startswith("fault kill "):
            if child is not None:
                child.fault_killed = True
        elif line.startswith("fault restart "):
            if robot_id not in self.agent_ids:
                self.status.message(f"run: robot {robot_id}'s agent is not the launcher's: "
                                    "restart it yourself")
                return
            n = sum(1 for c in self.agents if getattr(c, "robot_id", None) == robot_id)
            name = f"agent-{robot_id}-r{n}"
            argv = self.agent_argv(self.agent_exe, robot_id, True)
            self.agents.append(self.sup.start(name, argv, self.logs_dir / f"{name}.log"))
            self.agents[-1].robot_id = robot_id
            self.status.message(f"run: fault: restarted robot {robot_id}'s agent at tick "
                                f"{words.get('tick', '?')} ({name})")

    def _sim_line(self, line):
        """A line the world printed: status lines to the live line, its summary (printed when
        it could not write summary.json) kept, fault lines acted on, noteworthy lines on
        screen."""
        if line.startswith("fault "):
            self._fault_line(line)
        elif line.startswith("status "):
            self.status.update("run: " + line[len("status "):])
        elif line.startswith("summary {"):
            try:
                self.world_summary = json.loads(line[len("summary "):])
            except ValueError:
                self.status.message("run: the world's summary line is not JSON")
            return False  # too long for a log tail on screen
        elif any(word in line.lower() for word in _NOTEWORTHY):
            self.status.message("sim: " + line)
        return True

    def drain_sim_output(self, timeout_s=2.0):
        if "sim" in self.outputs:
            self.pump.drain(timeout_s, [self.outputs["sim"]])

    # Watching ------------------------------------------------------------------------------

    def watch(self, deadline):
        """Until the world ends (or, without a world, every agent), a signal, a crash or the
        deadline. Returns why it stopped: 'done', 'signal', 'crash' or 'timeout'."""
        helpers = self.agents + ([self.logger] if self.logger else [])
        while True:
            self.pump.pump(_POLL_S)
            if self.stopping():
                return "signal"
            if self.sim is not None and not self.sim.running():
                return "done"
            if self.sim is None and not self.sup.running(self.agents):
                return "done"
            # The logger leaves with 0 once it has logged the run's end: the world follows.
            crashed = self._crashed(helpers)
            if crashed:
                for child in crashed:
                    if child.name in self.outputs:
                        self.pump.drain(1.0, [self.outputs[child.name]])
                    last = self.last_lines(child, 1)
                    cause = f": {last[0]}" if last else ""
                    self.failures.append(f"{child.name} died early ({child.describe()}){cause}")
                    self.reported.add(child.name)
                    self.status.message(f"run: {child.name} died early ({child.describe()}){cause}")
                    self.show_log_tail(child)
                return "crash"
            if time.monotonic() > deadline:
                self.failures.append(f"overall timeout ({self.timeout_s:.0f} s wall clock)")
                return "timeout"

    def _crashed(self, children):
        """Children that ended with an error, but not agents the world killed on purpose
        (--fault kill): it prints that before the kill, so its line is read first."""
        crashed = [c for c in children if not c.running() and c.returncode != 0
                   and not getattr(c, "fault_killed", False)]
        if crashed and "sim" in self.outputs and any(c in self.agents for c in crashed):
            self.pump.pump(0.1)  # a `fault kill` line still in the pipe
            crashed = [c for c in crashed if not getattr(c, "fault_killed", False)]
        return crashed

    def last_lines(self, child, count=5):
        """The last lines a child printed: from its pipe when the launcher reads it (they are
        there even when its log file could not be written), else from its log file."""
        output = self.outputs.get(child.name)
        if output is not None:
            return list(output.recent)[-count:]
        return tail(child.log_path, count) if child.log_path else []

    def show_log_tail(self, child, count=5):
        """The last lines of a child's log, so the reason of a failure is on screen."""
        if child.log_path is None:  # its output went to the terminal
            return
        for line in self.last_lines(child, count):
            self.status.message(f"  {child.log_path.name}: {line}")

    def shut_down(self, reason):
        """Ordinary end: agents leave by themselves, then the logger stops. Otherwise the
        world is stopped first so it can still write an aborted summary."""
        if reason == "done":  # a world still running is stopped at once, its output read after
            self.drain_sim_output()
        self.status.finish()
        aborted = lambda: self.abort  # noqa: E731 (a second signal skips to SIGKILL)
        if reason == "done":
            if self.world_sent_stop():
                self.sup.wait(self.agents, AGENT_EXIT_GRACE_S, self.stopping)
                if self.logger:  # it leaves by itself once the run's end is in the log
                    self.sup.wait([self.logger], LOGGER_EXIT_GRACE_S, self.stopping)
            order = [self.agents, [self.logger] if self.logger else []]
        else:
            if reason == "signal":
                say(f"{signal_name(self.stop_signal)} received: stopping every process")
            else:
                say("stopping every process")
            order = [[self.sim] if self.sim else [], self.agents,
                     [self.logger] if self.logger else []]
        self.sup.teardown(order, STOP_GRACE_S, aborted)
        self.pump.drain(1.0)  # every child has exited: the rest of their output

    def world_sent_stop(self):
        """The world ended through its own shutdown (completed or aborted), which tells the
        agents STOP; a crash or a refused input does not."""
        return self.sim is not None and self.sim.exited_by_itself() and self.sim.returncode in (
            EXIT_OK, EXIT_FAILED)

    # Judging -------------------------------------------------------------------------------

    def judge(self, reason):
        """Fills failures/warnings from how each process ended."""
        sim = self.sim
        if sim is not None:
            code = sim.returncode
            if not sim.exited_by_itself():
                if reason == "done":
                    self.failures.append(f"world did not exit ({sim.describe()})")
            elif code == 1:
                self.failures.append("world aborted the run (exit 1)")
                self.show_log_tail(sim)
            elif code == EXIT_USAGE:
                self.failures.append("world refused its input (exit 2)")
                self.show_log_tail(sim)
            elif code != 0:
                self.failures.append(f"world crashed ({sim.describe()})")
                self.show_log_tail(sim)
        for agent in self.agents:
            if getattr(agent, "fault_killed", False):
                continue  # --fault kill: the world ended it
            if agent.exited_by_itself():
                if agent.returncode != 0 and agent.name not in self.reported:
                    self.failures.append(f"{agent.name} failed ({agent.describe()})")
                    self.show_log_tail(agent)
            elif reason == "done":
                if agent.sent == ["SIGINT"] and agent.returncode == 0:
                    if not self.world_sent_stop() and self.sim is not None:
                        continue
                    self.warnings.append(f"{agent.name} ignored the world's STOP "
                                         "(stopped with SIGINT)")
                else:
                    self.failures.append(f"{agent.name} did not stop ({agent.describe()})")
        logger = self.logger
        if logger is not None and reason == "done":
            if logger.exited_by_itself() and logger.returncode != 0:
                last = self.last_lines(logger, 1)
                cause = f": {last[0]}" if last else ""
                self.failures.append(f"logger failed ({logger.describe()}){cause}")
            elif logger.sent and logger.sent != ["SIGINT"]:
                self.failures.append(f"logger did not stop on SIGINT ({logger.describe()})")

    def collect_summary(self, out_dir):
        """The run's summary: DIR/summary.json, or the one the world printed when it could not
        write it, with fleet-logcheck's verdict as log_check; stored in DIR, else in a fallback
        file named in a warning. Raises ValueError when the world left none."""
        summary_path = out_dir / "summary.json"
        try:
            summary = load_summary(summary_path)
        except ValueError:
            if self.world_summary is None:
                raise
            summary = self.world_summary
        verdict = self.check_log(out_dir / "run.lcmlog")
        if verdict is not None:
            summary["log_check"] = verdict
        _, note = store_summary(summary, summary_path, fallback_summary_path(self.run_id))
        if note:
            self.warnings.append(note)
        return summary

    def check_log(self, log_path):
        """fleet-logcheck's verdict on the log (one FLEET_WORLD per tick, the run's end
        logged), or None; a gap is a warning on screen."""
        if not log_path.exists():
            return None
        exe = self.paths.require(self.paths.logcheck_exe)
        result = subprocess.run([exe, "--json", str(log_path)], stdin=subprocess.DEVNULL,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                check=False, timeout=300)
        try:
            verdict = json.loads(result.stdout)
        except ValueError:
            self.warnings.append(f"log check failed: {result.stderr.strip()[:200]}")
            return None
        if not verdict.get("continuous") or not verdict.get("run_end_seen"):
            self.warnings.append(f"the log is incomplete: {verdict.get('world_frames')} FLEET_WORLD "
                                 f"frames, {verdict.get('missing_ticks')} ticks missing, run end "
                                 f"{'logged' if verdict.get('run_end_seen') else 'missing'}")
        return verdict

    def process_line(self):
        """'processes: sim exit 0, 8 agents exit 0, logger exit 0 after SIGINT'; agents that
        ended differently from most are named one by one."""
        parts = [f"{self.sim.name} {self.sim.describe()}"] if self.sim else []
        if self.agents:
            endings = collections.Counter(agent.describe() for agent in self.agents)
            usual, count = endings.most_common(1)[0]
            if count > 1:
                parts.append(f"{count} agents {usual}")
            parts += [f"{agent.name} {agent.describe()}" for agent in self.agents
                      if count == 1 or agent.describe() != usual]
        if self.logger:
            parts.append(f"{self.logger.name} {self.logger.describe()}")
        return "processes: " + ", ".join(parts)


def print_commands_for_elsewhere(run, scenario_arg, robots, external, agent_exe):
    url = shlex.quote(run.url)
    if run.args.world_only:
        say(f"world is waiting for {robots} agent(s) on {run.url} (run id {run.run_id})")
        say("start them with: tools/fleet run "
            f"{shlex.quote(scenario_arg)} --agents-only --agents {robots} --lcm-url {url}")
    for robot_id in external:
        # any agent taking fleet-agent's flags (the Python SDK's too): it learns the lanes itself
        argv = run.agent_argv(agent_exe, robot_id, with_lanes=False)
        say(f"robot {robot_id} is external: start its agent with: "
            + " ".join(shlex.quote(a) for a in argv))


def render_video(run, out_dir):
    render_exe = run.paths.require(run.paths.render_exe)
    argv = [render_exe, str(out_dir / "run.lcmlog"), "--out", str(out_dir / "video.mp4"),
            "--paths", str(out_dir / "paths.png"),
            "--speed", f"{getattr(run.args, 'video_speed', 1.0):g}"]
    # On a terminal the renderer's own progress bar shows; otherwise its output is logged.
    log_path = None if sys.stdout.isatty() else out_dir / "logs" / "render.log"
    say("rendering video ...")
    child = run.sup.start("render", argv, log_path)
    run.sup.wait([child], float("inf"), run.stopping)
    if child.running():
        run.sup.teardown([[child]], STOP_GRACE_S, lambda: run.abort)
        run.failures.append("rendering interrupted")
        return
    if child.returncode != 0:
        run.failures.append(f"fleet-render failed ({child.describe()})")
        run.show_log_tail(child)
        return
    say(f"video {out_dir / 'video.mp4'}  paths {out_dir / 'paths.png'}")


def run_command(paths, args):
    validate_args(args)
    scenario_file = paths.resolve_scenario(args.scenario)
    needs_check = not (args.agents_only and args.agents is not None)
    sim_exe = paths.require(paths.sim_exe) if (needs_check or not args.agents_only) else None
    agent_exe = paths.require(paths.agent_exe) if not args.world_only else None
    if args.video:
        paths.require(paths.render_exe)
    info = {}
    if needs_check:
        # --fault's checks depend on these: no freeze or kill in-process; a restart after the
        # robot is lost, ceil(lost timeout / deadline) ticks after its kill.
        extra = ["--inproc"] if getattr(args, "inproc", False) else []
        if getattr(args, "fault", None) and getattr(args, "deadline_ms", None) is not None:
            extra += ["--deadline-ms", f"{args.deadline_ms:g}"]
        robots, info = check_scenario(sim_exe, scenario_file, args.agents, args.seed,
                                      scenario_overrides(args) + extra)
    else:
        robots = args.agents
    external = sorted(set(args.external))
    if getattr(args, "inproc", False) and (external or args.agents_only or args.world_only):
        raise FleetError("--inproc runs every agent inside the world: it cannot be combined with "
                         "--external, --agents-only or --world-only", EXIT_USAGE)
    bad = [i for i in external if not 0 <= i < robots]
    if bad:
        raise FleetError(f"--external {bad[0]}: robot ids are 0..{robots - 1}", EXIT_USAGE)

    lanes = lanes_for(getattr(args, "lanes", "auto"), robots)
    # The world and the logger hold one LCM instance per lane; agents two.
    ensure_fd_limit(busiest_process_fds(0 if args.agents_only else lanes), lanes)
    scenario_name = scenario_file.stem
    out_dir = Path(args.out).resolve() if args.out else default_out_dir(paths.runs_dir,
                                                                         scenario_name)
    prepare_out_dir(out_dir)
    logs_dir = out_dir / "logs"

    run = Run(paths, args)
    # A URL of the user's without recv_buf_size gets the launcher's: else the recorder drops frames.
    run.url = lcm_util.with_receive_buffer(args.lcm_url) if args.lcm_url else lcm_util.fresh_lcm_url()
    run.run_id = args.run_id or lcm_util.new_run_id()
    run.lanes = lanes
    max_time_s = args.max_time or _float_or_none(info.get("max_time_s")) or DEFAULT_MAX_TIME_S
    run.timeout_s = args.timeout or 10.0 * max_time_s + 60.0
    in_world = args.world_only or getattr(args, "inproc", False) or getattr(args, "replay", None)
    agent_ids = [] if in_world else [i for i in range(robots) if i not in external]
    if getattr(args, "ids", None):
        first, _, last = args.ids.partition("-")
        if not args.agents_only:
            raise FleetError("--ids A-B goes with --agents-only (the world runs elsewhere)", EXIT_USAGE)
        try:
            first, last = int(first), int(last or first)
        except ValueError:
            raise FleetError(f"--ids '{args.ids}': expected A-B", EXIT_USAGE) from None
        if not 0 <= first <= last < robots:
            raise FleetError(f"--ids {args.ids}: robot ids are 0..{robots - 1}", EXIT_USAGE)
        agent_ids = [i for i in agent_ids if first <= i <= last]
    what = "agents only" if args.agents_only else ("world only" if args.world_only else "")
    say(f"{scenario_name}: {robots} robot(s){' (' + what + ')' if what else ''}, out {out_dir}")
    if args.agents_only:
        say(f"lcm {run.url}  run id: the world's")
    else:
        say(f"lcm {run.url}  run id {run.run_id}")
    if getattr(args, "auth_key", None):
        say(f"messages signed with {args.auth_key}")
        if args.world_only or external:
            for line in auth_cmd.copy_hint(args.auth_key):
                say(line)

    run.install_signal_handlers()
    reason = "signal"
    try:
        if not args.agents_only:
            run.start_logger(run.url, out_dir / "run.lcmlog", logs_dir)
        if not run.stopping():
            if not args.agents_only:
                argv = run.sim_argv(sim_exe, scenario_file, robots, out_dir / "summary.json")
                run.start_sim(argv, logs_dir)
            run.start_agents(agent_exe, agent_ids, logs_dir, not args.agents_only)
            print_commands_for_elsewhere(run, args.scenario, robots, external, agent_exe)
            reason = run.watch(time.monotonic() + run.timeout_s)
    except (FleetError, OSError) as error:
        run.failures.append(str(error))
        reason = "crash"
    finally:
        run.shut_down(reason)
    run.judge(reason)

    if not args.agents_only:
        try:
            for line in format_summary(run.collect_summary(out_dir)):
                print(line)
        except ValueError as error:
            say(str(error))
            if reason == "done" and run.sim.returncode == 0:
                run.failures.append(str(error))
    say(run.process_line())
    if args.video:
        if not run.failures and not run.stopping():
            render_video(run, out_dir)
        else:
            say("no video: the run did not complete")

    for warning in run.warnings:
        say(f"warning: {warning}")
    if run.stopping():
        say(f"interrupted by {signal_name(run.stop_signal)}; logs in {logs_dir}")
        return 128 + run.stop_signal
    if run.failures:
        say("FAILED: " + "; ".join(run.failures) + f" (logs in {logs_dir})", sys.stderr)
        if run.sim is not None and run.sim.returncode == EXIT_USAGE:
            return EXIT_USAGE
        return EXIT_FAILED
    say(f"ok ({out_dir})")
    return EXIT_OK


def _float_or_none(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None
