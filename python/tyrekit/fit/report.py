"""Quality of a fit: error measures per stage and channel, a text table, and figures per condition.

The measures, for measured values D and model values M over a stage's samples:
RMS error sqrt(mean((M - D)^2)) [N or N m]; RMS as % of the peak max|D|; R^2 = 1 - sum((M - D)^2) /
sum((D - mean D)^2); total error sum|M - D| / sum|D| [-]. The figures overlay measured dots and model lines
per operating condition, as the book's Figures 4.28-4.34 do.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Callable, Iterator, List, Sequence, Tuple

import numpy as np

from tyrekit.fit.condition import condition_groups
from tyrekit.fit.data import Array, Dataset, PathLike

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from tyrekit.fit.fitter import FitResult, StageOutcome
    from tyrekit.fit.stages import Stage

UNITS = {"fx": "N", "fy": "N", "fz": "N", "mx": "N m", "my": "N m", "mz": "N m"}
MAX_PANELS = 12
"""Most condition panels per figure page."""
LINE_POINTS = 121
"""Points of each model line."""


@dataclass(frozen=True)
class StageMetrics:
    """Error measures of one stage's channel over the samples of its domain."""

    stage: str
    channel: str
    samples: int
    rms: float
    """RMS error [N or N m]."""
    rms_percent_of_peak: float
    """RMS error as a percentage of the peak max|measured| [%]."""
    r2: float
    """Coefficient of determination [-]."""
    total_error: float
    """sum|model - measured| / sum|measured| [-]."""

    @property
    def unit(self) -> str:
        return UNITS[self.channel]


def error_measures(model: Array, measured: Array) -> Tuple[float, float, float, float]:
    """(RMS, RMS % of peak, R^2, total error) of ``model`` against ``measured``, over finite pairs."""
    ok = np.isfinite(model) & np.isfinite(measured)
    m, d = model[ok], measured[ok]
    if d.size == 0:
        return (math.nan,) * 4
    residual = m - d
    rms = float(np.sqrt(np.mean(residual ** 2)))
    peak = float(np.max(np.abs(d)))
    spread = float(np.sum((d - d.mean()) ** 2))
    r2 = 1.0 - float(np.sum(residual ** 2)) / spread if spread > 0 else math.nan
    total = float(np.sum(np.abs(residual)) / np.sum(np.abs(d))) if np.any(d) else math.nan
    return rms, 100.0 * rms / peak if peak > 0 else math.nan, r2, total


def stage_metrics(st: Stage, data: Dataset, mask: Array,
                  model_of: Callable[[Dataset, str], Array]) -> Tuple[StageMetrics, ...]:
    """The measures of stage ``st`` over the samples ``mask`` selects (none if the channel is absent)."""
    if st.channel not in data:
        return ()
    part = data.select(mask & np.isfinite(data[st.channel]))
    if len(part) == 0:
        return ()
    rms, pct, r2, total = error_measures(model_of(part, st.channel), part[st.channel])
    return (StageMetrics(st.name, st.channel, len(part), rms, pct, r2, total),)


@dataclass(frozen=True)
class FitReport:
    """The quality report: measures per stage and channel, what each stage did, and notes."""

    metrics: Tuple[StageMetrics, ...]
    stages: Tuple[StageOutcome, ...]
    notes: Tuple[str, ...] = field(default_factory=tuple)

    def metric(self, stage: str) -> StageMetrics:
        """The measures of stage ``stage``; KeyError if it has none."""
        for m in self.metrics:
            if m.stage == stage:
                return m
        raise KeyError(f"no measures for stage {stage!r}")

    def lines(self) -> Iterator[str]:
        """The report as text lines: the table, then each stage's fitted and kept parameters, then notes."""
        yield f"{'stage':6} {'channel':7} {'samples':>8} {'RMS':>10} {'unit':4} {'RMS/peak':>9} {'R^2':>8} " \
              f"{'total err':>9}"
        for m in self.metrics:
            yield f"{m.stage:6} {m.channel:7} {m.samples:8d} {m.rms:10.4g} {m.unit:4} " \
                  f"{m.rms_percent_of_peak:8.2f}% {m.r2:8.4f} {m.total_error:9.4f}"
        for s in self.stages:
            if s.skipped:
                yield f"{s.stage}: skipped: {s.skipped}"
                continue
            yield (f"{s.stage}: {len(s.fitted)} parameters on {s.used} of {s.samples} samples, "
                   f"{s.iterations} iterations, cost {s.cost_start:.4g} -> {s.cost_end:.4g}, {s.seconds:.2f} s: "
                   f"{', '.join(s.fitted)}")
            reasons: dict = {}
            for key, why in s.kept:
                reasons.setdefault(why, []).append(key)
            for why, keys in reasons.items():
                yield f"  kept at start values ({why}): {', '.join(keys)}"
        for note in self.notes:
            yield f"note: {note}"

    def to_text(self) -> str:
        """:meth:`lines` joined by newlines."""
        return "\n".join(self.lines())


