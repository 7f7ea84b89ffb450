"""The figures and the PDF of a fit's quality report: measured dots and model lines per operating condition.

The figures overlay measured dots and model lines per operating condition, as the book's Figures 4.28-4.34 do;
the PDF opens with a summary page and the text report of :class:`tyrekit.fit.quality.FitReport`. Needs
matplotlib (Agg backend; nothing is shown).
"""

from __future__ import annotations

import math
import os
from typing import TYPE_CHECKING, Dict, List, Sequence

import numpy as np
import numpy.typing as npt

from tyrekit.fit.condition import condition_groups, domain_mask
from tyrekit.fit.quality import condition_label
from tyrekit.fit.stages import STAGE_NAMES, stage
from tyrekit.io.dataset import Array, Dataset, PathLike
from tyrekit.io.units import CHANNELS

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from tyrekit.fit.fitter import FitResult
    from tyrekit.fit.stages import Stage

__all__ = [
    "LINE_POINTS",
    "MAX_PANELS",
    "TEXT_LINES",
    "figures",
    "write_pdf",
]

MAX_PANELS = 12
"""Most condition panels per figure page."""
LINE_POINTS = 121
"""Points of each model line."""
TEXT_LINES = 56
"""Lines of the text report per PDF page."""


def figures(result: FitResult) -> List[Figure]:
    """One figure per stage that ran: measured dots and model lines per operating condition.

    A panel per combination of camber, pressure and speed (and, for combined stages, slip-angle step); each load
    step has its colour. Model lines are evaluated at the nominal condition over the measured slip range. Needs
    matplotlib (Agg backend; nothing is shown).

    Parameters
    ----------
    result : FitResult
        The fit.

    Returns
    -------
    list of matplotlib.figure.Figure
        One page per stage.
    """
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    pages: List[Figure] = []
    for outcome in result.stages:
        if outcome.skipped or outcome.stage not in STAGE_NAMES:
            continue
        st = stage(outcome.stage)
        data = result.data.select(
            domain_mask(result.data, st.domain, result.alpha_pure, result.kappa_pure)
            & np.isfinite(result.data[st.channel])
        )
        panel_channels = ("gamma", "p", "vx") + (("alpha",) if st.domain == "combined" else ())
        keys, group = condition_groups(data, panel_channels)
        order = np.argsort(-np.bincount(group, minlength=len(keys)))[:MAX_PANELS]
        columns = min(3, len(order))
        rows = int(math.ceil(len(order) / columns))
        fig = Figure(figsize=(4.2 * columns, 3.4 * rows + 0.8))
        fig.suptitle(f"{st.title} ({st.name})\nmeasured (dots), fitted model (lines)", fontsize=9)
        for panel, g in enumerate(order):
            ax = fig.add_subplot(rows, columns, panel + 1)
            _panel(ax, result, st, data.select(group == g), keys[g], panel_channels)
        fig.tight_layout()
        pages.append(fig)
    return pages


