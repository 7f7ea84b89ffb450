"""The fitting stages, their parameter groups, and every physical constraint in one place.

The stages run in the order MF-Tool and OptimumTire use: Fx0 -> Fy0 -> Mz0 -> Fx combined -> Fy combined ->
Mz combined -> Mx -> My; each fits its group with the groups of earlier stages fixed, and Mz0 is fitted once
more after Mz combined (see :data:`REFITS`). A parameter whose effect the data cannot show (a pressure term
without pressure steps, a camber term without camber steps, a load-squared term with fewer than three loads)
is left at its start value, and the report says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Dict, Mapping, Tuple

import numpy as np

from tyrekit.io.dataset import Array

INF = math.inf


@dataclass(frozen=True)
class Stage:
    """One fitting stage: a measured channel, the samples it uses and the parameters it fits."""

    name: str
    """Short name, used by ``--stages`` ("fx0", "fy0", "mz0", "fx", "fy", "mz", "mx", "my")."""
    title: str
    """What the stage fits, for reports."""
    channel: str
    """Measured Dataset channel the residuals compare ("fx", "fy", "mz", "mx", "my")."""
    domain: str
    """Samples used: "pure_long" (alpha ~ 0), "pure_lat" (kappa ~ 0), "combined" (both slips), "lateral" (the
    side-slip sweeps, or all samples without any), "all" (:func:`tyrekit.fit.condition.domain_mask`)."""
    slip: str
    """Slip channel plotted on the horizontal axis of the stage's figures ("kappa" or "alpha")."""
    parameters: Tuple[str, ...]
    """The .tir keys the stage fits, if the data can identify them (see :data:`NEEDS`)."""


def _keys(prefix: str, numbers: str) -> Tuple[str, ...]:
    return tuple(f"{prefix}{n}" for n in numbers.split())


STAGES: Tuple[Stage, ...] = (
    Stage(
        "fx0",
        "Fx, pure longitudinal slip",
        "fx",
        "pure_long",
        "kappa",
        _keys("PCX", "1")
        + _keys("PDX", "1 2 3")
        + _keys("PEX", "1 2 3 4")
        + _keys("PKX", "1 2 3")
        + _keys("PHX", "1 2")
        + _keys("PVX", "1 2")
        + _keys("PPX", "1 2 3 4"),
    ),
    Stage(
        "fy0",
        "Fy, pure side slip",
        "fy",
        "pure_lat",
        "alpha",
        _keys("PCY", "1")
        + _keys("PDY", "1 2 3")
        + _keys("PEY", "1 2 3 4 5")
        + _keys("PKY", "1 2 3 4 5 6 7")
        + _keys("PHY", "1 2")
        + _keys("PVY", "1 2 3 4")
        + _keys("PPY", "1 2 3 4 5"),
    ),
    Stage(
        "mz0",
        "Mz, pure side slip",
        "mz",
        "pure_lat",
        "alpha",
        _keys("QBZ", "1 2 3 4 5 9 10")
        + _keys("QCZ", "1")
        + _keys("QDZ", "1 2 3 4 6 7 8 9 10 11")
        + _keys("QEZ", "1 2 3 4 5")
        + _keys("QHZ", "1 2 3 4")
        + _keys("PPZ", "1 2"),
    ),
    Stage(
        "fx",
        "Fx, combined slip",
        "fx",
        "combined",
        "kappa",
        _keys("RBX", "1 2 3") + _keys("RCX", "1") + _keys("REX", "1 2") + _keys("RHX", "1"),
    ),
    Stage(
        "fy",
        "Fy, combined slip",
        "fy",
        "combined",
        "kappa",
        _keys("RBY", "1 2 3 4")
        + _keys("RCY", "1")
        + _keys("REY", "1 2")
        + _keys("RHY", "1 2")
        + _keys("RVY", "1 2 3 4 5 6"),
    ),
    Stage("mz", "Mz, combined slip", "mz", "combined", "kappa", _keys("SSZ", "1 2 3 4")),
    Stage(
        "mx",
        "Mx, overturning couple",
        "mx",
        "lateral",
        "alpha",
        _keys("QSX", "1 2 3 4 5 6 7 8 9 10 11 12 13 14") + ("PPMX1",),
    ),
    Stage("my", "My, rolling resistance", "my", "all", "kappa", _keys("QSY", "1 2 3 4 5 6 7 8")),
)
"""Every stage, in fitting order. Mx fits every term of (4.E69), in the passes of :data:`PASSES`, on the side-slip
sweeps (docs/fitting.md#mx)."""


