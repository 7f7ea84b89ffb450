"""A comparison page of several tyres: their key figures side by side and their curves overlaid at one load.

Needs matplotlib. Used by :func:`tyrekit.programme.fit_many` for a test programme; works for any labelled tyres:

>>> from tyrekit.views.comparison import comparison_page                          # doctest: +SKIP
>>> comparison_page([("A", a), ("B", b)]).savefig("comparison.pdf")         # doctest: +SKIP
"""

from __future__ import annotations

import os
from typing import Optional, Sequence, Tuple

import numpy as np
from matplotlib import rc_context
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.transforms import Bbox

from tyrekit.key_figures import key_figures
from tyrekit.tyre import Tyre
from tyrekit.views.plot import (
    AXES_NOTE,
    DATASHEET_FONT_SIZE,
    DATASHEET_SIZE,
    fx_kappa,
    fy_alpha,
    key_figure_rows,
    mz_alpha,
    sweep,
)

LOAD_RANGE = (0.25, 2.0)
"""Loads of the mu_y against F_z view, as multiples of the common load [-]."""


def common_load(tyres: Sequence[Tuple[str, Tyre]]) -> float:
    """The load every tyre's curves are drawn at: the median of their FNOMIN.

    Parameters
    ----------
    tyres : sequence of (str, Tyre)
        The labelled tyres.

    Returns
    -------
    float
        The load [N].
    """
    return float(np.median([tyre.params["FNOMIN"] for _, tyre in tyres]))


def comparison_page(tyres: Sequence[Tuple[str, Tyre]], fz: Optional[float] = None) -> Figure:
    """An A4 page comparing tyres.

    A table of every tyre's key figures at its own nominal load (:func:`tyrekit.key_figures`), then F_y-alpha,
    F_x-kappa and M_z-alpha of all tyres overlaid at one load, no camber, and mu_y against load.

    Parameters
    ----------
    tyres : sequence of (str, Tyre)
        The labelled tyres.
    fz : float, optional
        The load of the overlaid curves [N]; default :func:`common_load`.

    Returns
    -------
    matplotlib.figure.Figure
        The page.

    Raises
    ------
    ValueError
        For no tyres.
    """
    if not tyres:
        raise ValueError("no tyres to compare")
    load = common_load(tyres) if fz is None else float(fz)
    with rc_context({"font.size": DATASHEET_FONT_SIZE}):
        fig = Figure(figsize=DATASHEET_SIZE, layout="constrained")
        FigureCanvasAgg(fig)
        grid = fig.add_gridspec(3, 2, height_ratios=[1.3, 1.0, 1.0])
        fig.suptitle(f"tyrekit comparison of {len(tyres)} tyres, {AXES_NOTE}", fontsize="x-large", fontweight="bold")
        _figures_table(fig.add_subplot(grid[0, :]), tyres)
        fy_alpha(list(tyres), fz=load, ax=fig.add_subplot(grid[1, 0]))
        fx_kappa(list(tyres), fz=load, ax=fig.add_subplot(grid[1, 1]))
        mz_alpha(list(tyres), fz=load, ax=fig.add_subplot(grid[2, 0]))
        sweep(list(tyres), "fz", "muy", values=np.linspace(*LOAD_RANGE, 50) * load, ax=fig.add_subplot(grid[2, 1]))
    return fig


def _figures_table(ax: Axes, tyres: Sequence[Tuple[str, Tyre]]) -> None:
    """Key figures of each tyre as a table: a row per figure, a column per tyre."""
    ax.axis("off")
    rows = [key_figure_rows(key_figures(tyre), tyre) for _, tyre in tyres]
    labels = [f"{q} [{u}]" for q, _, u in rows[0]]
    cells = [[f"{row[i][1]:.4g}" for row in rows] for i in range(len(labels))]
    table = ax.table(
        cellText=cells,
        rowLabels=labels,
        colLabels=[name for name, _ in tyres],
        cellLoc="center",
        bbox=Bbox.from_bounds(0.3, 0.0, 0.7, 1.0),
    )
    table.auto_set_font_size(False)
    table.set_fontsize(DATASHEET_FONT_SIZE)
    for (r, c), cell in table.get_celld().items():
        cell.set_linewidth(0.3)
        if r == 0 or c == -1:
            cell.set_text_props(fontweight="bold" if r == 0 else "normal")
    ax.set_title(
        "key figures, each tyre at its own FNOMIN, LONGVL and INFLPRES, no camber", loc="left", fontsize="small"
    )


def write_comparison(tyres: Sequence[Tuple[str, Tyre]], base: str, fz: Optional[float] = None) -> Tuple[str, ...]:
    """Write :func:`comparison_page` as a PDF and a PNG.

    Parameters
    ----------
    tyres : sequence of (str, Tyre)
        The labelled tyres.
    base : str
        The path without extension; ".pdf" and ".png" are appended.
    fz : float, optional
        The load of the overlaid curves [N]; default :func:`common_load`.

    Returns
    -------
    tuple of str
        The paths written.
    """
    fig = comparison_page(tyres, fz)
    paths = (base + ".pdf", base + ".png")
    for path in paths:
        fig.savefig(os.fspath(path), dpi=150)
    return paths
