"""The scaling plot of `tools/fleet bench`: ticks per second against robots, log-log, for the
world alone, the bare ODE loop and lockstep end to end, with the LCM ping-pong floor and real
time as reference lines. Pure: a bench.json document in, a png.Canvas out."""

import math

from . import bench
from .png import Canvas

WIDTH, HEIGHT = 980, 600
LEFT, TOP, PLOT_W, PLOT_H = 110, 70, 560, 420
AXIS, GRID, LABEL = (40, 40, 40), (225, 225, 225), (90, 90, 90)
WORLD_COLOR, BARE_COLOR, LOCKSTEP_COLOR = (31, 119, 180), (150, 150, 150), (214, 39, 40)
FLOOR_COLOR, REAL_TIME_COLOR, ONE_PORT_COLOR = (44, 160, 44), (0, 0, 0), (255, 127, 14)
REAL_TIME_TICKS_PER_S = 60.0  # one tick is 1/60 s of simulated time


def _decades(low, high):
    """Powers of ten from below `low` to above `high` (at least two)."""
    first = math.floor(math.log10(low))
    last = max(math.ceil(math.log10(high)), first + 1)
    return [10.0 ** e for e in range(first, last + 1)]


def _label(value):
    return f"{value:.0f}" if value >= 1 else f"{value:g}"


class _LogAxes:
    def __init__(self, x_decades, y_decades):
        self.x_lo, self.x_hi = math.log10(x_decades[0]), math.log10(x_decades[-1])
        self.y_lo, self.y_hi = math.log10(y_decades[0]), math.log10(y_decades[-1])

    def px(self, x):
        return LEFT + round((math.log10(x) - self.x_lo) / (self.x_hi - self.x_lo) * PLOT_W)

    def py(self, y):
        return TOP + PLOT_H - round((math.log10(y) - self.y_lo) / (self.y_hi - self.y_lo) * PLOT_H)


def _points(rows, count_key, value_key, complete=True):
    """(N, value) of the rows that waited for every agent (complete) or of those that did not."""
    return sorted((r[count_key], r[value_key]) for r in rows
                  if r.get(count_key, 0) > 0 and (r.get(value_key) or 0) > 0
                  and bench.complete(r) == complete)


def _hollow_square(canvas, x, y, color):
    for dx, dy, w, h in ((-5, -5, 11, 2), (-5, 4, 11, 2), (-5, -5, 2, 11), (4, -5, 2, 11)):
        canvas.fill_rect(x + dx, y + dy, w, h, color)


def plot(doc, title="FLEET BENCH: TICKS PER SECOND VS ROBOTS"):
    """The scaling plot of a bench.json document."""
    world = _points(doc.get("world_alone") or [], "robots", "ticks_per_s")
    bare = _points(doc.get("world_alone") or [], "robots", "bare_ode_ticks_per_s")
    lockstep = _points(doc.get("lockstep") or [], "agents", "ticks_per_s")
    broken = [(p, LOCKSTEP_COLOR)
              for p in _points(doc.get("lockstep") or [], "agents", "ticks_per_s", False)]
    one_port = []
    if doc.get("lockstep_lanes", "none") != "none":
        one_port = _points(doc.get("lockstep_one_port") or [], "agents", "ticks_per_s")
        broken += [(p, ONE_PORT_COLOR) for p in _points(doc.get("lockstep_one_port") or [],
                                                         "agents", "ticks_per_s", False)]
    floor = doc.get("lcm_pingpong_per_s") or 0
    measured = world + bare + lockstep + one_port + [p for p, _ in broken]
    xs = [p[0] for p in measured] or [1]
    ys = [p[1] for p in measured] + [REAL_TIME_TICKS_PER_S]
    if floor > 0:
        ys.append(floor)
    x_decades = _decades(min(xs), max(xs))
    y_decades = _decades(min(ys), max(ys))
    axes = _LogAxes(x_decades, y_decades)

    canvas = Canvas(WIDTH, HEIGHT)
    canvas.text(LEFT, 20, title, scale=2)
    for x in x_decades:
        canvas.fill_rect(axes.px(x), TOP, 1, PLOT_H, GRID)
        text = _label(x)
        canvas.text(axes.px(x) - canvas.text_width(text) // 2, TOP + PLOT_H + 10, text,
                  LABEL)
    for y in y_decades:
        canvas.fill_rect(LEFT, axes.py(y), PLOT_W, 1, GRID)
        text = _label(y)
        canvas.text(LEFT - 10 - canvas.text_width(text), axes.py(y) - 7, text, LABEL)
    canvas.fill_rect(LEFT, TOP, 2, PLOT_H, AXIS)
    canvas.fill_rect(LEFT, TOP + PLOT_H, PLOT_W, 2, AXIS)
    canvas.text(LEFT + PLOT_W // 2 - 120, TOP + PLOT_H + 40, "ROBOTS N (LOG)", AXIS)
    canvas.text(10, TOP - 30, "TICKS/S (LOG)", AXIS)

    lines = [(f"REAL TIME ({REAL_TIME_TICKS_PER_S:.0f}/S)", REAL_TIME_COLOR, 1, 6,
              [(x_decades[0], REAL_TIME_TICKS_PER_S), (x_decades[-1], REAL_TIME_TICKS_PER_S)])]
    if floor > 0:
        lines.append(("LCM PING-PONG", FLOOR_COLOR, 3, 8,
                      [(x_decades[0], floor), (x_decades[-1], floor)]))
    lines += [("BARE ODE LOOP", BARE_COLOR, 3, 0, bare),
              ("WORLD ALONE", WORLD_COLOR, 5, 0, world),
              ("LOCKSTEP", LOCKSTEP_COLOR, 5, 0, lockstep)]
    if one_port:
        lines.append(("LOCKSTEP 1 PORT", ONE_PORT_COLOR, 5, 0, one_port))
    for _, color, thickness, dash, points in lines:
        for (x0, y0), (x1, y1) in zip(points, points[1:]):
            canvas.line(axes.px(x0), axes.py(y0), axes.px(x1), axes.py(y1), color,
                      thickness, dash)
        if not dash:
            for x, y in points:
                canvas.fill_rect(axes.px(x) - 4, axes.py(y) - 4, 9, 9, color)

    for (x, y), color in broken:
        _hollow_square(canvas, axes.px(x), axes.py(y), color)

    legend_x = LEFT + PLOT_W + 20
    for index, (name, color, thickness, _, points) in enumerate(lines):
        y = TOP + 10 + index * 30
        canvas.fill_rect(legend_x, y + 5, 24, max(thickness, 2), color)
        canvas.text(legend_x + 32, y, name if points else name + " -")
    if broken:
        y = TOP + 10 + len(lines) * 30
        _hollow_square(canvas, legend_x + 12, y + 7, LABEL)
        canvas.text(legend_x + 32, y, "AGENTS LOST")
    return canvas