def _residual_slope_ratio(p: Mapping[str, float]) -> float:
    """B_y C_y / (lambda_Ky / lambda_mu_y) at the nominal load and zero camber, from the F_y0 parameters:
    K_yalpha0 / D_y (4.E25, 4.E22 with F_z = F_z0, zeta = 1). Converts q_Bz9 into q_Bz10 of (4.E45) and back."""
    kya = p["PKY1"] * math.sin(p["PKY4"] * math.atan2(1.0, p["PKY2"])) * p["LKY"]
    dy = p["PDY1"] * p["LMUY"]
    ratio = (kya / dy) / (p["LKY"] / p["LMUY"]) if dy and p["LKY"] and p["LMUY"] else 0.0
    return ratio if math.isfinite(ratio) and ratio != 0.0 else 1.0


def _br_by_qbz9(p: Mapping[str, float]) -> Dict[str, float]:
    return {"QBZ9": p["QBZ9"] + p["QBZ10"] * _residual_slope_ratio(p), "QBZ10": 0.0}


def _br_by_qbz10(p: Mapping[str, float]) -> Dict[str, float]:
    return {"QBZ9": 0.0, "QBZ10": p["QBZ10"] + p["QBZ9"] / _residual_slope_ratio(p)}


@dataclass(frozen=True)
class Alternative:
    """One of several ways to describe the same effect: the keys it fits and their start values."""

    keys: Tuple[str, ...]
    """The .tir keys this alternative fits."""
    start: Callable[[Mapping[str, float]], Dict[str, float]]
    """Start values of every key of all the stage's alternatives, from the current parameters (the keys of the
    other alternatives are set to 0)."""


ALTERNATIVES: Dict[str, Tuple[Alternative, ...]] = {
    "mz0": (Alternative(("QBZ9",), _br_by_qbz9), Alternative(("QBZ10",), _br_by_qbz10)),
}
"""Per stage: parameter sets of which the stage fits one at a time, each from the other's values converted, and
keeps the set with the lower cost. B_r = (q_Bz9 lambda_Ky/lambda_muy* + q_Bz10 B_y C_y) zeta_6 (4.E45): the two
terms differ only through the load and camber dependence of B_y C_y, which side-slip sweeps hardly resolve;
both free, they ran to their bounds (M_z off by 7 % of its peak). Published files use either (q_Bz9 alone in
most, PacejkaBook App. 3 34.5; MagicFormula61 both), and fixing one to 0 left the other structure 0.65 % of the
M_z peak from noise-free data of a tyre that uses it."""

MX_LINEAR_START = {"QSX4": 0.0, "QSX7": 0.0, "QSX8": 0.0}
"""The Besselink term of (4.E69) off (its amplitude and both arguments 0, where its gradient vanishes too): M_x is
then linear in QSX1, QSX2, QSX3, QSX10, QSX12, QSX13, QSX14, and a fit finds their best values from any start."""
MX_BESSELINK_START = {"QSX4": 0.1, "QSX5": 1.0, "QSX6": 0.3, "QSX7": 1.0, "QSX8": 1.0, "QSX9": 0.4}
"""The Besselink term on, with a load factor cos(QSX5 arctan((QSX6 F_z/F_z0)^2)) near 1 at the usual loads, so
that each of its parameters has a gradient. The defaults QSX5 = 1, QSX6 = 10 make that factor about
cos(pi/2) = 0.01 at the nominal load and leave the term nearly inert."""

PASSES: Dict[str, Tuple[Tuple[Tuple[str, ...], Mapping[str, float]], ...]] = {
    "mx": ((_keys("QSX", "1 2 3 10 12 13 14") + ("PPMX1",), MX_LINEAR_START), ((), MX_BESSELINK_START)),
}
"""Per stage: its passes, each (the keys it fits, () for every free key; the values set before it, of the free
keys), kept only where a pass lowers the cost. Other stages fit the keys that need no load, camber or pressure
steps (:data:`NEEDS`), then all. M_x: the linear terms alone, then every term with the Besselink interaction on
(its shape factors QSX5, QSX6, QSX9, QSX11 too). With those shapes at their defaults and only the amplitudes
fitted, M_x was 9-11 % of its peak off on a synthetic MF 6.1 run and had R^2 < 0 on a real Calspan pair
(docs/fitting.md#mx)."""

