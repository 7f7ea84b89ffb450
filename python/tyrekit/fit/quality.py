"""Quality of a fit: error measures per stage and channel, the worst blocks, and the report as text.

The measures, for measured values D and model values M over a stage's samples:
RMS error sqrt(mean((M - D)^2)) [N or N m]; RMS as % of the peak max|D|; R^2 = 1 - sum((M - D)^2) /
sum((D - mean D)^2); total error sum|M - D| / sum|D| [-]. The figures and the PDF of a fit are drawn by
:mod:`tyrekit.views.fit_report`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Callable, Dict, Iterator, List, Tuple

import numpy as np

from tyrekit.fit.condition import levels_text, sweep_kinds
from tyrekit.fit.offsets import Offset
from tyrekit.io.dataset import Array, Dataset, Dropped, LevelSet, Mask, Refused
from tyrekit.io.units import CHANNELS
from tyrekit.key_figures import NO_PEAK, key_figures
from tyrekit.tyre import Tyre

DEG = 180.0 / math.pi
"""Degrees a radian."""

if TYPE_CHECKING:
    from tyrekit.fit.fitter import StageOutcome
    from tyrekit.fit.stages import Stage


__all__ = [
    "FitReport",
    "StageMetrics",
    "WorstBlock",
    "condition_label",
    "error_measures",
    "extrapolated_peaks",
    "stage_metrics",
    "summarise",
]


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
        return CHANNELS[self.channel][0]


def error_measures(model: Array, measured: Array) -> Tuple[float, float, float, float]:
    """RMS, RMS as % of the peak, R^2 and total error of a model against measurements, over finite pairs.

    Parameters
    ----------
    model : numpy.ndarray
        Model values M.
    measured : numpy.ndarray
        Measured values D, as many.

    Returns
    -------
    rms, rms_percent_of_peak, r2, total_error : float
        The measures of the module docstring (NaN without finite pairs).
    """
    ok = np.isfinite(model) & np.isfinite(measured)
    m, d = model[ok], measured[ok]
    if d.size == 0:
        return (math.nan,) * 4
    residual = m - d
    rms = float(np.sqrt(np.mean(residual**2)))
    peak = float(np.max(np.abs(d)))
    spread = float(np.sum((d - d.mean()) ** 2))
    r2 = 1.0 - float(np.sum(residual**2)) / spread if spread > 0 else math.nan
    total = float(np.sum(np.abs(residual)) / np.sum(np.abs(d))) if np.any(d) else math.nan
    return rms, 100.0 * rms / peak if peak > 0 else math.nan, r2, total


def extrapolated_peaks(tyre: Tyre, data: Dataset) -> List[str]:
    """Where the fitted tyre's peak friction lies beyond what the data measured.

    The peak of |F_x|/F_z over kappa (at alpha = 0) and of |F_y|/F_z over alpha (at kappa = 0), at the nominal load,
    speed and pressure (:func:`tyrekit.key_figures`, which searches within the file's slip ranges), is set by the
    data only if it lies inside the slips the data hold. A largest value at an end of the search (the curve still
    rising there) or a peak outside the data is the Magic Formula's extrapolation of the slope and curvature it
    was fitted to.

    Parameters
    ----------
    tyre : Tyre
        The fitted tyre.
    data : Dataset
        The samples it was fitted to.

    Returns
    -------
    list of str
        One sentence per such peak of a force the data measure (none if both peaks lie inside the data).
    """
    figures = key_figures(tyre)
    peaks = (
        ("F_x", "fx", "kappa", figures.mux_peak, figures.kappa_at_mux_peak, figures.mux_peak_inside, 1.0, ""),
        ("F_y", "fy", "alpha", figures.muy_peak, figures.alpha_at_muy_peak, figures.muy_peak_inside, DEG, " deg"),
    )
    found = []
    for name, force, slip, mu, at, inside, scale, unit in peaks:
        if force not in data or slip not in data:
            continue
        measured = data[slip][np.isfinite(data[slip]) & np.isfinite(data[force])]
        if not measured.size:
            continue
        lo, hi = measured.min(), measured.max()
        span = f"the measured {slip} {lo * scale:.3g} .. {hi * scale:.3g}{unit}"
        if not inside:
            found.append(
                f"the fitted |{name}|/F_z still rises at the end of its search, {slip} {at * scale:.3g}{unit} "
                f"({mu:.3g} at F_z = FNOMIN; {NO_PEAK}): its peak lies beyond {span}, and the curve there is "
                "extrapolated"
            )
        elif not lo < at < hi:
            found.append(
                f"the fitted peak |{name}|/F_z = {mu:.3g} (F_z = FNOMIN, {slip} {at * scale:.3g}{unit}) lies at or "
                f"beyond the edge of {span}: it and the curve beyond the data are extrapolated"
            )
    return found


def stage_metrics(
    st: Stage, data: Dataset, mask: Mask, model_of: Callable[[Dataset, str], Array]
) -> Tuple[StageMetrics, ...]:
    """The measures of a stage over the samples of its domain.

    Parameters
    ----------
    st : Stage
        The stage (its channel is compared).
    data : Dataset
        The samples.
    mask : numpy.ndarray
        Which samples are in the stage's domain (boolean, one per sample).
    model_of : callable
        ``model_of(dataset, channel)``: the model's values of ``channel`` at the samples of ``dataset``.

    Returns
    -------
    tuple of StageMetrics
        One measure, or none if the data lack the channel or the domain is empty.
    """
    if st.channel not in data:
        return ()
    part = data.select(mask & np.isfinite(data[st.channel]))
    if len(part) == 0:
        return ()
    rms, pct, r2, total = error_measures(model_of(part, st.channel), part[st.channel])
    return (StageMetrics(st.name, st.channel, len(part), rms, pct, r2, total),)


@dataclass(frozen=True)
class WorstBlock:
    """A condition block where the model is furthest from the measurement in one channel."""

    kind: str
    """Kind of sweep ("side-slip", "slip-ratio")."""
    channel: str
    condition: str
    """The block's nominal condition and the slip it holds, as text."""
    samples: int
    rms: float
    """RMS error over the block [N or N m]."""


@dataclass(frozen=True)
class FitReport:
    """The quality report: measures on all samples per kind of sweep, per stage and channel, the worst blocks,
    what each stage did, the levels found, what was dropped and refused, and notes."""

    metrics: Tuple[StageMetrics, ...]
    stages: Tuple[StageOutcome, ...]
    notes: Tuple[str, ...] = field(default_factory=tuple)
    summary: Tuple[StageMetrics, ...] = ()
    """Measures of each measured channel on every fitted sample, per kind of sweep (in the ``stage`` field)."""
    worst: Tuple[WorstBlock, ...] = ()
    """Per kind of sweep and channel of :attr:`summary`, the blocks of the largest RMS error."""
    levels: Tuple[LevelSet, ...] = ()
    dropped: Tuple[Dropped, ...] = ()
    refused: Tuple[Refused, ...] = ()
    samples_read: int = 0
    compared: Tuple[Tuple[str, Tuple[StageMetrics, ...]], ...] = ()
    """Other tyres measured on the same samples as :attr:`summary`: (name, measures per kind of sweep and
    channel), shown beside the fitted tyre's (``tyrekit fit --compare``)."""
    offsets: Tuple[Offset, ...] = ()
    """The zero offsets of the runs' transducers (docs/fitting.md#offsets); the measures are of the data less
    those removed."""

    def metric(self, stage: str) -> StageMetrics:
        """The measures of a stage.

        Parameters
        ----------
        stage : str
            The stage's name ("fx0", ...).

        Returns
        -------
        StageMetrics
            Its measures.

        Raises
        ------
        KeyError
            If the stage has none.
        """
        for m in self.metrics:
            if m.stage == stage:
                return m
        raise KeyError(f"no measures for stage {stage!r}")

    def summary_rows(self) -> List[Tuple[str, ...]]:
        """The summary table as rows of text.

        Returns
        -------
        list of tuple of str
            A header, then one row per kind of sweep and channel.
        """
        rows: List[Tuple[str, ...]] = [
            ("sweeps", "channel", "samples", "RMS", "unit", "RMS/peak", "R^2")
            + tuple(f"{label} {name}" for name, _ in self.compared for label in ("RMS", "R^2"))
        ]
        others = [{(m.stage, m.channel): m for m in measures} for _, measures in self.compared]
        for m in self.summary:
            beside: Tuple[str, ...] = ()
            for other in others:
                o = other.get((m.stage, m.channel))
                beside += (f"{o.rms:.4g}", f"{o.r2:.4f}") if o is not None else ("", "")
            rows.append(
                (
                    m.stage,
                    m.channel,
                    f"{m.samples}",
                    f"{m.rms:.4g}",
                    m.unit,
                    f"{m.rms_percent_of_peak:.2f} %",
                    f"{m.r2:.4f}",
                )
                + beside
            )
        return rows

    def lines(self) -> Iterator[str]:
        """The report as text lines: the summary on all samples, the table per stage, the worst blocks, each
        stage's fitted and kept parameters, the levels found, what was dropped and refused, then notes."""
        skipped = [s for s in self.stages if s.skipped]
        yield (
            f"stages: {len(self.stages) - len(skipped)} of {len(self.stages)} fitted"
            + (f"; not fitted: {', '.join(s.stage for s in skipped)}" if skipped else "")
        )
        if self.summary:
            yield "fit on every fitted sample, per kind of sweep:"
            rows = self.summary_rows()
            widths = [max(len(r[j]) for r in rows) for j in range(len(rows[0]))]
            for row in rows:
                yield "  " + " ".join(
                    cell.ljust(w) if j in (0, 1, 4) else cell.rjust(w) for j, (cell, w) in enumerate(zip(row, widths))
                )
            yield ""
        yield (
            f"{'stage':6} {'channel':7} {'samples':>8} {'RMS':>10} {'unit':4} {'RMS/peak':>9} {'R^2':>8} "
            f"{'total err':>9}"
        )
        for m in self.metrics:
            yield (
                f"{m.stage:6} {m.channel:7} {m.samples:8d} {m.rms:10.4g} {m.unit:4} "
                f"{m.rms_percent_of_peak:8.2f}% {m.r2:8.4f} {m.total_error:9.4f}"
            )
        if self.worst:
            yield "worst blocks:"
            for w in self.worst:
                unit = CHANNELS[w.channel][0]
                yield f"  {w.kind} {w.channel}: {w.condition}: RMS {w.rms:.4g} {unit} ({w.samples} samples)"
        for s in self.stages:
            if s.skipped:
                yield f"{s.stage}: skipped: {s.skipped}"
                continue
            yield (
                f"{s.stage}: {len(s.fitted)} parameters on {s.used} of {s.samples} samples, "
                f"{s.iterations} iterations, cost {s.cost_start:.4g} -> {s.cost_end:.4g}, {s.seconds:.2f} s: "
                f"{', '.join(s.fitted)}"
            )
            reasons: Dict[str, List[str]] = {}
            for key, why in s.kept:
                reasons.setdefault(why, []).append(key)
            for why, keys in reasons.items():
                yield f"  kept at start values ({why}): {', '.join(keys)}"
        for level in self.levels:
            yield (
                f"levels: {level.source}: {level.channel}: {levels_text(level.channel, np.array(level.levels))} "
                f"({level.method})"
            )
        if self.samples_read:
            kept = self.samples_read - sum(d.samples for d in self.dropped)
            yield f"samples: {kept} of {self.samples_read} kept"
        for d in self.dropped:
            if d.samples:
                yield f"dropped: {d.samples} samples {d.reason}"
        for r in self.refused:
            yield f"refused: {r}"
        for o in self.offsets:
            yield f"offset: {o}"
        for note in self.notes:
            yield f"note: {note}"

    def to_text(self) -> str:
        """The report as text: :meth:`lines` joined by newlines.

        Returns
        -------
        str
            The report.
        """
        return "\n".join(self.lines())


def summarise(
    data: Dataset, model_of: Callable[[Dataset, str], Array], worst: int = 3
) -> Tuple[Tuple[StageMetrics, ...], Tuple[WorstBlock, ...]]:
    """Measures and worst blocks of every measured channel on all samples, per kind of sweep.

    The kinds of sweep are those of :func:`tyrekit.fit.condition.sweep_kinds`; the worst blocks need the ``block``
    channel of conditioning.

    Parameters
    ----------
    data : Dataset
        The samples.
    model_of : callable
        ``model_of(dataset, channel)``: the model's values of ``channel`` at the samples of ``dataset``.
    worst : int
        How many blocks of the largest RMS error to keep per kind of sweep and channel.

    Returns
    -------
    measures : tuple of StageMetrics
        Per kind of sweep (in the ``stage`` field) and channel.
    worst : tuple of WorstBlock
        The worst blocks.
    """
    metrics: List[StageMetrics] = []
    blocks: List[WorstBlock] = []
    channels = [c for c in ("fx", "fy", "mz", "mx", "my") if c in data]
    for kind, mask in sweep_kinds(data):
        part = data.select(mask)
        for channel in channels:
            model = model_of(part, channel)
            measured = part[channel]
            rms, pct, r2, total = error_measures(model, measured)
            metrics.append(StageMetrics(kind, channel, int(np.isfinite(measured).sum()), rms, pct, r2, total))
            if "block" not in part:
                continue
            ok = np.isfinite(model) & np.isfinite(measured)
            ids, group = np.unique(part["block"][ok], return_inverse=True)
            counts = np.bincount(group)
            mean_square = np.bincount(group, weights=(model[ok] - measured[ok]) ** 2) / np.maximum(counts, 1)
            for g in np.argsort(-mean_square)[:worst]:
                first = np.flatnonzero(part["block"] == ids[g])[0]
                blocks.append(
                    WorstBlock(
                        kind, channel, _condition_text(part, first), int(counts[g]), float(np.sqrt(mean_square[g]))
                    )
                )
    return tuple(metrics), tuple(blocks)


def _condition_text(data: Dataset, index: int) -> str:
    """The nominal condition of sample ``index`` (its ``<name>_nom`` channels), as text."""
    parts = [f"block {int(data['block'][index])}"]
    for channel in ("fz", "gamma", "p", "vx"):
        if f"{channel}_nom" in data and math.isfinite(data[f"{channel}_nom"][index]):
            value = data[f"{channel}_nom"][index]
            parts.append(f"{value:.0f} N" if channel == "fz" else condition_label(channel, value))
    return ", ".join(parts)


def condition_label(channel: str, value: float) -> str:
    """The text of a nominal condition, e.g. "gamma 2.0 deg", "p 83 kPa", "vx 40 km/h".

    Parameters
    ----------
    channel : str
        "gamma", "alpha", "p" or "vx".
    value : float
        Its value [SI].

    Returns
    -------
    str
        The value in the unit engineers read, with the channel's name.
    """
    if channel in ("gamma", "alpha"):
        return f"{channel} {math.degrees(value):.1f} deg"
    if channel == "p":
        return f"p {value / 1e3:.0f} kPa"
    return f"vx {value * 3.6:.0f} km/h"
