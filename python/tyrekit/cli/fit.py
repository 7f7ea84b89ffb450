"""``tyrekit fit``: fit a .tir to measured data, with a quality report (needs scipy).

Prints per-stage progress to stderr and the report table to stdout; mistakes in the arguments raise
:class:`tyrekit.cli.common.UserError`, those in the data the library's errors (DataError, FitError, TirError).
:func:`add_fit_options` and :func:`fit_settings` are the options ``tyrekit fit-many`` shares.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import os
import sys
import time
import warnings
from typing import Any, Callable, Dict, Iterator, List, Tuple, Union

from tyrekit.cli.common import PROG, Commands, UserError, at_least
from tyrekit.fit.fitter import Progress, compare, fit, load_files
from tyrekit.fit.settings import Conditioning, FitSettings
from tyrekit.io.tir import read_tir
from tyrekit.views.fit_report import write_pdf

FIT_EPILOG = """\
data files: Calspan TTC run files (.dat ASCII with name and unit lines, .mat MAT v5), TYDEX 1.3 (.tdx),
  or CSV (.csv) with columns named like tyrekit channels (fz, kappa, alpha, gamma, p, vx, fx, fy, mz, mx, my;
  ISO-W axes, SI units). Axes, signs and units are converted at reading; several files are joined.
conditioning: samples are labelled with their nominal load, camber, pressure and speed; samples off every
  level, within --settle seconds of a change, or in the warm-up (--warmup seconds, --warmup-blocks blocks)
  are dropped; --downsample N keeps every N-th.
stages (fitted in this order): fx0 fy0 mz0 fx fy mz, then all of those together (the refinement; without it,
  --no-refine, mz0 again), mx my; a stage without data for it is skipped.

example:
  tyrekit fit B1654run21.dat B1654run41.dat -o fitted.tir --report report.pdf
  tyrekit fit run.tdx -o fitted.tir --stages fy0,mz0 --start start.tir --fix PKY3,PKY5 --loss soft_l1
