"""Conditioning of measured data: operating-condition steps, labels, warm-up and transients, downsampling.

A test run holds slip sweeps at a few nominal loads, cambers, pressures and speeds. :func:`find_levels`
finds those nominal levels of one channel as the dense modes of its histogram; :func:`condition` labels every
sample with the nominal value of each condition channel (``fz_nom``, ``gamma_nom``, ``p_nom``, ``vx_nom``) and
a ``block`` number (consecutive samples with the same labels), and drops samples that are off every level
(not settled), that follow a change of condition by less than the settling time, or that lie in the warm-up.
With ``drift="reference"`` it also removes a slow additive drift of the force and moment channels measured by
sweeps of one reference condition repeated through the run (:func:`compensate_drift`).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, replace
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

from tyrekit.fit.settings import Conditioning
from tyrekit.io.dataset import Array, Dataset, Dropped, LevelSet, Mask
from tyrekit.io.errors import DataError, DataWarning

CONDITION_CHANNELS = ("fz", "gamma", "p", "vx")
"""Channels whose steps define an operating condition, in the order of their labels."""

MIN_SPEED = 1.0
"""Samples slower than this [m/s] are dropped (wheel at standstill, slip undefined)."""
MIN_LOAD_FRACTION = 0.05
"""Samples with a load below this fraction of the largest load level are dropped (tyre lifted)."""
KAPPA_SWEEP = 0.05
"""Range of kappa [-] above which a condition block counts as a longitudinal (drive/brake) sweep."""
DRIFT_CHANNELS = ("fx", "fy", "mz", "mx", "my")
"""Measured channels whose slow additive drift :func:`compensate_drift` removes."""
DRIFT_BINS = 24
"""Slip bins in which two sweeps of the reference condition are compared."""
MIN_BLOCK_SAMPLES = 50
"""Samples a recorded block needs for its median to count towards the levels (:func:`levels_of_blocks`)."""
MIN_BLOCKS = 3
"""Recorded blocks a file needs for its levels to be found from block medians rather than the histogram."""
MAX_BINS = 100_000
"""Most bins of the histogram of :func:`find_levels`: a channel with a wild value (a corrupt sample of 1e11) gets
wider bins rather than billions of them."""
WARN_FRACTION = 0.1
"""Fraction of the samples above which conditioning warns of what it dropped."""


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
    alpha: float = np.radians(0.5)
    """Tolerance of the slip angle a slip-ratio sweep holds [rad] (grouping figures of combined slip)."""
    kappa: float = 0.01
    """Tolerance of the slip ratio a slip-angle sweep holds [-]."""

    def of(self, channel: str, values: Array) -> float:
        """The tolerance of a channel in its SI unit.

        Parameters
        ----------
        channel : str
            "fz", "gamma", "p", "vx", "alpha" or "kappa".
        values : numpy.ndarray
            The measured values (a load's tolerance is a fraction of its largest level).

        Returns
        -------
        float
            The tolerance [SI].
        """
        if channel == "fz":
            finite = values[np.isfinite(values)]
            return self.fz_fraction * float(np.percentile(np.abs(finite), 99)) if finite.size else 1.0
        return float(getattr(self, channel))


def find_levels(values: npt.ArrayLike, tolerance: float, min_fraction: float = 0.01) -> Array:
    """The nominal levels of a stepped channel, ascending.

    The histogram of ``values`` with bins of ``tolerance``/2 (wider if that makes more than :data:`MAX_BINS`) is
    split into runs of dense bins (at least ``min_fraction`` of the samples each, gaps of one bin bridged); each
    run is a level, its value the median of its samples. Levels closer than ``tolerance`` are merged. Transitions
    between steps pass through intermediate values quickly and leave no dense bin.

    Parameters
    ----------
    values : array_like
        The channel [SI].
    tolerance : float
        How far a sample may lie from its level, and two levels from each other [SI].
    min_fraction : float
        The share of the samples a bin needs to be dense [-].

    Returns
    -------
    numpy.ndarray
        The levels [SI].
    """
    x = np.asarray(values, dtype=np.float64)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return np.empty(0)
    lo, hi = float(x.min()), float(x.max())
    if hi - lo <= tolerance:
        return np.array([float(np.median(x))])
    width = max(tolerance / 2.0, (hi - lo) / MAX_BINS)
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
    """The nearest level of each value, NaN where no level lies within the tolerance.

    Parameters
    ----------
    values : array_like
        The channel [SI].
    levels : array_like
        Its levels [SI].
    tolerance : float
        How far a value may lie from its level [SI].

    Returns
    -------
    numpy.ndarray
        The level of each value, or NaN.
    """
    x = np.asarray(values, dtype=np.float64)
    lv = np.asarray(levels, dtype=np.float64)
    if lv.size == 0:
        return np.full(x.shape, np.nan)
    nearest = lv[np.argmin(np.abs(x[:, None] - lv[None, :]), axis=1)]
    return np.where(np.abs(x - nearest) <= tolerance, nearest, np.nan)


def _same_rows(a: Array, b: Array) -> npt.NDArray[np.bool_]:
    """Rows of ``a`` equal to those of ``b``, NaN equal to NaN."""
    return np.asarray(((a == b) | (np.isnan(a) & np.isnan(b))).all(axis=1))


def blocks(labels: Array, breaks: Optional[npt.NDArray[np.bool_]] = None) -> npt.NDArray[np.int64]:
    """Block number of each sample.

    It grows by one wherever any column of ``labels`` changes, and at the samples where ``breaks`` is set (e.g.
    the first sample of the next file).

    Parameters
    ----------
    labels : numpy.ndarray
        (n, k) nominal labels of the samples.
    breaks : numpy.ndarray, optional
        Samples that start a new block whatever their labels.

    Returns
    -------
    numpy.ndarray
        The block of each sample, from 0.
    """
    if len(labels) == 0:
        return np.zeros(0, dtype=np.int64)
    same = _same_rows(labels[1:], labels[:-1])
    if breaks is not None:
        same &= ~breaks[1:]
    return np.concatenate([[0], np.cumsum(~same)]).astype(np.int64)


def time_gaps(t: Array) -> npt.NDArray[np.bool_]:
    """Samples that follow a gap in time of more than ten sampling intervals (or a step back in time).

    Where one recording ends and the next begins (:meth:`Dataset.concat` leaves a gap of one second).

    Parameters
    ----------
    t : numpy.ndarray
        Time of each sample [s].

    Returns
    -------
    numpy.ndarray
        True at the first sample after a gap.
    """
    step = np.diff(t)
    finite = step[np.isfinite(step) & (step > 0)]
    limit = 10.0 * float(np.median(finite)) if finite.size else np.inf
    return np.concatenate([[False], (step > limit) | (step < 0)])


def levels_of_blocks(
    values: Array, segment: npt.NDArray[np.int64], tolerance: float, min_samples: int = MIN_BLOCK_SAMPLES
) -> Optional[Tuple[Array, Array]]:
    """The nominal levels of a channel that a rig held constant through each recorded block.

    The medians of the blocks (``segment`` numbers, each at least ``min_samples`` long) are sorted and split
    into clusters wherever two neighbours lie more than ``tolerance`` apart; each level is the median of its
    cluster's block medians. A sample carries its block's level: the channel may wander inside the block (the
    load follows the forces on a rig by +-10 %) without leaving it. Why: docs/fitting.md#levels.

    Parameters
    ----------
    values : numpy.ndarray
        The channel [SI].
    segment : numpy.ndarray
        The recorded block of each sample.
    tolerance : float
        How far two levels may lie apart and still be one [SI].
    min_samples : int
        The samples a block needs for its median to count.

    Returns
    -------
    (levels, level of each sample) or None
        None when the data are not recorded that way: fewer than :data:`MIN_BLOCKS` blocks are long enough, or a
        block holds several conditions (more than 10 % of its samples farther than :func:`wander` from its
        median).
    """
    ids, start, counts = np.unique(segment, return_index=True, return_counts=True)
    long = counts >= min_samples
    if long.sum() < MIN_BLOCKS:
        return None
    order = np.argsort(segment, kind="stable")
    parts = np.split(values[order], np.cumsum(counts)[:-1])
    medians = np.array([np.median(part[np.isfinite(part)]) if np.isfinite(part).any() else np.nan for part in parts])
    for part, median, is_long in zip(parts, medians, long):
        if is_long and np.mean(np.abs(part - median) > wander(median, tolerance)) > 0.1:
            return None
    held = np.sort(medians[long & np.isfinite(medians)])
    if held.size == 0:
        return None
    clusters = np.split(held, np.flatnonzero(np.diff(held) > tolerance) + 1)
    levels = np.array([float(np.median(c)) for c in clusters])
    nearest = levels[np.argmin(np.abs(medians[:, None] - levels[None, :]), axis=1)]
    block_level = np.where(long & (np.abs(medians - nearest) <= tolerance), nearest, np.nan)
    return levels, block_level[np.searchsorted(ids, segment)]


def wander(level: Array, tolerance: float) -> Array:
    """How far a sample may lie from the level of the block it belongs to.

    Twice the tolerance, or a fifth of the level, whichever is larger (a rig's load follows the forces by up to
    about 10 %).

    Parameters
    ----------
    level : numpy.ndarray
        The levels [SI].
    tolerance : float
        The channel's tolerance [SI].

    Returns
    -------
    numpy.ndarray
        The distance allowed, per level [SI].
    """
    return np.maximum(2.0 * tolerance, 0.2 * np.abs(level))


def condition(
    dataset: Dataset,
    settings: Optional[Conditioning] = None,
    *,
    tolerances: Tolerances = Tolerances(),
    **changes: Any,
) -> Dataset:
    """Label every sample with its nominal condition and drop warm-up, transients and unsettled samples.

    Levels are found per file (the ``file`` channel of a join) and channel: from the medians of the blocks the
    rig held (:func:`levels_of_blocks`) where the recording is cut into blocks by gaps in time, else as the dense
    modes of the histogram (:func:`find_levels`). If more than :data:`WARN_FRACTION` of the samples are dropped
    (not counting the warm-up asked for), a :class:`DataWarning` says how many for each reason.

    Parameters
    ----------
    dataset : Dataset
        Measured data; ``fz`` is required, ``gamma``, ``p``, ``vx`` are labelled when present.
    settings : Conditioning, optional
        What to drop (:class:`tyrekit.fit.settings.Conditioning`: the settle time after a change of condition
        (needs the ``t`` channel; without it the first 1 % of each block is dropped instead; a block that starts
        after a gap in time starts settled: the rig cut the transition out), the warm-up time and blocks, the
        decimation, the drift of the forces and moments measured by repeated sweeps of a reference condition,
        :func:`compensate_drift`, before decimation); default its defaults.
    tolerances : Tolerances
        How far a sample may lie from its nominal level (and two levels from each other).
    **changes : Any
        Fields of ``settings`` changed for this call (``drift="reference"``, ...).

    Returns
    -------
    Dataset
        The kept samples with the channels ``<name>_nom`` for each condition channel present and ``block``, the
        levels found (:attr:`Dataset.levels`), what was dropped (:attr:`Dataset.dropped`) and one note per step.
    """
    chosen = (settings or Conditioning()).but(**changes)
    settle_time, warmup_time, warmup_blocks = chosen.settle_time, chosen.warmup_time, chosen.warmup_blocks
    downsample, drift = chosen.downsample, chosen.drift
    if "fz" not in dataset:
        raise DataError(f"{dataset.source}: no fz channel to condition")
    n0 = len(dataset)
    keep = np.ones(n0, dtype=bool)
    notes: List[str] = []
    dropped: List[Dropped] = []
    speed = dataset.get("vx", MIN_SPEED)
    fz = dataset["fz"]
    moving: Mask = np.isfinite(fz) & (np.abs(speed) >= MIN_SPEED)
    files = dataset.files()
    gaps = time_gaps(dataset["t"]) if "t" in dataset else np.zeros(n0, dtype=bool)
    gaps |= np.diff(files, prepend=files[:1]) != 0
    segment = np.cumsum(gaps).astype(np.int64)
    sources = dataset.source.split(", ") if "file" in dataset else [dataset.source]
    present = [c for c in CONDITION_CHANNELS if c in dataset]
    nominal: Dict[str, Array] = {c: np.full(n0, np.nan) for c in present}
    found: List[LevelSet] = []
    for index in np.unique(files):
        in_file = files == index
        for channel in present:
            values = dataset[channel]
            tol = tolerances.of(channel, values[moving])
            part = in_file & moving
            by_blocks = (
                levels_of_blocks(np.where(part, values, np.nan)[in_file], segment[in_file], tol)
                if "t" in dataset
                else None
            )
            if by_blocks is not None:
                levels, level = by_blocks
                labels = np.where(np.abs(values[in_file] - level) <= wander(level, tol), level, np.nan)
                method = "blocks"
            else:
                levels = find_levels(values[part], tol)
                labels = label(values[in_file], levels, tol)
                method = "histogram"
            if channel == "fz":
                top = levels.max() if levels.size else 0.0
                levels = levels[levels > MIN_LOAD_FRACTION * top]
                labels = np.where(labels > MIN_LOAD_FRACTION * top, labels, np.nan)
            nominal[channel][in_file] = labels
            source = sources[int(index)] if int(index) < len(sources) else dataset.source
            found.append(LevelSet(source, channel, tuple(float(v) for v in levels), method))
            notes.append(f"{source}: {channel}: {len(levels)} levels {levels_text(channel, levels)} ({method})")
    table = np.column_stack([nominal[c] for c in present])
    block = blocks(table, gaps)
    _drop(keep, ~moving, f"not rolling (V_x < {MIN_SPEED:g} m/s) or without a load", dropped)
    _drop(keep, np.asarray(np.isnan(table).any(axis=1)), "off every nominal level (or the block's level)", dropped)
    if "t" in dataset:
        t = dataset["t"]
        changed = np.flatnonzero(np.concatenate([[False], ~_same_rows(table[1:], table[:-1])]) & ~gaps)
        last = np.searchsorted(changed, np.arange(n0), side="right") - 1
        since = np.where(last >= 0, t - t[changed[np.maximum(last, 0)]], np.inf) if changed.size else np.inf
        _drop(keep, np.asarray(since < settle_time), f"within {settle_time:g} s of a change of condition", dropped)
    else:
        counts = np.bincount(block)
        starts = np.flatnonzero(np.diff(block, prepend=-1))
        position = np.arange(n0) - starts[block]
        _drop(keep, position < 0.01 * counts[block], "in the first 1 % of each block (no time channel)", dropped)
    lost = n0 - int(keep.sum())
    if n0 and lost > WARN_FRACTION * n0:
        reasons = "; ".join(f"{d.samples} {d.reason}" for d in dropped if d.samples)
        warnings.warn(
            f"{dataset.source}: conditioning dropped {lost} of {n0} samples ({100 * lost / n0:.0f} %): {reasons}",
            DataWarning,
            stacklevel=2,
        )
    if warmup_time > 0 and "t" in dataset:
        t = dataset["t"]
        _drop(keep, t - t[0] < warmup_time, f"in the first {warmup_time:g} s (warm-up, as asked)", dropped)
    if warmup_blocks > 0:
        valid_blocks = np.unique(block[keep])
        first = valid_blocks[:warmup_blocks]
        _drop(
            keep, np.isin(block, first), f"in the first {warmup_blocks} condition block(s) (warm-up, as asked)", dropped
        )
    channels = {f"{c}_nom": nominal[c] for c in present}
    channels["block"] = block.astype(np.float64)
    out = dataset.with_channels(channels).select(np.flatnonzero(keep))
    out = replace(out, levels=tuple(found), dropped=tuple(dropped), samples_read=n0)
    if drift == "reference":
        out = compensate_drift(out)
    if downsample > 1:
        index = np.arange(0, len(out), downsample)
        notes.append(f"decimated by {downsample}: {len(index)} of {len(out)} samples kept")
        out = out.select(index)
    notes += [f"{d.samples} samples dropped {d.reason}" for d in dropped]
    for note in notes:
        out = out.with_note(f"conditioning: {note}")
    return out.with_note(f"conditioning: {len(out)} of {n0} samples kept")


def longitudinal_sweeps(data: Dataset) -> Mask:
    """Samples of condition blocks that sweep kappa (its 5..95 % range in the block exceeds :data:`KAPPA_SWEEP`).

    The drive/brake runs, told apart from cornering runs whose slip ratio only scatters. Blocks are the
    ``block`` channel of :func:`condition`, else the distinct nominal conditions.

    Parameters
    ----------
    data : Dataset
        Measured, conditioned samples.

    Returns
    -------
    numpy.ndarray
        True for the samples of a longitudinal sweep.
    """
    group, parts = _block_parts(data, data.get("kappa", 0.0))
    sweeping = np.array([np.ptp(np.percentile(part, [5, 95])) > KAPPA_SWEEP for part in parts], dtype=bool)
    return sweeping[group] if group.size else np.zeros(0, dtype=bool)


def sweep_kinds(data: Dataset) -> List[Tuple[str, Mask]]:
    """The samples of each kind of sweep present: "side-slip" and "slip-ratio" (:func:`longitudinal_sweeps`).

    Parameters
    ----------
    data : Dataset
        Measured, conditioned samples.

    Returns
    -------
    list of (str, numpy.ndarray)
        (kind, mask) of each kind present.
    """
    sweeps = longitudinal_sweeps(data) if len(data) else np.zeros(0, dtype=bool)
    return [(kind, mask) for kind, mask in (("side-slip", ~sweeps), ("slip-ratio", sweeps)) if mask.any()]


def domain_mask(data: Dataset, domain: str, alpha_pure: float, kappa_pure: float) -> Mask:
    """Samples of a fitting stage's domain.

    Longitudinal sweeps are found by :func:`longitudinal_sweeps`: "pure_long" their samples with
    |alpha| <= alpha_pure; "pure_lat" the other (side-slip) sweeps' samples with |kappa| <= kappa_pure;
    "combined" every sample of the longitudinal sweeps (those at alpha ~ 0 pin the kappa-induced side force
    S_Vykappa where the cornering data cannot); "lateral" the side-slip sweeps' samples (every sample if there
    are none); "all" every sample.

    Parameters
    ----------
    data : Dataset
        Measured, conditioned samples.
    domain : str
        "pure_long", "pure_lat", "combined", "lateral" or "all".
    alpha_pure : float
        |alpha| up to which a sample counts as pure longitudinal slip [rad].
    kappa_pure : float
        |kappa| up to which a sample counts as pure side slip [-].

    Returns
    -------
    numpy.ndarray
        True for the samples of the domain.
    """
    alpha = np.abs(data.get("alpha", 0.0))
    kappa = np.abs(data.get("kappa", 0.0))
    sweeps = longitudinal_sweeps(data) if len(data) else np.zeros(0, dtype=bool)
    masks = {
        "pure_long": sweeps & (alpha <= alpha_pure),
        "pure_lat": ~sweeps & (kappa <= kappa_pure),
        "combined": sweeps,
        "lateral": ~sweeps if not np.all(sweeps) else np.ones(len(data), dtype=bool),
        "all": np.ones(len(data), dtype=bool),
    }
    return masks[domain]


def _block_parts(data: Dataset, values: Array) -> Tuple[npt.NDArray[np.intp], List[Array]]:
    """(group of each sample, ``values`` of each group): groups are the ``block`` channel of :func:`condition`,
    else the distinct nominal conditions."""
    if "block" in data:
        _, group = np.unique(data["block"], return_inverse=True)
    else:
        _, group = condition_groups(data)
    group = group.ravel()
    order = np.argsort(group, kind="stable")
    bounds = np.flatnonzero(np.diff(group[order], prepend=-1))
    return group, np.split(values[order], bounds[1:]) if group.size else []


def free_rolling(data: Dataset, kappa_pure: float) -> Dataset:
    """The data with kappa = 0 in the side-slip sweeps of a free-rolling tyre.

    Those are the blocks that do not sweep kappa (:func:`longitudinal_sweeps`) and whose median |kappa| is at
    most ``kappa_pure``. A rig computes the slip ratio from a radius measured in straight running; at large slip
    angles the loaded and effective radii change and the computed ratio drifts from the zero of a wheel without
    drive or brake torque (F_x stays near the rolling resistance). Blocks held at a slip ratio keep theirs.

    Parameters
    ----------
    data : Dataset
        Measured, conditioned samples.
    kappa_pure : float
        The largest median |kappa| of a free-rolling block [-].

    Returns
    -------
    Dataset
        The same samples, kappa set to 0 in those blocks (with a note), or ``data`` itself if there are none.
    """
    if "kappa" not in data or len(data) == 0:
        return data
    kappa = data["kappa"]
    group, parts = _block_parts(data, kappa)
    held = np.array([np.median(np.abs(part)) <= kappa_pure for part in parts], dtype=bool)[group]
    free = held & ~longitudinal_sweeps(data)
    if not free.any() or not np.any(kappa[free] != 0):
        return data
    lo, hi = np.percentile(kappa[free], [0.5, 99.5])
    return data.with_channels(
        {"kappa": np.where(free, 0.0, kappa)},
        f"kappa of the free-rolling side-slip sweeps taken as 0 ({int(free.sum())} samples; "
        f"measured 0.5..99.5 % range {lo:.3g} .. {hi:.3g})",
    )


def _sweeps(dataset: Dataset) -> Tuple[Mask, Array, Array]:
    """Per sample of conditioned data: whether its block sweeps kappa (:func:`longitudinal_sweeps`), the
    level of the slip the block holds (its median alpha rounded to 0.25 deg, or median kappa to 0.005) and
    the block's mean time (sample index without a ``t`` channel)."""
    sweeping = longitudinal_sweeps(dataset)
    held = np.where(sweeping, dataset.get("alpha", 0.0), dataset.get("kappa", 0.0))
    time = dataset["t"] if "t" in dataset else np.arange(len(dataset), dtype=np.float64)
    group, held_parts = _block_parts(dataset, held)
    _, time_parts = _block_parts(dataset, time)
    _, sweep_parts = _block_parts(dataset, sweeping.astype(np.float64))
    step = np.where([part[0] > 0 for part in sweep_parts], np.radians(0.25), 0.005)
    level = (step * np.round(np.array([np.median(part) for part in held_parts]) / step))[group]
    when = np.array([np.mean(part) for part in time_parts])[group]
    return sweeping, level, when