STAGE_NAMES: Tuple[str, ...] = tuple(s.name for s in STAGES)

REFITS: Dict[str, Tuple[Tuple[str, str], ...]] = {"mz": (("mz0", "all"),)}
"""Per stage: the earlier stages fitted once more after it when the fit is not refined (``refine=False``; the
refinement fits those parameters and the later stage's together), from the values reached, and the domain of
samples they then use. The M_z of the model, -t F'_y + M_zr + s F_x (4.E71), keeps s F_x in pure side slip: at kappa = 0
the slip kappa_x = S_Hx (4.E10), so F_x = G_xalpha F_x0 (4.E50, 4.E9) is not zero while S_Hx or S_Vx is not. The
mz0 stage runs before the mz stage fits the arm s (SSZ1..SSZ4, 4.E76), so its M_z0 terms take up s F_x;
refitted once s is known, they do not. The refit uses every sample, the drive/brake sweeps too: combined M_z is
the pure trail and residual torque at the equivalent slips (4.E77, 4.E78), so those sweeps also measure the M_z0
terms (combined-slip recovery, seeds 5/6, 15/16, 25/26: M_z 0.71, 1.04, 1.06 % of its peak refitted on the side
slip sweeps alone, 0.61, 0.53, 0.92 % on all; refined instead of refitted: 0.50, 0.77, 0.47 %)."""


def stage(name: str) -> Stage:
    """The stage of a name.

    Parameters
    ----------
    name : str
        One of :data:`STAGE_NAMES`.

    Returns
    -------
    Stage
        The stage.

    Raises
    ------
    ValueError
        Listing the names, for another.
    """
    for s in STAGES:
        if s.name == name:
            return s
    raise ValueError(f"unknown stage {name!r}; stages: {', '.join(STAGE_NAMES)}")


BOUNDS: Dict[str, Tuple[float, float]] = {
    # shape factors C > 0 (a peak needs C > 1 for the sine forms; the cosine forms of Mz, G need C > 0)
    "PCX1": (1.0, 2.5),
    "PCY1": (1.0, 2.5),
    "QCZ1": (0.5, 2.0),
    "RCX1": (0.2, 2.0),
    "RCY1": (0.2, 2.0),
    # peak factors D > 0 (friction, trail)
    "PDX1": (0.05, 5.0),
    "PDY1": (0.05, 5.0),
    "QDZ1": (0.0, 1.0),
    # curvature factors E <= 1 at the reference load (the load and sign dependence is checked by CONSTRAINTS)
    "PEX1": (-20.0, 1.0),
    "PEY1": (-20.0, 1.0),
    "QEZ1": (-20.0, 1.0),
    "REX1": (-20.0, 1.0),
    "REY1": (-20.0, 1.0),
    "PEX4": (-1.0, 1.0),
    "PEY3": (-1.0, 1.0),
    # slip stiffnesses: K_xkappa > 0; K_yalpha < 0 in ISO-W with a positive, bounded load of its peak
    "PKX1": (0.0, 300.0),
    "PKY1": (-300.0, 0.0),
    "PKY2": (0.05, 20.0),
    "PKY4": (0.5, 3.0),
    # stiffness factors B > 0
    "QBZ1": (0.0, 100.0),
    "RBX1": (0.0, 200.0),
    "RBY1": (0.0, 200.0),
    "RBX2": (-200.0, 200.0),
    "RBY2": (-200.0, 200.0),
    # kappa-induced side force S_Vykappa = D sin(r_Vy5 arctan(r_Vy6 kappa)) (4.E66) keeps one sign on each side of
    # kappa = 0 only for |r_Vy5| <= 2; beyond, it oscillates near the origin where data are sparse
    "RVY5": (-2.0, 2.0),
    # rolling resistance: load exponent and constant term positive
    "QSY1": (0.0, 0.2),
    "QSY7": (0.05, 3.0),
}
"""Bounds (low, high) per .tir key; a key not listed is unbounded. User bounds replace these."""

