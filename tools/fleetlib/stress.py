"""The pure half of `tools/fleet stress`: the sweep plan, one result row per run, the table per
cell, results.csv and the progress line (stress_plot.py draws the plot). No processes, no clock,
no files."""

import collections
import csv
import io
import math

CSV_FIELDS = [
    "scenario", "seed", "mode", "controller", "agents", "moving", "speed_mps", "moving_kind", "outcome",
    "ticks", "sim_time_s", "wall_time_s", "real_time_factor", "robots", "reached",
    "collisions_static", "collisions_moving", "collisions_robot",
    "collisions_at_fault_static", "collisions_at_fault_moving", "collisions_at_fault_robot",
    "collisions_struck_static", "collisions_struck_moving", "collisions_struck_robot",
    "missed_deadlines",
    "mean_time_to_goal_s", "min_clearance_m", "stuck", "lost", "exit_code", "run_dir",
]

COLLISION_KINDS = ("static", "moving", "robot")
# summary.json's per-robot collision counts by kind, each a results.csv column per kind
# (collisions_at_fault_static, ...): every collision is also either at fault (the robot drove
# into the other body) or struck.
COLLISION_COUNTS = ("collisions", "collisions_at_fault", "collisions_struck")

# One run of the sweep; speed_mps None keeps the scenario's own obstacle speeds, moving_kind
# None the scenario's own kinds of motion (else blind, static_aware or social_force).
RunSpec = collections.namedtuple("RunSpec", "agents moving speed_mps seed moving_kind",
                                 defaults=(None,))
MOVING_KINDS = ("blind", "static_aware", "social_force")


def parse_count_list(text, name, minimum):
    """'1,2,4' -> [1, 2, 4] (sorted, unique); ValueError naming the flag otherwise."""
    values = []
    for part in text.split(","):
        try:
            value = int(part.strip())
        except ValueError:
            raise ValueError(f"{name} '{text}': expected a comma-separated list of integers") \
                from None
        if value < minimum:
            raise ValueError(f"{name} '{text}': every value must be >= {minimum}")
        values.append(value)
    return sorted(set(values))


def parse_speed_list(text, name="--speed"):
    """'0.5,1' -> [0.5, 1.0] (sorted, unique, finite, >= 0); ValueError naming the flag."""
    values = []
    for part in text.split(","):
        try:
            value = float(part.strip())
        except ValueError:
            raise ValueError(f"{name} '{text}': expected a comma-separated list of speeds in m/s") \
                from None
        if not 0.0 <= value < math.inf:
            raise ValueError(f"{name} '{text}': every speed must be a finite number >= 0")
        values.append(value)
    return sorted(set(values))


def parse_kind_list(text, name="--moving-kind"):
    """'blind,social_force' -> ['blind', 'social_force'] (in MOVING_KINDS order, unique)."""
    values = {part.strip() for part in text.split(",")}
    unknown = sorted(values - set(MOVING_KINDS))
    if unknown:
        raise ValueError(f"{name} '{text}': unknown kind '{unknown[0]}' "
                         f"(choose from {', '.join(MOVING_KINDS)})")
    return [k for k in MOVING_KINDS if k in values]


def plan_runs(agents, moving, speeds, seeds, kinds=(None,)):
    """Every (agents, moving, speed, kind, seed) combination, seeds 1..seeds, in a stable order.
    speeds is a list of m/s values, or [None] for the scenario's own speeds; kinds likewise."""
    return [RunSpec(a, m, v, s, k) for a in agents for m in moving for v in speeds for k in kinds
            for s in range(1, seeds + 1)]


def format_speed(speed_mps):
    return "-" if speed_mps is None else f"{speed_mps:g}"


def run_name(spec):
    """a4_m20_s1, or a4_m20_v1.5_s1 with a speed override: the run's directory name."""
    speed = "" if spec.speed_mps is None else f"_v{spec.speed_mps:g}"
    kind = "" if spec.moving_kind is None else f"_{spec.moving_kind}"
    return f"a{spec.agents}_m{spec.moving}{speed}{kind}_s{spec.seed}"


def _mean(values):
    return sum(values) / len(values) if values else None


def _number(value):
    """A finite int/float from a summary field, else None (bools and strings are not figures)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return value if math.isfinite(value) else None


def result_row(spec, exit_code, summary, run_dir, scenario):
    """One results.csv row from a run's summary.json (None when it wrote none)."""
    summary = summary if isinstance(summary, dict) else {}
    robots = [r for r in summary.get("robots") or [] if isinstance(r, dict)]
    reached = [r for r in robots if r.get("reached_goal") is True]

    def total(get):
        return sum(int(_number(get(r)) or 0) for r in robots)

    def collisions(field, kind):
        return total(lambda r: r[field].get(kind) if isinstance(r.get(field), dict) else None)

    times = [_number(r.get("time_to_goal_s")) for r in reached]
    clearances = [_number(r.get("min_clearance_m")) for r in robots]
    clearances = [c for c in clearances if c is not None]
    counts = {f"{field}_{kind}": collisions(field, kind)
              for field in COLLISION_COUNTS for kind in COLLISION_KINDS}
    return {
        "scenario": summary.get("scenario") or scenario,
        "seed": spec.seed,
        "mode": summary.get("mode"),
        "controller": summary.get("controller"),
        "agents": spec.agents,
        "moving": spec.moving,
        "speed_mps": spec.speed_mps,
        "moving_kind": spec.moving_kind,
        "outcome": summary.get("outcome") or "none",
        "ticks": _number(summary.get("ticks")),
        "sim_time_s": _number(summary.get("sim_time_s")),
        "wall_time_s": _number(summary.get("wall_time_s")),
        "real_time_factor": _number(summary.get("real_time_factor")),
        "robots": len(robots),
        "reached": len(reached),
        **counts,
        "missed_deadlines": total(lambda r: r.get("missed_deadlines")),
        "mean_time_to_goal_s": _mean([t for t in times if t is not None]),
        "min_clearance_m": min(clearances) if clearances else None,
        "stuck": sum(1 for r in robots if r.get("status") == "stuck"),
        "lost": sum(1 for r in robots if r.get("status") == "lost"),
        "exit_code": exit_code,
        "run_dir": run_dir,
    }


