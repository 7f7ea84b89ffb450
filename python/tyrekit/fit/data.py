"""Measured tyre data: one :class:`Dataset` of channels in ISO-W axes and SI units, and its readers.

Every reader converts axes, signs and units at the edge, so the rest of :mod:`tyrekit.fit` only ever sees
ISO-W (TYDEX W-axis, contact point: x forward, y left, z up) and SI (N, N m, m, s, rad, Pa, m/s, rad/s).

Calspan TIRF / FSAE TTC files use the SAE axes (x forward, y right, z down). The SAE frame is the ISO frame
turned 180 degrees about x, so a component along or about x keeps its sign and one along or about y or z
flips:

========  =============  ======================================================================
TTC       ISO-W          reasoning
========  =============  ======================================================================
FX        fx = +FX       along x: kept (> 0 driving in both)
FY        fy = -FY       along y: flipped
FZ        fz = -FZ       along z: flipped (SAE FZ < 0 under load, ISO normal load > 0)
MX        mx = +MX       about x: kept
MZ        mz = -MZ       about z: flipped
SA        alpha = -SA    a rotation about z: flipped (the force still opposes the lateral sliding)
IA        gamma = +IA    a rotation about x: kept. SAE IA > 0 leans the wheel top to the right
                         (+y_SAE); ISO gamma > 0 is a positive rotation about +x, which also takes
                         the top (+z_ISO) towards -y_ISO, i.e. to the right. Camber thrust points
                         to the side the top leans to: right, so FY_SAE > 0 and fy < 0.
SR, SL    kappa = +SR    (Omega R / V) - 1 in both: > 0 driving
========  =============  ======================================================================

TYDEX W-axis channels are already ISO-W; only their units and conversion factors are applied.
"""

from __future__ import annotations

import csv
import math
import os
import re
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

if TYPE_CHECKING:
    import h5py

Array = npt.NDArray[np.float64]
PathLike = Union[str, "os.PathLike[str]"]


class DataError(ValueError):
    """A measurement file that cannot be read or converted; the message names the file (and line)."""


CHANNELS: Dict[str, Tuple[str, str]] = {
    "t": ("s", "time"),
    "vx": ("m/s", "forward speed of the wheel centre (road speed)"),
    "omega": ("rad/s", "wheel spin rate"),
    "fz": ("N", "normal load, > 0 pressing the tyre on the road"),
    "kappa": ("-", "longitudinal slip, > 0 driving"),
    "alpha": ("rad", "slip angle (ISO-W)"),
    "gamma": ("rad", "inclination angle (ISO-W: > 0 wheel top leaning to -y, the right)"),
    "p": ("Pa", "inflation pressure (gauge)"),
    "fx": ("N", "longitudinal force, > 0 driving"),
    "fy": ("N", "lateral force (ISO-W, > 0 to the left)"),
    "mx": ("N m", "overturning moment"),
    "my": ("N m", "rolling resistance moment (< 0 rolling forward)"),
    "mz": ("N m", "aligning torque (ISO-W, about +z up)"),
    "rl": ("m", "loaded radius"),
    "re": ("m", "effective rolling radius"),
    "t_amb": ("degC", "ambient temperature"),
    "t_road": ("degC", "road surface temperature"),
    "t_inner": ("degC", "tyre surface temperature, inner"),
    "t_centre": ("degC", "tyre surface temperature, centre"),
    "t_outer": ("degC", "tyre surface temperature, outer"),
}
"""Channels a :class:`Dataset` may hold: name -> (SI unit, meaning). ISO-W axes."""

KIND_OF_CHANNEL: Dict[str, str] = {
    "t": "time", "vx": "speed", "omega": "spin", "fz": "force", "kappa": "ratio", "alpha": "angle",
    "gamma": "angle", "p": "pressure", "fx": "force", "fy": "force", "mx": "moment", "my": "moment",
    "mz": "moment", "rl": "length", "re": "length", "t_amb": "temperature", "t_road": "temperature",
    "t_inner": "temperature", "t_centre": "temperature", "t_outer": "temperature",
}

LB = 4.4482216152605
"""One pound-force [N]."""
INCH = 0.0254
"""One inch [m]."""

