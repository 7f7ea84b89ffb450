"""The zero offsets of a rig's transducers, per run: estimated, reported, and removed from the data fitted.

Each run of a test (each file of a join) is recorded with the transducers zeroed anew, so the forces and moments
of two runs can differ by a constant that no tyre makes (docs/fitting.md#offsets):

* M_x: the overturning couple of (4.E69) vanishes with F_z, so a constant of a run's M_x at every load is the
  rig's zero. It is fitted with the M_x terms (the stage's residuals less their mean per run, which is the
  least-squares constant of each run) and removed from that run's M_x.
* F_x, F_y, M_z: the model has shifts of its own (S_Hx, S_Vy, ...) that a constant would trade with, so the
  offset of a run is measured against the reference run (the first with side-slip sweeps) where the two held
  the same condition: the difference of their means in bins of load, camber, pressure, slip angle and slip
  ratio. It is removed only where it is the same across the bins (interquartile range below its median's
  size); else it is reported as measured and left in the data (hysteresis and temperature, not a zero).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Sequence, Tuple

import numpy as np

from tyrekit.fit.condition import sweep_kinds
from tyrekit.io.dataset import Array, Dataset
from tyrekit.io.units import CHANNELS

OVERLAP_CHANNELS = ("fx", "fy", "mz")
"""Channels whose offsets are measured where two runs overlap."""
OVERLAP_BINS = {"fz": 250.0, "gamma": np.radians(0.5), "p": 5e3, "alpha": np.radians(0.25), "kappa": 0.005}
"""Bin widths [SI] of the conditions two runs are compared at."""
MIN_BIN_SAMPLES = 5
"""Samples a bin needs in each run."""
MIN_BINS = 10
"""Bins two runs need in common for an offset to be removed."""


@dataclass(frozen=True)
class Offset:
    """The zero offset of one channel of one run: measured = true + value."""

    source: str
    """The run (file)."""
    channel: str
    """Dataset channel ("fx", "fy", "mz", "mx")."""
    value: float
    """The offset [SI]."""
    how: str
    """How it was estimated, with its spread."""
    removed: bool
    """Whether it was removed from the data fitted."""

    def __str__(self) -> str:
        unit = CHANNELS[self.channel][0]
        action = "removed" if self.removed else "left in the data"
        return f"{self.source}: {self.channel} offset {self.value:+.4g} {unit} ({action}): {self.how}"


def sources(data: Dataset) -> List[str]:
    """The name of each file of a join, in the order of the ``file`` channel.

    Parameters
    ----------
    data : Dataset
        The samples.

    Returns
    -------
    list of str
        One name per file index.
    """
    names = data.source.split(", ") if "file" in data else [data.source]
    count = int(np.max(data.files())) + 1 if len(data) else 1
    return names if len(names) == count else [f"{data.source} (file {i})" for i in range(count)]


def remove(data: Dataset, offsets: Sequence[Offset]) -> Dataset:
    """The data less the offsets marked removed.

    Parameters
    ----------
    data : Dataset
        The samples.
    offsets : sequence of Offset
        The offsets; those with ``removed`` are subtracted from their run's channel.

    Returns
    -------
    Dataset
        The corrected samples (``data`` itself if nothing is removed).
    """
    names = sources(data)
    files = data.files()
    changed: Dict[str, Array] = {}
    for offset in offsets:
        if offset.removed and offset.source in names and offset.channel in data:
            values = changed.get(offset.channel, data[offset.channel].copy())
            values[files == names.index(offset.source)] -= offset.value
            changed[offset.channel] = values
    return data.with_channels(changed) if changed else data


def run_constants(data: Dataset, residual: Array, channel: str, how: str) -> Tuple[Offset, ...]:
    """The least-squares constant of each run's ``residual`` (measured - model), as removed offsets.

    Parameters
    ----------
    data : Dataset
        The samples.
    residual : numpy.ndarray
        Measured less modelled ``channel`` per sample (NaN where not compared).
    channel : str
        The channel.
    how : str
        How the model was fitted, for :attr:`Offset.how`.

    Returns
    -------
    tuple of Offset
        One per run with compared samples.
    """
    files = data.files()
    out = []
    for index, name in enumerate(sources(data)):
        inside = (files == index) & np.isfinite(residual)
        if inside.any():
            spread = float(np.std(residual[inside]))
            out.append(Offset(name, channel, float(np.mean(residual[inside])), f"{how}; scatter {spread:.3g}", True))
    return tuple(out)


def overlap_offsets(data: Dataset) -> Tuple[Offset, ...]:
    """The offsets of F_x, F_y and M_z of each run against the reference run where both held the same condition.

    The reference is the first run with side-slip sweeps (the first run without). In every bin of
    :data:`OVERLAP_BINS` with :data:`MIN_BIN_SAMPLES` samples of both runs the difference of their means is
    taken; the offset is the median difference, removed if at least :data:`MIN_BINS` bins agree on it
    (interquartile range below its size).

    Parameters
    ----------
    data : Dataset
        Conditioned samples of several runs (the ``file`` channel of a join).

    Returns
    -------
    tuple of Offset
        One per channel and run other than the reference with bins in common; none for a single run.
    """
    if "file" not in data or len(data) == 0:
        return ()
    names = sources(data)
    files = data.files()
    side = dict(sweep_kinds(data)).get("side-slip", np.zeros(len(data), dtype=bool))
    with_side = [i for i in range(len(names)) if np.any(side & (files == i))]
    reference = with_side[0] if with_side else 0
    keys = np.column_stack([np.round(data.get(c, 0.0) / width) for c, width in OVERLAP_BINS.items()])
    finite = np.all(np.isfinite(keys), axis=1)
    out: List[Offset] = []
    for index in range(len(names)):
        if index == reference:
            continue
        for channel in OVERLAP_CHANNELS:
            if channel not in data:
                continue
            differences = _bin_differences(keys, data[channel], finite, files, reference, index)
            if differences.size == 0:
                continue
            median = float(np.median(differences))
            low, high = np.percentile(differences, [25, 75])
            agree = differences.size >= MIN_BINS and high - low < abs(median)
            how = (
                f"against {names[reference]} in {differences.size} bins of the same condition, "
                f"interquartile range {low:.3g} .. {high:.3g}"
                + ("" if agree else ": not the same across the bins, so not a zero")
            )
            out.append(Offset(names[index], channel, median, how, agree))
    return tuple(out)


def _bin_differences(keys: Array, values: Array, finite: Array, files: Array, reference: int, other: int) -> Array:
    """Per bin of ``keys`` held by both runs, the other run's mean less the reference's."""
    ok = finite & np.isfinite(values)
    means = []
    for index in (reference, other):
        inside = ok & (files == index)
        bins, group = np.unique(keys[inside], axis=0, return_inverse=True)
        group = group.ravel()
        counts = np.bincount(group)
        sums = np.bincount(group, weights=values[inside])
        full = counts >= MIN_BIN_SAMPLES
        means.append({tuple(b): s / c for b, s, c, f in zip(bins, sums, counts, full) if f})
    common = sorted(set(means[0]) & set(means[1]))
    return np.array([means[1][k] - means[0][k] for k in common])
