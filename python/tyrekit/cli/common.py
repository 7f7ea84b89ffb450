"""What every command shares: the one error type, how a mistake is reported, what a command module adds to.

A command module (``tyrekit.cli.evaluate``, ``.info``, ...) has ``add_parser(commands)``, which adds its
subcommand to :class:`Commands` with ``run`` as its default, and ``run(args)``, which returns the exit status.
A command raises :class:`UserError` for a mistake in its own arguments; :func:`tyrekit.cli.main.main` reports it,
like the library's errors of bad input (:class:`tyrekit.TirError`, :class:`tyrekit.io.DataError` and other
ValueErrors, OSError), as one line ``tyrekit: error: ...`` on stderr with exit status :data:`EXIT_USER_ERROR`.
"""

from __future__ import annotations

import argparse
import math
from typing import Any, Callable, Protocol, TypeVar

PROG = "tyrekit"
"""The command's name, which starts every message."""
EXIT_USER_ERROR = 2
"""Exit status of a user mistake (argparse's own)."""


class UserError(Exception):
    """A mistake in the command's input; reported as one line, exit status 2."""


def one_line(e: BaseException) -> str:
    """The message of ``e`` on one line (its type name if it has none).

    Parameters
    ----------
    e : BaseException
        The error.

    Returns
    -------
    str
        Its text with every run of white space one blank.
    """
    return " ".join(str(e).split()) or type(e).__name__


Number = TypeVar("Number", int, float)


def at_least(kind: Callable[[str], Number], minimum: Number) -> Callable[[str], Number]:
    """An argparse ``type`` of the numbers of ``kind`` that are finite and at least ``minimum``.

    Parameters
    ----------
    kind : int or float
        The type of the number.
    minimum : int or float
        The smallest value accepted.

    Returns
    -------
    callable
        The converter: a text to its number, :class:`argparse.ArgumentTypeError` (one line, through
        :class:`tyrekit.cli.main.Parser`) for a text that is no such number, NaN, infinity or less than ``minimum``.
    """

    def number(text: str) -> Number:
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        if not (math.isfinite(value) and value >= minimum):
            raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number of at least {minimum}")
        return value

    return number


class Commands(Protocol):
    """The subcommands of the ``tyrekit`` parser, as ``ArgumentParser.add_subparsers`` returns them."""

    def add_parser(self, name: str, **kwargs: Any) -> argparse.ArgumentParser:
        """Add the subcommand ``name``; the keyword arguments are those of :class:`argparse.ArgumentParser`.

        Parameters
        ----------
        name : str
            The subcommand.
        **kwargs : Any
            Arguments of :class:`argparse.ArgumentParser` (``help``, ``description``, ``epilog``, ...).

        Returns
        -------
        argparse.ArgumentParser
            The parser of the subcommand.
        """
        ...
