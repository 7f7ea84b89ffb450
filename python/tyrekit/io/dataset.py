"""Measured tyre data: one :class:`Dataset` of channels in ISO-W axes and SI units, and what readers refuse.

Every reader (:mod:`tyrekit.io.ttc`, :mod:`tyrekit.io.tydex`, :mod:`tyrekit.io.measurements`) converts axes,
signs and units at the edge, so the rest of tyrekit only ever sees ISO-W (TYDEX W-axis, contact point: x
forward, y left, z up) and SI (N, N m, m, s, rad, Pa, m/s, rad/s; the units of :data:`tyrekit.io.CHANNELS`).
Channels no rolling tyre can have measured are refused (:func:`implausible`, :func:`screen`).
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, field, replace
from typing import Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from tyrekit.io.errors import DataError, DataWarning

Array = npt.NDArray[np.float64]
Mask = npt.NDArray[np.bool_]
"""One true/false value per sample: which samples something selects."""
PathLike = Union[str, "os.PathLike[str]"]


@dataclass(frozen=True)
class Refused:
    """A channel a reader did not use because no rolling tyre can have measured it."""

    def __str__(self) -> str:
        return f"{self.source}: channel {self.channel} refused: {self.reason}"

    source: str
    """The file."""
    channel: str
    """The file's channel name (e.g. "SR", "RE")."""
    reason: str
    """What is implausible about it, with the values found."""


@dataclass(frozen=True)
class LevelSet:
    """The nominal levels conditioning found for one condition channel of one file."""

    source: str
    channel: str
    """Dataset channel ("fz", "gamma", "p", "vx")."""
    levels: Tuple[float, ...]
    """The levels, ascending [SI]."""
    method: str
    """How they were found: "blocks" (medians of the blocks the rig held) or "histogram" (dense modes)."""


@dataclass(frozen=True)
class Dropped:
    """Samples conditioning dropped for one reason."""

    reason: str
    samples: int


