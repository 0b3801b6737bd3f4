"""The pure half of `tools/fleet compare`: the run plan of a suite, one results.csv row per run,
the figures per family and controller, report.md, and the comparison with a baseline CSV.
No processes, no clock, no files.

Figures (docs/scenarios.md "Benchmark suites" defines them for users):
  success    runs whose outcome is all_reached / runs
  SPL        success weighted by path length (Anderson et al. 2018, "On Evaluation of Embodied
             Navigation Agents"): per robot S * l / max(p, l) with S = 1 when it reached its
             goal, l the straight line start-goal, p the path it drove; averaged over robots
  t_goal_s   mean time to goal of the robots that reached it
  per robot-minute: collisions / robot-minutes, where a robot counts from the start until it
             reached its goal (or the run's end), so parked robots do not dilute the figure
"""

import collections
import csv
import io
import math

from . import stress

KINDS = ("static", "moving", "robot")
CSV_FIELDS = (
    ["family", "scene", "scenario", "controller", "seed", "outcome", "robots", "reached",
     "success", "spl", "mean_time_to_goal_s", "mean_path_length_m", "mean_straight_line_m",
     "min_clearance_m", "robot_minutes"]
    + [f"collisions_{k}" for k in KINDS]
    + [f"at_fault_{k}" for k in KINDS]
    + [f"struck_{k}" for k in KINDS]
    + ["stuck", "lost", "timeout", "missed_deadlines", "ticks", "sim_time_s", "wall_time_s",
       "exit_code", "run_dir"])

# One run of the plan: the suite's scene entry, a controller and a seed.
RunSpec = collections.namedtuple("RunSpec", "entry controller seed")


def parse_controllers(text):
    """'thesis, fleet' -> ['thesis', 'fleet'] (order kept, duplicates dropped)."""
    names = []
    for part in text.split(","):
        name = part.strip()
        if not name or not all(c.isalnum() or c in "_-" for c in name):
            raise ValueError(f"--controllers '{text}': expected names like thesis,fleet")
        if name not in names:
            names.append(name)
    return names


def seeds_of(entry, seeds):
    """Seeds 1..seeds for a seeded scene; [1] for one whose runs do not depend on the seed."""
    return list(range(1, seeds + 1)) if entry.seeded else [1]


def plan_runs(suite, controllers, seeds):
    """Every family x scene x controller x seed, in the suite's order."""
    return [RunSpec(entry, controller, seed)
            for family in suite.families for entry in family.scenes
            for controller in controllers for seed in seeds_of(entry, seeds)]


def run_name(spec):
    """<family>/<scene>/<controller>_s<seed>: the run's directory under DIR/runs."""
    return f"{spec.entry.family}/{spec.entry.label}/{spec.controller}_s{spec.seed}"


