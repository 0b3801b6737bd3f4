"""scaling.png of `tools/fleet bench`, drawn with matplotlib (figures.py): ticks per second
against robots, log-log, for the world alone, the bare ODE loop and lockstep end to end (and
lockstep on one port when lanes were measured), with the LCM ping-pong floor and real time as
reference lines; hollow markers are runs that lost agents. One run per point: no error bars."""

from . import bench
from .figures import new_figure, save

REAL_TIME_TICKS_PER_S = 60.0  # one tick is 1/60 s of simulated time
TITLE = "Fleet bench: ticks per second against robots"


def points(rows, count_key, value_key, complete=True):
    """(N, value) of the rows that waited for every agent (complete) or of those that did not."""
    return sorted((r[count_key], r[value_key]) for r in rows
                  if r.get(count_key, 0) > 0 and (r.get(value_key) or 0) > 0
                  and bench.complete(r) == complete)


def curves(doc):
    """[(label, colour, [(N, ticks/s)], lost [(N, ticks/s)])] of the document, in drawing order."""
    lockstep_rows = doc.get("lockstep") or []
    result = [("bare ODE loop", "0.55", points(doc.get("world_alone") or [], "robots",
                                               "bare_ode_ticks_per_s"), []),
              ("world alone", "C0", points(doc.get("world_alone") or [], "robots",
                                           "ticks_per_s"), []),
              ("lockstep over LCM", "C3", points(lockstep_rows, "agents", "ticks_per_s"),
               points(lockstep_rows, "agents", "ticks_per_s", False))]
    if doc.get("lockstep_lanes", "none") != "none":
        one_port = doc.get("lockstep_one_port") or []
        result.append(("lockstep, one port", "C1", points(one_port, "agents", "ticks_per_s"),
                       points(one_port, "agents", "ticks_per_s", False)))
    return result


def write_plot(doc, path, title=TITLE):
    """Draws the scaling plot of a bench.json document into `path`."""
    figure, ax = new_figure(8.0, 5.0)
    ax.set_title(title)
    drawn = False
    for label, color, good, lost in curves(doc):
        if good:
            ax.plot(*zip(*good), color=color, marker="s", label=label)
            drawn = True
        if lost:
            ax.plot(*zip(*lost), color=color, marker="s", linestyle="none",
                    markerfacecolor="none", label=f"{label}: agents lost")
            drawn = True
    floor = doc.get("lcm_pingpong_per_s") or 0
    if floor > 0:
        ax.axhline(floor, color="C2", linestyle="--", label="LCM ping-pong floor")
    ax.axhline(REAL_TIME_TICKS_PER_S, color="black", linestyle=":",
               label=f"real time ({REAL_TIME_TICKS_PER_S:.0f} ticks/s)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    if not drawn:
        ax.set_xlim(1, 1000)
    ax.set_xlabel("robots N [count, log scale]")
    ax.set_ylabel("ticks per second [1/s, log scale]")
    ax.legend(fontsize="small", loc="best")
    save(figure, path)
