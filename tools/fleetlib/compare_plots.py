"""The plots of `tools/fleet compare`, drawn with matplotlib (build/pyenv): success per
controller and family with 95 % Wilson intervals, and at-fault collisions per robot-minute per
controller and family, stacked by kind. The backend is chosen in figures.py."""

from . import compare
from .figures import plt

KIND_HATCH = {"static": "", "moving": "//", "robot": ".."}


def _layout(cells):
    families = compare.families_of(cells)
    controllers = compare.controllers_of(cells)
    width = 0.8 / max(1, len(controllers))
    return families, controllers, width


def _axes(families, title, ylabel):
    figure, axes = plt.subplots(figsize=(max(6.0, 1.3 * len(families) + 2.5), 4.5), dpi=110)
    axes.set_title(title)
    axes.set_ylabel(ylabel)
    axes.set_xlabel("scene family")
    axes.set_xticks(range(len(families)))
    axes.set_xticklabels(families)
    axes.grid(axis="y", alpha=0.3)
    axes.set_axisbelow(True)
    return figure, axes


def success_plot(cells, path, title):
    families, controllers, width = _layout(cells)
    figure, axes = _axes(families, title, "success rate [% of runs, every robot at its goal]")
    for i, controller in enumerate(controllers):
        xs, heights, low, high = [], [], [], []
        for j, family in enumerate(families):
            cell = cells.get((family, controller))
            if cell is None:
                continue
            rate = cell["success_rate"]
            lo, hi = compare.wilson_interval(cell["successes"], cell["runs"])
            xs.append(j - 0.4 + width * (i + 0.5))
            heights.append(100.0 * rate)
            low.append(100.0 * (rate - lo))
            high.append(100.0 * (hi - rate))
        axes.bar(xs, heights, width, label=controller, yerr=[low, high], capsize=3,
                 color=f"C{i}")
    axes.set_ylim(0, 105)
    axes.legend(title="controller", loc="upper left", bbox_to_anchor=(1.01, 1.0),
                fontsize="small")
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def collisions_plot(cells, path, title):
    families, controllers, width = _layout(cells)
    figure, axes = _axes(families, title, "at-fault collisions [per robot-minute]")
    top = 0.0
    for i, controller in enumerate(controllers):
        bottom = [0.0] * len(families)
        for kind in compare.KINDS:
            xs, heights, bases = [], [], []
            for j, family in enumerate(families):
                cell = cells.get((family, controller))
                value = cell.get(f"at_fault_{kind}_per_min") if cell else None
                if value is None:
                    continue
                xs.append(j - 0.4 + width * (i + 0.5))
                heights.append(value)
                bases.append(bottom[j])
                bottom[j] += value
            axes.bar(xs, heights, width, bottom=bases, color=f"C{i}", edgecolor="black",
                     linewidth=0.5, hatch=KIND_HATCH[kind],
                     label=f"{controller}: {kind}")
        top = max([top] + bottom)
    axes.set_ylim(0, max(0.1, 1.15 * top))
    axes.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="x-small")
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def write_plots(rows, out_dir, suite_name):
    """success.png and collisions.png in out_dir; returns their paths."""
    cells = compare.aggregate(rows)
    success = out_dir / "success.png"
    collisions = out_dir / "collisions.png"
    success_plot(cells, success, f"{suite_name}: success per family")
    collisions_plot(cells, collisions, f"{suite_name}: at-fault collisions per family")
    return [success, collisions]
