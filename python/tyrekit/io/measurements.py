"""Measured data from CSV, and reading any measurement file by its suffix.

:func:`read_csv` (and its parse twin :func:`parse_csv`) read a CSV table through the one CSV reader
(:mod:`tyrekit.io.table`) into a :class:`tyrekit.io.Dataset`; :func:`read_measurements` picks the reader of a
file by its suffix (:data:`READERS`) and :func:`read_many` joins several files.
"""

from __future__ import annotations

import math
import os
from typing import Callable, Dict, Iterable, Mapping, Optional, Tuple, Union

from tyrekit.io.dataset import Array, Dataset, PathLike, screen
from tyrekit.io.errors import DataError
from tyrekit.io.table import parse_table
from tyrekit.io.text import read_text
from tyrekit.io.ttc import read_ttc_dat, read_ttc_mat
from tyrekit.io.tydex import read_tydex
from tyrekit.io.units import CHANNELS

ColumnMap = Mapping[str, Union[str, Tuple[str, float]]]
"""Dataset channel -> CSV column, or (CSV column, factor): the SI value is factor x the file's value."""


def read_csv(path: PathLike, column_map: Optional[ColumnMap] = None, *, delimiter: str = ",") -> Dataset:
    """Read measurements from a CSV file with a header line.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    column_map : ColumnMap, optional
        Dataset channels (:data:`tyrekit.io.CHANNELS`) to CSV columns, each optionally with a factor to SI and
        ISO-W (a negative factor flips a sign; e.g. ``{"fz": ("FZ", -1.0), "alpha": ("SA", -math.pi/180)}`` for
        SAE-axis data in N and degrees). Default: columns named like Dataset channels (any case), read as
        ISO-W SI values.
    delimiter : str
        The field separator.

    Returns
    -------
    Dataset
        The mapped channels; empty fields are NaN.

    Raises
    ------
    OSError
        If the file cannot be read.
    DataError
        Naming the file (and line): binary data, an empty file, a malformed row, a map naming an unknown channel or a
        missing column, or no normal load.

    Warns
    -----
    DecodingWarning
        For a file that is not UTF-8, read as cp1252 (docs/inputs-and-limits.md#reading-files).
    """
    name = os.fspath(path)
    return parse_csv(read_text(name), name, column_map, delimiter=delimiter)


def parse_csv(
    text: str, source: str = "<string>", column_map: Optional[ColumnMap] = None, *, delimiter: str = ","
) -> Dataset:
    """Parse CSV text of measurements; :func:`read_csv` of text.

    Parameters
    ----------
    text : str
        The CSV text.
    source : str
        What the text is, in messages and notes.
    column_map : ColumnMap, optional
        Dataset channels to CSV columns (see :func:`read_csv`).
    delimiter : str
        The field separator.

    Returns
    -------
    Dataset
        The mapped channels; empty fields are NaN.

    Raises
    ------
    DataError
        As :func:`read_csv`.
    """
    table = parse_table(text, source, delimiter=delimiter, blank=math.nan)
    header = table.header
    lower = {h.lower(): j for j, h in enumerate(header)}
    if column_map is None:
        column_map = {h.lower(): h for h in header if h.lower() in CHANNELS}
    out: Dict[str, Array] = {}
    for channel, spec in column_map.items():
        if channel not in CHANNELS:
            raise DataError(f"{source}: column map names unknown channel {channel!r}; known: {', '.join(CHANNELS)}")
        column, factor = (spec, 1.0) if isinstance(spec, str) else spec
        j = lower.get(column.strip().lower())
        if j is None:
            raise DataError(f"{source}:1: no column {column!r} (for channel {channel}); header: {', '.join(header)}")
        out[channel] = table.values[:, j] * float(factor)
    if "fz" not in out:
        raise DataError(f"{source}: no normal load: map a column to channel 'fz' (ISO-W, > 0 loaded)")
    notes = (f"{source}: CSV columns {', '.join(f'{k}<-{v}' for k, v in column_map.items())}",)
    refused = screen(source, out, {k: v if isinstance(v, str) else v[0] for k, v in column_map.items()})
    return Dataset(out, source, notes, refused=refused)


READERS: Dict[str, Callable[..., Dataset]] = {
    ".mat": read_ttc_mat,
    ".dat": read_ttc_dat,
    ".tdx": read_tydex,
    ".csv": read_csv,
}
"""Reader per file suffix (lower case), used by :func:`read_measurements`."""


def read_measurements(path: PathLike, *, slip: str = "SL") -> Dataset:
    """Read a measurement file with the reader its suffix names (:data:`READERS`).

    Parameters
    ----------
    path : str or os.PathLike
        A .mat or .dat file (Calspan TTC), .tdx (TYDEX) or .csv (columns named like Dataset channels, ISO-W SI).
    slip : str
        For TTC files, the slip ratio read as kappa (see :func:`tyrekit.io.read_ttc_dat`).

    Returns
    -------
    Dataset
        The file's channels in ISO-W axes and SI units.

    Raises
    ------
    OSError
        If the file cannot be read.
    DataError
        For an unknown suffix, or what the reader refuses.
    """
    suffix = os.path.splitext(os.fspath(path))[1].lower()
    reader = READERS.get(suffix)
    if reader is None:
        raise DataError(f"{os.fspath(path)}: unknown measurement file type {suffix!r}; known: {', '.join(READERS)}")
    if reader in (read_ttc_mat, read_ttc_dat):
        return reader(path, slip=slip)
    return reader(path)


def read_many(paths: Iterable[PathLike], *, slip: str = "SL") -> Dataset:
    """Read every file with :func:`read_measurements` and join them with :meth:`Dataset.concat`.

    Parameters
    ----------
    paths : iterable of str or os.PathLike
        The files.
    slip : str
        For TTC files, the slip ratio read as kappa.

    Returns
    -------
    Dataset
        The samples of every file, one after the other (the ``file`` channel says which).

    Raises
    ------
    OSError
        If a file cannot be read.
    DataError
        For no files, or what a reader refuses.
    """
    return Dataset.concat([read_measurements(p, slip=slip) for p in paths])