UNIT_FACTORS: Dict[str, Dict[str, float]] = {
    "time": {"s": 1.0, "sec": 1.0, "ms": 1e-3, "min": 60.0},
    "speed": {"m/s": 1.0, "m/sec": 1.0, "kph": 1 / 3.6, "km/h": 1 / 3.6, "kmh": 1 / 3.6, "km/hr": 1 / 3.6,
              "mph": 0.44704, "mi/h": 0.44704, "ft/s": 0.3048},
    "spin": {"rad/s": 1.0, "rpm": 2 * math.pi / 60, "1/min": 2 * math.pi / 60, "deg/s": math.pi / 180},
    "force": {"n": 1.0, "kn": 1e3, "lb": LB, "lbf": LB, "lbs": LB},
    "moment": {"nm": 1.0, "n*m": 1.0, "n-m": 1.0, "n m": 1.0, "n.m": 1.0, "knm": 1e3, "ft-lb": LB * 0.3048,
               "ft*lb": LB * 0.3048, "lb-ft": LB * 0.3048, "ft-lbf": LB * 0.3048, "lbf-ft": LB * 0.3048,
               "in-lb": LB * INCH, "lb-in": LB * INCH},
    "ratio": {"-": 1.0, "": 1.0, "none": 1.0, "1": 1.0, "sr": 1.0, "%": 0.01},
    "angle": {"rad": 1.0, "deg": math.pi / 180, "degree": math.pi / 180, "degrees": math.pi / 180},
    "pressure": {"pa": 1.0, "kpa": 1e3, "bar": 1e5, "mbar": 1e2, "psi": 6894.757293168361, "mpa": 1e6},
    "length": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "in": INCH, "inch": INCH, "ft": 0.3048},
}
"""Multiplicative factors to SI per quantity kind, by lower-case unit name (spaces stripped except "n m")."""

TEMPERATURE_UNITS = ("degc", "c", "deg c", "°c", "degf", "f", "deg f", "°f", "k")


def to_si(values: Array, unit: str, kind: str, where: str) -> Array:
    """``values`` given in ``unit`` converted to the SI unit of ``kind``; DataError naming ``where`` otherwise."""
    key = unit.strip().lower()
    if kind == "temperature":
        if key in ("degf", "f", "deg f", "°f"):
            return (values - 32.0) * (5.0 / 9.0)
        if key == "k":
            return values - 273.15
        if key in TEMPERATURE_UNITS:
            return values
        raise DataError(f"{where}: unit {unit!r} is not a known temperature unit (degC, degF, K)")
    factors = UNIT_FACTORS[kind]
    factor = factors.get(key, factors.get(key.replace(" ", "")))
    if factor is None:
        known = ", ".join(k for k in factors if k)
        raise DataError(f"{where}: unit {unit!r} is not a known {kind} unit; known: {known}")
    return values * factor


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
    """Measured channels, one float64 array each, all of one length; ISO-W axes, SI units (see :data:`CHANNELS`).

    Channels beyond :data:`CHANNELS` may be added by conditioning (``fz_nom``, ``gamma_nom``, ... and ``block``)
    and by joining files (``file``, the index of the file each sample came from).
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
            raise KeyError(f"{self.source or 'dataset'} has no channel {name!r}; it has {', '.join(self.channels)}")

    def __contains__(self, name: object) -> bool:
        return name in self.channels

    @property
    def names(self) -> Tuple[str, ...]:
        """Channel names, in insertion order."""
        return tuple(self.channels)

    def get(self, name: str, default: float) -> Array:
        """The channel ``name``, or an array filled with ``default`` if the dataset lacks it."""
        return self.channels[name] if name in self.channels else np.full(len(self), float(default))

    def select(self, mask: npt.ArrayLike) -> Dataset:
        """A new dataset with the samples where ``mask`` (boolean array or index array) selects."""
        return replace(self, channels={k: v[mask] for k, v in self.channels.items()})

    def with_channels(self, channels: Mapping[str, npt.ArrayLike], note: Optional[str] = None) -> Dataset:
        """A new dataset with ``channels`` added or replaced (and ``note`` appended to the notes)."""
        merged = dict(self.channels)
        merged.update({k: np.asarray(v, dtype=np.float64) for k, v in channels.items()})
        return replace(self, channels=merged, notes=self.notes + ((note,) if note else ()))

    def with_note(self, note: str) -> Dataset:
        """The same samples with ``note`` appended."""
        return replace(self, notes=self.notes + (note,))

    def files(self) -> Array:
        """The index of the file of each sample (the ``file`` channel of a join; 0 everywhere without one)."""
        return self.get("file", 0.0)

    @classmethod
    def concat(cls, datasets: Sequence[Dataset]) -> Dataset:
        """The samples of every dataset, one after the other, with the channels all of them have.

        Time ``t`` is made continuous (each dataset's time offset to follow the previous one, after a gap of one
        second), so time windows of conditioning keep working on the joined data; the channel ``file`` holds the
        index of the dataset each sample came from.
        """
        if not datasets:
            raise DataError("no datasets to join")
        common = [k for k in datasets[0].names if all(k in d for d in datasets) and k != "file"]
        parts: Dict[str, List[Array]] = {k: [] for k in common}
        offset = 0.0
        for d in datasets:
            for k in common:
                values = d[k]
                if k == "t" and len(values):
                    values = values - values[0] + offset
                parts[k].append(values)
            if "t" in common and len(d):
                offset = parts["t"][-1][-1] + 1.0
        notes: Tuple[str, ...] = ()
        for d in datasets:
            notes += d.notes
        dropped = sorted({k for d in datasets for k in d.names} - set(common) - {"file"})
        if dropped:
            notes += (f"channels not in every file were left out: {', '.join(dropped)}",)
        joined = {k: np.concatenate(v) for k, v in parts.items()}
        joined["file"] = np.concatenate([np.full(len(d), float(i)) for i, d in enumerate(datasets)])
        ids = [d.tyre_id for d in datasets if d.tyre_id]
        return cls(joined, ", ".join(d.source for d in datasets), notes, tyre_id=ids[0] if ids else "",
                   refused=tuple(r for d in datasets for r in d.refused))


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


def implausible(channel: str, values: Array, vx: Optional[Array]) -> str:
    """Why ``values`` of the Dataset ``channel`` (SI) cannot have been measured on a rolling tyre, or "".

    Refused: a channel that is mostly not finite; one of :data:`VARYING` that is constant over at least
    :data:`MIN_CONSTANT_SAMPLES` samples; a radius outside
    :data:`RADIUS_RANGE`, a slip ratio with |kappa| >= 0.9 (a wheel locked or stopped: -1 is what a rig writes when
    its wheel-speed channel is blanked) or a wheel speed giving V_x / Omega outside :data:`RADIUS_RANGE`, each on
    more than :data:`IMPLAUSIBLE_FRACTION` of the rolling samples (V_x >= :data:`ROLLING_SPEED`).
    Why: docs/fitting.md#refused-channels.
    """
    finite = np.isfinite(values)
    if not values.size:
        return "no samples"
    if finite.mean() < 0.5:
        return f"{100 * (1 - finite.mean()):.0f} % of the samples are not finite"
    if channel in VARYING and finite.sum() >= MIN_CONSTANT_SAMPLES and np.ptp(values[finite]) == 0:
        return f"constant at {values[finite][0]:.6g}"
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


def _screen(source: str, out: Dict[str, Array], names: Mapping[str, str]) -> Tuple[Refused, ...]:
    """Remove from ``out`` (Dataset channels, SI) every channel :func:`implausible` refuses; ``names`` gives the
    file's name of each Dataset channel. Returns what was refused."""
    vx = out.get("vx")
    refused = []
    for channel in list(out):
        why = implausible(channel, out[channel], vx)
        if why:
            refused.append(Refused(source, names.get(channel, channel), why))
            del out[channel]
    return tuple(refused)


