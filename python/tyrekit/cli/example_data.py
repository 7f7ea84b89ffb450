"""``tyrekit example-data``: a rig-like Calspan TTC pair to try the fitter and the studio on (docs/guide.md)."""

from __future__ import annotations

import argparse
from pathlib import Path

from tyrekit.cli.common import Commands, UserError

FILES = ("cornering.mat", "drivebrake.mat", "truth.tir")
"""What ``tyrekit example-data DIR`` writes into DIR."""

EPILOG = """\
Writes DIR/cornering.mat and DIR/drivebrake.mat, a cornering and a drive/brake run as the TTC distributes
them (MAT files, SAE axes, the TTC's channels and units), recorded by tyrekit's rig-like generator from a
Formula Student tyre, and DIR/truth.tir, that tyre. The runs have what real rig files have: blanked and
refused channels, load that wanders with the force, hysteresis, a warming tyre, per-run M_x zero offsets
(docs/fitting.md#rig-data). The full-size pair has about 136,000 samples; --scale 0.2 a fifth of each block.

examples:
  tyrekit example-data ttc
  tyrekit fit ttc/cornering.mat ttc/drivebrake.mat -o fitted.tir --compare ttc/truth.tir
  tyrekit studio ttc/cornering.mat ttc/drivebrake.mat
"""


def add_parser(commands: Commands) -> None:
    """Add ``example-data`` to the subcommands of the ``tyrekit`` parser.

    Parameters
    ----------
    commands : Commands
        The subcommands.
    """
    command = commands.add_parser(
        "example-data",
        help="write a rig-like TTC cornering and drive/brake pair (MAT files) and the tyre that made it",
        description="Write a rig-like Calspan TTC pair to fit, and the tyre that made it.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    command.add_argument("directory", metavar="DIR", help="where to write the files (created if missing)")
    command.add_argument(
        "--scale", type=float, default=1.0, help="fraction (0, 1] of every block's duration (default 1: full size)"
    )
    command.add_argument("--seed", type=int, default=1, help="random seed of the first run (default 1)")
    command.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``tyrekit example-data``.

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
        For a scale outside (0, 1].
    """
    from tyrekit.io import write_ttc_mat
    from tyrekit.synthetic import fs_tyre, rig_cornering, rig_drive_brake

    if not 0.0 < args.scale <= 1.0:
        raise UserError(f"--scale {args.scale:g}: give a fraction in (0, 1]")
    directory = Path(args.directory)
    directory.mkdir(parents=True, exist_ok=True)
    truth = fs_tyre()
    cornering, drive_brake, tir = (directory / name for name in FILES)
    write_ttc_mat(rig_cornering(truth, seed=args.seed, scale=args.scale), cornering)
    write_ttc_mat(rig_drive_brake(truth, seed=args.seed + 1, scale=args.scale), drive_brake)
    truth.write_tir(tir)
    for path in (cornering, drive_brake, tir):
        print(path)
    return 0
