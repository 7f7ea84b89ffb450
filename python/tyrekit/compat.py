"""A shim with the calling convention of MFeval (the MATLAB Magic Formula solver), for people migrating.

The idiomatic API is :meth:`tyrekit.Tyre.steady_state`; this one takes MFeval's input matrix and
three-digit ``useMode`` and returns its 30-column output matrix.
"""

from __future__ import annotations

from typing import Dict, Tuple, Union

import numpy as np
import numpy.typing as npt

from tyrekit.io.tir import read_tir
from tyrekit.options import Options
from tyrekit.tyre import PathLike, Tyre

MFEVAL_COLUMNS = (
    "Fx",
    "Fy",
    "Fz",
    "Mx",
    "My",
    "Mz",
    "kappa",
    "alpha",
    "gamma",
    "phit",
    "Vx",
    "P",
    "Re",
    "rho",
    "two_a",
    "t",
    "mux",
    "muy",
    "omega",
    "Rl",
    "two_b",
    "Mzr",
    "Cx",
    "Cy",
    "Cz",
    "Kya",
    "sigmax",
    "sigmay",
    "iKya",
    "Kxk",
)
"""MFeval's 30 output columns, in order. ``iKya`` (index 28) is always NaN here."""

IKYA_COLUMN = MFEVAL_COLUMNS.index("iKya")

_LIMITS_DIGIT: Dict[int, bool] = {1: True, 2: False}
_SLIP_FORMS_DIGIT: Dict[int, Tuple[str, str]] = {1: ("angle", "angle"), 2: ("tangent", "sine")}
"""(slip_angle, camber) of the tens digit."""
_TURN_SLIP_DIGIT: Dict[int, bool] = {1: False, 2: True}


def mfeval(
    tyre_or_path: Union[Tyre, PathLike],
    inputs: npt.ArrayLike,
    use_mode: int,
) -> npt.NDArray[np.float64]:
    """Evaluate like MFeval 4.0's ``mfeval(tir, inputs, useMode)``, point by point.

    Parameters
    ----------
    tyre_or_path : Tyre or str or os.PathLike
        A :class:`Tyre` or the path of a .tir file.
    inputs : array_like
        (N, 6), (N, 7) or (N, 8) array, columns
        [Fz [N], kappa [-], alpha [rad], gamma [rad], phit [1/m], Vx [m/s], P [Pa], omega [rad/s]].
        A pressure of 0 (or no pressure column) means the file's INFLPRES, decided per point
        (MFeval decides it once for the batch from the column sum, docs/mfeval.md#pressure-zero; the two agree
        unless a batch mixes zero and non-zero pressures). An omega of 0 (or no omega column) means
        "estimate it", also per point (from Vx + kappa abs(Vx) = Re omega; MFeval uses (1 + kappa) Vx, the same
        for Vx >= 0).
    use_mode : int
        MFeval's three digits. Hundreds: 1 = limit checks on, 2 = off. Tens: 1 = alpha* = alpha,
        gamma* = gamma; 2 = alpha* = tan(alpha) sgn(Vx), gamma* = sin(gamma) (MFeval's "book" switch, which
        keeps the MF-Tyre forms, docs/mf-tyre-forms.md#mfeval-book-switch). Units: 1 = no turn slip, 2 = turn
        slip (tyrekit follows K_zgammar0 (4.99) of Pacejka (2012) where MFeval has a defect, docs/mfeval.md#kzgr0,
        so M_z and M_zr differ from MFeval's in that mode). The mode becomes a :class:`tyrekit.Options`.

    Returns
    -------
    numpy.ndarray
        (N, 30) float64 array in MFeval's column order (:data:`MFEVAL_COLUMNS`), ISO-W axes, SI units.
        Column 29 (1-based), iKya, is NaN: MFeval's finite difference across rows has no per-point meaning.

    Raises
    ------
    ValueError
        For a malformed ``inputs`` array or ``use_mode``.
    """
    tyre = tyre_or_path if isinstance(tyre_or_path, Tyre) else read_tir(tyre_or_path)
    options = _options_of_use_mode(use_mode)
    table = np.asarray(inputs, dtype=np.float64)
    if table.ndim != 2 or not 6 <= table.shape[1] <= 8:
        raise ValueError(
            f"inputs must be an (N, 6..8) array [Fz, kappa, alpha, gamma, phit, Vx, P?, omega?], got shape "
            f"{table.shape} (use inputs.reshape(1, -1) for a single point)"
        )
    n = table.shape[0]
    column = [np.ascontiguousarray(table[:, j]) for j in range(table.shape[1])]
    inflpres = tyre.params["INFLPRES"]
    p = np.where(column[6] == 0.0, inflpres, column[6]) if len(column) > 6 else np.full(n, inflpres)
    omega = column[7] if len(column) > 7 else np.zeros(n)
    estimate = omega == 0.0

    out = np.full((n, len(MFEVAL_COLUMNS)), np.nan)
    ours = [j for j in range(len(MFEVAL_COLUMNS)) if j != IKYA_COLUMN]
    for rows, given_omega in ((estimate, False), (~estimate, True)):
        if not rows.any():
            continue
        picked = [np.ascontiguousarray(c[rows]) for c in column[:6]] + [np.ascontiguousarray(p[rows])]
        result = tyre.evaluate_table(
            *picked, omega=np.ascontiguousarray(omega[rows]) if given_omega else None, options=options
        )
        out[np.ix_(rows, ours)] = result
    return out


def _options_of_use_mode(use_mode: int) -> Options:
    """The steady-state options of an MFeval ``useMode``; ValueError if it is not one."""
    digits = str(use_mode) if isinstance(use_mode, (int, np.integer)) and not isinstance(use_mode, bool) else ""
    valid = (
        len(digits) == 3
        and digits.isdigit()
        and int(digits[0]) in _LIMITS_DIGIT
        and int(digits[1]) in _SLIP_FORMS_DIGIT
        and int(digits[2]) in _TURN_SLIP_DIGIT
    )
    if not valid:
        raise ValueError(
            f"use_mode={use_mode!r} is not an MFeval mode: three digits, hundreds 1 (limits) or 2 (no limits), "
            "tens 1 (alpha, gamma) or 2 (tan alpha, sin gamma), units 1 (no turn slip) or 2 (turn slip)"
        )
    slip_angle, camber = _SLIP_FORMS_DIGIT[int(digits[1])]
    return Options(
        variant="mf-tyre",
        slip_angle=slip_angle,
        camber=camber,
        limits=_LIMITS_DIGIT[int(digits[0])],
        turn_slip=_TURN_SLIP_DIGIT[int(digits[2])],
    )
