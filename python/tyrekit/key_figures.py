"""Key figures of a tyre at its nominal operating point, found by dense evaluation and a central difference: the
numbers of ``tyrekit info`` and the datasheet, and what the fitter checks its peaks against the data with."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

import numpy as np
import numpy.typing as npt

from tyrekit.tyre import Tyre

__all__ = [
    "ALPHA_RANGE_DEG",
    "CAMBER_STEP",
    "KAPPA_RANGE",
    "KeyFigures",
    "NO_PEAK",
    "SEARCH_POINTS",
    "key_figures",
]

KAPPA_RANGE = (-1.0, 1.0)
"""Longitudinal slip searched for the peak of |F_x|/F_z [-], within the file's KPUMIN .. KPUMAX."""
ALPHA_RANGE_DEG = (-30.0, 30.0)
"""Slip angle searched for the peak of |F_y|/F_z [deg], within the file's ALPMIN .. ALPMAX."""
NO_PEAK = "at the search's end: no peak within it"
"""What a largest |F|/F_z at an end of the search is (:attr:`KeyFigures.mux_peak_inside`), as the views say it."""
SEARCH_POINTS = 4001
"""Points of each dense sweep."""
CAMBER_STEP = 1.0e-3
"""Half-width of the central difference in gamma that gives the camber stiffness [rad]."""


@dataclass(frozen=True)
class KeyFigures:
    """Stiffnesses, peak friction, relaxation lengths and radii at F_z = FNOMIN, V_x = LONGVL, p = INFLPRES,
    no camber, MF-Tyre forms."""

    fz: float
    """Normal load of the evaluation, FNOMIN [N]."""
    vx: float
    """Forward speed, LONGVL [m/s]."""
    p: float
    """Inflation pressure, INFLPRES [Pa]."""
    kxk: float
    """Longitudinal slip stiffness K_x_kappa at kappa = 0 [N] (4.E15)."""
    kya: float
    """Cornering stiffness K_y_alpha at alpha = 0 [N/rad] (4.E25)."""
    kappa_searched: Tuple[float, float]
    """The longitudinal slips searched: :data:`KAPPA_RANGE` within the file's KPUMIN .. KPUMAX, where the model's
    limit checks clip kappa (beyond them every slip gives the force at the limit) [-]."""
    mux_peak: float
    """Peak |F_x|/F_z over ``kappa_searched`` at alpha = 0 [-] (NaN if not finite anywhere)."""
    kappa_at_mux_peak: float
    """Longitudinal slip at that peak [-]."""
    mux_peak_inside: bool
    """Whether that largest value lies inside ``kappa_searched``: False where it is at an end, so that F_x has no
    peak within it (``mux_peak`` is then the value at that end)."""
    alpha_searched: Tuple[float, float]
    """The slip angles searched: :data:`ALPHA_RANGE_DEG` within the file's ALPMIN .. ALPMAX [rad]."""
    muy_peak: float
    """Peak |F_y|/F_z over ``alpha_searched`` at kappa = 0 [-] (NaN if not finite anywhere)."""
    alpha_at_muy_peak: float
    """Slip angle at that peak [rad]."""
    muy_peak_inside: bool
    """Whether that largest value lies inside ``alpha_searched``: False where it is at an end."""
    kyg: float
    """Camber stiffness dF_y/dgamma at alpha = kappa = gamma = 0 [N/rad], central difference of +-CAMBER_STEP."""
    sigmax: float
    """Longitudinal relaxation length at zero slip [m]."""
    sigmay: float
    """Lateral relaxation length at zero slip [m]."""
    re: float
    """Effective rolling radius R_e at zero slip [m]."""
    rl: float
    """Loaded radius R_l at zero slip [m]."""
    cz: float
    """Vertical stiffness at the nominal load [N/m]."""

    @property
    def kya_per_deg(self) -> float:
        """Cornering stiffness per degree [N/deg]."""
        return self.kya * np.pi / 180.0

    @property
    def kyg_per_deg(self) -> float:
        """Camber stiffness per degree [N/deg]."""
        return self.kyg * np.pi / 180.0


def _peak(force: npt.NDArray[np.float64], fz: float, slip: npt.NDArray[np.float64]) -> Tuple[float, float, bool]:
    """Largest |force|/fz, the slip where it occurs, and whether that is inside the sweep rather than at one of its
    ends; (NaN, NaN, False) if no value is finite."""
    mu = np.abs(force) / fz
    finite = np.isfinite(mu)
    if not finite.any():
        return float("nan"), float("nan"), False
    i = int(np.argmax(np.where(finite, mu, -np.inf)))
    return float(mu[i]), float(slip[i]), 0 < i < len(slip) - 1


def key_figures(tyre: Tyre) -> KeyFigures:
    """Key figures of a tyre at its nominal load, speed and pressure (limits on, the peaks searched within the
    file's slip ranges).

    Parameters
    ----------
    tyre : Tyre
        The tyre.

    Returns
    -------
    KeyFigures
        Stiffnesses, peak friction with its slips, relaxation lengths, radii and vertical stiffness.
    """
    params = tyre.params
    fz, vx, p = params["FNOMIN"], params["LONGVL"], params["INFLPRES"]
    at_zero = tyre.steady_state(fz, vx=vx, p=p)
    kappa_searched = (max(KAPPA_RANGE[0], params["KPUMIN"]), min(KAPPA_RANGE[1], params["KPUMAX"]))
    alpha_deg = np.radians(ALPHA_RANGE_DEG)
    alpha_searched = (max(alpha_deg[0], params["ALPMIN"]), min(alpha_deg[1], params["ALPMAX"]))
    kappa = np.linspace(*kappa_searched, SEARCH_POINTS)
    alpha = np.linspace(*alpha_searched, SEARCH_POINTS)
    mux, kappa_peak, mux_inside = _peak(tyre.steady_state(fz, kappa=kappa, vx=vx, p=p).fx, fz, kappa)
    muy, alpha_peak, muy_inside = _peak(tyre.steady_state(fz, alpha=alpha, vx=vx, p=p).fy, fz, alpha)
    fy_cambered = tyre.steady_state(fz, gamma=[-CAMBER_STEP, CAMBER_STEP], vx=vx, p=p).fy
    return KeyFigures(
        fz=fz,
        vx=vx,
        p=p,
        kxk=float(at_zero.kxk),
        kya=float(at_zero.kya),
        kappa_searched=kappa_searched,
        mux_peak=mux,
        kappa_at_mux_peak=kappa_peak,
        mux_peak_inside=mux_inside,
        alpha_searched=alpha_searched,
        muy_peak=muy,
        alpha_at_muy_peak=alpha_peak,
        muy_peak_inside=muy_inside,
        kyg=float(fy_cambered[1] - fy_cambered[0]) / (2.0 * CAMBER_STEP),
        sigmax=float(at_zero.sigmax),
        sigmay=float(at_zero.sigmay),
        re=float(at_zero.re),
        rl=float(at_zero.rl),
        cz=float(at_zero.cz),
    )
