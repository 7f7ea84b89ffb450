"""The error of tyrekit's readers of measured data, and their warnings: a file read in a fallback encoding, data
lost or dropped."""

from __future__ import annotations


class DataError(ValueError):
    """A data file that cannot be read or converted; the message names the file (and line, or channel)."""


class DecodingWarning(UserWarning):
    """A text file that is not UTF-8, read in a fallback encoding (docs/inputs-and-limits.md#reading-files)."""


class DataWarning(UserWarning):
    """Data a user gave that tyrekit left out or could not use (a channel dropped in a join, samples dropped by
    conditioning, a stage without its data); the message says what and why."""