def _number(value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return value if math.isfinite(value) else None


def _count(robot, field, kind):
    group = robot.get(field)
    if not isinstance(group, dict):
        return None
    value = _number(group.get(kind))
    return int(value) if value is not None else None


def _total(robots, field, kind):
    """Sum over robots; None when no robot reports the field (an older world)."""
    values = [_count(r, field, kind) for r in robots]
    values = [v for v in values if v is not None]
    return sum(values) if values else None


def _mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def robot_spl(robot):
    """S * l / max(p, l) of one robot (0 when it did not reach its goal)."""
    if robot.get("reached_goal") is not True:
        return 0.0
    line = _number(robot.get("straight_line_m"))
    path = _number(robot.get("path_length_m"))
    if line is None or path is None:
        return None
    longest = max(path, line)
    return 1.0 if longest <= 0.0 else line / longest


def robot_minutes(robot, sim_time_s):
    """Minutes the robot was on its way: until its goal, else the whole run."""
    if sim_time_s is None:
        return None
    t_goal = _number(robot.get("time_to_goal_s"))
    active = t_goal if robot.get("reached_goal") is True and t_goal is not None else sim_time_s
    return max(0.0, min(active, sim_time_s)) / 60.0


def result_row(spec, exit_code, summary, run_dir):
    """One results.csv row from a run's summary.json (None or {} when it wrote none)."""
    summary = summary if isinstance(summary, dict) else {}
    robots = [r for r in summary.get("robots") or [] if isinstance(r, dict)]
    reached = [r for r in robots if r.get("reached_goal") is True]
    sim_time_s = _number(summary.get("sim_time_s"))
    minutes = [robot_minutes(r, sim_time_s) for r in robots]
    outcome = summary.get("outcome") or "none"
    row = {
        "family": spec.entry.family,
        "scene": spec.entry.label,
        "scenario": summary.get("scenario") or spec.entry.scene,
        "controller": spec.controller,
        "seed": spec.seed,
        "outcome": outcome,
        "robots": len(robots),
        "reached": len(reached),
        "success": 1 if outcome == "all_reached" else 0,
        "spl": _mean([robot_spl(r) for r in robots]),
        "mean_time_to_goal_s": _mean([_number(r.get("time_to_goal_s")) for r in reached]),
        "mean_path_length_m": _mean([_number(r.get("path_length_m")) for r in robots]),
        "mean_straight_line_m": _mean([_number(r.get("straight_line_m")) for r in robots]),
        "min_clearance_m": min([c for c in (_number(r.get("min_clearance_m")) for r in robots)
                                if c is not None], default=None),
        "robot_minutes": sum(minutes) if robots and None not in minutes else None,
        "stuck": sum(1 for r in robots if r.get("status") == "stuck"),
        "lost": sum(1 for r in robots if r.get("status") == "lost"),
        "timeout": 1 if outcome == "timeout" else 0,
        "missed_deadlines": sum(int(_number(r.get("missed_deadlines")) or 0) for r in robots),
        "ticks": _number(summary.get("ticks")),
        "sim_time_s": sim_time_s,
        "wall_time_s": _number(summary.get("wall_time_s")),
        "exit_code": exit_code,
        "run_dir": run_dir,
    }
    for kind in KINDS:
        row[f"collisions_{kind}"] = _total(robots, "collisions", kind) or 0
        row[f"at_fault_{kind}"] = _total(robots, "collisions_at_fault", kind)
        row[f"struck_{kind}"] = _total(robots, "collisions_struck", kind)
    return row


def csv_text(rows):
    return stress.csv_text(rows, CSV_FIELDS)


_INT_FIELDS = {"seed", "robots", "reached", "success", "stuck", "lost", "timeout",
               "missed_deadlines", "exit_code"} | {f"{p}_{k}" for p in (
                   "collisions", "at_fault", "struck") for k in KINDS}
_TEXT_FIELDS = {"family", "scene", "scenario", "controller", "outcome", "run_dir"}


def read_csv(text, source):
    """Rows of a results.csv written by compare (numbers parsed; empty cells None); ValueError
    naming the source when it is not one."""
    reader = csv.DictReader(io.StringIO(text))
    needed = {"family", "scene", "controller", "seed", "outcome", "success"}
    if reader.fieldnames is None or not needed <= set(reader.fieldnames):
        missing = sorted(needed - set(reader.fieldnames or []))
        raise ValueError(f"{source}: not a compare results.csv (missing columns: "
                         f"{', '.join(missing)})")
    rows = []
    for number, raw in enumerate(reader, start=2):
        row = {}
        for key, value in raw.items():
            if key is None:
                raise ValueError(f"{source}:{number}: more cells than columns")
            if key in _TEXT_FIELDS:
                row[key] = value
            elif value in ("", None):
                row[key] = None
            else:
                try:
                    row[key] = int(value) if key in _INT_FIELDS else float(value)
                except ValueError:
                    raise ValueError(f"{source}:{number}: {key}: '{value}' is not a number") \
                        from None
        for kind in KINDS:
            row.setdefault(f"collisions_{kind}", 0)
            row.setdefault(f"at_fault_{kind}", None)
            row.setdefault(f"struck_{kind}", None)
        rows.append(row)
    return rows


def _sum_or_none(rows, field):
    values = [r.get(field) for r in rows]
    return None if any(v is None for v in values) else sum(values)


def aggregate(rows):
    """{(family, controller): figures over the group's runs}, families and controllers in
    first-seen order."""
    groups = {}
    for row in rows:
        groups.setdefault((row["family"], row["controller"]), []).append(row)
    cells = {}
    for key, group in groups.items():
        robots = sum(r["robots"] or 0 for r in group)
        reached = sum(r["reached"] or 0 for r in group)
        timed = [r for r in group if r.get("robot_minutes") is not None]
        minutes = sum(r["robot_minutes"] for r in timed)
        spl_rows = [r for r in group if r.get("spl") is not None and r["robots"]]
        spl_robots = sum(r["robots"] for r in spl_rows)
        goal_rows = [r for r in group if r.get("mean_time_to_goal_s") is not None]
        cell = {
            "runs": len(group),
            "failed_runs": sum(1 for r in group if r["exit_code"] not in (0, None)),
            "success_rate": sum(r["success"] for r in group) / len(group),
            "successes": sum(r["success"] for r in group),
            "reached_fraction": reached / robots if robots else 0.0,
            "spl": (sum(r["spl"] * r["robots"] for r in spl_rows) / spl_robots
                    if spl_robots else None),
            "mean_time_to_goal_s": (
                sum(r["mean_time_to_goal_s"] * r["reached"] for r in goal_rows)
                / sum(r["reached"] for r in goal_rows)
                if goal_rows and sum(r["reached"] for r in goal_rows) else None),
            "robot_minutes": minutes,
            "stuck": sum(r.get("stuck") or 0 for r in group),
            "timeouts": sum(r.get("timeout") or 0 for r in group),
        }
        for kind in KINDS:
            for prefix in ("collisions", "at_fault", "struck"):
                total = _sum_or_none(timed, f"{prefix}_{kind}")
                cell[f"{prefix}_{kind}"] = _sum_or_none(group, f"{prefix}_{kind}")
                cell[f"{prefix}_{kind}_per_min"] = (
                    total / minutes if total is not None and minutes > 0 else None)
        at_fault = [cell[f"at_fault_{k}_per_min"] for k in KINDS]
        cell["at_fault_per_min"] = None if None in at_fault else sum(at_fault)
        cells[key] = cell
    return cells


def families_of(cells):
    return list(dict.fromkeys(family for family, _ in cells))


def controllers_of(cells):
    return list(dict.fromkeys(controller for _, controller in cells))


# report.md ---------------------------------------------------------------------------------

# (header, cell field, format, better: "max" / "min")
REPORT_COLUMNS = [
    ("runs", "runs", "d", None),
    ("success", "success_rate", "pct", "max"),
    ("SPL", "spl", ".2f", "max"),
    ("t_goal_s", "mean_time_to_goal_s", ".1f", "min"),
    ("at fault static", "at_fault_static_per_min", ".3f", "min"),
    ("at fault moving", "at_fault_moving_per_min", ".3f", "min"),
    ("at fault robot", "at_fault_robot_per_min", ".3f", "min"),
    ("struck static", "struck_static_per_min", ".3f", "min"),
    ("struck moving", "struck_moving_per_min", ".3f", "min"),
    ("struck robot", "struck_robot_per_min", ".3f", "min"),
    ("stuck", "stuck", "d", "min"),
    ("timeouts", "timeouts", "d", "min"),
]


def _format(value, fmt):
    if value is None:
        return "-"
    if fmt == "pct":
        return f"{100.0 * value:.0f} %"
    return format(value, fmt)


def _rounded(value, fmt):
    """The value as the table shows it, so ties in the table are ties for 'best'."""
    if value is None:
        return None
    return round(100.0 * value) if fmt == "pct" else float(_format(value, fmt))


def _best(values, fmt, better):
    shown = [_rounded(v, fmt) for v in values]
    present = [v for v in shown if v is not None]
    if better is None or len(values) < 2 or not present:
        return set()
    target = max(present) if better == "max" else min(present)
    return {i for i, v in enumerate(shown) if v == target}


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |",
             "| " + " | ".join(["---"] + ["---:"] * (len(header) - 1)) + " |"]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return lines