@dataclass(eq=False)
class Dataset:
    """Measured channels, one float64 array each, all of one length; ISO-W axes, SI units.

    The channels are those of :data:`tyrekit.io.CHANNELS`, and those conditioning adds (``fz_nom``,
    ``gamma_nom``, ... and ``block``) and a join of files adds (``file``, the index of the file each sample came
    from).
    """

    channels: Dict[str, Array]
    """Channel name -> values."""
    source: str = ""
    """Where the data came from (file names, joined by ", ")."""
    notes: Tuple[str, ...] = field(default_factory=tuple)
    """What readers and conditioning did or assumed, one sentence each."""
    tyre_id: str = ""
    """The tyre as the file names it (e.g. "Hoosier 43075 16x7.5-10 R25B"), "" if it does not."""
    refused: Tuple[Refused, ...] = field(default_factory=tuple)
    """Channels the readers refused (:func:`implausible`)."""
    levels: Tuple[LevelSet, ...] = field(default_factory=tuple)
    """The nominal levels conditioning found, per file and channel."""
    dropped: Tuple[Dropped, ...] = field(default_factory=tuple)
    """What conditioning dropped, per reason."""
    samples_read: int = 0
    """Samples before conditioning (0: not conditioned)."""

    def __post_init__(self) -> None:
        lengths = {len(v) for v in self.channels.values()}
        if len(lengths) > 1:
            raise DataError(f"{self.source or 'dataset'}: channels of different lengths {sorted(lengths)}")
        self.channels = {k: np.asarray(v, dtype=np.float64) for k, v in self.channels.items()}

    def __len__(self) -> int:
        return len(next(iter(self.channels.values()))) if self.channels else 0

    def __getitem__(self, name: str) -> Array:
        try:
            return self.channels[name]
        except KeyError:
            raise KeyError(
                f"{self.source or 'dataset'} has no channel {name!r}; it has {', '.join(self.channels)}"
            ) from None

    def __contains__(self, name: object) -> bool:
        return name in self.channels

    @property
    def names(self) -> Tuple[str, ...]:
        """Channel names, in insertion order."""
        return tuple(self.channels)

    def get(self, name: str, default: float) -> Array:
        """A channel, or an array filled with a default if the dataset lacks it.

        Parameters
        ----------
        name : str
            The channel.
        default : float
            The value of every sample if the channel is absent.

        Returns
        -------
        numpy.ndarray
            The channel's values.
        """
        return self.channels[name] if name in self.channels else np.full(len(self), float(default))

    def select(self, mask: npt.ArrayLike) -> Dataset:
        """A new dataset with some of the samples.

        Parameters
        ----------
        mask : array_like
            A boolean array of one value per sample, or an index array.

        Returns
        -------
        Dataset
            The samples selected, every channel.
        """
        index = np.asarray(mask)
        return replace(self, channels={k: v[index] for k, v in self.channels.items()})

    def with_channels(self, channels: Mapping[str, npt.ArrayLike], note: Optional[str] = None) -> Dataset:
        """A new dataset with channels added or replaced.

        Parameters
        ----------
        channels : Mapping[str, array_like]
            The channels, one value per sample each.
        note : str, optional
            A note to append to the notes.

        Returns
        -------
        Dataset
            The same samples with the channels.
        """
        merged = dict(self.channels)
        merged.update({k: np.asarray(v, dtype=np.float64) for k, v in channels.items()})
        return replace(self, channels=merged, notes=self.notes + ((note,) if note else ()))

    def with_note(self, note: str) -> Dataset:
        """The same samples with a note appended.

        Parameters
        ----------
        note : str
            What was done or assumed, one sentence.

        Returns
        -------
        Dataset
            The same samples and channels.
        """
        return replace(self, notes=self.notes + (note,))

    def files(self) -> Array:
        """The index of the file of each sample.

        Returns
        -------
        numpy.ndarray
            The ``file`` channel of a join; 0 everywhere without one.
        """
        return self.get("file", 0.0)

    @classmethod
    def concat(cls, datasets: Sequence[Dataset]) -> Dataset:
        """The samples of every dataset, one after the other, with every channel any of them has.

        Time ``t`` is made continuous (each dataset's time offset to follow the previous one, after a gap of one
        second), so time windows of conditioning keep working on the joined data; the channel ``file`` holds the
        index of the dataset each sample came from. A channel that some datasets lack is kept
        (docs/fitting.md#joins): where its value is known it is filled in with a note (kappa = 0 in a run whose
        wheel rolled freely, :func:`longitudinal_force_ratio`), else it is NaN in those datasets' samples, and a
        :class:`tyrekit.io.DataWarning` (for a channel of :data:`MODEL_CHANNELS`; a note for the others) names
        each dataset and channel.

        Parameters
        ----------
        datasets : sequence of Dataset
            The datasets to join.

        Returns
        -------
        Dataset
            The joined samples, with the notes and refusals of all.

        Raises
        ------
        DataError
            For no datasets.
        """
        if not datasets:
            raise DataError("no datasets to join")
        names = list(dict.fromkeys(k for d in datasets for k in d.names if k != "file"))
        parts: Dict[str, List[Array]] = {k: [] for k in names}
        notes: Tuple[str, ...] = ()
        for d in datasets:
            notes += d.notes
        offset = 0.0
        for d in datasets:
            for k in names:
                if k in d:
                    values = d[k]
                    if k == "t" and len(values):
                        values = values - values[0] + offset
                elif k == "kappa" and (ratio := longitudinal_force_ratio(d.channels)) <= FREE_ROLLING_FX:
                    values = np.zeros(len(d))
                    notes += (
                        f"{d.source}: no slip ratio; kappa = 0 filled in, |F_x| / F_z "
                        f"({ratio:.3g}, 95th percentile) says the wheel rolled freely",
                    )
                else:
                    values = np.full(len(d), np.nan)
                    text = f"{d.source}: has no channel {k}, which other files of the join have: NaN in its samples"
                    if k in MODEL_CHANNELS:
                        warnings.warn(text, DataWarning, stacklevel=2)
                    else:
                        notes += (text,)
                parts[k].append(values)
            if "t" in names and len(d):
                offset = parts["t"][-1][-1] + 1.0
        joined = {k: np.concatenate(v) for k, v in parts.items()}
        joined["file"] = np.concatenate([np.full(len(d), float(i)) for i, d in enumerate(datasets)])
        ids = [d.tyre_id for d in datasets if d.tyre_id]
        return cls(
            joined,
            ", ".join(d.source for d in datasets),
            notes,
            tyre_id=ids[0] if ids else "",
            refused=tuple(r for d in datasets for r in d.refused),
        )


MODEL_CHANNELS = ("fz", "kappa", "alpha", "gamma", "vx", "p", "fx", "fy", "mz", "mx", "my")
"""The channels the Magic Formula takes or gives: a join warns of a file without one of them."""
ROLLING_SPEED = 2.0
"""Samples at least this fast [m/s] are the rolling samples that :func:`implausible` judges."""
RADIUS_RANGE = (0.1, 2.0)
"""Radii a tyre can have [m]; a radius channel outside it on more than :data:`IMPLAUSIBLE_FRACTION` is refused."""
IMPLAUSIBLE_FRACTION = 0.05
"""Fraction of the rolling samples beyond which an impossible value refuses the whole channel."""
VARYING = ("omega", "kappa", "rl", "re", "fx", "fy", "mz", "mx", "my")
"""Channels that vary whenever a rig measures them: constant, they were blanked."""
MIN_CONSTANT_SAMPLES = 100
"""Samples a channel needs before :func:`implausible` calls it constant (blanked) rather than just steady."""
FREE_ROLLING_FX = 0.15
"""The largest 95th percentile of |F_x| / F_z of a free-rolling run, whose slip ratio of exactly 0 is data; a
real cornering run of a Formula Student tyre reaches 0.04 (rolling resistance, the rig's offset, the drag of the
side force at large slip angles), a drive/brake run 1.5."""