# --- Calspan TIRF / FSAE TTC --------------------------------------------------------------------------------

TTC_CHANNELS: Dict[str, Tuple[str, float]] = {
    "ET": ("t", 1.0),
    "V": ("vx", 1.0),
    "N": ("omega", 1.0),
    "SA": ("alpha", -1.0),
    "IA": ("gamma", 1.0),
    "RL": ("rl", 1.0),
    "RE": ("re", 1.0),
    "P": ("p", 1.0),
    "FX": ("fx", 1.0),
    "FY": ("fy", -1.0),
    "FZ": ("fz", -1.0),
    "MX": ("mx", 1.0),
    "MZ": ("mz", -1.0),
    "SR": ("kappa", 1.0),
    "AMBTMP": ("t_amb", 1.0),
    "RST": ("t_road", 1.0),
    "TSTI": ("t_inner", 1.0),
    "TSTC": ("t_centre", 1.0),
    "TSTO": ("t_outer", 1.0),
}
"""TTC channel -> (Dataset channel, sign from SAE to ISO-W); the reasoning is in the module docstring."""

TTC_SI_UNITS: Dict[str, str] = {
    "ET": "s", "V": "kph", "N": "rpm", "SA": "deg", "IA": "deg", "RL": "cm", "RE": "cm", "P": "kPa",
    "FX": "N", "FY": "N", "FZ": "N", "MX": "N-m", "MZ": "N-m", "SR": "-", "SL": "-", "AMBTMP": "degC",
    "RST": "degC", "TSTI": "degC", "TSTC": "degC", "TSTO": "degC",
}
"""Units of the metric TTC release, used only for a .mat file without a ``channel`` unit table."""