NEEDS: Dict[str, Tuple[str, ...]] = {}
"""What variation in the data a parameter needs to be identified: "load2"/"load3" (two or three load
steps), "camber2"/"camber3", "pressure2"/"pressure3", "speed2"/"speed3", "camber_signs2" (camber steps on both
sides of zero, which tell a |gamma| term from a gamma term). Keys not listed need nothing."""


def _need(requirement: Tuple[str, ...], names: str) -> None:
    for key in names.split():
        NEEDS[key] = NEEDS.get(key, ()) + requirement


_need(
    ("load2",),
    "PDX2 PEX2 PKX2 PHX2 PVX2 PDY2 PEY2 PKY2 PHY2 PVY2 PKY7 PVY4 QBZ2 QDZ2 QDZ7 QDZ9 QDZ11 "
    "QEZ2 QHZ2 QHZ4 REX2 REY2 RHY2 RVY2 SSZ4 QSX11 QSX13 QSY6 QSY7",
)
_need(("load3",), "PEX3 PKX3 PKY4 QBZ3 QEZ3 QSX5 QSX6")
_need(
    ("camber2",),
    "PEY4 PKY6 PKY7 PVY3 PVY4 PPY5 QBZ4 QDZ3 QDZ8 QDZ9 QEZ5 QHZ3 QHZ4 PPZ2 RVY3 SSZ3 SSZ4 "
    "QSX2 QSX7 QSX10 QSX11 QSX14 PPMX1",
)
_need(("camber3",), "PDX3 PEY5 PKY3 PKY5 PDY3 QBZ5 QDZ4 QDZ10 QDZ11 RBX3 RBY4 QSX12 QSY5 QSY6")
_need(("camber_signs2",), "QBZ5")  # B_t (4.E40): QBZ5 |gamma| is QBZ4 gamma while all cambers have one sign
_need(("pressure2",), "PPX1 PPX3 PPY1 PPY2 PPY3 PPY5 PPZ1 PPZ2 PPMX1 QSY8")
_need(("pressure3",), "PPX2 PPX4 PPY4")
_need(("speed2",), "QSY3")
_need(("speed3",), "QSY4")


@dataclass(frozen=True)
class Levels:
    """The nominal operating levels present in a stage's data, for identifiability and constraints."""

    dfz: Array
    """Normalised load increments (F_z - F_z0)/F_z0 of the load steps (4.E2a) [-]."""
    gamma: Array
    """Inclination steps [rad]."""
    pressure: int
    """Number of pressure steps."""
    speed: int
    """Number of speed steps."""

    def count(self, what: str) -> int:
        """Number of steps of a condition, or of signs of the camber steps.

        Parameters
        ----------
        what : str
            "load", "camber", "pressure", "speed" or "camber_signs".

        Returns
        -------
        int
            The count.
        """
        return {
            "load": len(self.dfz),
            "camber": len(self.gamma),
            "pressure": self.pressure,
            "speed": self.speed,
            "camber_signs": len(np.unique(np.sign(self.gamma[self.gamma != 0]))),
        }[what]

    def missing(self, key: str) -> Tuple[str, ...]:
        """The requirements of a parameter (see :data:`NEEDS`) the levels do not meet.

        Parameters
        ----------
        key : str
            A .tir key.

        Returns
        -------
        tuple of str
            E.g. ("pressure2",); empty if the data identify the parameter.
        """
        return tuple(r for r in NEEDS.get(key, ()) if self.count(r[:-1]) < int(r[-1]))


RANGE_POINTS = 21
"""Loads (and cambers) across a file's range at which :func:`range_levels` puts the conditions."""


def range_levels(params: Mapping[str, float]) -> Tuple[Array, Levels]:
    """The loads and cambers at which a file's conditions are checked (:func:`tyrekit.checks.check`) and the
    fitter keeps its constraints: :data:`RANGE_POINTS` of each across FZMIN .. FZMAX and CAMMIN .. CAMMAX.

    Parameters
    ----------
    params : Mapping[str, float]
        The tyre's parameters.

    Returns
    -------
    loads : numpy.ndarray
        The loads [N].
    levels : Levels
        Those loads as (F_z - F_z0') / F_z0' (4.E2a), and the cambers [rad].
    """
    fz0 = params["FNOMIN"] * params["LFZO"]
    loads = np.linspace(max(params["FZMIN"], 0.0), max(params["FZMAX"], params["FZMIN"]), RANGE_POINTS)
    gamma = np.linspace(params["CAMMIN"], params["CAMMAX"], RANGE_POINTS)
    return loads, Levels(dfz=(loads - fz0) / fz0, gamma=gamma, pressure=1, speed=1)