def figures(result: FitResult) -> List[Figure]:
    """One figure per stage that ran: measured dots and model lines per operating condition.

    A panel per combination of camber, pressure and speed (and, for combined stages, slip-angle step);
    each load step has its colour. Model lines are evaluated at the nominal condition over the measured slip
    range. Needs matplotlib (Agg backend; nothing is shown).
    """
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from tyrekit.fit.fitter import domain_mask
    from tyrekit.fit.stages import stage

    pages: List[Figure] = []
    for outcome in result.stages:
        if outcome.skipped:
            continue
        st = stage(outcome.stage)
        data = result.data.select(domain_mask(result.data, st.domain, result.alpha_pure, result.kappa_pure)
                                  & np.isfinite(result.data[st.channel]))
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


def _panel(ax: object, result: FitResult, st: Stage, data: Dataset, key: Array,
           panel_channels: Sequence[str]) -> None:
    """Dots and lines of one condition, coloured by load step."""
    loads, load_group = condition_groups(data, ("fz",))
    slip = data[st.slip]
    scale = 180 / math.pi if st.slip == "alpha" else 1.0
    colours = ["C0", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "C8", "C9"]
    params = result.tyre.params
    for i in range(len(loads)):
        inside = load_group == i
        colour = colours[i % len(colours)]
        fz = loads[i, 0] if math.isfinite(loads[i, 0]) else float(np.mean(data["fz"][inside]))
        ax.plot(slip[inside] * scale, data[st.channel][inside], ".", ms=1.5, color=colour, alpha=0.4)
        line = np.linspace(slip[inside].min(), slip[inside].max(), LINE_POINTS)
        nominal = dict(zip(panel_channels, key))
        other = {"kappa": 0.0, "alpha": 0.0}
        other[st.slip] = line
        if st.domain == "combined":
            other["alpha"] = nominal.get("alpha", 0.0) if st.slip == "kappa" else line
        model = result.tyre.steady_state(
            fz, kappa=other["kappa"], alpha=other["alpha"], gamma=_finite(nominal.get("gamma"), 0.0),
            vx=_finite(nominal.get("vx"), params["LONGVL"]), p=_finite(nominal.get("p"), params["INFLPRES"]),
            limits=False)
        ax.plot(line * scale, getattr(model, st.channel), "-", color=colour, lw=1.2, label=f"{fz:.0f} N")
    ax.set_xlabel("slip angle [deg]" if st.slip == "alpha" else "longitudinal slip [-]")
    ax.set_ylabel(f"{st.channel} [{UNITS[st.channel]}]")
    ax.set_title(", ".join(_label(c, v) for c, v in zip(panel_channels, key) if math.isfinite(v)), fontsize=8)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=6, loc="best")


def _finite(value: object, default: float) -> float:
    return float(value) if value is not None and math.isfinite(float(value)) else default  # type: ignore[arg-type]


def _label(channel: str, value: float) -> str:
    if channel in ("gamma", "alpha"):
        return f"{channel} {math.degrees(value):.1f} deg"
    if channel == "p":
        return f"p {value / 1e3:.0f} kPa"
    return f"vx {value * 3.6:.0f} km/h"


def write_pdf(result: FitResult, path: PathLike) -> None:
    """A multi-page PDF: the report table on page one, then the figures of :func:`figures`."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.backends.backend_pdf import PdfPages
    from matplotlib.figure import Figure

    text = result.report.to_text().splitlines()
    with PdfPages(os.fspath(path)) as pdf:
        for start in range(0, max(len(text), 1), 60):
            page = Figure(figsize=(11.7, 8.3))
            page.text(0.02, 0.98, "\n".join(text[start:start + 60]), family="monospace", fontsize=6.5, va="top")
            pdf.savefig(page)
        for fig in figures(result):
            pdf.savefig(fig)