SLIP_CHANNELS = {"SL": "the effective rolling radius (the Magic Formula's kappa, 0 where F_x = 0)",
                 "SR": "the loaded radius (offset from kappa by R_l / R_e - 1 where F_x = 0)"}
"""The slip ratios of a TTC file: (Omega R / V) - 1 with the radius each is computed from
(docs/fitting.md#ttc-slip)."""


def _from_ttc(source: str, columns: Mapping[str, Array], units: Mapping[str, str], slip: str,
              notes: Tuple[str, ...], tyre_id: str = "") -> Dataset:
    """A Dataset from TTC channels (SAE axes) with their units; ``slip`` is the TTC channel read as kappa.

    Implausible channels (:func:`implausible`) are refused. If the ``slip`` channel is absent or refused, the
    other slip ratio is read, and a note says so.
    """
    if slip not in SLIP_CHANNELS:
        raise DataError(f"{source}: slip channel must be one of {', '.join(SLIP_CHANNELS)}, got {slip!r}")
    for required in ("FZ", "SA"):
        if required not in columns:
            raise DataError(f"{source}: no {required} channel; found {', '.join(columns)}")
    mapping = dict(TTC_CHANNELS)
    del mapping["SR"]
    converted: Dict[str, Array] = {}
    names: Dict[str, str] = {}
    for name, (channel, sign) in list(mapping.items()) + [(k, ("kappa_" + k, 1.0)) for k in SLIP_CHANNELS]:
        if name in columns:
            kind = KIND_OF_CHANNEL[channel] if channel in KIND_OF_CHANNEL else "ratio"
            converted[channel] = sign * to_si(np.asarray(columns[name], dtype=np.float64), units.get(name, ""),
                                              kind, f"{source}: channel {name}")
            names[channel] = name
    slips = {k: converted.pop("kappa_" + k) for k in SLIP_CHANNELS if "kappa_" + k in converted}
    refused = list(_screen(source, converted, names))
    for name, values in list(slips.items()):
        why = implausible("kappa", values, converted.get("vx"))
        if why:
            refused.append(Refused(source, name, why))
            del slips[name]
    if slip in slips:
        chosen = slip
    else:
        chosen = next(iter(slips), "")
        why = "refused" if slip in columns else "absent"
        notes += (f"{source}: slip channel {slip} {why}, "
                  + (f"kappa read from {chosen}" if chosen else "no other slip ratio: kappa taken as 0"),)
    if chosen:
        converted["kappa"] = slips[chosen]
        notes += (f"{source}: kappa from {chosen}, the slip ratio from {SLIP_CHANNELS[chosen]}",)
    return Dataset(converted, source, notes + (f"{source}: TTC SAE axes converted to ISO-W",), tyre_id=tyre_id,
                   refused=tuple(refused))


def read_ttc_dat(path: PathLike, *, slip: str = "SL") -> Dataset:
    """Read a Calspan TTC ASCII run file (.dat): a title line, a line of channel names, a line of units, rows.

    Names and units are tab-separated (whitespace also accepted). Units are read from the units line and
    converted to SI (kph, mph, kPa, psi, deg, cm, in, N, lb, N-m, ft-lb are known); SAE axes are converted to
    ISO-W as the module docstring explains. ``slip`` is the TTC channel read as kappa: "SL" (default, the slip
    from the effective rolling radius, which is the Magic Formula's kappa) or "SR" (from the loaded radius).
    Channels no rolling tyre can give (blanked, constant, impossible radii: :func:`implausible`) are refused
    and listed in :attr:`Dataset.refused`. The title line is the tyre id.
    """
    name = os.fspath(path)
    with open(name, newline="") as f:
        head = [f.readline() for _ in range(6)]
    names_line = next((i for i, line in enumerate(head) if _looks_like_ttc_names(line)), None)
    if names_line is None:
        raise DataError(f"{name}: no line of TTC channel names (ET, SA, FZ, ...) in the first lines")
    names = _split_fields(head[names_line])
    unit_fields = _split_fields(head[names_line + 1], len(names))
    if len(unit_fields) != len(names):
        raise DataError(f"{name}:{names_line + 2}: {len(unit_fields)} units for {len(names)} channels")
    try:
        table = np.loadtxt(name, skiprows=names_line + 2, ndmin=2)
    except ValueError as e:
        raise DataError(f"{name}: numeric rows expected after the units line: {e}") from None
    if table.shape[1] != len(names):
        raise DataError(f"{name}:{names_line + 3}: {table.shape[1]} columns for {len(names)} channel names")
    columns = {n: table[:, j] for j, n in enumerate(names)}
    units = dict(zip(names, unit_fields))
    title = head[names_line - 1].strip() if names_line else ""
    notes = (f"{name}: {title}",) if title else ()
    return _from_ttc(name, columns, units, slip, notes, title)


