"""The one text decoder of the readers of measured data, points and manifests (docs/inputs-and-limits.md#reading-files).

A file is read as bytes and decoded as UTF-8, a leading byte-order mark (what spreadsheets write) dropped. A file
that is not UTF-8 is decoded as cp1252, the Windows code page rig software writes its degree signs and micro
signs in (Latin-1 where cp1252 leaves a byte undefined), with a :class:`tyrekit.io.DecodingWarning` naming the
file and the line of the first byte that is not UTF-8. A NUL byte never occurs in text: such a file is refused
as binary.
"""

from __future__ import annotations

import os
import warnings
from typing import Union

from tyrekit.io.errors import DataError, DecodingWarning

PathLike = Union[str, "os.PathLike[str]"]

FALLBACK = "cp1252"
"""The encoding of a file that is not UTF-8."""
UTF16_BOMS = (b"\xff\xfe", b"\xfe\xff")
"""The byte-order marks of UTF-16 text (a spreadsheet's "Unicode text"), which is not read."""


def read_text(path: PathLike) -> str:
    """The text of a file, decoded as :func:`decode` does.

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    str
        Its text, line ends as in the file.

    Raises
    ------
    OSError
        If the file cannot be read (FileNotFoundError, IsADirectoryError, PermissionError, ...).
    DataError
        For binary data, naming the file.
    """
    name = os.fspath(path)
    with open(name, "rb") as f:
        return decode(f.read(), name)


def decode(data: bytes, source: str) -> str:
    """The text of a file's bytes: UTF-8 without its byte-order mark, else :data:`FALLBACK` with a warning.

    Parameters
    ----------
    data : bytes
        The file's contents.
    source : str
        What the bytes are, in the message and the warning.

    Returns
    -------
    str
        The text.

    Raises
    ------
    DataError
        For binary data (a NUL byte), naming the source and the byte.

    Warns
    -----
    DecodingWarning
        If the bytes are not UTF-8, naming the source, the line and the byte.
    """
    nul = data.find(b"\0")
    if nul >= 0:
        hint = "; UTF-16 text: save it as UTF-8" if data.startswith(UTF16_BOMS) else ""
        raise DataError(f"{source}: binary data (a NUL byte at byte {nul}), not text{hint}")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        bad = e.start
    try:
        text, encoding = data.decode(FALLBACK), FALLBACK
    except UnicodeDecodeError:
        text, encoding = data.decode("latin-1"), "latin-1"
    line = data.count(b"\n", 0, bad) + 1
    warnings.warn(
        f"{source}:{line}: not UTF-8 (byte 0x{data[bad]:02x}); read as {encoding}", DecodingWarning, stacklevel=2
    )
    return text
