"""``tyrekit fit-many``: fit every tyre of a test programme, on a local Dask cluster or an existing one."""

from __future__ import annotations

import argparse
import logging
import sys
from typing import TYPE_CHECKING

from tyrekit.cli.common import PROG, Commands, UserError
from tyrekit.cli.fit import add_fit_options, fit_settings

if TYPE_CHECKING:
    from tyrekit.programme import TyreOutcome

EPILOG = """\
manifest: a CSV file with a header and the columns
  tyre   the tyre's name (the output files are named after it)
  path   one measurement file; the files of one tyre are fitted together
  start  (optional) a .tir to start that tyre from
  notes  (optional) free text copied to summary.csv
  Paths are relative to the manifest's folder.

OUTDIR gets <tyre>.tir, <tyre>-report.txt and <tyre>-report.pdf per tyre, summary.csv (status, error, samples,
RMS and R^2 per channel and kind of sweep, key figures at the nominal load) and comparison.pdf/.png. A tyre
whose .tir is newer than its data and start is not fitted again (--force refits it). A tyre that fails is
marked failed with its error and does not stop the others; the exit status is then 1.

examples:
  tyrekit fit-many programme.csv -o fitted                                # a local cluster, one worker a core
  tyrekit fit-many programme.csv -o fitted --scheduler tcp://10.0.0.5:8786  # an existing Dask cluster
"""


def add_parser(commands: Commands) -> None:
    """Add ``fit-many`` to the subcommands of the ``tyrekit`` parser.

    Parameters
    ----------
    commands : Commands
        The subcommands.
    """
    many = commands.add_parser(
        "fit-many",
        help="fit every tyre of a manifest (one Dask task per tyre) and compare them",
        description="Fit the Magic Formula to the measurement files of every tyre of MANIFEST, as tyrekit fit "
        "does, one Dask task per tyre, and write the fitted files, a summary and a comparison page to OUTDIR.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    many.add_argument("manifest", metavar="MANIFEST", help="CSV of tyre,path[,start][,notes] rows (see below)")
    many.add_argument("--output", "-o", required=True, metavar="OUTDIR", help="folder of the results (made if missing)")
    many.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="address of a running Dask scheduler, e.g. tcp://host:8786 (default: a local cluster)",
    )
    many.add_argument(
        "--workers", type=int, metavar="N", help="worker processes of the local cluster (default: the number of cores)"
    )
    many.add_argument("--force", action="store_true", help="refit tyres whose .tir is newer than their data")
    many.add_argument("--no-pdf", action="store_true", help="write the reports as text only")
    add_fit_options(many)
    many.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``tyrekit fit-many``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments.

    Returns
    -------
    int
        The exit status: 0, or 1 if a tyre failed.

    Raises
    ------
    UserError
        Without scipy or dask.distributed, for fewer than one worker, or a scheduler that cannot be reached.
    """
    try:
        from distributed import Client

        from tyrekit.programme import fit_many, read_manifest
    except ImportError as e:
        raise UserError(
            f"tyrekit fit-many needs scipy and dask.distributed: python -m pip install 'tyrekit[fit,dask]' ({e})"
        ) from None
    reading, fitting = fit_settings(args)
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers must be at least 1, got {args.workers}")
    entries = read_manifest(args.manifest)
    print(f"{PROG}: {len(entries)} tyres in {args.manifest}", file=sys.stderr)
    logging.getLogger("distributed").setLevel(logging.ERROR)
    if args.scheduler:
        try:
            client = Client(args.scheduler, timeout=30)
        except (OSError, TimeoutError) as e:
            raise UserError(f"--scheduler {args.scheduler}: cannot connect ({e})") from None
        with client:
            programme = fit_many(
                args.manifest,
                args.output,
                client,
                force=args.force,
                pdf=not args.no_pdf,
                progress=_progress,
                settings=fitting,
                **reading,
            )
    else:
        programme = fit_many(
            args.manifest,
            args.output,
            workers=args.workers,
            force=args.force,
            pdf=not args.no_pdf,
            progress=_progress,
            settings=fitting,
            **reading,
        )
    failed = [o for o in programme.outcomes if o.status == "failed"]
    for o in failed:
        print(f"{PROG}: {o.name} failed: {o.error}", file=sys.stderr)
    print(f"wrote {programme.summary}")
    for path in programme.comparison:
        print(f"wrote {path}")
    print(f"{len(programme.outcomes) - len(failed)} of {len(programme.outcomes)} tyres fitted or up to date")
    return 1 if failed else 0


def _progress(outcome: TyreOutcome, done: int, total: int) -> None:
    """One line on stderr per tyre as it finishes."""
    what = outcome.error if outcome.status == "failed" else f"{outcome.samples} samples"
    print(
        f"{PROG}: [{done}/{total}] {outcome.name}: {outcome.status} in {outcome.seconds:.1f} s ({what})",
        file=sys.stderr,
        flush=True,
    )
