"""matplotlib set up once for the plots of stress, bench and compare (build/pyenv has it):
the offscreen backend, a figure with the house style, saving and closing."""

import matplotlib

matplotlib.use("Agg")  # offscreen: no display needed

import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)

DPI = 110


def new_figure(width_in, height_in, columns=1):
    """A figure and its axes (a list when columns > 1), each with a light grid under the data."""
    figure, axes = plt.subplots(1, columns, figsize=(width_in, height_in), dpi=DPI,
                                squeeze=False)
    for ax in axes[0]:
        ax.grid(alpha=0.3)
        ax.set_axisbelow(True)
    return figure, list(axes[0]) if columns > 1 else axes[0][0]


def save(figure, path):
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)
