"""`tools/fleet bench [--quick] [--out DIR]`: runs the benchmarks one after another (never two at
once: they would share the 2 cores), writes DIR/bench.json and DIR/scaling.png, prints every figure
next to its baseline and the targets. The pure parts are in bench.py and bench_plot.py."""

import argparse
import json
import re
import os
import platform
import resource
import shutil
import signal
import subprocess
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

from . import bench, pyenv
from .errors import EXIT_FAILED, EXIT_OK, EXIT_USAGE, FleetError
from .lcm_util import fresh_lcm_url

DESCRIPTION = """Measures, one after another, on the thesis arena (240 static boxes):
  1. the LCM floor: fleet-lcm-pingpong round trips/s with a robot_sensors_t-sized message;
  2. the world alone: fleet-sim --bench (in-process controllers) against a bare ODE loop over the
     same bodies and rays, N = 1, 10, 100, 1000 robots (quick: 1, 10, 100; N = 1000 for memory);
  3. memory: one fleet-sim and one fleet-agent started here (so their peak RSS is their own);
  4. lockstep end to end: tools/fleet run thesis_arena with N agent processes, N = 1, 10, 50, 100
     (quick: 1, 10), ticks/s and the per-tick latency from summary.json; when the launcher has
     --lanes, once more with --lanes 0 (every robot on one multicast port: the N^2 curve);
  5. the renderer: fleet-render at 1280x720 over the 10-agent lockstep log, --null (rendering
     alone, nothing written) and H.264 MP4.
docs/BENCHMARKS.md explains every figure.
Writes DIR/bench.json, DIR/scaling.png and every run under DIR/runs/; prints the tables and which
targets are met. A full run copies its plot to docs/bench/scaling.png. Exit 0 when every
measurement ran (targets not met are reported, not failures), 1 when one failed, 2 on bad input."""

PINGPONG_TIMEOUT_S = 120.0
WORLD_TIMEOUT_S = 600.0
RENDER_TIMEOUT_S = 600.0
STOP_GRACE_S = 30.0  # a launcher's own teardown takes up to ~20 s
MEMORY_RUN_TIMEOUT_S = 120.0
MEMORY_RUN_MAX_TIME_S = 5.0

# Linux reports in ru_maxrss (getrusage, what fleet-sim and fleet-agent print) the larger of the
# process's own peak and the RSS of the forked copy of its parent just before exec: a process
# started by Python (this tool, the launcher) reports at least the Python interpreter's RSS.
# A shell in between whose background job execs the program makes that copy the shell's, ~1 MB.
FRESH_RSS_WRAPPER = ["/bin/sh", "-c", '"$@" & wait $!', "sh"]


def make_parser():
    parser = argparse.ArgumentParser(
        prog="tools/fleet bench", description=DESCRIPTION,
        formatter_class=lambda prog: argparse.RawDescriptionHelpFormatter(prog, width=100))
    parser.add_argument("--quick", action="store_true",
                        help="fewer and shorter runs: about a minute on 2 cores")
    parser.add_argument("--out", metavar="DIR", help="output directory (default runs/bench/)")
    return parser


def machine_description():
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores (nproc), {platform.system()} {platform.release()}"


def load_average():
    try:
        return round(os.getloadavg()[0], 2)
    except OSError:
        return None


def _children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