"""


def add_parser(commands: Commands) -> None:
    """Add ``fit`` to the subcommands of the ``tyrekit`` parser.

    Parameters
    ----------
    commands : Commands
        The subcommands.
    """
    fit = commands.add_parser(
        "fit",
        help="fit Magic Formula parameters to measured data and write a .tir",
        description="Read measured tyre data, condition it, fit the Magic Formula stage by stage and write the "
        "fitted .tir (read back to check the round trip), with a quality report.",
        epilog=FIT_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    fit.add_argument("data", metavar="DATA", nargs="+", help="measurement files (.dat, .mat, .tdx, .csv)")
    fit.add_argument("--output", "-o", required=True, metavar="TIR", help="where to write the fitted .tir")
    fit.add_argument("--report", metavar="PDF", help="write the report and figures to this PDF")
    fit.add_argument("--start", metavar="TIR", help="start from this .tir (default: defaults sized from the data)")
    fit.add_argument(
        "--compare",
        metavar="TIR",
        action="append",
        default=[],
        help="measure this .tir on the same samples and show its RMS and R^2 beside the fitted file's (repeatable)",
    )
    add_fit_options(fit)
    fit.set_defaults(run=run)


def add_fit_options(parser: argparse.ArgumentParser) -> None:
    """Add the options that say how data are read, conditioned and fitted (:func:`fit_settings` reads them).

    A flag for every field of :class:`tyrekit.fit.FitSettings` and :class:`tyrekit.fit.Conditioning` that has one
    in its metadata, with the field's default (docs/fitting.md); then ``--no-condition`` and ``--slip``, which say
    how files are read. ``tyrekit fit`` and ``tyrekit fit-many`` take them.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The parser of the command.
    """
    for settings in (FitSettings(), Conditioning()):
        for f in dataclasses.fields(settings):
            if "flag" not in f.metadata:
                continue
            flag, text, metavar, least = (f.metadata[k] for k in ("flag", "help", "metavar", "least"))
            default = getattr(settings, f.name)
            if isinstance(default, bool):
                action = "store_false" if default else "store_true"
                parser.add_argument(flag, dest=f.name, action=action, default=default, help=text)
            elif isinstance(default, tuple):
                parser.add_argument(flag, dest=f.name, default=",".join(default), metavar=metavar, help=text)
            elif "choices" in f.metadata:
                choices = f.metadata["choices"]
                parser.add_argument(
                    flag, dest=f.name, choices=choices, default=default, help=f"{text} (default {default})"
                )
            elif default is None:
                parser.add_argument(flag, dest=f.name, metavar=metavar, help=text)
            else:
                parser.add_argument(
                    flag,
                    dest=f.name,
                    type=at_least(type(default), least),
                    default=default,
                    metavar=metavar,
                    help=f"{text} (default {default:g})",
                )
    parser.add_argument("--no-condition", action="store_true", help="fit the samples as read, without conditioning")
    parser.add_argument(
        "--slip",
        choices=("SL", "SR"),
        default="SL",
        help="TTC slip ratio read as kappa: SL (default; from the effective rolling radius, the Magic "
        "Formula's kappa) or SR (from the loaded radius)",
    )


def fit_settings(args: argparse.Namespace) -> Tuple[Dict[str, Any], FitSettings]:
    """How to read and fit, from the options of :func:`add_fit_options`.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of a command with those options.

    Returns
    -------
    reading : dict
        Keyword arguments of :func:`tyrekit.fit.load_files` (``conditioning``: a :class:`tyrekit.fit.Conditioning`
        or False; ``slip``).
    fitting : FitSettings
        The settings of :func:`tyrekit.fit.fit`.

    Raises
    ------
    tyrekit.fit.FitError
        For an unknown stage, parameter or loss.
    """

    def values(settings: Any) -> Dict[str, Any]:
        flagged = [f for f in dataclasses.fields(settings) if "flag" in f.metadata]
        return {
            f.name: tuple(_split(getattr(args, f.name))) if isinstance(f.default, tuple) else getattr(args, f.name)
            for f in flagged
        }

    fitting = FitSettings(**values(FitSettings))
    conditioning: Union[Conditioning, bool] = False if args.no_condition else Conditioning(**values(Conditioning))
    return {"conditioning": conditioning, "slip": args.slip}, fitting


def _split(text: str) -> List[str]:
    return [t.strip() for t in text.split(",") if t.strip()]


def _writable(path: str, option: str) -> None:
    """UserError unless ``path`` can be written: its folder exists and is writable, and it is not a folder."""
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise UserError(f"{option} {path}: is a folder, not a file")
    if not os.path.isdir(folder):
        raise UserError(f"{option} {path}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise UserError(f"{option} {path}: folder {folder} is not writable")


def run(args: argparse.Namespace) -> int:
    """Run ``tyrekit fit``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments.

    Returns
    -------
    int
        The exit status, 0.

    Raises
    ------
    UserError
        Without scipy (or matplotlib for ``--report``), or for an output that cannot be written.
    """
    try:
        import scipy  # noqa: F401
    except ImportError:
        raise UserError("tyrekit fit needs scipy: python -m pip install 'tyrekit[fit]'") from None
    reading, fitting = fit_settings(args)
    _writable(args.output, "-o")
    if args.report:
        _writable(args.report, "--report")
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise UserError("--report needs matplotlib: python -m pip install 'tyrekit[fit]'") from None
    start = read_tir(args.start) if args.start else None
    others = {os.path.basename(path): read_tir(path) for path in args.compare}
    clock = time.perf_counter()
    with _warnings_printed():
        data = load_files(args.data, **reading)
    for refused in data.refused:
        print(f"{PROG}: {refused}", file=sys.stderr)
    print(f"{PROG}: {len(data)} samples from {len(args.data)} file(s)", file=sys.stderr)
    with _warnings_printed():
        result = fit(data, fitting, start=start, progress=_progress(sys.stderr.isatty()))
    if others:
        result = compare(result, others)
    deviation = result.write_tir(args.output)
    print(result.report.to_text())
    print(
        f"wrote {args.output} (read back: largest difference {deviation:.3g} N or N m); "
        f"fit took {time.perf_counter() - clock:.1f} s"
    )
    if args.report:
        write_pdf(result, args.report)
        print(f"wrote {args.report}")
    return 0


@contextlib.contextmanager
def _warnings_printed() -> Iterator[None]:
    """Print to stderr, after the block, every warning raised inside it (each once)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield
    for message in dict.fromkeys(str(w.message) for w in caught):
        print(f"{PROG}: warning: {message}", file=sys.stderr)


def _progress(terminal: bool) -> Callable[[Progress], None]:
    """A progress printer to stderr: on a terminal one line per stage rewritten at every iteration, elsewhere
    (a log, a pipe) one line when a stage starts and one when it is done."""

    def progress(event: Progress) -> None:
        if event.event == "start":
            print(f"{PROG}: {event.stage}: {event.message}", file=sys.stderr, flush=True)
        elif event.event == "iteration":
            if terminal:
                print(
                    f"\r{PROG}: {event.stage}: iteration {event.iteration}, cost {event.cost:.6g}",
                    end="",
                    file=sys.stderr,
                    flush=True,
                )
        else:
            print(
                f"{chr(13) if terminal else ''}{PROG}: {event.stage}: done after {event.iteration} iterations, "
                f"cost {event.cost:.6g} ({event.message})",
                file=sys.stderr,
                flush=True,
            )

    return progress