def _looks_like_ttc_names(line: str) -> bool:
    tokens = set(_split_fields(line))
    return len(tokens & {"ET", "SA", "FZ", "FY", "FX", "IA"}) >= 3


def _split_fields(line: str, expected: Optional[int] = None) -> List[str]:
    """Tab-separated fields of a header line; whitespace-separated if tabs do not give ``expected`` fields."""
    stripped = line.rstrip("\r\n")
    fields_ = [f.strip() for f in stripped.split("\t")]
    while fields_ and fields_[-1] == "":
        fields_.pop()
    if expected is not None and len(fields_) != expected:
        fields_ = stripped.split()
    elif expected is None and len(fields_) <= 1:
        fields_ = stripped.split()
    return fields_


MAT73_HEADER = b"MATLAB 7.3 MAT-file"
"""How the 128-byte header text of a MAT v7.3 file (in the HDF5 userblock) begins."""

MAT73_CLASSES = ("double", "single", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64",
                 "logical", "char", "cell", "")
"""MATLAB_class attributes of the MAT v7.3 datasets read ("" for a dataset written without one)."""

HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
"""The HDF5 superblock signature: at offset 0, 512, 1024, 2048, ... (after a userblock)."""


def read_ttc_mat(path: PathLike, *, slip: str = "SL") -> Dataset:
    """Read a Calspan TTC run file saved by MATLAB (.mat): one variable per channel plus metadata.

    Both MAT formats are read: MAT v5 (MATLAB's default) through scipy, and MAT v7.3 (HDF5, what
    ``save -v7.3`` writes and MATLAB needs for variables over 2 GB) through h5py. A v7.3 file is told by the
    ``MATLAB 7.3 MAT-file`` text of its header or by an HDF5 signature; both give the same channels, units and
    notes.

    Parameters
    ----------
    path : the .mat file.
    slip : the TTC channel read as kappa, as for :func:`read_ttc_dat` (default "SL"); the other one is taken,
        with a note, if it is absent or refused.

    Returns
    -------
    Dataset
        The TTC channels in ISO-W axes and SI units (the module docstring gives the signs). Units come from the
        ``channel`` struct (fields ``name`` and ``units``: one struct of two lists, or a struct array) when
        present; without it the metric TTC units (:data:`TTC_SI_UNITS`) are assumed and a note says so.
        ``tireid`` is the tyre id; ``tireid``, ``testid`` and ``source`` go into the notes. Channels no rolling
        tyre can give are refused (:func:`implausible`).

    Raises
    ------
    DataError
        Naming the file: not a readable MAT file (or a truncated or corrupt one), h5py missing for a v7.3 file,
        no FZ or SA channel, or a unit that is not known.
    """
    name = os.fspath(path)
    variables, units = _read_mat73(name) if _is_mat73(name) else _read_mat5(name)
    columns = {k: np.atleast_1d(np.asarray(v, dtype=np.float64)) for k, v in variables.items()
               if (k in TTC_CHANNELS or k == "SL") and _is_numeric(v)}
    notes: Tuple[str, ...] = tuple(f"{name}: {key} {_text(variables[key])}" for key in ("tireid", "testid", "source")
                                   if key in variables)
    if not units:
        units = dict(TTC_SI_UNITS)
        notes += (f"{name}: no channel unit table; metric TTC units assumed (kph, kPa, deg, cm, N, N-m)",)
    return _from_ttc(name, columns, units, slip, notes, _text(variables["tireid"]) if "tireid" in variables else "")


def _is_mat73(name: str) -> bool:
    """Whether ``name`` is a MAT v7.3 file: the v7.3 header text, or the HDF5 signature where HDF5 looks for it."""
    with open(name, "rb") as f:
        if f.read(len(MAT73_HEADER)) == MAT73_HEADER:
            return True
        size = os.fstat(f.fileno()).st_size
        offset = 0
        while offset + len(HDF5_SIGNATURE) <= size:
            f.seek(offset)
            if f.read(len(HDF5_SIGNATURE)) == HDF5_SIGNATURE:
                return True
            offset = max(512, 2 * offset)
    return False


