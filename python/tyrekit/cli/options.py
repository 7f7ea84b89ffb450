"""The evaluation flags of the commands, built from the fields of :class:`tyrekit.Options` in one place.

Every field becomes a flag named after it (``slip_angle`` -> ``--slip-angle``): a text field takes one of its
valid values, a number field (a count: ``--threads``) a whole number of at least 1, and a true/false field is a
switch, ``--no-NAME`` for one that is on by default (``--no-limits``), ``--NAME`` for one that is off
(``--turn-slip``). The help is the field's text.
"""

from __future__ import annotations

import argparse
import dataclasses
import typing

from tyrekit.cli.common import at_least
from tyrekit.options import OPTION_FIELDS, Options


def add_option_flags(parser: argparse.ArgumentParser) -> None:
    """Add a flag for every field of :class:`tyrekit.Options` to ``parser``, in an "evaluation options" group.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of a command that evaluates tyres.
    """
    group = parser.add_argument_group("evaluation options (tyrekit.Options)")
    hints = typing.get_type_hints(Options)
    for f in dataclasses.fields(Options):
        flag = "--" + f.name.replace("_", "-")
        text: str = f.metadata["help"]
        kind = next(t for t in typing.get_args(hints[f.name]) or (hints[f.name],) if t is not type(None))
        if kind is bool:
            group.add_argument(
                f"--no-{flag[2:]}" if f.default else flag,
                dest=f.name,
                default=f.default,
                action="store_false" if f.default else "store_true",
                help=f"switch {'off' if f.default else 'on'}: {text}",
            )
        elif f.metadata["choices"]:
            group.add_argument(
                flag,
                dest=f.name,
                default=f.default,
                choices=f.metadata["choices"],
                help=f"{text} (default {f.default})",
            )
        else:  # a count (threads): a whole number of at least 1
            group.add_argument(
                flag, dest=f.name, default=f.default, type=at_least(kind, 1), metavar=f.name.upper(), help=text
            )


def options_of(args: argparse.Namespace) -> Options:
    """The :class:`tyrekit.Options` the flags of :func:`add_option_flags` give.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of a command whose parser has the flags.

    Returns
    -------
    Options
        The options, checked.
    """
    return Options(**{name: getattr(args, name) for name in OPTION_FIELDS})
