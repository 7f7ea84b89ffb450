"""Load the MFeval 4.0.0 reference CSVs of tests/data and compare tyrekit's answers with them.

Used by test_reference_mfeval.py and parity_report.py.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterator, List, Tuple

import numpy as np
import numpy.typing as npt

import tyrekit

DATA = Path(__file__).parent / "data"
FILES = ("MagicFormula61_Parameters", "PacejkaBook_App3_205_60R15")
MODES = (111, 121, 211, 112, 212)
TURN_SLIP_MODES = (112, 212)
BOOK_NOT_MFEVAL = ("Mz", "Mzr")
"""Columns not compared in the turn-slip modes: tyrekit follows K_zgammar0 (4.99) of Pacejka (2012) where MFeval has a
defect (docs/mfeval.md#kzgr0; infinite M_z at F_z = F_zo for PacejkaBook_App3). The Rust tests check the printed
form."""
INPUT_COLUMNS = ("Fz_in", "kappa_in", "alpha_in", "gamma_in", "phit_in", "Vx_in", "P_in")
COMPARED = tuple(c for c in tyrekit.MFEVAL_COLUMNS if c != "iKya")
REL_TOL = 1e-6
ABS_TOL = 1e-6

Array = npt.NDArray[np.float64]


@dataclass(frozen=True)
class Case:
    """The reference rows of one (property file, useMode): the turn-slip groups in the turn-slip modes, the others
    elsewhere."""

    file: str
    mode: int
    groups: Tuple[str, ...]
    inputs: Array
    """(N, 7) [Fz, kappa, alpha, gamma, phit, Vx, P]."""
    expected: Array
    """(N, 30) MFeval outputs in MFeval's column order."""

    @property
    def compared(self) -> Tuple[str, ...]:
        """The columns compared with MFeval for this mode."""
        skip = BOOK_NOT_MFEVAL if self.mode in TURN_SLIP_MODES else ()
        return tuple(c for c in COMPARED if c not in skip)

    @property
    def tir(self) -> Path:
        return DATA / f"{self.file}.tir"


def cases() -> Iterator[Case]:
    """Every (file, mode) case of the reference CSVs."""
    for file in FILES:
        with open(DATA / f"mfeval_ref_{file}.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        for mode in MODES:
            picked = [r for r in rows if int(r["useMode"]) == mode]
            yield Case(
                file=file,
                mode=mode,
                groups=tuple(r["group"] for r in picked),
                inputs=np.array([[float(r[c]) for c in INPUT_COLUMNS] for r in picked]),
                expected=np.array([[float(r[c]) for c in tyrekit.MFEVAL_COLUMNS] for r in picked]),
            )


def evaluate(case: Case) -> Array:
    """tyrekit's (N, 30) answer for ``case``, all rows in one mfeval call."""
    return tyrekit.mfeval(case.tir, case.inputs, case.mode)


def deviation(ours: Array, ref: Array) -> Tuple[Array, Array, npt.NDArray[np.bool_]]:
    """Absolute and relative deviation, and whether each value is within tolerance.

    NaN against NaN, and equal infinities, count as equal (deviation 0).
    """
    same = (ours == ref) | (np.isnan(ours) & np.isnan(ref))
    with np.errstate(invalid="ignore", divide="ignore"):
        absolute = np.where(same, 0.0, np.abs(ours - ref))
        absolute = np.where(np.isnan(absolute), np.inf, absolute)
        relative = np.where(same, 0.0, absolute / np.abs(ref))
        relative = np.where(np.isnan(relative), np.inf, relative)
    ok = same | (absolute <= REL_TOL * np.abs(ref) + ABS_TOL)
    return absolute, relative, ok


def worst_per_column(case: Case, ours: Array) -> Dict[str, Tuple[float, float, int]]:
    """For each compared column: (worst absolute deviation, worst relative deviation, row of the worst absolute)."""
    absolute, relative, _ = deviation(ours, case.expected)
    table: Dict[str, Tuple[float, float, int]] = {}
    for name in case.compared:
        j = tyrekit.MFEVAL_COLUMNS.index(name)
        row = int(np.argmax(absolute[:, j])) if len(absolute) else 0
        worst_abs = float(absolute[:, j].max()) if len(absolute) else 0.0
        worst_rel = float(relative[:, j].max()) if len(relative) else 0.0
        table[name] = (worst_abs, worst_rel, row)
    return table


def failures(case: Case, ours: Array) -> List[str]:
    """One line per compared column with values out of tolerance, worst first: column, row, group, values."""
    absolute, _, ok = deviation(ours, case.expected)
    lines = []
    for name in case.compared:
        j = tyrekit.MFEVAL_COLUMNS.index(name)
        bad = np.flatnonzero(~ok[:, j])
        if bad.size:
            i = int(bad[np.argmax(absolute[bad, j])])
            lines.append(
                f"{name}: {bad.size} rows out of tolerance; worst row {i} (group {case.groups[i]}, "
                f"inputs {case.inputs[i].tolist()}): ours {float(ours[i, j])!r}, "
                f"MFeval {float(case.expected[i, j])!r}, "
                f"|diff| {absolute[i, j]:.3g}"
            )
    return lines
