"""The pure part of `tools/fleet bench`: what to measure, how to read each tool's output, the
bench.json document, the targets and the printed tables. No processes, files or clock here."""

import json
import math
import re

SCENARIO = "thesis_arena"
SIM_DT_S = 1.0 / 60.0  # the scenario's fixed step: ticks/s over 60 is the real-time factor

# Which robot / agent counts each mode measures (the brief's targets name 100, 1000 and 100).
WORLD_COUNTS = {"full": [1, 10, 100, 1000], "quick": [1, 10, 100]}
LOCKSTEP_COUNTS = {"full": [1, 10, 50, 100], "quick": [1, 10]}
MEMORY_ROBOTS = 1000  # the world's memory target is at N = 1000
# The pedestrian scene (1000 social-force pedestrians, 120 boxes, 10 robots) and its twin with
# blind random walkers instead, both in tools/bench/scenes/: the ratio of their speeds is the cost
# of the social force model.
PEDESTRIAN_SCENES = ("pedestrians_1000", "pedestrians_1000_blind")
PEDESTRIAN_RTF_TARGET = 20.0
# The sparse world: the same 120 cubes and 10 robots in a 240 m and a 10^6 m arena (both with
# walls, tools/bench/scenes/), world alone with the thesis controller in-process (the fleet
# controller's own maps, ~5 MB a robot whatever the arena, would hide the world's memory).
ARENA_SCENES = ("arena_240", "arena_1e6")
ARENA_RSS_TARGET_MB = 50.0
ARENA_SPEED_TOLERANCE = 0.2  # the 10^6 m arena within 20 % of the 240 m one's ticks/s
# Both cores for the world: N = 1000 on the thesis arena (20 moving), thesis controller, with
# fleet-sim --bench --threads 1 and 2.
THREADS_ROBOTS = 1000
THREADS_RTF_TARGET = 4.0
# Every speed row runs the reactive thesis controller: the bench measures the simulator and its
# messaging, not the fleet controller's map and planner (about 0.5 ms a step; compare's wall time).
SCENE_CONTROLLER = "thesis"


# The scale rows (issue "Scale"): the demo scene's log, and 1000 robots in 4 batched agents or
# in 1000 processes, each for SCALE_MAX_TIME_S simulated with SCALE_CONTROLLER (the reactive
# controller: the fleet controller's own cost, ~0.5 ms a step, would be what they measured).
LOG_BYTES_TARGET = 2048.0
BATCHED_RTF_TARGET = 1.0
PROCESSES_RTF_TARGET = 0.25
SCALE_ROBOTS = 1000
SCALE_ROBOTS_PER_AGENT = 250
SCALE_MAX_TIME_S = 5.0
SCALE_CONTROLLER = "thesis"
SCALE_DEADLINE_MS = 10000.0


def scale_figures(log_row, batched, processes):
    """bench.json's scale keys from the three runs (None where one failed)."""
    return {"log_bytes_per_tick": log_row and log_row["bytes_per_tick"],
            "lockstep_1000_batched_rtf": batched and batched["rtf"],
            "lockstep_1000_batched": batched,
            "lockstep_1000_processes_rtf": processes and processes["rtf"],
            "lockstep_1000_processes": processes}


class Plan:
    """Every knob of one bench run; `quick` keeps it to about a minute on 2 cores."""

    def __init__(self, quick):
        self.mode = "quick" if quick else "full"
        self.world_counts = WORLD_COUNTS[self.mode]
        self.lockstep_counts = LOCKSTEP_COUNTS[self.mode]
        self.world_ticks = 600
        # Best of 3 (the run least disturbed by other load); N = 1000 takes ~1 min a run.
        self.world_repeats = {1: 3, 10: 3, 100: 3, 1000: 1}
        # A world run at N = 1000 only for its memory when quick does not time N = 1000.
        self.memory_ticks = 20
        self.pingpong_count = 10000 if quick else 20000
        # Simulated seconds per lockstep run: long enough for hundreds of ticks, short enough for
        # 100 agent processes on 2 cores.
        self.lockstep_max_time_s = {1: 20.0, 10: 5.0, 50: 5.0, 100: 5.0}
        if quick:
            self.lockstep_max_time_s = {1: 10.0, 10: 3.0}
        self.pedestrian_ticks = 300 if quick else 1200
        self.arena_ticks = 600 if quick else 3000
        self.threads_ticks = 30 if quick else 600
        self.render_agents = 10
        self.render_size = "1280x720"