def family_table(cells, family):
    """The markdown table of one family: a row per controller, the best value per column bold."""
    controllers = [c for f, c in cells if f == family]
    columns = []
    for _, field, fmt, better in REPORT_COLUMNS:
        values = [cells[(family, c)].get(field) for c in controllers]
        best = _best(values, fmt, better)
        columns.append([f"**{_format(v, fmt)}**" if i in best else _format(v, fmt)
                        for i, v in enumerate(values)])
    rows = [[controller] + [column[i] for column in columns]
            for i, controller in enumerate(controllers)]
    return markdown_table(["controller"] + [h for h, _, _, _ in REPORT_COLUMNS], rows)


def overview_table(cells):
    """Success per controller (rows) and family (columns), best per family bold."""
    families = families_of(cells)
    controllers = controllers_of(cells)
    columns = []
    for family in families:
        values = [cells[(family, c)]["success_rate"] if (family, c) in cells else None
                  for c in controllers]
        best = _best(values, "pct", "max")
        columns.append([f"**{_format(v, 'pct')}**" if i in best else _format(v, "pct")
                        for i, v in enumerate(values)])
    rows = [[controller] + [column[i] for column in columns]
            for i, controller in enumerate(controllers)]
    return markdown_table(["success"] + families, rows)


def scene_lines(rows, family):
    """Per scene of a family: success and runs of each controller, e.g.
    'rooms_2: fleet 3/10, thesis 0/10'."""
    scenes = {}
    for row in rows:
        if row["family"] != family:
            continue
        per = scenes.setdefault(row["scene"], {})
        done, total = per.get(row["controller"], (0, 0))
        per[row["controller"]] = (done + row["success"], total + 1)
    return [f"- `{scene}`: " + ", ".join(f"{c} {d}/{t}" for c, (d, t) in per.items())
            for scene, per in scenes.items()]