class Runner:
    """Runs one measurement process at a time, logging its output under the out dir."""

    def __init__(self, paths, out_dir):
        self.paths = paths
        self.out_dir = out_dir
        self.env = dict(os.environ, FLEET_BUILD_DIR=str(paths.build_dir))

    def start(self, argv, log, fresh_rss):
        if fresh_rss:
            argv = [*FRESH_RSS_WRAPPER, *argv]
        log.write("$ " + " ".join(argv) + "\n")
        log.flush()
        return subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=log, env=self.env, text=True, start_new_session=True)

    def run(self, name, argv, timeout_s, log_name, fresh_rss=False):
        """(stdout text, wall seconds, CPU seconds of the whole process tree); FleetError when it
        fails. The tree's CPU is counted when every process in it was waited for. `fresh_rss`
        starts argv through FRESH_RSS_WRAPPER so its own peak-RSS report is its own."""
        log_path = self.out_dir / "logs" / log_name
        log_path.parent.mkdir(parents=True, exist_ok=True)
        cpu_before = _children_cpu_s()
        start = time.monotonic()
        with open(log_path, "w") as log:
            child = self.start(argv, log, fresh_rss)
            try:
                stdout, _ = child.communicate(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.stop(child)
                raise FleetError(f"bench: {name} did not finish within {timeout_s:.0f} s "
                                 f"(see {log_path})") from None
            except BaseException:
                self.stop(child)
                raise
            log.write(stdout)
        wall_s = time.monotonic() - start
        cpu_s = _children_cpu_s() - cpu_before
        if child.returncode != 0:
            tail = stdout.strip().splitlines()[-1:] or ["no output"]
            raise FleetError(f"bench: {name} failed (exit {child.returncode}): {tail[0]} "
                             f"(see {log_path})")
        return stdout, wall_s, cpu_s

    @staticmethod
    def stop(child):
        """SIGINT then SIGTERM to the child's session (a launcher tears its processes down on
        either; a shell's background job ignores SIGINT), then SIGKILL after the grace."""
        half_grace_s = STOP_GRACE_S / 2
        for signum, grace_s in ((signal.SIGINT, half_grace_s), (signal.SIGTERM, half_grace_s),
                                (signal.SIGKILL, 5.0)):
            try:
                os.killpg(child.pid, signum)
            except ProcessLookupError:
                return
            try:
                child.wait(timeout=grace_s)
                return
            except subprocess.TimeoutExpired:
                continue


def measure_pingpong(runner, plan):
    exe = runner.paths.require(runner.paths.build_dir / "tools" / "bench" / "fleet-lcm-pingpong")
    stdout, _, _ = runner.run("fleet-lcm-pingpong", [exe, "--count", str(plan.pingpong_count)],
                              PINGPONG_TIMEOUT_S, "pingpong.log")
    record = bench.parse_json_line(stdout, "fleet-lcm-pingpong")
    return bench.pingpong_rate(record), record


def measure_world(runner, robots, ticks):
    sim = runner.paths.require(runner.paths.sim_exe)
    scenario = runner.paths.resolve_scenario(bench.SCENARIO)
    stdout, _, _ = runner.run(
        f"fleet-sim --bench --agents {robots}",
        [sim, "--bench", "--scenario", str(scenario), "--agents", str(robots),
         "--ticks", str(ticks), "--controller", bench.SCENE_CONTROLLER],
        WORLD_TIMEOUT_S, f"world_{robots}.log", fresh_rss=True)
    return bench.world_row(bench.parse_json_line(stdout, "fleet-sim --bench"))


def measure_pedestrian_scene(runner, name, ticks):
    sim = runner.paths.require(runner.paths.sim_exe)
    scene = runner.paths.root / "tools" / "bench" / "scenes" / f"{name}.yaml"
    if not scene.is_file():
        raise FleetError(f"bench: the scene {scene} is missing")
    stdout, _, _ = runner.run(
        f"fleet-sim --bench {name}",
        [sim, "--bench", "--scenario", str(scene), "--moving", "0", "--ticks", str(ticks)],
        WORLD_TIMEOUT_S, f"{name}.log")
    return bench.world_row(bench.parse_json_line(stdout, f"fleet-sim --bench {name}"))


def measure_arena_scene(runner, name, ticks):
    """The world alone in tools/bench/scenes/<name>.yaml (bench.ARENA_SCENES), one thread, its
    own peak RSS."""
    sim = runner.paths.require(runner.paths.sim_exe)
    scene = runner.paths.root / "tools" / "bench" / "scenes" / f"{name}.yaml"
    if not scene.is_file():
        raise FleetError(f"bench: the scene {scene} is missing")
    stdout, _, _ = runner.run(
        f"fleet-sim --bench {name}",
        [sim, "--bench", "--scenario", str(scene), "--moving", "0", "--ticks", str(ticks),
         "--controller", bench.SCENE_CONTROLLER, "--threads", "1"],
        WORLD_TIMEOUT_S, f"{name}.log", fresh_rss=True)
    return bench.world_row(bench.parse_json_line(stdout, f"fleet-sim --bench {name}"))


def measure_world_threads(runner, threads, ticks):
    """The world alone at N = bench.THREADS_ROBOTS on the thesis arena with --threads."""
    sim = runner.paths.require(runner.paths.sim_exe)
    scenario = runner.paths.resolve_scenario(bench.SCENARIO)
    robots = bench.THREADS_ROBOTS
    stdout, _, _ = runner.run(
        f"fleet-sim --bench --agents {robots} --threads {threads}",
        [sim, "--bench", "--scenario", str(scenario), "--agents", str(robots), "--ticks", str(ticks),
         "--controller", bench.SCENE_CONTROLLER, "--threads", str(threads)],
        WORLD_TIMEOUT_S, f"world_{robots}_threads_{threads}.log", fresh_rss=True)
    return bench.world_row(bench.parse_json_line(stdout, "fleet-sim --bench --threads"))


def launcher_has_lanes(runner):
    """Whether `tools/fleet run` takes --lanes (robot channels spread over UDP ports)."""
    result = subprocess.run([sys.executable, str(runner.paths.root / "tools" / "fleet"), "run",
                             "--help"], stdin=subprocess.DEVNULL, capture_output=True, text=True,
                            env=runner.env, timeout=60, check=False)
    return "--lanes" in result.stdout


def measure_lockstep(runner, plan, agents, lanes=None):
    """(lockstep row, the run's directory). `lanes` None runs the launcher's default; "0" keeps
    every robot on one multicast port. The processes' peak RSS reports here include the
    launcher's (see FRESH_RSS_WRAPPER): memory is measured by measure_memory_run."""
    runner.paths.require(runner.paths.sim_exe)
    runner.paths.require(runner.paths.agent_exe)
    name = f"lockstep_{agents}" + ("" if lanes is None else f"_lanes{lanes}")
    what = f"lockstep with {agents} agents" + ("" if lanes is None else f", --lanes {lanes}")
    run_dir = runner.out_dir / "runs" / name
    if run_dir.exists():
        shutil.rmtree(run_dir)
    max_time_s = bench.lockstep_max_time(plan, agents)
    launcher_timeout_s = 120.0 + 2.0 * agents  # startup of N processes on 2 cores, then < 1x
    argv = [sys.executable, str(runner.paths.root / "tools" / "fleet"), "run", bench.SCENARIO,
            "--agents", str(agents), "--max-time", f"{max_time_s:g}", "--out", str(run_dir),
            "--timeout", f"{launcher_timeout_s:g}", "--controller", bench.SCENE_CONTROLLER]
    if lanes is not None:
        argv += ["--lanes", lanes]
    _, _, cpu_s = runner.run(what, argv, launcher_timeout_s + STOP_GRACE_S + 30.0,
                             f"{name}.log")
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise FleetError(f"bench: {what}: no summary.json ({error})") from None
    try:
        row = bench.lockstep_row(agents, summary, cpu_s)
    except ValueError as error:
        raise FleetError(f"bench: {what}: {error}") from None
    return row, run_dir


def measure_log_bytes(runner, plan):
    """Bytes of run.lcmlog per tick of the demo scene with 4 agents (what an hour would take)."""
    run_dir = runner.out_dir / "runs" / "log_bytes"
    if run_dir.exists():
        shutil.rmtree(run_dir)
    max_time_s = 5.0 if plan.mode == "quick" else 20.0
    argv = [sys.executable, str(runner.paths.root / "tools" / "fleet"), "run", bench.SCENARIO,
            "--agents", "4", "--max-time", f"{max_time_s:g}", "--out", str(run_dir)]
    runner.run("log bytes per tick, 4 agents", argv, 300.0, "log_bytes.log")
    summary = json.loads((run_dir / "summary.json").read_text())
    ticks = int(summary["ticks"])
    size = (run_dir / "run.lcmlog").stat().st_size
    return {"ticks": ticks, "log_bytes": size, "bytes_per_tick": round(size / max(ticks, 1), 1)}


def measure_scale_run(runner, name, per_agent):
    """1000 robots lockstep, SCALE_MAX_TIME_S simulated: rtf, lost, missed, from the summary."""
    run_dir = runner.out_dir / "runs" / name
    if run_dir.exists():
        shutil.rmtree(run_dir)
    argv = [sys.executable, str(runner.paths.root / "tools" / "fleet"), "run", bench.SCENARIO,
            "--agents", str(bench.SCALE_ROBOTS), "--max-time", f"{bench.SCALE_MAX_TIME_S:g}",
            "--controller", bench.SCALE_CONTROLLER, "--out", str(run_dir), "--timeout", "900",
            # 1000 processes on a few cores cannot all answer within 250 ms: the row measures
            # throughput with no robot braked, so a tick may wait this long
            "--deadline-ms", f"{bench.SCALE_DEADLINE_MS:g}"]
    if per_agent > 1:
        argv += ["--robots-per-agent", str(per_agent)]
    runner.run(f"lockstep {bench.SCALE_ROBOTS} robots, {per_agent} per agent", argv, 960.0,
               f"{name}.log")
    summary = json.loads((run_dir / "summary.json").read_text())
    robots = summary["robots"]
    wall = float(summary["wall_time_s"])
    return {"robots": len(robots), "robots_per_agent": per_agent, "ticks": summary["ticks"],
            "wall_time_s": wall, "rtf": round(float(summary["sim_time_s"]) / wall, 3) if wall else None,
            "lost": sum(1 for r in robots if r["status"] == "lost"),
            "missed_deadlines": sum(r["missed_deadlines"] for r in robots),
            "resent_sensors": summary["resent_sensors"], "outcome": summary["outcome"]}


def measure_memory_run(runner):
    """Peak RSS of one fleet-agent and its fleet-sim in a short lockstep run that this tool starts
    itself, both through FRESH_RSS_WRAPPER: {"agent_rss_mb", "world_rss_mb_lockstep_1"}."""
    paths = runner.paths
    run_dir = runner.out_dir / "runs" / "memory_1"
    if run_dir.exists():
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)
    url = fresh_lcm_url()
    scenario = paths.resolve_scenario(bench.SCENARIO)
    sim_argv = [paths.require(paths.sim_exe), "--scenario", str(scenario), "--agents", "1",
                "--max-time", f"{MEMORY_RUN_MAX_TIME_S:g}", "--lcm-url", url,
                "--summary", str(run_dir / "summary.json"), "--status-interval", "5"]
    agent_argv = [paths.require(paths.agent_exe), "--id", "0", "--lcm-url", url]
    children = []
    logs = [open(run_dir / "sim.log", "w"), open(run_dir / "agent-0.log", "w")]
    try:
        children = [runner.start(sim_argv, logs[0], True), runner.start(agent_argv, logs[1], True)]
        deadline = time.monotonic() + MEMORY_RUN_TIMEOUT_S
        outputs = []
        for child, log in zip(children, logs):
            try:
                stdout, _ = child.communicate(timeout=max(1.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                raise FleetError(f"bench: memory run did not finish within "
                                 f"{MEMORY_RUN_TIMEOUT_S:.0f} s (see {run_dir})") from None
            log.write(stdout)
            outputs.append(stdout)
    finally:
        for child in children:
            if child.poll() is None:
                runner.stop(child)
        for log in logs:
            log.close()
    if any(child.returncode != 0 for child in children):
        codes = ", ".join(f"{name} exit {child.returncode}"
                          for name, child in zip(("fleet-sim", "fleet-agent"), children))
        raise FleetError(f"bench: memory run failed ({codes}, see {run_dir})")
    agent_mb = bench.agent_rss_mb(outputs[1])
    try:
        world_mb = json.loads((run_dir / "summary.json").read_text()).get("peak_rss_mb")
    except (OSError, json.JSONDecodeError) as error:
        raise FleetError(f"bench: memory run: no summary.json ({error})") from None
    if agent_mb is None or not isinstance(world_mb, (int, float)):
        raise FleetError(f"bench: memory run: no peak RSS reported (see {run_dir})")
    return {"agent_rss_mb": agent_mb, "world_rss_mb_lockstep_1": round(float(world_mb), 2)}


def measure_render(runner, plan, log_path):
    """fps of fleet-render over `log_path`: rendering alone (--null: every frame drawn, none
    written) and an H.264 MP4 (rendering + ffmpeg encoding); both include reading the log."""
    exe = runner.paths.require(runner.paths.render_exe)
    stdout, raw_wall_s, _ = runner.run(
        "fleet-render --null", [exe, str(log_path), "--null", "--size", plan.render_size],
        RENDER_TIMEOUT_S, "render_null.log")
    match = re.search(r"rendered (\d+) frames", stdout)
    if not match:
        raise FleetError("bench: fleet-render --null did not say how many frames it rendered")
    frames = int(match.group(1))
    video = runner.out_dir / "runs" / "render.mp4"
    _, encoded_wall_s, _ = runner.run(
        "fleet-render --out",
        [exe, str(log_path), "--out", str(video), "--size", plan.render_size],
        RENDER_TIMEOUT_S, "render_video.log")
    try:
        return {"fps_raw": bench.fps(frames, raw_wall_s),
                "fps_encoded": bench.fps(frames, encoded_wall_s),
                "frames": frames, "size": plan.render_size,
                "raw_includes": "log read, OSMesa rendering (fleet-render --null)",
                "encoded_includes": "log read, OSMesa rendering, H.264 encoding by ffmpeg"}
    except ValueError as error:
        raise FleetError(f"bench: {error}") from None


class Bench:
    """One bench run: the measurements in order, each failure recorded and the rest still run."""

    def __init__(self, paths, plan, out_dir):
        self.plan = plan
        self.runner = Runner(paths, out_dir)
        self.failures = []
        self.retried = []

    def attempt(self, what, function, *args, retry=False):
        print(f"bench: {what} ...", flush=True)
        for attempt in range(2 if retry else 1):
            try:
                return function(*args)
            except FleetError as error:
                message = str(error)
                print(message if message.startswith("bench:") else f"bench: {message}",
                      file=sys.stderr, flush=True)
                if retry and attempt == 0:
                    print(f"bench: {what}: once more", flush=True)
                    self.retried.append(what)
        self.failures.append(what)
        return None

    def lockstep_series(self, lanes):
        """Lockstep rows over the plan's agent counts, each run retried once on failure (a
        lockstep run of 100 processes on 2 cores has more ways to fail than a benchmark should
        report as a figure); {agents: run.lcmlog} of the runs that succeeded."""
        rows, logs = [], {}
        suffix = "" if lanes is None else f", --lanes {lanes}"
        for agents in self.plan.lockstep_counts:
            what = (f"lockstep, {agents} agents, "
                    f"{bench.lockstep_max_time(self.plan, agents):g} s simulated{suffix}")
            measured = self.attempt(what, measure_lockstep, self.runner, self.plan, agents,
                                    lanes, retry=True)
            if measured:
                rows.append(measured[0])
                logs[agents] = measured[1] / "run.lcmlog"
        return rows, logs

    def run(self):
        plan, runner = self.plan, self.runner
        load = load_average()
        pingpong = self.attempt("LCM ping-pong floor", measure_pingpong, runner, plan)
        world = []
        for robots in plan.world_counts:
            repeats = plan.world_repeats.get(robots, 1)
            rows = [self.attempt(f"world alone, {robots} robots, {plan.world_ticks} ticks "
                                 f"({index + 1}/{repeats})",
                                 measure_world, runner, robots, plan.world_ticks)
                    for index in range(repeats)]
            row = bench.best_world_row([r for r in rows if r])
            if row:
                row["repeats"] = repeats
                world.append(row)
        memory_row = next((r for r in world if r["robots"] == bench.MEMORY_ROBOTS), None)
        if memory_row is None:
            memory_row = self.attempt(
                f"world memory, {bench.MEMORY_ROBOTS} robots, {plan.memory_ticks} ticks",
                measure_world, runner, bench.MEMORY_ROBOTS, plan.memory_ticks)
        processes = self.attempt("memory of one agent and its world (lockstep, 1 robot)",
                                 measure_memory_run, runner) or {}
        lanes = launcher_has_lanes(runner)
        lockstep, logs = self.lockstep_series(None)
        render_log = logs.get(plan.render_agents)
        # The N^2 curve: every robot on one multicast port (when the launcher can spread them,
        # its default does, so measure the single port on its own).
        one_port = self.lockstep_series("0")[0] if lanes else lockstep
        render = {"fps_raw": None, "fps_encoded": None}
        if render_log is None:
            print(f"bench: no {plan.render_agents}-agent log to render", file=sys.stderr)
            self.failures.append("render")
        else:
            render = self.attempt(f"renderer, {plan.render_size}", measure_render, runner,
                                  plan, render_log) or render
        social, blind = (self.attempt(f"world alone, {name}, {plan.pedestrian_ticks} ticks",
                                      measure_pedestrian_scene, runner, name,
                                      plan.pedestrian_ticks)
                         for name in bench.PEDESTRIAN_SCENES)
        pedestrians = bench.pedestrian_figures(social, blind)
        small, large = (self.attempt(f"world alone, {name}, {plan.arena_ticks} ticks",
                                     measure_arena_scene, runner, name, plan.arena_ticks)
                        for name in bench.ARENA_SCENES)
        one, two = (self.attempt(f"world alone, {bench.THREADS_ROBOTS} robots, {threads} "
                                 f"thread(s), {plan.threads_ticks} ticks",
                                 measure_world_threads, runner, threads, plan.threads_ticks)
                    for threads in (1, 2))
        sparse = {**bench.arena_figures(small, large), **bench.threads_figures(one, two)}
        log_row = self.attempt("log bytes per tick", measure_log_bytes, runner, plan)
        batched = processes_run = None
        if plan.mode == "full":  # minutes of 1000 robots: the full bench only
            batched = self.attempt("lockstep 1000 robots in 4 batched agents", measure_scale_run,
                                   runner, "lockstep_1000_batched", bench.SCALE_ROBOTS_PER_AGENT)
            processes_run = self.attempt("lockstep 1000 agent processes", measure_scale_run,
                                         runner, "lockstep_1000_processes", 1)
        sparse.update(bench.scale_figures(log_row, batched, processes_run))
        memory = {"world_rss_mb_1000": memory_row["peak_rss_mb"] if memory_row else None,
                  "agent_rss_mb": processes.get("agent_rss_mb"),
                  "world_rss_mb_lockstep_1": processes.get("world_rss_mb_lockstep_1")}
        extra = {**pedestrians, **sparse,
                 "mode": plan.mode, "failures": self.failures, "retried": self.retried,
                 "load_avg_1min": load, "load_avg_1min_end": load_average(),
                 "lockstep_lanes": "launcher default (--lanes auto)" if lanes else "none",
                 "lockstep_one_port": one_port,
                 "lockstep_cost_exponent": bench.cost_exponent(lockstep, "agents",
                                                               "wall_ms_per_tick"),
                 "lockstep_cpu_exponent": bench.cost_exponent(lockstep, "agents",
                                                              "cpu_ms_per_tick"),
                 "lockstep_one_port_cost_exponent": bench.cost_exponent(
                     one_port, "agents", "wall_ms_per_tick"),
                 "lockstep_one_port_cpu_exponent": bench.cost_exponent(
                     one_port, "agents", "cpu_ms_per_tick"),
                 "pingpong": pingpong[1] if pingpong else None,
                 "targets": [{"target": name, "measured": measured, "met": met}
                             for name, measured, met in bench.evaluate_targets(
                                 {"world_alone": world, "lockstep": lockstep,
                                  "render": render, "memory": memory, **pedestrians,
                                  **sparse})]}
        return bench.make_document(
            machine_description(), datetime.now(timezone.utc).isoformat(timespec="seconds"),
            pingpong[0] if pingpong else None, world, lockstep, render, memory, extra)


def bench_command(paths, argv):
    args = make_parser().parse_args(argv)
    out_dir = Path(args.out).resolve() if args.out else paths.runs_dir / "bench"
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise FleetError(f"bench: cannot create --out {out_dir}: {error.strerror}",
                         EXIT_USAGE) from None
    for exe in (paths.sim_exe, paths.agent_exe, paths.render_exe,
                paths.build_dir / "tools" / "bench" / "fleet-lcm-pingpong"):
        paths.require(exe)  # nothing is started unless everything is built
    pyenv.ensure_modules(paths, "bench", argv, ["matplotlib"])  # for the plot
    from . import bench_plot  # needs matplotlib
    plan = bench.Plan(args.quick)
    started = datetime.now(timezone.utc).isoformat(timespec="seconds")
    print(f"bench: {plan.mode} run into {out_dir} (build {paths.build_dir})", flush=True)
    doc = Bench(paths, plan, out_dir).run()
    doc["date"] = started
    doc["command"] = "tools/fleet bench" + (" --quick" if args.quick else "") + \
        (f" --out {args.out}" if args.out else "")
    (out_dir / "bench.json").write_text(json.dumps(doc, indent=2) + "\n")
    plot_path = out_dir / "scaling.png"
    bench_plot.write_plot(doc, plot_path)
    print()
    for line in bench.format_report(doc):
        print(line)
    print(f"\nbench: wrote {out_dir / 'bench.json'} and {plot_path}")
    if not args.quick and not _failed(doc):
        docs_plot = paths.root / "docs" / "bench" / "scaling.png"
        docs_plot.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(plot_path, docs_plot)
        print(f"bench: copied the plot to {docs_plot}")
    if _failed(doc):
        print("bench: FAILED: some measurements did not run (see above)", file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


def _failed(doc):
    return bool(doc.get("failures"))

