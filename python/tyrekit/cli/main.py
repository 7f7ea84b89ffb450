"""The ``tyrekit`` command: its parser, built from the command modules, and :func:`main`."""

from __future__ import annotations

import argparse
import sys
import warnings
from typing import NoReturn, Optional, Sequence, TextIO, Type, Union

from tyrekit._core import TirError
from tyrekit.cli import curve, datasheet, demo, evaluate, example_data, fit, fit_many, fmu, info, plot, studio
from tyrekit.cli.common import EXIT_USER_ERROR, PROG, UserError, one_line

COMMANDS = (evaluate, info, datasheet, plot, demo, example_data, fit, fit_many, curve, fmu, studio)
"""The command modules, in the order of ``tyrekit --help``."""

EPILOG = """\
examples:
  tyrekit demo
  tyrekit info examples/MagicFormula61_Parameters.tir
  tyrekit eval examples/MagicFormula61_Parameters.tir --input examples/points.csv --output out.csv
  tyrekit datasheet examples/MagicFormula61_Parameters.tir -o sheet.pdf
"""


class Parser(argparse.ArgumentParser):
    """An argument parser whose mistakes are :class:`UserError` (argparse prints its usage and exits), so that
    :func:`main` reports them like every other mistake: one line, exit status 2."""

    def error(self, message: str) -> NoReturn:
        """Raise the mistake in the arguments.

        Parameters
        ----------
        message : str
            What argparse found wrong.

        Raises
        ------
        UserError
            Always, with the message and where the usage is.
        """
        raise UserError(f"{message} (see {self.prog} --help)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``tyrekit`` command, with a subcommand per module of :data:`COMMANDS`.

    Returns
    -------
    argparse.ArgumentParser
        The parser; the parsed arguments' ``run`` runs the command.
    """
    parser = Parser(
        prog=PROG,
        description="Magic Formula tyre models: evaluate, summarise and plot .tir property files.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for command in COMMANDS:
        command.add_parser(commands)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the command line.

    The only entry of the package that prints or exits: a user mistake (:class:`UserError`, a mistake in the
    arguments, a property file or data file that cannot be read, another ValueError or OSError) is one line
    ``tyrekit: error: ...`` on stderr and exit status 2, and a warning of the library one line
    ``tyrekit: warning: ...`` (docs/inputs-and-limits.md#command-errors).

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments; default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status.
    """
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            args = build_parser().parse_args(argv)
            return int(args.run(args))
    except BrokenPipeError:
        # The reader of our output went away (e.g. `tyrekit info x.tir | head`): not an error of ours.
        sys.stderr.close()
        return 0
    except (UserError, TirError, OSError, ValueError) as e:
        print(f"{PROG}: error: {one_line(e)}", file=sys.stderr)
        return EXIT_USER_ERROR


def _show_warning(
    message: Union[Warning, str],
    category: Type[Warning],
    filename: str,
    lineno: int,
    file: Optional[TextIO] = None,
    line: Optional[str] = None,
) -> None:
    """:func:`warnings.showwarning` of the command line: the warning's text on one line of stderr."""
    print(f"{PROG}: warning: {' '.join(str(message).split())}", file=sys.stderr)