def _csv_value(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.6g}"
    return value


def csv_text(rows, fields=CSV_FIELDS):
    """The rows as CSV with a header (missing cells empty, floats to 6 significant digits)."""
    stream = io.StringIO()
    writer = csv.DictWriter(stream, fieldnames=fields, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _csv_value(row.get(k)) for k in fields})
    return stream.getvalue()


def cell_key(row):
    return (row["agents"], row["moving"], row["speed_mps"], row.get("moving_kind"))


def _kind_rank(kind):
    return -1 if kind is None else MOVING_KINDS.index(kind)


def sort_key(key):
    """Orders (agents, moving, speed, kind) keys with the scenario's own speed and kind (None)
    first."""
    agents, moving, speed, kind = key
    return (agents, moving, speed is not None, speed or 0.0, _kind_rank(kind))


def aggregate(rows):
    """{(agents, moving, speed_mps, moving_kind): the cell's figures over its seeds}, sorted:
    success_rate      runs whose outcome is all_reached / runs
    reached_fraction  robots that reached their goal / robots
    collisions_per_robot_min  collisions of all kinds / (robots x simulated minutes), None
                      while no run reports its simulated time
    at_fault_per_robot_min    the same for the collisions the robots were at fault in
    mean_time_to_goal_s over every robot that reached its goal; real_time_factor the runs' mean."""
    groups = {}
    for row in rows:
        groups.setdefault(cell_key(row), []).append(row)
    cells = {}
    for key in sorted(groups, key=sort_key):
        group = groups[key]
        robots = sum(r["robots"] for r in group)
        timed = [r for r in group if r["sim_time_s"] is not None]
        robot_minutes = sum(r["robots"] * r["sim_time_s"] / 60.0 for r in timed)
        hits = sum(r[f"collisions_{kind}"] for r in timed for kind in COLLISION_KINDS)
        at_fault = sum(r[f"collisions_at_fault_{kind}"] for r in timed for kind in COLLISION_KINDS)
        goal_time_sum = sum(r["mean_time_to_goal_s"] * r["reached"] for r in group
                            if r["mean_time_to_goal_s"] is not None)
        goal_time_count = sum(r["reached"] for r in group if r["mean_time_to_goal_s"] is not None)
        cells[key] = {
            "runs": len(group),
            "failed_runs": sum(1 for r in group if r["exit_code"] != 0),
            "success_rate": sum(1 for r in group if r["outcome"] == "all_reached") / len(group),
            "reached_fraction": sum(r["reached"] for r in group) / robots if robots else 0.0,
            "collisions_per_robot_min": hits / robot_minutes if robot_minutes > 0 else None,
            "at_fault_per_robot_min": at_fault / robot_minutes if robot_minutes > 0 else None,
            "mean_time_to_goal_s": goal_time_sum / goal_time_count if goal_time_count else None,
            "real_time_factor": _mean([r["real_time_factor"] for r in group
                                       if r["real_time_factor"] is not None]),
        }
    return cells


def _fmt(value, fmt):
    return "-" if value is None else format(value, fmt)


TABLE_HEADER = ["agents", "moving", "speed_mps", "runs", "failed", "success", "reached",
                "hits/robot-min", "at-fault/robot-min", "t_goal_s", "rtf"]


def format_table(cells):
    """A header and one right-aligned line per cell; a `kind` column after speed_mps when the
    sweep has a moving-kind axis."""
    with_kind = any(key[3] is not None for key in cells)
    header = TABLE_HEADER[:3] + ["kind"] + TABLE_HEADER[3:] if with_kind else TABLE_HEADER
    rows = [header]
    for (agents, moving, speed, kind), c in cells.items():
        rows.append([str(agents), str(moving), format_speed(speed)] + ([kind or "-"] if with_kind else []) +
                    [str(c["runs"]),
                     str(c["failed_runs"]), f"{100 * c['success_rate']:.0f}%",
                     f"{100 * c['reached_fraction']:.0f}%",
                     _fmt(c["collisions_per_robot_min"], ".2f"),
                     _fmt(c["at_fault_per_robot_min"], ".2f"),
                     _fmt(c["mean_time_to_goal_s"], ".1f"), _fmt(c["real_time_factor"], ".1f")])
    widths = [max(len(r[i]) for r in rows) for i in range(len(header))]
    return ["  ".join(v.rjust(w) for v, w in zip(r, widths)) for r in rows]


def format_duration(seconds):
    seconds = max(0, int(round(seconds)))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"


def progress_text(done, total, failed, running, elapsed_s, width=20):
    """'[#####...............] 2/8 runs, 0 failed, 2 running, elapsed 0:24, eta 1:12' (no bar
    when width is 0); the eta extrapolates the mean time per finished run, '?' before one."""
    filled = width * done // total if total else width
    bar = f"[{'#' * filled}{'.' * (width - filled)}] " if width else ""
    eta = format_duration(elapsed_s / done * (total - done)) if done else "?"
    return (f"{bar}{done}/{total} runs, {failed} failed, {running} running, "
            f"elapsed {format_duration(elapsed_s)}, eta {eta}")