def compensate_drift(dataset: Dataset) -> Dataset:
    """Remove a slow additive drift of the force and moment channels (:data:`DRIFT_CHANNELS`).

    The drift is measured by repeated sweeps of a reference condition. Blocks are grouped by their nominal
    condition, the slip they sweep and the level of the other slip. For each kind of sweep (slip angle, slip
    ratio) the condition swept in the most blocks, at least two, is the reference; each later sweep of it is
    compared with its first in :data:`DRIFT_BINS` bins of the swept slip (the mean difference over the bins both
    occupy), which gives the drift at the sweep's mean time relative to the first sweep. The drift is
    interpolated linearly in time between the reference sweeps (held constant beyond them) and subtracted from
    every sample of that kind of sweep. An offset common to the whole run, and a drift of the friction level
    (wear, temperature: a factor, not an offset) are not what this removes.

    Parameters
    ----------
    dataset : Dataset
        Conditioned samples (the ``block`` channel of :func:`condition`).

    Returns
    -------
    Dataset
        The samples with the drift removed, and a note per kind of sweep.
    """
    if "block" not in dataset:
        raise DataError("compensate_drift needs conditioned data (the block channel of condition())")
    if len(dataset) == 0:
        return dataset
    sweeping, level, when = _sweeps(dataset)
    kind = sweeping.astype(np.float64)
    labels = [dataset[f"{c}_nom"] for c in CONDITION_CHANNELS if f"{c}_nom" in dataset]
    _, key_of = np.unique(np.column_stack(labels + [kind, level]), axis=0, return_inverse=True)
    key_of = key_of.ravel()
    block = dataset["block"]
    channels = {c: dataset[c].copy() for c in DRIFT_CHANNELS if c in dataset}
    notes: List[str] = []
    for k, name in ((0.0, "slip-angle"), (1.0, "slip-ratio")):
        of_kind = kind == k
        if not of_kind.any():
            continue
        repeats = [(len(np.unique(block[key_of == j])), j) for j in np.unique(key_of[of_kind])]
        count, ref = max(repeats)
        if count < 2:
            notes.append(f"drift: no repeated condition among the {name} sweeps; not compensated")
            continue
        ref_blocks = np.unique(block[key_of == ref])
        slip = dataset["alpha" if k == 0.0 else "kappa"]
        first = block == ref_blocks[0]
        edges = np.linspace(slip[first].min(), slip[first].max(), DRIFT_BINS + 1)
        times = [float(np.mean(when[first]))]
        offsets: Dict[str, List[float]] = {c: [0.0] for c in channels}
        for b in ref_blocks[1:]:
            inside = block == b
            times.append(float(np.mean(when[inside])))
            for c in channels:
                offsets[c].append(_binned_difference(slip, dataset[c], inside, first, edges))
        for c, values in offsets.items():
            channels[c][of_kind] -= np.interp(when[of_kind], times, np.nan_to_num(values))
        largest = ", ".join(f"{c} {np.nanmax(np.abs(v)):.3g}" for c, v in offsets.items())
        notes.append(
            f"drift: {name} sweeps compensated by {count} sweeps of one reference condition (largest drift {largest})"
        )
    out = dataset.with_channels(channels)
    for note in notes:
        out = out.with_note(f"conditioning: {note}")
    return out