def _panel(ax: Axes, result: FitResult, st: Stage, data: Dataset, key: Array, panel_channels: Sequence[str]) -> None:
    """Dots and lines of one condition, coloured by load step."""
    loads, load_group = condition_groups(data, ("fz",))
    slip = data[st.slip]
    scale = 180 / math.pi if st.slip == "alpha" else 1.0
    colours = ["C0", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "C8", "C9"]
    params = result.tyre.params
    for i in range(len(loads)):
        inside = load_group == i
        colour = colours[i % len(colours)]
        fz = float(loads[i, 0]) if math.isfinite(loads[i, 0]) else float(np.mean(data["fz"][inside]))
        ax.plot(slip[inside] * scale, data[st.channel][inside], ".", ms=1.5, color=colour, alpha=0.4)
        line = np.linspace(slip[inside].min(), slip[inside].max(), LINE_POINTS)
        nominal = dict(zip(panel_channels, key))
        other: Dict[str, npt.ArrayLike] = {"kappa": 0.0, "alpha": 0.0}
        other[st.slip] = line
        if st.domain == "combined":
            other["alpha"] = nominal.get("alpha", 0.0) if st.slip == "kappa" else line
        model = result.tyre.steady_state(
            fz,
            kappa=other["kappa"],
            alpha=other["alpha"],
            gamma=_finite(nominal.get("gamma"), 0.0),
            vx=_finite(nominal.get("vx"), params["LONGVL"]),
            p=_finite(nominal.get("p"), params["INFLPRES"]),
            limits=False,
        )
        ax.plot(line * scale, getattr(model, st.channel), "-", color=colour, lw=1.2, label=f"{fz:.0f} N")
    ax.set_xlabel("slip angle [deg]" if st.slip == "alpha" else "longitudinal slip [-]")
    ax.set_ylabel(f"{st.channel} [{CHANNELS[st.channel][0]}]")
    ax.set_title(", ".join(condition_label(c, v) for c, v in zip(panel_channels, key) if math.isfinite(v)), fontsize=8)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=6, loc="best")


def _finite(value: object, default: float) -> float:
    return float(value) if value is not None and math.isfinite(float(value)) else default  # type: ignore[arg-type]


def write_pdf(result: FitResult, path: PathLike) -> None:
    """Write a fit's report as a multi-page PDF.

    A summary page (the fit on every sample per kind of sweep, the samples kept, the channels refused), the whole
    text report, then the figures of :func:`figures`. Needs matplotlib.

    Parameters
    ----------
    result : FitResult
        The fit.
    path : str or os.PathLike
        Where to write the PDF.
    """
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.backends.backend_pdf import PdfPages
    from matplotlib.figure import Figure

    report = result.report
    with PdfPages(os.fspath(path)) as pdf:
        page = Figure(figsize=(11.7, 8.3))
        page.text(0.05, 0.95, f"tyrekit fit: {result.data.source or 'data'}"[:140], fontsize=13, va="top")
        facts = [f"{report.samples_read or len(result.data)} samples read, {len(result.data)} fitted"]
        facts += [f"refused: {r.channel} of {os.path.basename(r.source)}: {r.reason}" for r in report.refused]
        facts += [f"dropped: {d.samples} samples {d.reason}" for d in report.dropped if d.samples]
        facts += [
            f"zero offset of {o.channel} in {os.path.basename(o.source)}: {o.value:+.4g} {CHANNELS[o.channel][0]} "
            + ("removed" if o.removed else "measured, left in the data")
            for o in report.offsets
        ]
        page.text(0.05, 0.90, "\n".join(f[:150] for f in facts[:12]), fontsize=8.5, va="top")
        rows = report.summary_rows()
        if len(rows) > 1:
            ax = page.add_axes((0.05, 0.12, 0.9, 0.5))
            ax.axis("off")
            ax.set_title("model against measurement on every fitted sample", fontsize=11, loc="left")
            table = ax.table(
                cellText=[list(r) for r in rows[1:]],
                colLabels=[label.replace(" ", "\n", 1) if j >= 7 else label for j, label in enumerate(rows[0])],
                loc="upper left",
                cellLoc="right",
                colLoc="right",
            )
            table.auto_set_font_size(False)
            table.set_fontsize(10)
            table.scale(1.0, 1.6)
            if report.compared:
                for j in range(len(rows[0])):
                    table[0, j].set_height(1.8 * table[0, j].get_height())
        pdf.savefig(page)
        text = [line.replace("\t", " ") for line in report.to_text().splitlines()]
        for start in range(0, max(len(text), 1), TEXT_LINES):
            page = Figure(figsize=(11.7, 8.3))
            page.text(
                0.03,
                0.97,
                "\n".join(line[:170] for line in text[start : start + TEXT_LINES]),
                family="monospace",
                fontsize=7.5,
                va="top",
            )
            pdf.savefig(page)
        for fig in figures(result):
            pdf.savefig(fig)
