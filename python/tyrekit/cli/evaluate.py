"""``tyrekit eval``: steady-state forces and moments at the points of a CSV file, written as CSV."""

from __future__ import annotations

import argparse
import sys
from typing import Dict, List, TextIO

import numpy as np
import numpy.typing as npt

from tyrekit import _core
from tyrekit.cli.common import PROG, Commands, UserError
from tyrekit.cli.options import add_option_flags, options_of
from tyrekit.io.points import INPUTS, read_points
from tyrekit.io.tir import read_tir
from tyrekit.io.units import CHANNELS
from tyrekit.result import output_names
from tyrekit.tyre import Tyre

CHUNK_ROWS = 200_000
"""Rows evaluated per call of the core (a progress line follows each on a terminal)."""

EPILOG = f"""\
input CSV: a header line naming the columns, then one point per line. Columns (any order, any case):
  {", ".join(f"{name} [{CHANNELS[name][0]}]" for name in INPUTS)}; fz is required.
  Missing columns default to kappa = alpha = gamma = phit = 0, vx = LONGVL, p = INFLPRES of the file,
  omega estimated from the rolling speed vx + kappa abs(vx) = Re omega.
output CSV: the input columns, renamed NAME_in, then the 29 outputs (fx fy fz mx my mz kappa ... kya kxk), or
  those of --outputs in its order, ISO-W axes, SI units, floats written in full precision.

example:
  tyrekit eval examples/MagicFormula61_Parameters.tir --input examples/points.csv --output out.csv
  tyrekit eval examples/MagicFormula61_Parameters.tir -i examples/points.csv -o forces.csv --outputs fx,fy,mz
"""


def add_parser(commands: Commands) -> None:
    """Add ``eval`` to the subcommands of the ``tyrekit`` parser.

    Parameters
    ----------
    commands : Commands
        The subcommands.
    """
    ev = commands.add_parser(
        "eval",
        help="evaluate steady-state forces and moments at the points of a CSV file",
        description="Evaluate the steady-state Magic Formula model of TIR at every point of a CSV file.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ev.add_argument("tir", metavar="TIR", help="tyre property file (.tir)")
    ev.add_argument("--input", "-i", required=True, metavar="CSV", help="points to evaluate (see below)")
    ev.add_argument("--output", "-o", required=True, metavar="CSV", help="where to write the results")
    ev.add_argument("--degrees", action="store_true", help="alpha and gamma columns are in degrees")
    ev.add_argument(
        "--outputs",
        metavar="NAMES",
        help="comma-separated outputs to compute and write, in this order (default all 29); only what they need "
        "is worked out (docs/outputs.md#selection)",
    )
    add_option_flags(ev)
    ev.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``tyrekit eval``.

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
        For an unknown output name in ``--outputs``.
    """
    options = options_of(args)
    try:
        names = _core.OUTPUT_NAMES if args.outputs is None else output_names(args.outputs.split(","))
    except ValueError as e:
        raise UserError(f"--outputs: {e}") from e
    points = read_points(args.input)
    header, table = list(points.header), points.values
    tyre = read_tir(args.tir)
    columns = _inputs_of(tyre, header, table, degrees=args.degrees)
    n = table.shape[0]
    outputs = np.empty((n, len(names)))
    progress = sys.stderr.isatty() and n > CHUNK_ROWS
    for start in range(0, n, CHUNK_ROWS):
        part = slice(start, min(start + CHUNK_ROWS, n))
        chunk = {k: np.ascontiguousarray(v[part]) for k, v in columns.items()}
        outputs[part] = tyre.evaluate_table(
            chunk["fz"],
            chunk["kappa"],
            chunk["alpha"],
            chunk["gamma"],
            chunk["phit"],
            chunk["vx"],
            chunk["p"],
            omega=chunk.get("omega"),
            options=options,
            outputs=names,
        )
        if progress:
            print(f"\r{PROG}: evaluated {part.stop}/{n} points", end="", file=sys.stderr, flush=True)
    with open(args.output, "w", newline="") as f:
        f.write(",".join([f"{name}_in" for name in header] + list(names)) + "\n")
        for start in range(0, n, CHUNK_ROWS):
            part = slice(start, min(start + CHUNK_ROWS, n))
            write_rows(f, table[part], outputs[part])
            if progress:
                print(
                    f"\r{PROG}: evaluated {n} points, wrote {part.stop}/{n} rows", end="", file=sys.stderr, flush=True
                )
    if progress:
        print(file=sys.stderr)
    return 0


def _inputs_of(
    tyre: Tyre, names: List[str], table: npt.NDArray[np.float64], *, degrees: bool
) -> Dict[str, npt.NDArray[np.float64]]:
    """Every input column in SI units, missing ones at their defaults."""
    n = table.shape[0]
    params = tyre.params
    defaults = {"kappa": 0.0, "alpha": 0.0, "gamma": 0.0, "phit": 0.0, "vx": params["LONGVL"], "p": params["INFLPRES"]}
    columns = {name: np.ascontiguousarray(table[:, j]) for j, name in enumerate(names)}
    for name, value in defaults.items():
        columns.setdefault(name, np.full(n, value))
    if degrees:
        columns["alpha"] = np.radians(columns["alpha"])
        columns["gamma"] = np.radians(columns["gamma"])
    return columns


def write_rows(f: TextIO, inputs: npt.NDArray[np.float64], outputs: npt.NDArray[np.float64]) -> None:
    """Write CSV rows of the input values then the outputs, floats in full (shortest round-trip) precision.

    Parameters
    ----------
    f : TextIO
        The open output file.
    inputs : numpy.ndarray
        (N, inputs) values as read.
    outputs : numpy.ndarray
        (N, k) outputs.
    """
    f.writelines(",".join(map(repr, given + result)) + "\n" for given, result in zip(inputs.tolist(), outputs.tolist()))
