"""Common look of vehdyn's figures."""

from __future__ import annotations


def new_figure(width: float, height: float):
    """A matplotlib Figure of width x height [in] with constrained layout, made without pyplot:
    it needs no screen, leaves the user's backend alone (a notebook keeps showing its figures
    inline) and is not kept alive by pyplot's figure manager."""
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def label_axes(ax, title: str, xlabel: str, ylabel: str, legend: bool = True) -> None:
    """Title, axis labels ('quantity [unit]'), a light grid and a small legend (when
    something is labelled)."""
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if legend and ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, ncol=2)