def _read_mat5(name: str) -> Tuple[Dict[str, object], Dict[str, str]]:
    """The variables of a MAT v5 file (as scipy reads them) but ``channel``, and the ``channel`` unit table."""
    from scipy.io import loadmat
    from scipy.io.matlab import MatReadError

    try:
        raw = loadmat(name, squeeze_me=True, struct_as_record=False)
    except (MatReadError, ValueError, NotImplementedError, TypeError) as e:
        raise DataError(f"{name}: not a readable MAT v5 file: {e}") from None
    units = _mat_units(raw.pop("channel", None))
    return raw, units


def _read_mat73(name: str) -> Tuple[Dict[str, object], Dict[str, str]]:
    """The variables of a MAT v7.3 (HDF5) file but ``channel``, as the v5 reader gives them (numbers as arrays,
    char arrays as str, cell arrays as object arrays), and the ``channel`` unit table."""
    try:
        import h5py
    except ImportError:
        raise DataError(f"{name}: a MAT v7.3 (HDF5) file needs h5py: python -m pip install h5py "
                        "(or the tyrekit[fit] extra)") from None
    try:
        with h5py.File(name, "r") as f:
            variables = {key: _h5_value(node) for key, node in f.items()
                         if not key.startswith("#") and key != "channel"}
            channel = f.get("channel")
            units = _h5_units(channel) if isinstance(channel, h5py.Group) else {}
    except (OSError, KeyError, RuntimeError, TypeError, ValueError) as e:
        raise DataError(f"{name}: not a readable MAT v7.3 (HDF5) file: {e}") from None
    return {k: v for k, v in variables.items() if v is not None}, units


def _h5_units(channel: h5py.Group) -> Dict[str, str]:
    """``{name: unit}`` from a TTC ``channel`` struct of a MAT v7.3 file: one struct whose fields are cell arrays,
    or a struct array (its fields are then references to each element's value)."""
    if "name" not in channel or "units" not in channel:
        return {}
    return _unit_table([(_h5_value(channel["name"]), _h5_value(channel["units"]))])


def _h5_value(node: h5py.HLObject) -> object:
    """One MAT v7.3 variable or cell as the v5 reader gives it, in MATLAB's element order; None for a struct
    or a class other than numbers, logicals, char and cell (string and other objects are opaque in the file).

    MATLAB writes its column-major arrays with the dimensions reversed, so the C order of the HDF5 dataset is
    MATLAB's element order. A cell array is a dataset of object references (a struct array's fields are too).
    """
    import h5py

    if not isinstance(node, h5py.Dataset):
        return None
    matlab_class = node.attrs.get("MATLAB_class", b"")
    matlab_class = matlab_class.decode() if isinstance(matlab_class, bytes) else str(matlab_class)
    if matlab_class not in MAT73_CLASSES:
        return None
    if node.attrs.get("MATLAB_empty", 0):
        return "" if matlab_class == "char" else np.zeros(0, dtype=object if matlab_class == "cell" else np.float64)
    data = node[()]
    if h5py.check_dtype(ref=node.dtype) is not None:
        values = [_h5_value(node.file[ref]) for ref in np.ravel(data)]
        cells = np.empty(len(values), dtype=object)
        cells[:] = values
        return cells
    if matlab_class == "char":
        return _h5_text(np.asarray(data))
    return np.ravel(data)


def _h5_text(codes: npt.NDArray[np.uint16]) -> str:
    """A MATLAB char array from its UTF-16 codes; the rows of a char matrix are joined by spaces."""
    rows = codes.T if codes.ndim == 2 and min(codes.shape) > 1 else np.ravel(codes)[None, :]
    return " ".join(row.astype("<u2").tobytes().decode("utf-16-le", errors="replace") for row in rows)


def _is_numeric(value: object) -> bool:
    return isinstance(value, np.ndarray) and value.dtype.kind in "fiu" or isinstance(value, (int, float))


def _text(value: object) -> str:
    if isinstance(value, np.ndarray):
        return " ".join(str(v) for v in value.ravel())
    return str(value)


def _mat_units(channel: object) -> Dict[str, str]:
    """``{name: unit}`` from a TTC ``channel`` struct as scipy reads it: one struct with name/units lists, or a
    struct array."""
    if channel is None:
        return {}
    items = channel.ravel().tolist() if isinstance(channel, np.ndarray) else [channel]
    return _unit_table([(getattr(item, "name", []), getattr(item, "units", [])) for item in items])