def best_world_row(rows):
    """The repeat with the most ticks/s: contention only ever slows a run down."""
    return max(rows, key=lambda row: row["ticks_per_s"]) if rows else None


def lockstep_max_time(plan, agents):
    return plan.lockstep_max_time_s.get(agents, 5.0)


def parse_json_line(text, what):
    """The last line of `text` that parses as a JSON object; ValueError naming `what` if none."""
    for line in reversed(text.strip().splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                value = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(value, dict):
                return value
    raise ValueError(f"{what} printed no JSON line (got {text.strip()[-200:]!r})")


def _positive(record, key, what):
    value = record.get(key)
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not value > 0 \
            or math.isinf(value):
        raise ValueError(f"{what}: expected a positive number for '{key}', got {value!r}")
    return float(value)


def world_row(record):
    """A world_alone entry from fleet-sim --bench's JSON line."""
    what = "fleet-sim --bench"
    row = {"robots": int(_positive(record, "robots", what))}
    for key in ("ticks_per_s", "rtf", "bare_ode_ticks_per_s", "overhead"):
        row[key] = round(_positive(record, key, what), 4)
    row["peak_rss_mb"] = round(_positive(record, "peak_rss_mb", what), 2)
    return row


def lockstep_row(agents, summary, cpu_s=None):
    """A lockstep entry from a run's summary.json (and the run's total CPU seconds, if known)."""
    what = "summary.json"
    ticks = _positive(summary, "ticks", what)
    wall_s = _positive(summary, "wall_time_s", what)
    latency = summary.get("tick_latency_ms")
    if not isinstance(latency, dict):
        raise ValueError(f"{what}: no tick_latency_ms")
    ticks_per_s = ticks / wall_s
    row = {"agents": agents, "ticks": int(ticks), "ticks_per_s": round(ticks_per_s, 2),
           "rtf": round(_positive(summary, "real_time_factor", what), 3),
           "p50_ms": round(_positive(latency, "p50", what), 4),
           "p99_ms": round(_positive(latency, "p99", what), 4),
           "wall_ms_per_tick": round(1000.0 / ticks_per_s, 4)}
    robots = summary.get("robots") if isinstance(summary.get("robots"), list) else []
    # A run that lost agents or missed deadlines stepped without waiting for everyone: its speed
    # is not a lockstep figure.
    row["resent_sensors"] = int(summary.get("resent_sensors") or 0)
    row["missed_deadlines"] = sum(int(r.get("missed_deadlines") or 0) for r in robots)
    row["lost_agents"] = sum(1 for r in robots if r.get("status") == "lost")
    if cpu_s is not None and cpu_s > 0:
        # Every process of the run (launcher, logger, world, agents), startup included.
        row["cpu_ms_per_tick"] = round(1000.0 * cpu_s / ticks, 4)
    return row


_AGENT_RSS = re.compile(r"peak RSS ([0-9.]+) MB")


def agent_rss_mb(log_text):
    """The peak RSS an agent log reports on its last line, or None."""
    found = _AGENT_RSS.findall(log_text)
    return float(found[-1]) if found else None


def pingpong_rate(record):
    return round(_positive(record, "round_trips_per_s", "fleet-lcm-pingpong"), 1)


def fps(frames, wall_s):
    if frames <= 0 or wall_s <= 0:
        raise ValueError(f"render: no frames timed ({frames} frames in {wall_s:.3f} s)")
    return round(frames / wall_s, 2)


def complete(row):
    """Whether a lockstep run waited for every agent on every tick."""
    return not row.get("lost_agents") and not row.get("missed_deadlines")


def cost_exponent(rows, count_key, cost_key):
    """Least-squares slope of log(cost) over log(N) for N > 1 over complete runs: 2 means the
    cost grows as N^2."""
    points = [(math.log(r[count_key]), math.log(r[cost_key])) for r in rows
              if r.get(count_key, 0) > 1 and r.get(cost_key, 0) > 0 and complete(r)]
    if len(points) < 2:
        return None
    mean_x = sum(p[0] for p in points) / len(points)
    mean_y = sum(p[1] for p in points) / len(points)
    spread = sum((p[0] - mean_x) ** 2 for p in points)
    if spread == 0:
        return None
    return round(sum((p[0] - mean_x) * (p[1] - mean_y) for p in points) / spread, 3)


def make_document(machine, date, pingpong_per_s, world, lockstep, render, memory, extra=None):
    """bench.json: the contract keys first (see docs/BENCHMARKS.md), then `extra`."""
    doc = {"machine": machine, "date": date, "lcm_pingpong_per_s": pingpong_per_s,
           "world_alone": world, "lockstep": lockstep, "render": render, "memory": memory}
    doc.update(extra or {})
    return doc


def pedestrian_figures(social, blind):
    """bench.json's pedestrian keys from the two fleet-sim --bench rows (world_row); None when
    a row is missing."""
    rtf = social["rtf"] if social else None
    blind_rtf = blind["rtf"] if blind else None
    ratio = round(rtf / blind_rtf, 3) if rtf and blind_rtf else None
    return {"pedestrians_1000_rtf": round(rtf, 3) if rtf else None,
            "pedestrians_1000_blind_rtf": round(blind_rtf, 3) if blind_rtf else None,
            "pedestrians_1000_vs_blind": ratio}


def arena_figures(small, large):
    """bench.json's sparse-world keys from the arena_240 and arena_1e6 rows (world_row); None
    when a row is missing."""
    ratio = None
    if small and large and small["ticks_per_s"]:
        ratio = round(large["ticks_per_s"] / small["ticks_per_s"], 3)
    return {"arena_1e6_rss_mb": round(large["peak_rss_mb"], 2) if large and large.get("peak_rss_mb") else None,
            "arena_240_rss_mb": round(small["peak_rss_mb"], 2) if small and small.get("peak_rss_mb") else None,
            "arena_1e6_ticks_per_s": round(large["ticks_per_s"], 1) if large else None,
            "arena_240_ticks_per_s": round(small["ticks_per_s"], 1) if small else None,
            "arena_1e6_vs_240": ratio}


def threads_figures(one, two):
    """bench.json's thread keys from the N = 1000 rows with --threads 1 and 2 (world_row)."""
    rtf1 = one["rtf"] if one else None
    rtf2 = two["rtf"] if two else None
    return {"world_alone_1000_rtf_1_thread": round(rtf1, 3) if rtf1 else None,
            "world_alone_1000_rtf_2_threads": round(rtf2, 3) if rtf2 else None,
            "world_alone_1000_threads_speedup": round(rtf2 / rtf1, 3) if rtf1 and rtf2 else None}


def _row(rows, key, count):
    for row in rows:
        if row.get(key) == count:
            return row
    return None


def evaluate_targets(doc):
    """[(target, measured text, met: True / False / None when not measured)] of the brief."""
    results = []

    def add(name, value, threshold, at_least, unit="", row=None):
        if value is None:
            results.append((name, "not measured", None))
            return
        met = value >= threshold if at_least else value < threshold
        text = f"{value:.4g}{unit}"
        if row is not None and not complete(row):
            met = False
            text += (f" but {row.get('lost_agents', 0)} agents lost, "
                     f"{row.get('missed_deadlines', 0)} missed deadlines")
        results.append((name, text, met))

    world = doc.get("world_alone") or []
    lockstep = doc.get("lockstep") or []
    for robots, rtf in ((100, 40.0), (1000, 2.0)):
        row = _row(world, "robots", robots)
        add(f"world alone N={robots} >= {rtf:g}x real time", row and row["rtf"], rtf, True, "x")
    overheads = [r["overhead"] for r in world if r.get("overhead")]
    add("world alone overhead vs bare ODE <= 1.3 (worst N)",
        max(overheads) if overheads else None, 1.3 + 1e-12, False)
    row = _row(lockstep, "agents", 1)
    add("lockstep 1 agent >= 5000 ticks/s", row and row["ticks_per_s"], 5000.0, True, " ticks/s",
        row)
    for agents, rtf in ((10, 30.0), (100, 1.0)):
        row = _row(lockstep, "agents", agents)
        add(f"lockstep {agents} agents >= {rtf:g}x real time", row and row["rtf"], rtf, True, "x",
            row)
    render = doc.get("render") or {}
    add("renderer 1280x720 with encoding >= 60 fps", render.get("fps_encoded"), 60.0, True,
        " fps")
    memory = doc.get("memory") or {}
    add("world at N=1000 < 200 MB", memory.get("world_rss_mb_1000"), 200.0, False, " MB")
    add("one agent < 10 MB", memory.get("agent_rss_mb"), 10.0, False, " MB")
    add(f"world alone, 1000 pedestrians, 120 boxes, 10 robots >= {PEDESTRIAN_RTF_TARGET:g}x real time",
        doc.get("pedestrians_1000_rtf"), PEDESTRIAN_RTF_TARGET, True, "x")
    add(f"log bytes per tick, {SCENARIO} with 4 agents <= {LOG_BYTES_TARGET:g}",
        doc.get("log_bytes_per_tick"), LOG_BYTES_TARGET + 1e-9, False, " B")
    add(f"lockstep 1000 robots in 4 batched agents >= {BATCHED_RTF_TARGET:g}x real time",
        doc.get("lockstep_1000_batched_rtf"), BATCHED_RTF_TARGET, True, "x")
    add(f"lockstep 1000 agent processes >= {PROCESSES_RTF_TARGET:g}x real time",
        doc.get("lockstep_1000_processes_rtf"), PROCESSES_RTF_TARGET, True, "x")
    add(f"world alone, 10^6 m arena, 10 robots, 120 boxes < {ARENA_RSS_TARGET_MB:g} MB",
        doc.get("arena_1e6_rss_mb"), ARENA_RSS_TARGET_MB, False, " MB")
    add(f"10^6 m arena ticks/s within {ARENA_SPEED_TOLERANCE:.0%} of the 240 m arena's",
        doc.get("arena_1e6_vs_240"), 1.0 - ARENA_SPEED_TOLERANCE, True, "x")
    add(f"world alone N={THREADS_ROBOTS}, 2 threads >= {THREADS_RTF_TARGET:g}x real time",
        doc.get("world_alone_1000_rtf_2_threads"), THREADS_RTF_TARGET, True, "x")
    return results


def _table(header, rows):
    widths = [max(len(str(cell)) for cell in column) for column in zip(header, *rows)]
    lines = ["  ".join(str(cell).rjust(w) for cell, w in zip(line, widths))
             for line in [header, *rows]]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return lines


def _num(value, digits=4):
    return "-" if value is None else f"{value:.{digits}g}"


def _lockstep_table(rows, floor):
    cells = []
    for r in rows:
        ratio = r["ticks_per_s"] / floor if floor else None
        cells.append([r["agents"], _num(r["ticks_per_s"]), _num(r["rtf"]), _num(ratio, 3),
                      _num(r["p50_ms"]), _num(r["p99_ms"]), _num(r.get("wall_ms_per_tick")),
                      _num(r.get("cpu_ms_per_tick")), r.get("resent_sensors", "-"),
                      f"{r.get('missed_deadlines', '-')}/{r.get('lost_agents', '-')}"])
    return _table(["agents", "ticks/s", "rtf", "of floor", "p50 ms", "p99 ms", "wall ms/tick",
                   "cpu ms/tick", "resent", "missed/lost"], cells)


def _exponent_line(wall, cpu):
    """How the per-tick cost grows with N (fitted over N > 1)."""
    if wall is None:
        return "cost per tick vs N: too few points to fit"
    return (f"cost per tick grows as N^{wall:.2f} (wall), N^{_num(cpu, 3)} (cpu of every "
            f"process); fitted over N > 1, runs with missed deadlines or lost agents left out")


def format_report(doc):
    """The printed result: every figure next to its baseline, then the targets."""
    lines = [f"machine: {doc['machine']}", f"date: {doc['date']}"]
    load = doc.get("load_avg_1min")
    if load is not None:
        lines.append(f"load average (1 min) at the start: {load:.2f}")
    lines += ["", "world alone (fleet-sim --bench) vs bare ODE loop (same bodies and rays):"]
    lines += _table(["robots", "ticks/s", "rtf", "bare ticks/s", "overhead", "rss MB"],
                    [[r["robots"], _num(r["ticks_per_s"]), _num(r["rtf"]),
                      _num(r["bare_ode_ticks_per_s"]), _num(r["overhead"], 3),
                      _num(r.get("peak_rss_mb"))] for r in doc["world_alone"]])
    floor = doc.get("lcm_pingpong_per_s")
    lanes = doc.get("lockstep_lanes", "none")
    lines += ["", f"lockstep end to end (robot channels: {lanes}) vs LCM ping-pong floor "
                  f"({_num(floor)} round trips/s):"]
    lines += _lockstep_table(doc["lockstep"], floor)
    lines.append(_exponent_line(doc.get("lockstep_cost_exponent"),
                                doc.get("lockstep_cpu_exponent")))
    one_port = doc.get("lockstep_one_port")
    if one_port and lanes != "none":
        lines += ["", "lockstep with every robot on one multicast port (--lanes 0):"]
        lines += _lockstep_table(one_port, floor)
        lines.append(_exponent_line(doc.get("lockstep_one_port_cost_exponent"),
                                    doc.get("lockstep_one_port_cpu_exponent")))
    render = doc["render"]
    lines += ["", f"renderer ({render.get('size', '1280x720')}, {render.get('frames', '?')} "
                  f"frames): {_num(render.get('fps_raw'))} fps without video encoding "
                  f"(--null: rendering alone), "
                  f"{_num(render.get('fps_encoded'))} fps with H.264 encoding"]
    memory = doc["memory"]
    lines.append(f"memory (peak RSS): world alone at N=1000 "
                 f"{_num(memory.get('world_rss_mb_1000'))} MB, one agent "
                 f"{_num(memory.get('agent_rss_mb'))} MB (its world "
                 f"{_num(memory.get('world_rss_mb_lockstep_1'))} MB)")
    if doc.get("pedestrians_1000_rtf") is not None:
        lines.append(f"pedestrians (world alone, 1000 pedestrians, 120 boxes, 10 robots): "
                     f"{_num(doc['pedestrians_1000_rtf'])}x real time, "
                     f"{_num(doc.get('pedestrians_1000_blind_rtf'))}x with blind walkers "
                     f"instead (ratio {_num(doc.get('pedestrians_1000_vs_blind'), 3)})")
    if doc.get("arena_1e6_vs_240") is not None or doc.get("arena_1e6_rss_mb") is not None:
        lines.append(f"sparse world (world alone, 120 cubes, 10 robots, thesis controller): "
                     f"10^6 m arena {_num(doc.get('arena_1e6_ticks_per_s'))} ticks/s, "
                     f"{_num(doc.get('arena_1e6_rss_mb'))} MB; 240 m arena "
                     f"{_num(doc.get('arena_240_ticks_per_s'))} ticks/s, "
                     f"{_num(doc.get('arena_240_rss_mb'))} MB (ratio "
                     f"{_num(doc.get('arena_1e6_vs_240'), 3)})")
    if doc.get("world_alone_1000_rtf_2_threads") is not None:
        lines.append(f"threads (world alone N={THREADS_ROBOTS}, thesis controller): "
                     f"{_num(doc.get('world_alone_1000_rtf_1_thread'))}x real time on 1 thread, "
                     f"{_num(doc.get('world_alone_1000_rtf_2_threads'))}x on 2 (speed-up "
                     f"{_num(doc.get('world_alone_1000_threads_speedup'), 3)})")
    lines += ["", "targets:"]
    for name, measured, met in evaluate_targets(doc):
        mark = {True: "met    ", False: "NOT MET", None: "-      "}[met]
        lines.append(f"  {mark} {name}: {measured}")
    return lines