def _binned_difference(slip: Array, values: Array, later: Mask, first: Mask, edges: Array) -> float:
    """Mean over the slip bins occupied by both sweeps of (mean of ``values`` in ``later`` - in ``first``)."""

    def means(mask: Mask) -> Array:
        index = np.clip(np.searchsorted(edges, slip[mask], side="right") - 1, 0, len(edges) - 2)
        counts = np.bincount(index, minlength=len(edges) - 1)
        sums = np.bincount(index, weights=values[mask], minlength=len(edges) - 1)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(counts > 0, sums / counts, np.nan)

    difference = means(later) - means(first)
    return float(np.nanmean(difference)) if np.isfinite(difference).any() else float("nan")


def _drop(keep: npt.NDArray[np.bool_], mask: npt.NDArray[np.bool_], why: str, dropped: List[Dropped]) -> None:
    """Clear ``keep`` where ``mask``; record how many samples that removed."""
    removed = int((keep & mask).sum())
    keep &= ~mask
    dropped.append(Dropped(why, removed))


def levels_text(channel: str, levels: Array) -> str:
    """Levels of a condition channel as text in the units engineers read them in (N, deg, kPa, km/h).

    Parameters
    ----------
    channel : str
        "fz", "gamma", "p" or "vx".
    levels : numpy.ndarray
        The levels [SI].

    Returns
    -------
    str
        The levels in brackets, then their unit, e.g. "[1500, 3000] N".
    """
    scale, unit = {"fz": (1.0, "N"), "gamma": (180 / np.pi, "deg"), "p": (1e-3, "kPa"), "vx": (3.6, "km/h")}[channel]
    return "[" + ", ".join(f"{v * scale:.4g}" for v in levels) + f"] {unit}"