def implausible(channel: str, values: Array, channels: Mapping[str, Array]) -> str:
    """Why values of a channel cannot have been measured on a rolling tyre, or "".

    Refused: a channel that is mostly not finite; one of :data:`VARYING` that is constant over at least
    :data:`MIN_CONSTANT_SAMPLES` samples, but a slip ratio of exactly 0 where the longitudinal force says the
    wheel rolled freely (:data:`FREE_ROLLING_FX`: a cornering run's slip is 0 by design, which is data); a radius
    outside :data:`RADIUS_RANGE`, a slip ratio with |kappa| >= 0.9 (a wheel locked or stopped: -1 is what a rig
    writes when its wheel-speed channel is blanked) or a wheel speed giving V_x / Omega outside
    :data:`RADIUS_RANGE`, each on more than :data:`IMPLAUSIBLE_FRACTION` of the rolling samples (V_x >=
    :data:`ROLLING_SPEED`). Why: docs/fitting.md#refused-channels.

    Parameters
    ----------
    channel : str
        The Dataset channel.
    values : numpy.ndarray
        Its values [SI].
    channels : Mapping[str, numpy.ndarray]
        The file's other channels [SI]: the forward speed ``vx`` says which samples roll, ``fx`` and ``fz`` whether
        a slip ratio of 0 is free rolling.

    Returns
    -------
    str
        The reason, with the values found; "" if the channel is plausible.
    """
    finite = np.isfinite(values)
    if not values.size:
        return "no samples"
    if finite.mean() < 0.5:
        return f"{100 * (1 - finite.mean()):.0f} % of the samples are not finite"
    vx = channels.get("vx")
    if channel in VARYING and finite.sum() >= MIN_CONSTANT_SAMPLES and np.ptp(values[finite]) == 0:
        constant = float(values[finite][0])
        if channel != "kappa" or constant != 0.0:
            return f"constant at {constant:.6g}"
        ratio = longitudinal_force_ratio(channels)
        if ratio > FREE_ROLLING_FX:
            return f"constant at 0 while |F_x| / F_z reaches {ratio:.3g} (95th percentile): not a free-rolling wheel"
    rolling = finite & (np.abs(vx) >= ROLLING_SPEED) if vx is not None else finite
    if not rolling.any():
        return ""
    x = values[rolling]
    lo, hi = RADIUS_RANGE
    if channel in ("rl", "re"):
        bad, what = (x < lo) | (x > hi), f"outside {lo:g}-{hi:g} m"
    elif channel == "kappa":
        bad, what = np.abs(x) >= 0.9, "at |kappa| >= 0.9 (wheel stopped)"
    elif channel == "omega" and vx is not None:
        with np.errstate(divide="ignore", invalid="ignore"):
            radius = np.abs(vx[rolling] / x)
        bad, what = ~((radius >= lo) & (radius <= hi)), f"with V_x / Omega outside {lo:g}-{hi:g} m (no wheel speed)"
    else:
        return ""
    if bad.mean() <= IMPLAUSIBLE_FRACTION:
        return ""
    low, high = np.percentile(x, [0.5, 99.5])
    return f"{100 * bad.mean():.0f} % of the rolling samples {what}; 0.5..99.5 % range {low:.4g} .. {high:.4g}"


def longitudinal_force_ratio(channels: Mapping[str, Array]) -> float:
    """The 95th percentile of |F_x| / F_z over the loaded samples (F_z above a tenth of its 99th percentile): how
    far from free rolling a run's wheel was; 0 without both channels.

    Parameters
    ----------
    channels : Mapping[str, numpy.ndarray]
        A file's channels [SI].

    Returns
    -------
    float
        The ratio [-].
    """
    if "fx" not in channels or "fz" not in channels:
        return 0.0
    fx, fz = channels["fx"], channels["fz"]
    ok = np.isfinite(fx) & np.isfinite(fz) & (fz > 0)
    if not ok.any():
        return 0.0
    loaded = ok & (fz > 0.1 * np.percentile(fz[ok], 99))
    return float(np.percentile(np.abs(fx[loaded]) / fz[loaded], 95)) if loaded.any() else 0.0


def screen(source: str, out: Dict[str, Array], names: Mapping[str, str]) -> Tuple[Refused, ...]:
    """Remove every channel :func:`implausible` refuses.

    Parameters
    ----------
    source : str
        The file, for the refusals.
    out : dict of str to numpy.ndarray
        Dataset channels [SI], changed in place.
    names : Mapping[str, str]
        The file's name of each Dataset channel.

    Returns
    -------
    tuple of Refused
        What was refused.
    """
    context = dict(out)
    refused = []
    for channel in list(out):
        why = implausible(channel, out[channel], context)
        if why:
            refused.append(Refused(source, names.get(channel, channel), why))
            del out[channel]
    return tuple(refused)
