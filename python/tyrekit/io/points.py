"""Points to evaluate, from CSV: the input file of ``tyrekit eval``.

A header line names the columns, any of :data:`INPUTS` in any order and case (``fz`` required), then one point
per line, SI units (:data:`tyrekit.io.CHANNELS`).
"""

from __future__ import annotations

import os
from typing import Union

from tyrekit._arrays import INPUTS as INPUTS  # re-exported: the columns a points file may have
from tyrekit.io.errors import DataError
from tyrekit.io.table import Table, parse_table
from tyrekit.io.text import read_text

PathLike = Union[str, "os.PathLike[str]"]


def read_points(path: PathLike) -> Table:
    """Read a CSV file of points to evaluate.

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    Table
        Its columns, named in lower case.

    Raises
    ------
    OSError
        If the file cannot be read.
    DataError
        For binary data, a column that is not an input, a repeated column, no ``fz`` column, or a malformed row
        (naming the line).

    Warns
    -----
    DecodingWarning
        For a file that is not UTF-8, read as cp1252 (docs/inputs-and-limits.md#reading-files).
    """
    name = os.fspath(path)
    return parse_points(read_text(name), name)


def parse_points(text: str, source: str = "<string>") -> Table:
    """Parse CSV text of points to evaluate; :func:`read_points` of text.

    Parameters
    ----------
    text : str
        The CSV text.
    source : str
        What the text is, in messages.

    Returns
    -------
    Table
        Its columns, named in lower case.

    Raises
    ------
    DataError
        For a column that is not an input, a repeated column, no ``fz`` column, or a malformed row (naming the
        line).
    """
    table = parse_table(text, source)
    names = tuple(h.lower() for h in table.header)
    for name in names:
        if name not in INPUTS:
            raise DataError(f"{source}:1: unknown column {name!r}; known columns: {', '.join(INPUTS)}")
        if names.count(name) > 1:
            raise DataError(f"{source}:1: column {name!r} appears more than once")
    if "fz" not in names:
        raise DataError(f"{source}:1: no fz column (normal load [N] is required)")
    return Table(source, names, table.values)