def bin_average(dataset: Dataset, slip: str, width: float) -> Dataset:
    """Average the samples of each condition block in bins of a slip.

    Needs the ``block`` channel of :func:`condition`. Up and down sweeps of one block fall into the same
    bins, so hysteresis of the sweep direction averages out; the result has one sample per occupied bin.

    Parameters
    ----------
    dataset : Dataset
        Conditioned samples.
    slip : str
        The channel binned, e.g. "alpha".
    width : float
        The width of a bin [SI].

    Returns
    -------
    Dataset
        One sample per block and occupied bin.
    """
    if "block" not in dataset:
        raise DataError("bin_average needs conditioned data (the block channel of condition())")
    key = np.column_stack([dataset["block"], np.floor(dataset[slip] / width)])
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.ravel()
    averaged = {name: np.bincount(inverse, weights=values) / counts for name, values in dataset.channels.items()}
    return Dataset(
        averaged, dataset.source, dataset.notes + (f"binned by {slip} in steps of {width:g}: {len(counts)} samples",)
    )


def condition_groups(
    dataset: Dataset, channels: Tuple[str, ...] = CONDITION_CHANNELS
) -> Tuple[Array, npt.NDArray[np.intp]]:
    """The distinct nominal conditions and each sample's row among them.

    Uses the ``<name>_nom`` channels of :func:`condition`, or finds the levels when they are absent.

    Parameters
    ----------
    dataset : Dataset
        The samples.
    channels : tuple of str
        The condition channels that tell conditions apart.

    Returns
    -------
    keys : numpy.ndarray
        (conditions, channels) nominal values (NaN for a channel the data lack).
    group : numpy.ndarray
        The row of ``keys`` of each sample.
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