def _unit_table(pairs: Iterable[Tuple[object, object]]) -> Dict[str, str]:
    """``{name: unit}`` from pairs of (channel names, their units), each a str or a list of them."""
    units: Dict[str, str] = {}
    for names, unit_list in pairs:
        names_ = np.atleast_1d(np.asarray(names, dtype=object)).tolist()
        units_ = np.atleast_1d(np.asarray(unit_list, dtype=object)).tolist()
        units.update({str(n).strip(): str(u).strip() for n, u in zip(names_, units_)})
    return units


# --- TYDEX 1.3 ----------------------------------------------------------------------------------------------

TYDEX_CHANNELS: Dict[str, str] = {
    "RUNTIME": "t", "MEASTIME": "t", "TRAVVEL": "vx", "LONGVEL": "vx", "ROTSPEED": "omega", "ROTSPEED_": "omega",
    "SLIPANGL": "alpha", "INCLANGL": "gamma", "LONGSLIP": "kappa", "INFLPRES": "p",
    "FXW": "fx", "FYW": "fy", "FZW": "fz", "MXW": "mx", "MYW": "my", "MZW": "mz",
    "RADLOAD": "rl", "RADEFF": "re",
}
"""TYDEX 1.3 channel (W-axis, ISO-like) -> Dataset channel. Other channels are listed in a note and skipped."""

TYDEX_SECTION = re.compile(r"^\*\*(\w+)")


def read_tydex(path: PathLike) -> Dataset:
    """Read a TYDEX 1.3 measurement file (.tdx).

    **MEASURCHANNELS lines give name, description, unit and conversion factor (the file's number times the
    factor is the value in that unit); **MEASURDATA rows hold one number per channel. W-axis channels
    (FXW, FYW, FZW, MXW, MYW, MZW, SLIPANGL, INCLANGL, LONGSLIP, ...) are ISO-W already; their units are
    converted to SI and a unit tyrekit does not know is refused with the channel named. A channel such as
    INFLPRES missing from the data but given under **CONSTANTS is filled with that constant.
    """
    name = os.fspath(path)
    sections: Dict[str, List[Tuple[int, str]]] = {}
    current = ""
    with open(name, newline="") as f:
        for number, line in enumerate(f, start=1):
            text = line.rstrip("\r\n")
            match = TYDEX_SECTION.match(text)
            if match:
                current = match.group(1).upper()
                sections.setdefault(current, [])
            elif current and text.strip() and not text.lstrip().startswith("!"):
                sections[current].append((number, text))
    for required in ("MEASURCHANNELS", "MEASURDATA"):
        if required not in sections:
            raise DataError(f"{name}: no **{required} section (is this a TYDEX file?)")
    channel_rows = [_tydex_channel(name, number, text) for number, text in sections["MEASURCHANNELS"]]
    rows = []
    for number, text in sections["MEASURDATA"]:
        try:
            values = [float(v) for v in text.split()]
        except ValueError:
            raise DataError(f"{name}:{number}: **MEASURDATA row is not all numbers") from None
        if len(values) != len(channel_rows):
            raise DataError(f"{name}:{number}: {len(values)} values for {len(channel_rows)} channels")
        rows.append(values)
    table = np.array(rows, dtype=np.float64).reshape(len(rows), len(channel_rows))
    out: Dict[str, Array] = {}
    skipped = []
    for j, (key, unit, factor, number) in enumerate(channel_rows):
        channel = TYDEX_CHANNELS.get(key)
        if channel is None:
            skipped.append(key)
            continue
        out[channel] = to_si(table[:, j] * factor, unit, KIND_OF_CHANNEL[channel], f"{name}:{number}: {key}")
    for key, unit, value, number in (_tydex_channel(name, n, t) for n, t in sections.get("CONSTANTS", [])):
        channel = TYDEX_CHANNELS.get(key)
        if channel is not None and channel not in out and math.isfinite(value):
            out[channel] = to_si(np.full(len(table), value), unit, KIND_OF_CHANNEL[channel],
                                 f"{name}:{number}: {key}")
    if "fz" not in out:
        raise DataError(f"{name}: no FZW channel (W-axis normal force)")
    notes = (f"{name}: TYDEX W-axis channels, ISO-W already",)
    if skipped:
        notes += (f"{name}: channels not used: {', '.join(skipped)}",)
    file_names = {channel: key for key, channel in TYDEX_CHANNELS.items()}
    refused = _screen(name, out, file_names)
    return Dataset(out, name, notes, refused=refused)