Constraint = Callable[[Mapping[str, float], Levels], Array]

_SIGNS = np.array([-1.0, 1.0])


def _e_x(p: Mapping[str, float], lv: Levels) -> Array:
    """E_x (4.E14) at every load step and both signs of kappa_x."""
    d = lv.dfz[:, None]
    return np.asarray((p["PEX1"] + p["PEX2"] * d + p["PEX3"] * d * d) * (1.0 - p["PEX4"] * _SIGNS[None, :]))


def _e_y(p: Mapping[str, float], lv: Levels) -> Array:
    """E_y (4.E24) at every load step, camber step and both signs of alpha_y."""
    d = lv.dfz[:, None, None]
    g = lv.gamma[None, :, None]
    return np.asarray((p["PEY1"] + p["PEY2"] * d) * (1.0 + p["PEY5"] * g * g - (p["PEY3"] + p["PEY4"] * g) * _SIGNS))


def _e_t_extremes(p: Mapping[str, float], lv: Levels) -> Array:
    """E_t (4.E44) at its two extremes over alpha_t (the arctan factor at -1 and +1), every load and camber."""
    d = lv.dfz[:, None, None]
    g = lv.gamma[None, :, None]
    base = p["QEZ1"] + p["QEZ2"] * d + p["QEZ3"] * d * d
    return np.asarray(base * (1.0 + (p["QEZ4"] + p["QEZ5"] * g) * _SIGNS))


CONSTRAINTS: Dict[str, Tuple[Tuple[str, Constraint], ...]] = {
    "fx0": (
        ("C_x > 0 (4.E11)", lambda p, lv: np.full(len(lv.dfz), p["PCX1"])),
        ("mu_x > 0 (4.E12, 4.E13)", lambda p, lv: p["PDX1"] + p["PDX2"] * lv.dfz),
        ("K_xkappa > 0 (4.E15)", lambda p, lv: p["PKX1"] + p["PKX2"] * lv.dfz),
        ("E_x <= 1 (4.E14)", lambda p, lv: 1.0 - _e_x(p, lv)),
    ),
    "fy0": (
        ("C_y > 0 (4.E21)", lambda p, lv: np.full(len(lv.dfz), p["PCY1"])),
        ("mu_y > 0 (4.E22, 4.E23)", lambda p, lv: p["PDY1"] + p["PDY2"] * lv.dfz),
        ("E_y <= 1 (4.E24)", lambda p, lv: 1.0 - _e_y(p, lv)),
    ),
    "mz0": (
        ("C_t > 0 (4.E41)", lambda p, lv: np.full(len(lv.dfz), p["QCZ1"])),
        ("D_t > 0 (4.E42)", lambda p, lv: p["QDZ1"] + p["QDZ2"] * lv.dfz),
        ("B_t > 0 (4.E40)", lambda p, lv: p["QBZ1"] + p["QBZ2"] * lv.dfz + p["QBZ3"] * lv.dfz**2),
        ("E_t <= 1 (4.E44)", lambda p, lv: 1.0 - _e_t_extremes(p, lv)),
    ),
    "fx": (("E_xalpha <= 1 (4.E56)", lambda p, lv: 1.0 - (p["REX1"] + p["REX2"] * lv.dfz)),),
    "fy": (("E_ykappa <= 1 (4.E64)", lambda p, lv: 1.0 - (p["REY1"] + p["REY2"] * lv.dfz)),),
}
"""Per stage: (description, g(params, levels)) pairs; every element of g must be >= 0 (the fitter's penalty), and
> 0 where the description says so (:func:`tyrekit.checks.check`). Together with :data:`BOUNDS` these are all the
physical constraints the fitter keeps; the shape factors' C > 0 also lie inside their bounds."""
