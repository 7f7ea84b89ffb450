"""The error of tyrekit's readers of measured data, and the warning of a file read in a fallback encoding."""

from __future__ import annotations


class DataError(ValueError):
    """A data file that cannot be read or converted; the message names the file (and line, or channel)."""


class DecodingWarning(UserWarning):
    """A text file that is not UTF-8, read in a fallback encoding (docs/inputs-and-limits.md#reading-files)."""