def report_markdown(rows, suite, controllers, seeds, command):
    cells = aggregate(rows)
    lines = [f"# Benchmark `{suite.name}`: {', '.join(controllers)}", ""]
    if suite.description:
        lines += [suite.description, ""]
    failed = sum(1 for r in rows if r["exit_code"] not in (0, None))
    lines += [f"`{command}`: {len(rows)} runs, seeds 1..{seeds} of the seeded scenes, "
              f"{failed} failed to complete.", "",
              "Success = runs in which every robot reached its goal. SPL = success weighted by "
              "straight line / path length (Anderson et al. 2018), averaged over robots. "
              "Collisions are contact episodes per robot-minute (a robot counts until it "
              "reached its goal), split by kind and by fault: *at fault* when the robot moved "
              "toward the contact point at first contact, *struck* when it was still or moving "
              "away. Best value per column in bold.", "",
              "## Success by family", ""]
    lines += overview_table(cells)
    for family in families_of(cells):
        lines += ["", f"## {family}", ""]
        lines += family_table(cells, family)
        lines += [""] + scene_lines(rows, family)
    lines += ["", "Plots: `success.png` (success per controller and family, 95 % Wilson "
              "intervals over runs), `collisions.png` (at-fault collisions per robot-minute by "
              "kind)."]
    return "\n".join(lines) + "\n"


# --baseline ---------------------------------------------------------------------------------

Change = collections.namedtuple("Change", "family controller line regression")


