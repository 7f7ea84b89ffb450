"""Shared plumbing of the example scripts: the output directory, the axes style and saving a figure as PNG (Agg)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Tuple

from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure


def output_dir() -> Path:
    """The directory named by the first command-line argument (default: the current one), created if needed."""
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")
    out.mkdir(parents=True, exist_ok=True)
    return out


def figure(rows: int, cols: int, size: Tuple[float, float]) -> Tuple[Figure, "list[Axes]"]:
    """A figure with an Agg canvas and its axes as a flat list."""
    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, cols, squeeze=False)
    return fig, [ax for row in axes for ax in row]


def style(ax: Axes, *, vertical_axis: bool = True) -> None:
    """Grid, the zero line(s) and a small legend: the look every example's axes share."""
    ax.grid(True, alpha=0.3)
    ax.axhline(0.0, color="k", lw=0.6)
    if vertical_axis:
        ax.axvline(0.0, color="k", lw=0.6)
    ax.legend(fontsize=8)


def save(fig: Figure, out: Path, name: str) -> Path:
    """Write ``fig`` to ``out/name`` (PNG) and say so."""
    path = out / name
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
    return path
