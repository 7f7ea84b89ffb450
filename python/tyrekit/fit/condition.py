"""Conditioning of measured data: operating-condition steps, labels, warm-up and transients, downsampling.

A test run holds slip sweeps at a few nominal loads, cambers, pressures and speeds. :func:`find_levels`
finds those nominal levels of one channel as the dense modes of its histogram; :func:`condition` labels every
sample with the nominal value of each condition channel (``fz_nom``, ``gamma_nom``, ``p_nom``, ``vx_nom``) and
a ``block`` number (consecutive samples with the same labels), and drops samples that are off every level
(not settled), that follow a change of condition by less than the settling time, or that lie in the warm-up.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from tyrekit.fit.data import Array, Dataset, DataError

CONDITION_CHANNELS = ("fz", "gamma", "p", "vx")
"""Channels whose steps define an operating condition, in the order of their labels."""

MIN_SPEED = 1.0
"""Samples slower than this [m/s] are dropped (wheel at standstill, slip undefined)."""
MIN_LOAD_FRACTION = 0.05
"""Samples with a load below this fraction of the largest load level are dropped (tyre lifted)."""


@dataclass(frozen=True)
class Tolerances:
    """How far a sample may lie from a nominal level and still carry its label."""

    fz_fraction: float = 0.08
    """Load tolerance as a fraction of the 99th percentile of the load [-]."""
    gamma: float = np.radians(0.4)
    """Inclination tolerance [rad]."""
    p: float = 5e3
    """Pressure tolerance [Pa]."""
    vx: float = 1.5
    """Speed tolerance [m/s]."""

    def of(self, channel: str, values: Array) -> float:
        """The tolerance of ``channel`` in its SI unit, for the measured ``values``."""
        if channel == "fz":
            finite = values[np.isfinite(values)]
            return self.fz_fraction * float(np.percentile(np.abs(finite), 99)) if finite.size else 1.0
        return float(getattr(self, channel))


def find_levels(values: npt.ArrayLike, tolerance: float, min_fraction: float = 0.01) -> Array:
    """The nominal levels of a stepped channel, ascending.

    The histogram of ``values`` with bins of ``tolerance``/2 is split into runs of dense bins (at least
    ``min_fraction`` of the samples each, gaps of one bin bridged); each run is a level, its value the
    median of its samples. Levels closer than ``tolerance`` are merged. Transitions between steps pass
    through intermediate values quickly and leave no dense bin.
    """
    x = np.asarray(values, dtype=np.float64)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return np.empty(0)
    lo, hi = float(x.min()), float(x.max())
    if hi - lo <= tolerance:
        return np.array([float(np.median(x))])
    width = tolerance / 2.0
    edges = np.arange(lo, hi + width, width)
    counts, edges = np.histogram(x, bins=edges)
    dense = counts >= max(min_fraction * x.size, 1)
    bridged = dense.copy()
    bridged[1:-1] |= dense[:-2] & dense[2:]
    levels: List[float] = []
    start: Optional[int] = None
    for i, flag in enumerate(np.append(bridged, False)):
        if flag and start is None:
            start = i
        elif not flag and start is not None:
            inside = x[(x >= edges[start]) & (x <= edges[i])]
            levels.append(float(np.median(inside)))
            start = None
    merged: List[float] = []
    for level in sorted(levels):
        if merged and level - merged[-1] < tolerance:
            merged[-1] = 0.5 * (merged[-1] + level)
        else:
            merged.append(level)
    return np.array(merged)


def label(values: npt.ArrayLike, levels: npt.ArrayLike, tolerance: float) -> Array:
    """The nearest level of each value, NaN where no level lies within ``tolerance``."""
    x = np.asarray(values, dtype=np.float64)
    lv = np.asarray(levels, dtype=np.float64)
    if lv.size == 0:
        return np.full(x.shape, np.nan)
    nearest = lv[np.argmin(np.abs(x[:, None] - lv[None, :]), axis=1)]
    return np.where(np.abs(x - nearest) <= tolerance, nearest, np.nan)


def blocks(labels: Array) -> npt.NDArray[np.int64]:
    """Block number of each sample: it grows by one wherever any column of ``labels`` (n, k) changes."""
    if len(labels) == 0:
        return np.zeros(0, dtype=np.int64)
    same = (labels[1:] == labels[:-1]) | (np.isnan(labels[1:]) & np.isnan(labels[:-1]))
    return np.concatenate([[0], np.cumsum(~same.all(axis=1))]).astype(np.int64)


def condition(
    dataset: Dataset,
    *,
    tolerances: Tolerances = Tolerances(),
    settle_time: float = 0.5,
    warmup_time: float = 0.0,
    warmup_blocks: int = 0,
    downsample: int = 1,
) -> Dataset:
    """Label every sample with its nominal condition and drop warm-up, transients and unsettled samples.

    Parameters
    ----------
    dataset : measured data; ``fz`` is required, ``gamma``, ``p``, ``vx`` are labelled when present.
    tolerances : how far a sample may lie from its nominal level.
    settle_time : samples less than this time [s] after a change of nominal condition are dropped
        (needs the ``t`` channel; without it the first 1 % of each block is dropped instead).
    warmup_time : samples in the first ``warmup_time`` seconds of the data are dropped [s].
    warmup_blocks : the first this many condition blocks (e.g. a warm-up sweep) are dropped.
    downsample : keep every ``downsample``-th of the remaining samples (decimation; 1 keeps all).

    Returns
    -------
    A Dataset with the channels ``<name>_nom`` for each condition channel present and ``block``, and one
    note per dropping step saying how many samples it removed.
    """
    if downsample < 1:
        raise DataError(f"downsample must be >= 1, got {downsample}")
    if "fz" not in dataset:
        raise DataError(f"{dataset.source}: no fz channel to condition")
    n0 = len(dataset)
    keep = np.ones(n0, dtype=bool)
    notes: List[str] = []
    speed = dataset.get("vx", MIN_SPEED)
    fz = dataset["fz"]
    moving = np.isfinite(fz) & (np.abs(speed) >= MIN_SPEED)
    present = [c for c in CONDITION_CHANNELS if c in dataset]
    nominal: Dict[str, Array] = {}
    for channel in present:
        values = dataset[channel]
        tol = tolerances.of(channel, values[moving])
        levels = find_levels(values[moving], tol)
        if channel == "fz":
            levels = levels[levels > MIN_LOAD_FRACTION * (levels.max() if levels.size else 0.0)]
        nominal[channel] = label(values, levels, tol)
        notes.append(f"{channel}: {len(levels)} levels {_levels_text(channel, levels)}")
    table = np.column_stack([nominal[c] for c in present])
    block = blocks(table)
    settled = moving & ~np.isnan(table).any(axis=1)
    _drop(keep, ~settled, "off every nominal level or not rolling", notes)
    if "t" in dataset:
        t = dataset["t"]
        starts = np.flatnonzero(np.diff(block, prepend=-1))
        since = t - t[starts][np.searchsorted(starts, np.arange(n0), side="right") - 1]
        _drop(keep, since < settle_time, f"within {settle_time:g} s of a change of condition", notes)
        if warmup_time > 0:
            _drop(keep, t - t[0] < warmup_time, f"in the first {warmup_time:g} s (warm-up)", notes)
    else:
        counts = np.bincount(block)
        starts = np.flatnonzero(np.diff(block, prepend=-1))
        position = np.arange(n0) - starts[block]
        _drop(keep, position < 0.01 * counts[block], "in the first 1 % of each block (no time channel)", notes)
    if warmup_blocks > 0:
        valid_blocks = np.unique(block[keep])
        first = valid_blocks[:warmup_blocks]
        _drop(keep, np.isin(block, first), f"in the first {warmup_blocks} condition block(s) (warm-up)", notes)
    index = np.flatnonzero(keep)[::downsample]
    if downsample > 1:
        notes.append(f"decimated by {downsample}: {len(index)} of {int(keep.sum())} samples kept")
    channels = {f"{c}_nom": nominal[c] for c in present}
    channels["block"] = block.astype(np.float64)
    out = dataset.with_channels(channels).select(index)
    for note in notes:
        out = out.with_note(f"conditioning: {note}")
    return out.with_note(f"conditioning: {len(out)} of {n0} samples kept")


def _drop(keep: npt.NDArray[np.bool_], mask: npt.NDArray[np.bool_], why: str, notes: List[str]) -> None:
    """Clear ``keep`` where ``mask``; note how many samples that removed."""
    removed = int((keep & mask).sum())
    keep &= ~mask
    notes.append(f"{removed} samples dropped {why}")


def _levels_text(channel: str, levels: Array) -> str:
    scale, unit = {"fz": (1.0, "N"), "gamma": (180 / np.pi, "deg"), "p": (1e-3, "kPa"), "vx": (3.6, "km/h")}[channel]
    return "[" + ", ".join(f"{v * scale:.4g}" for v in levels) + f"] {unit}"


def bin_average(dataset: Dataset, slip: str, width: float) -> Dataset:
    """Average the samples of each condition block in bins of ``slip`` (e.g. "alpha") of ``width`` [SI].

    Needs the ``block`` channel of :func:`condition`. Up and down sweeps of one block fall into the same
    bins, so hysteresis of the sweep direction averages out; the result has one sample per occupied bin.
    """
    if "block" not in dataset:
        raise DataError("bin_average needs conditioned data (the block channel of condition())")
    key = np.column_stack([dataset["block"], np.floor(dataset[slip] / width)])
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.ravel()
    averaged = {name: np.bincount(inverse, weights=values) / counts for name, values in dataset.channels.items()}
    return Dataset(averaged, dataset.source,
                   dataset.notes + (f"binned by {slip} in steps of {width:g}: {len(counts)} samples",))


def condition_groups(dataset: Dataset, channels: Tuple[str, ...] = CONDITION_CHANNELS) -> Tuple[Array, Array]:
    """(keys, group index): the distinct nominal conditions and each sample's row in ``keys``.

    Uses the ``<name>_nom`` channels of :func:`condition`, or finds the levels when they are absent.
    """
    columns = []
    for c in channels:
        if f"{c}_nom" in dataset:
            columns.append(dataset[f"{c}_nom"])
        elif c in dataset:
            values = dataset[c]
            tol = Tolerances().of(c, values)
            levels = find_levels(values, tol)
            columns.append(label(values, levels, tol) if levels.size else np.full(len(dataset), np.nan))
        else:
            columns.append(np.full(len(dataset), np.nan))
    table = np.nan_to_num(np.column_stack(columns), nan=np.inf)
    keys, inverse = np.unique(table, axis=0, return_inverse=True)
    return np.where(np.isinf(keys), np.nan, keys), inverse.ravel()