def _tydex_channel(path: str, number: int, text: str) -> Tuple[str, str, float, int]:
    """(name, unit, factor-or-value, line) of a TYDEX header line ``NAME description unit value``.

    The unit is the field before the last; a line whose description ends without a unit has none ("-").
    A non-numeric last field (a text constant) gives NaN.
    """
    fields_ = text.split()
    key = fields_[0].upper()
    try:
        value = float(fields_[-1]) if len(fields_) > 1 else float("nan")
    except ValueError:
        return key, "-", float("nan"), number
    unit = fields_[-2] if len(fields_) > 2 else "-"
    if TYDEX_CHANNELS.get(key) == "kappa" and not _is_unit_of(unit, "ratio"):
        unit = "-"
    return key, unit, value, number


def _is_unit_of(unit: str, kind: str) -> bool:
    key = unit.strip().lower()
    return key in UNIT_FACTORS[kind] or key.replace(" ", "") in UNIT_FACTORS[kind]


# --- CSV ------------------------------------------------------------------------------------------------------

ColumnMap = Mapping[str, Union[str, Tuple[str, float]]]
"""Dataset channel -> CSV column, or (CSV column, factor): the SI value is factor x the file's value."""


def read_csv(path: PathLike, column_map: Optional[ColumnMap] = None, *, delimiter: str = ",") -> Dataset:
    """Read measurements from a CSV file with a header line.

    ``column_map`` maps Dataset channels (:data:`CHANNELS`) to CSV columns, each optionally with a factor to
    SI and ISO-W (a negative factor flips a sign; e.g. ``{"fz": ("FZ", -1.0), "alpha": ("SA", -math.pi/180)}``
    for SAE-axis data in N and degrees). Without a map, columns named like Dataset channels (any case) are
    read as ISO-W SI values.
    """
    name = os.fspath(path)
    with open(name, newline="") as f:
        reader = csv.reader(f, delimiter=delimiter)
        header = next(reader, None)
        if header is None:
            raise DataError(f"{name}: empty file; expected a header line")
        header = [h.strip() for h in header]
        rows = []
        for row in reader:
            if not any(cell.strip() for cell in row):
                continue
            if len(row) != len(header):
                raise DataError(f"{name}:{reader.line_num}: {len(row)} fields, the header names {len(header)}")
            try:
                rows.append([float(cell) if cell.strip() else float("nan") for cell in row])
            except ValueError:
                raise DataError(f"{name}:{reader.line_num}: a field is not a number") from None
    table = np.array(rows, dtype=np.float64).reshape(len(rows), len(header))
    lower = {h.lower(): j for j, h in enumerate(header)}
    if column_map is None:
        column_map = {h.lower(): h for h in header if h.lower() in CHANNELS}
    out: Dict[str, Array] = {}
    for channel, spec in column_map.items():
        if channel not in CHANNELS:
            raise DataError(f"{name}: column map names unknown channel {channel!r}; known: {', '.join(CHANNELS)}")
        column, factor = (spec, 1.0) if isinstance(spec, str) else spec
        j = lower.get(column.strip().lower())
        if j is None:
            raise DataError(f"{name}:1: no column {column!r} (for channel {channel}); header: {', '.join(header)}")
        out[channel] = table[:, j] * float(factor)
    if "fz" not in out:
        raise DataError(f"{name}: no normal load: map a column to channel 'fz' (ISO-W, > 0 loaded)")
    notes = (f"{name}: CSV columns {', '.join(f'{k}<-{v}' for k, v in column_map.items())}",)
    refused = _screen(name, out, {k: v if isinstance(v, str) else v[0] for k, v in column_map.items()})
    return Dataset(out, name, notes, refused=refused)


READERS = {".mat": read_ttc_mat, ".dat": read_ttc_dat, ".tdx": read_tydex, ".csv": read_csv}
"""Reader per file suffix (lower case), used by :func:`read_measurements`."""


def read_measurements(path: PathLike, *, slip: str = "SL") -> Dataset:
    """Read a measurement file with the reader its suffix names: .mat and .dat (Calspan TTC; ``slip`` the slip
    ratio read as kappa, see :func:`read_ttc_dat`), .tdx (TYDEX), .csv (columns named like Dataset channels,
    ISO-W SI)."""
    suffix = os.path.splitext(os.fspath(path))[1].lower()
    reader = READERS.get(suffix)
    if reader is None:
        raise DataError(f"{os.fspath(path)}: unknown measurement file type {suffix!r}; known: {', '.join(READERS)}")
    if reader in (read_ttc_mat, read_ttc_dat):
        return reader(path, slip=slip)
    return reader(path)


def read_many(paths: Iterable[PathLike], *, slip: str = "SL") -> Dataset:
    """Read every file with :func:`read_measurements` and join them with :meth:`Dataset.concat`."""
    return Dataset.concat([read_measurements(p, slip=slip) for p in paths])
