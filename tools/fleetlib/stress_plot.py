"""stress.png of `tools/fleet stress`, drawn with matplotlib (figures.py): success rate and
collisions per robot-minute against the number of moving obstacles, one line per agent count (and
speed and moving kind, when the sweep has several), with error bars over the seeds: the 95 %
Wilson interval of the success rate, one standard deviation of the runs' collision rates."""

import math

from . import compare, stress
from .figures import new_figure, save


def series_key(cell_key):
    agents, _, speed, kind = cell_key
    return agents, speed, kind


def series_label(agents, speed, kind, with_speed, with_kind=False):
    label = f"{agents} robot{'s' if agents != 1 else ''}"
    if with_speed:
        label += f", {stress.format_speed(speed)} m/s"
    if with_kind:
        label += f", {(kind or 'own').replace('_', ' ')}"
    return label


def collision_rate(row):
    """Collisions of all kinds per robot-minute of one run, None without its simulated time."""
    if row.get("sim_time_s") is None or not row.get("robots"):
        return None
    minutes = row["robots"] * row["sim_time_s"] / 60.0
    if minutes <= 0:
        return None
    return sum(row[f"collisions_{kind}"] for kind in stress.COLLISION_KINDS) / minutes


def _spread(values):
    """Standard deviation of the values (0 with fewer than two)."""
    if len(values) < 2:
        return 0.0
    mean = sum(values) / len(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def series(rows):
    """{(agents, speed, kind): [point, ...] by moving count}; a point holds moving, the success
    rate with its interval and the collision rate with its spread over the seeds."""
    groups = {}
    for row in rows:
        groups.setdefault(stress.cell_key(row), []).append(row)
    cells = stress.aggregate(rows)
    lines = {}
    for key, cell in cells.items():
        group = groups[key]
        successes = sum(1 for r in group if r["outcome"] == "all_reached")
        low, high = compare.wilson_interval(successes, len(group))
        rates = [r for r in (collision_rate(row) for row in group) if r is not None]
        lines.setdefault(series_key(key), []).append({
            "moving": key[1], "runs": len(group), "success": cell["success_rate"],
            "success_low": low, "success_high": high,
            "collisions": cell["collisions_per_robot_min"], "collisions_sd": _spread(rates)})
    return {key: sorted(points, key=lambda p: p["moving"]) for key, points in lines.items()}


def write_plot(rows, path, title):
    """Draws stress.png of the sweep's rows into `path`."""
    lines = series(rows)
    with_speed = len({key[1] for key in lines}) > 1
    with_kind = len({key[2] for key in lines}) > 1
    seeds = max([p["runs"] for points in lines.values() for p in points], default=1)
    figure, (success_ax, hits_ax) = new_figure(11.0, 4.8, columns=2)
    figure.suptitle(title)
    moving = [p["moving"] for points in lines.values() for p in points]
    dodge = 0.012 * ((max(moving) - min(moving)) if moving else 0)  # error bars side by side
    for index, (key, points) in enumerate(lines.items()):
        style = {"color": f"C{index % 10}", "marker": "o", "capsize": 3,
                 "label": series_label(*key, with_speed, with_kind)}
        shift = dodge * (index - (len(lines) - 1) / 2)
        xs = [p["moving"] + shift for p in points]
        ys = [100.0 * p["success"] for p in points]
        errors = None
        if seeds > 1:
            errors = [[100.0 * (p["success"] - p["success_low"]) for p in points],
                      [100.0 * (p["success_high"] - p["success"]) for p in points]]
        success_ax.errorbar(xs, ys, yerr=errors, **style)
        timed = [p for p in points if p["collisions"] is not None]
        if timed:
            hits_ax.errorbar([p["moving"] + shift for p in timed],
                             [p["collisions"] for p in timed],
                             yerr=[p["collisions_sd"] for p in timed] if seeds > 1 else None,
                             **style)
    success_ax.set_title("success rate" + (" (95 % Wilson interval)" if seeds > 1 else ""))
    success_ax.set_ylabel("runs with every robot at its goal [%]")
    success_ax.set_ylim(-5, 105)
    hits_ax.set_title("collisions" + (" (mean ± 1 s.d. over seeds)" if seeds > 1 else ""))
    hits_ax.set_ylabel("collisions of all kinds [per robot-minute]")
    hits_ax.set_ylim(bottom=0)
    for ax in (success_ax, hits_ax):
        ax.set_xlabel("moving obstacles [count]")
        if lines:
            ax.legend(fontsize="small")
    save(figure, path)
