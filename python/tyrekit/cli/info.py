"""``tyrekit info``: a property file summarised: format, nominal figures, stiffnesses, peak friction."""

from __future__ import annotations

import argparse

import numpy as np

from tyrekit.checks import check
from tyrekit.cli.common import Commands
from tyrekit.io.tir import read_tir
from tyrekit.key_figures import NO_PEAK, key_figures

EPILOG = """\
example:
  tyrekit info examples/MagicFormula61_Parameters.tir
"""


def add_parser(commands: Commands) -> None:
    """Add ``info`` to the subcommands of the ``tyrekit`` parser.

    Parameters
    ----------
    commands : Commands
        The subcommands.
    """
    info = commands.add_parser(
        "info",
        help="summarise a property file: format, nominal figures, stiffnesses, peak friction",
        description="Summarise TIR: file format, FITTYP, TYRESIDE, FNOMIN, R0, slip stiffnesses and peak "
        "friction at the nominal load, speed and pressure, defaulted parameters, reader warnings, and the Magic "
        "Formula's conditions (mu > 0, K_xkappa > 0, E <= 1, ...) the parameters break over the file's load and "
        "camber range.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    info.add_argument("tir", metavar="TIR", help="tyre property file (.tir)")
    info.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``tyrekit info``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments.

    Returns
    -------
    int
        The exit status, 0.
    """
    tyre = read_tir(args.tir)
    params = tyre.params
    figures = key_figures(tyre)
    kappa, alpha = figures.kappa_searched, figures.alpha_searched
    lines = [
        f"file            {args.tir}",
        f"format          {tyre.format} (PROPERTY_FILE_FORMAT {tyre.text('PROPERTY_FILE_FORMAT')}, "
        f"FILE_VERSION {tyre.given_value('FILE_VERSION')})",
        f"FITTYP          {tyre.given_value('FITTYP')}",
        f"TYRESIDE        {tyre.text('TYRESIDE')}",
        f"FNOMIN          {params['FNOMIN']:g} N",
        f"R0              {params['UNLOADED_RADIUS']:g} m",
        f"at Fz = FNOMIN = {figures.fz:g} N, Vx = LONGVL = {figures.vx:g} m/s, p = INFLPRES = {figures.p:g} Pa:",
        f"  Kxk           {figures.kxk:.6g} N",
        f"  Kya           {figures.kya:.6g} N/rad ({figures.kya_per_deg:.6g} N/deg)",
        f"  peak mu_x     {figures.mux_peak:.4f} at kappa = {figures.kappa_at_mux_peak:.4f} "
        f"(searched kappa {kappa[0]:.4g}..{kappa[1]:.4g}, alpha = 0{_end(figures.mux_peak_inside)})",
        f"  peak mu_y     {figures.muy_peak:.4f} at alpha = {np.degrees(figures.alpha_at_muy_peak):.3f} deg "
        f"(searched alpha {np.degrees(alpha[0]):.4g}..{np.degrees(alpha[1]):.4g} deg, kappa = 0"
        f"{_end(figures.muy_peak_inside)})",
        f"defaulted       {len(tyre.defaulted)}: {', '.join(tyre.defaulted) or '-'}",
        f"warnings        {len(tyre.warnings)}",
    ]
    lines += [f"  {w}" for w in tyre.warnings]
    failures = check(tyre)
    lines.append(
        f"conditions      {len(failures)} broken at F_z {params['FZMIN']:g} .. {params['FZMAX']:g} N, "
        f"camber {params['CAMMIN']:g} .. {params['CAMMAX']:g} rad"
    )
    lines += [f"  {f}" for f in failures]
    print("\n".join(lines))
    return 0


def _end(inside: bool) -> str:
    """What ``tyrekit info`` adds to a peak's search: nothing, or that the largest value is at its end."""
    return "" if inside else f"; {NO_PEAK}"