def _delta(old, new, fmt, better, label):
    if old is None or new is None:
        return f"{label} {_format(old, fmt)} -> {_format(new, fmt)}", 0
    if fmt == "pct":
        diff = 100.0 * (new - old)
        text = f"{label} {_format(old, fmt)} -> {_format(new, fmt)} ({diff:+.0f} points)"
    else:
        diff = new - old
        text = f"{label} {_format(old, fmt)} -> {_format(new, fmt)} ({diff:+{fmt[:-1]}f})"
    # Better or worse as the printed figures say: a change below their precision is none.
    shown = _rounded(new, fmt) - _rounded(old, fmt)
    sign = 0 if abs(shown) < 1e-9 else (1 if (shown > 0) == (better == "max") else -1)
    return text, sign


def compare_with_baseline(old_rows, new_rows, fail_drop_pct):
    """Per family and controller present in both: what got better or worse. Returns (lines,
    regressions): a regression is a success rate that fell by more than fail_drop_pct points."""
    old = aggregate(old_rows)
    new = aggregate(new_rows)
    lines = []
    regressions = []
    for key in new:
        family, controller = key
        if key not in old:
            lines.append(f"{family:<10} {controller:<8} new (no baseline)")
            continue
        parts = []
        signs = []
        for label, field, fmt, better in (("success", "success_rate", "pct", "max"),
                                          ("SPL", "spl", ".2f", "max"),
                                          ("at-fault/robot-min", "at_fault_per_min", ".3f",
                                           "min"),
                                          ("collisions/robot-min", "total_per_min", ".3f",
                                           "min")):
            if field == "total_per_min":
                old_v, new_v = _total_per_min(old[key]), _total_per_min(new[key])
            else:
                old_v, new_v = old[key].get(field), new[key].get(field)
            text, sign = _delta(old_v, new_v, fmt, better, label)
            parts.append(text)
            signs.append(sign)
        verdict = ("better" if max(signs) > 0 and min(signs) >= 0 else
                   "worse" if min(signs) < 0 and max(signs) <= 0 else
                   "mixed" if signs and max(signs) > 0 else "same")
        noise = success_noise(old[key], new[key])
        drop = 100.0 * (old[key]["success_rate"] - new[key]["success_rate"])
        regression = drop > fail_drop_pct + 1e-9
        if regression:
            regressions.append(f"{family}/{controller}: success fell {drop:.0f} points "
                               f"(more than {fail_drop_pct:g}; {noise})")
        lines.append(f"{family:<10} {controller:<8} {verdict:<6} " + ";  ".join(parts)
                     + f";  {noise}")
    for key in old:
        if key not in new:
            lines.append(f"{key[0]:<10} {key[1]:<8} only in the baseline")
    return lines, regressions


def success_noise(old_cell, new_cell):
    """Whether a change of success rate is more than the runs can tell: both rates' 95 % Wilson
    intervals over their runs, and whether they overlap (then the change may be noise)."""
    old_low, old_high = wilson_interval(old_cell["successes"], old_cell["runs"])
    low, high = wilson_interval(new_cell["successes"], new_cell["runs"])
    overlap = low <= old_high + 1e-9 and old_low <= high + 1e-9
    return (f"95 % intervals {100 * old_low:.0f}-{100 * old_high:.0f} % -> "
            f"{100 * low:.0f}-{100 * high:.0f} % ({old_cell['runs']} -> {new_cell['runs']} runs): "
            + ("overlap, within the noise" if overlap else "apart"))


def _total_per_min(cell):
    values = [cell.get(f"collisions_{k}_per_min") for k in KINDS]
    return None if None in values else sum(values)


def wilson_interval(successes, runs, z=1.96):
    """95 % Wilson score interval of a success rate, (low, high); (0, 1) with no runs."""
    if runs <= 0:
        return 0.0, 1.0
    p = successes / runs
    denominator = 1.0 + z * z / runs
    centre = (p + z * z / (2 * runs)) / denominator
    half = z * math.sqrt(p * (1 - p) / runs + z * z / (4 * runs * runs)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)
