"""TYDEX 1.3 measurement files (.tdx): :func:`read_tydex` and its parse twin :func:`parse_tydex`.

TYDEX W-axis channels are already ISO-W; only their units and conversion factors are applied.
"""

from __future__ import annotations

import math
import os
import re
from typing import Dict, List, Tuple

import numpy as np

from tyrekit.io.dataset import Array, Dataset, PathLike, screen
from tyrekit.io.errors import DataError
from tyrekit.io.text import read_text
from tyrekit.io.units import KIND_OF_CHANNEL, is_unit_of, to_si

TYDEX_CHANNELS: Dict[str, str] = {
    "RUNTIME": "t",
    "MEASTIME": "t",
    "TRAVVEL": "vx",
    "LONGVEL": "vx",
    "ROTSPEED": "omega",
    "ROTSPEED_": "omega",
    "SLIPANGL": "alpha",
    "INCLANGL": "gamma",
    "LONGSLIP": "kappa",
    "INFLPRES": "p",
    "FXW": "fx",
    "FYW": "fy",
    "FZW": "fz",
    "MXW": "mx",
    "MYW": "my",
    "MZW": "mz",
    "RADLOAD": "rl",
    "RADEFF": "re",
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

    Parameters
    ----------
    path : str or os.PathLike
        The .tdx file.

    Returns
    -------
    Dataset
        The channels of :data:`TYDEX_CHANNELS` in SI units.

    Raises
    ------
    OSError
        If the file cannot be read.
    DataError
        Naming the file (and line): binary data, no **MEASURCHANNELS or **MEASURDATA section, a row that is not
        all numbers or has the wrong count, no FZW channel, or a unit that is not known.

    Warns
    -----
    DecodingWarning
        For a file that is not UTF-8, read as cp1252 (docs/inputs-and-limits.md#reading-files).
    """
    name = os.fspath(path)
    return parse_tydex(read_text(name), name)


def parse_tydex(text: str, source: str = "<string>") -> Dataset:
    """Parse the text of a TYDEX 1.3 measurement file; :func:`read_tydex` of text.

    Parameters
    ----------
    text : str
        The file's text.
    source : str
        What the text is, in messages and notes.

    Returns
    -------
    Dataset
        The channels of :data:`TYDEX_CHANNELS` in SI units.

    Raises
    ------
    DataError
        As :func:`read_tydex`.
    """
    name = source
    sections: Dict[str, List[Tuple[int, str]]] = {}
    current = ""
    for number, line in enumerate(text.splitlines(), start=1):
        match = TYDEX_SECTION.match(line)
        if match:
            current = match.group(1).upper()
            sections.setdefault(current, [])
        elif current and line.strip() and not line.lstrip().startswith("!"):
            sections[current].append((number, line))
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
            out[channel] = to_si(np.full(len(table), value), unit, KIND_OF_CHANNEL[channel], f"{name}:{number}: {key}")
    if "fz" not in out:
        raise DataError(f"{name}: no FZW channel (W-axis normal force)")
    notes: Tuple[str, ...] = (f"{name}: TYDEX W-axis channels, ISO-W already",)
    if skipped:
        notes += (f"{name}: channels not used: {', '.join(skipped)}",)
    file_names = {channel: key for key, channel in TYDEX_CHANNELS.items()}
    refused = screen(name, out, file_names)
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
    if TYDEX_CHANNELS.get(key) == "kappa" and not is_unit_of(unit, "ratio"):
        unit = "-"
    return key, unit, value, number
