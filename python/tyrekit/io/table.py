"""The one CSV reader of tyrekit: a header line naming the columns, then one row of numbers per line.

:func:`parse_table` reads text, :func:`read_table` a file; both give a :class:`Table`. A well-formed table is
read by numpy in one go; otherwise a careful pass names the first bad line (``file:line: ...``) in a
:class:`tyrekit.io.DataError`. The readers of evaluation points (:mod:`tyrekit.io.points`) and of measured
CSV files (:mod:`tyrekit.io.measurements`) are built on it.
"""

from __future__ import annotations

import csv
import io
import os
import warnings
from dataclasses import dataclass
from typing import List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from tyrekit.io.errors import DataError
from tyrekit.io.text import read_text

Array = npt.NDArray[np.float64]
PathLike = Union[str, "os.PathLike[str]"]


@dataclass(frozen=True, eq=False)
class Table:
    """The columns of a CSV file: their names as the header gives them, and the values."""

    source: str
    """Where the table came from (a file name, or the ``source`` given to :func:`parse_table`)."""
    header: Tuple[str, ...]
    """The column names, stripped of surrounding blanks."""
    values: Array
    """(rows, columns) float64 values."""


def read_table(path: PathLike, *, delimiter: str = ",", blank: Optional[float] = None) -> Table:
    """Read a CSV file of numbers with a header line.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    delimiter : str
        The field separator.
    blank : float, optional
        The value of an empty field (e.g. NaN); None makes an empty field an error.

    Returns
    -------
    Table
        The header and the values.

    Raises
    ------
    OSError
        If the file cannot be read.
    DataError
        For binary data, an empty file, a row with a different number of fields than the header, or a field that
        is not a number, naming the file and line.

    Warns
    -----
    DecodingWarning
        For a file that is not UTF-8, read as cp1252 (docs/inputs-and-limits.md#reading-files).
    """
    name = os.fspath(path)
    return parse_table(read_text(name), name, delimiter=delimiter, blank=blank)


def parse_table(text: str, source: str = "<string>", *, delimiter: str = ",", blank: Optional[float] = None) -> Table:
    """Parse CSV text of numbers with a header line; :func:`read_table` of text.

    Parameters
    ----------
    text : str
        The CSV text.
    source : str
        What the text is, in messages.
    delimiter : str
        The field separator.
    blank : float, optional
        The value of an empty field (e.g. NaN); None makes an empty field an error.

    Returns
    -------
    Table
        The header and the values.

    Raises
    ------
    DataError
        For empty text, a row with a different number of fields than the header, or a field that is not a
        number, naming the source and line.
    """
    stream = io.StringIO(text, newline="")
    reader = csv.reader(stream, delimiter=delimiter)
    try:
        first = next(reader, None)
        if first is None:
            raise DataError(f"{source}: empty file; expected a header line naming the columns")
        header = tuple(h.strip() for h in first)
        try:  # the quick reader; the careful one below says which line is wrong
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # "input contained no data": a header alone is a table
                values = np.loadtxt(stream, delimiter=delimiter, dtype=np.float64, ndmin=2)
            if values.size == 0 or values.shape[1] == len(header):
                return Table(source, header, values.reshape(-1, len(header)))
        except ValueError:
            pass
        stream.seek(0)
        reader = csv.reader(stream, delimiter=delimiter)
        next(reader)
        rows: List[List[float]] = []
        for row in reader:
            if any(cell.strip() for cell in row):
                rows.append(_numbers(source, reader.line_num, header, row, blank))
    except csv.Error as e:
        raise DataError(f"{source}:{reader.line_num}: {e}") from e
    return Table(source, header, np.array(rows, dtype=np.float64).reshape(len(rows), len(header)))


def _numbers(source: str, line: int, header: Tuple[str, ...], row: List[str], blank: Optional[float]) -> List[float]:
    """The numbers of one row; DataError naming the line and column of the first field that is not one."""
    if len(row) != len(header):
        raise DataError(f"{source}:{line}: {len(row)} fields, but the header names {len(header)} columns")
    values = []
    for name, cell in zip(header, row):
        if blank is not None and not cell.strip():
            values.append(blank)
            continue
        try:
            values.append(float(cell))
        except ValueError:
            raise DataError(f"{source}:{line}: column {name}: not a number: {cell.strip()!r}") from None
    return values
