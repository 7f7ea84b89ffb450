"""Standard views of Magic Formula tyre models, and a one-page datasheet, drawn with matplotlib.

Every view takes one tyre or several and draws on a given :class:`matplotlib.axes.Axes` or on a new
figure, and returns the Axes. Several tyres share a figure as a list whose items are a :class:`~tyrekit.Tyre`,
a ``(label, tyre)`` pair or a ``(label, tyre, options)`` triple, where ``options`` is a
:class:`tyrekit.Options` or keyword arguments of :meth:`tyrekit.Tyre.steady_state` (``variant="book"``,
``limits=False``, ``vx=...``): the same tyre before and after a change of scaling factors, or under two option
sets, is then two entries.

Inputs are SI as everywhere in tyrekit (loads [N], slips [-] and angles [rad]); the axes show what
engineers read: forces in kN, moments in N m, angles in degrees, lengths in mm, cornering stiffness in
N/deg. ISO-W (TYDEX W) contact-point axes, so a positive slip angle gives a negative F_y on a usual tyre.

The plotted line data are the record of what was evaluated: each view makes one vectorised
:meth:`~tyrekit.Tyre.steady_state` call per tyre and draws, per tyre, one line per curve (the Cartesian
product of the inputs given as sequences, in the order fz, gamma, kappa, alpha, vx) and per plotted output,
in that order, x and y both read from the outputs. No pyplot: figures are :class:`matplotlib.figure.Figure`
objects with an Agg canvas, so everything works without a display; save with ``ax.figure.savefig(path)``.
"""

from __future__ import annotations

import itertools
import math
import textwrap
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Callable, Dict, List, Literal, Mapping, NamedTuple, Optional, Sequence, Tuple, Union, cast

import numpy as np
import numpy.typing as npt

try:
    from matplotlib import rc_context
    from matplotlib.axes import Axes
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.transforms import Bbox
except ImportError as e:
    raise ImportError(
        'tyrekit.views.plot needs matplotlib >= 3.6: python -m pip install "tyrekit[plot]" (or matplotlib)'
    ) from e

from tyrekit.key_figures import KeyFigures, key_figures
from tyrekit.options import OPTION_FIELDS, Options
from tyrekit.result import SteadyState
from tyrekit.tyre import Tyre

__all__ = [
    "AXES_NOTE",
    "COMBINED_ALPHA",
    "COMBINED_KAPPA",
    "DATASHEET_FONT_SIZE",
    "DATASHEET_SIZE",
    "DATASHEET_VIEWS",
    "DEG",
    "Entry",
    "INPUTS",
    "LINESTYLES",
    "LOAD_FACTORS",
    "Outputs",
    "PLOTTABLE",
    "POINTS",
    "TyreEntry",
    "Tyres",
    "VIEWS",
    "Values",
    "datasheet",
    "entries",
    "fx_fy",
    "fx_kappa",
    "fy_alpha",
    "fy_fx",
    "key_figure_rows",
    "kxk_fz",
    "kya_fz",
    "mu_fz",
    "mx_alpha",
    "my_vx",
    "mz_alpha",
    "mz_fx",
    "mzr_alpha",
    "new_axes",
    "radius_fz",
    "sweep",
    "trail_alpha",
]

AXES_NOTE = "ISO-W (TYDEX W) axes"
"""The axis system every view states in its title."""
POINTS = 121
"""Points of a default sweep."""
LOAD_FACTORS = (0.5, 1.0, 1.5)
"""Default curve loads of the pure-slip views, as multiples of FNOMIN [-]."""
COMBINED_ALPHA = tuple(math.radians(a) for a in (1.0, 2.0, 4.0, 8.0))
"""Default slip angles of the curves of constant alpha in combined slip: 1, 2, 4, 8 deg [rad]."""
COMBINED_KAPPA = (-0.1, -0.03, 0.0, 0.03, 0.1)
"""Default longitudinal slips of the curves of constant kappa in combined slip [-]."""
LINESTYLES: Tuple[Literal["-", "--", ":", "-."], ...] = ("-", "--", ":", "-.")
"""Line style of the first, second, ... tyre of a comparison (colours tell the curves apart)."""
INPUTS = ("fz", "gamma", "kappa", "alpha", "vx")
"""Inputs a view can sweep or hold, in the order their curve values are combined."""
DATASHEET_SIZE = (8.27, 11.69)
"""Size of the datasheet page, A4 portrait [in]."""
DATASHEET_FONT_SIZE = 6.5
"""Base font size of the datasheet [pt]."""

DEG = 180.0 / math.pi


class Entry(NamedTuple):
    """One tyre of a figure: its legend label, the tyre, its options and any inputs it holds of its own."""

    label: str
    tyre: Tyre
    options: Options
    """How the tyre is evaluated."""
    inputs: Mapping[str, Any]
    """Inputs of :meth:`Tyre.steady_state` this tyre is evaluated at besides the view's (e.g. ``vx``)."""


TyreEntry = Union[Tyre, Tuple[str, Tyre], Tuple[str, Tyre, Union[Options, Mapping[str, Any]]], Entry]
Tyres = Union[TyreEntry, Sequence[TyreEntry]]
Values = Union[float, Sequence[float], npt.NDArray[np.float64]]
"""A fixed input (a number) or the values of a family of curves (a sequence)."""
Outputs = Union[str, Sequence[str]]


class _Quantity(NamedTuple):
    """How an output is shown: name and symbol for labels, the factor from SI to the shown unit, the unit."""

    name: str
    symbol: str
    scale: float
    unit: str


_QUANTITIES: Mapping[str, _Quantity] = MappingProxyType(
    {
        "fx": _Quantity("longitudinal force", "$F_x$", 1e-3, "kN"),
        "fy": _Quantity("lateral force", "$F_y$", 1e-3, "kN"),
        "fz": _Quantity("normal load", "$F_z$", 1e-3, "kN"),
        "mx": _Quantity("overturning moment", "$M_x$", 1.0, "N m"),
        "my": _Quantity("rolling resistance moment", "$M_y$", 1.0, "N m"),
        "mz": _Quantity("aligning torque", "$M_z$", 1.0, "N m"),
        "kappa": _Quantity("longitudinal slip", r"$\kappa$", 1.0, "-"),
        "alpha": _Quantity("slip angle", r"$\alpha$", DEG, "deg"),
        "gamma": _Quantity("inclination angle", r"$\gamma$", DEG, "deg"),
        "phit": _Quantity("turn slip", r"$\varphi_t$", 1.0, "1/m"),
        "vx": _Quantity("forward speed", "$V_x$", 1.0, "m/s"),
        "p": _Quantity("inflation pressure", "$p$", 1e-3, "kPa"),
        "re": _Quantity("effective rolling radius", "$R_e$", 1e3, "mm"),
        "rho": _Quantity("radial deflection", r"$\rho_z$", 1e3, "mm"),
        "two_a": _Quantity("contact length", "$2a$", 1e3, "mm"),
        "t": _Quantity("pneumatic trail", "$t$", 1e3, "mm"),
        "mux": _Quantity("friction coefficient", r"$\mu_x$", 1.0, "-"),
        "muy": _Quantity("friction coefficient", r"$\mu_y$", 1.0, "-"),
        "omega": _Quantity("wheel spin rate", r"$\omega$", 1.0, "rad/s"),
        "rl": _Quantity("loaded radius", "$R_l$", 1e3, "mm"),
        "two_b": _Quantity("contact width", "$2b$", 1e3, "mm"),
        "mzr": _Quantity("residual torque", "$M_{zr}$", 1.0, "N m"),
        "cx": _Quantity("longitudinal stiffness", "$C_x$", 1e-3, "N/mm"),
        "cy": _Quantity("lateral stiffness", "$C_y$", 1e-3, "N/mm"),
        "cz": _Quantity("vertical stiffness", "$C_z$", 1e-3, "N/mm"),
        "kya": _Quantity("cornering stiffness", r"$K_{y\alpha}$", 1.0 / DEG, "N/deg"),
        "sigmax": _Quantity("relaxation length", r"$\sigma_x$", 1e3, "mm"),
        "sigmay": _Quantity("relaxation length", r"$\sigma_y$", 1e3, "mm"),
        "kxk": _Quantity("slip stiffness", r"$K_{x\kappa}$", 1e-3, "kN"),
    }
)
PLOTTABLE: Tuple[str, ...] = tuple(_QUANTITIES)
"""Outputs a view can draw (every output of :class:`tyrekit.SteadyState`)."""


@dataclass(frozen=True)
class _Family:
    """A family of curves: one input swept, the others held per curve; what is drawn against what."""

    sweep: str
    values: npt.NDArray[np.float64]
    """Values of the swept input [SI]."""
    curves: Tuple[Dict[str, float], ...]
    """Held inputs of each curve [SI]; every curve holds the same inputs."""
    x: str
    ys: Tuple[str, ...]

    def inputs(self) -> Dict[str, npt.NDArray[np.float64]]:
        """Keyword inputs of :meth:`Tyre.steady_state`: the sweep down axis 0, the curves along axis 1."""
        held = {name: np.array([[curve[name] for curve in self.curves]]) for name in self.curves[0]}
        return {self.sweep: self.values[:, None], **held}


def entries(tyres: Tyres) -> List[Entry]:
    """The tyres of a view as :class:`Entry` items; unlabelled tyres are called "tyre 1", "tyre 2", ...

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, Tyre)`` or ``(label, Tyre, options)`` tuple, an :class:`Entry`, or a sequence of
        them. ``options`` is an :class:`tyrekit.Options` or a mapping of keyword arguments of
        :meth:`tyrekit.Tyre.steady_state`: fields of Options (``variant="book"``) and inputs (``vx=...``).

    Returns
    -------
    list of Entry
        One entry per tyre, in order.

    Raises
    ------
    TypeError
        For an item that is none of those, or a mapping key that is neither an option nor an input.
    ValueError
        For no tyres.
    """
    items: List[Any] = (
        [tyres] if isinstance(tyres, (Tyre, Entry)) or _is_labelled(tyres) else list(cast(Sequence[Any], tyres))
    )
    if not items:
        raise ValueError("no tyres to plot")
    result = []
    for i, item in enumerate(items):
        if isinstance(item, Entry):
            result.append(item)
        elif isinstance(item, Tyre):
            result.append(Entry(f"tyre {i + 1}", item, Options(), {}))
        elif _is_labelled(item):
            given = item[2] if len(item) == 3 else Options()
            if isinstance(given, Options):
                result.append(Entry(item[0], item[1], given, {}))
            else:
                inputs = {k: v for k, v in given.items() if k not in OPTION_FIELDS}
                changes = {k: v for k, v in given.items() if k in OPTION_FIELDS}
                result.append(Entry(item[0], item[1], Options(**changes), inputs))
        else:
            raise TypeError(f"expected a Tyre, (label, Tyre) or (label, Tyre, options), got {item!r}")
    return result


def _is_labelled(item: object) -> bool:
    return (
        isinstance(item, tuple)
        and not isinstance(item, Entry)
        and len(item) in (2, 3)
        and isinstance(item[0], str)
        and isinstance(item[1], Tyre)
        and (len(item) == 2 or isinstance(item[2], (Options, Mapping)))
    )


def sweep(
    tyres: Tyres,
    over: str,
    y: Outputs,
    *,
    x: Optional[str] = None,
    values: Optional[npt.ArrayLike] = None,
    fz: Optional[Values] = None,
    gamma: Optional[Values] = None,
    kappa: Optional[Values] = None,
    alpha: Optional[Values] = None,
    vx: Optional[Values] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Outputs ``y`` against ``x`` (default: the swept input ``over``) while ``over`` runs through ``values``.

    Each of fz, gamma, kappa, alpha, vx is a number (held) or a sequence (one curve per value; several sequences
    give every combination). The swept input must not be given.

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    over : str
        The input swept: "fz", "gamma", "kappa", "alpha" or "vx".
    y : str or sequence of str
        The output drawn, or several (names of :data:`PLOTTABLE`, e.g. "fy", or ("re", "rl")).
    x : str, optional
        The output on the horizontal axis (e.g. "fx" for F_y against F_x while kappa is swept).
    values : array_like, optional
        Values of ``over`` [SI]; default ``POINTS`` points over a standard range (kappa -0.3..0.3, alpha -15..15 deg,
        gamma -6..6 deg, fz 0.05..2 FNOMIN, vx 0..2 LONGVL, of the first tyre).
    fz : float or sequence of float, optional
        Normal load [N]; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    gamma, kappa, alpha : float or sequence of float, optional
        Inclination angle [rad], longitudinal slip [-], slip angle [rad]; default 0.
    vx : float or sequence of float, optional
        Forward speed [m/s]; default each tyre's LONGVL.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, with one line per tyre, curve and output (see the module docstring for the order).

    Raises
    ------
    ValueError
        For an unknown input or output name, a swept input that is also given, or inputs of an entry that the
        view sets itself.
    """
    if over not in INPUTS:
        raise ValueError(f"cannot sweep {over!r}; choose one of {', '.join(INPUTS)}")
    ys = (y,) if isinstance(y, str) else tuple(y)
    for name in ys + ((x,) if x is not None else ()):
        if name not in _QUANTITIES:
            raise ValueError(f"unknown output {name!r}; choose from {', '.join(PLOTTABLE)}")
    items = entries(tyres)
    first = items[0].tyre.params
    given: Dict[str, Optional[Values]] = {"fz": fz, "gamma": gamma, "kappa": kappa, "alpha": alpha, "vx": vx}
    if given[over] is not None:
        raise ValueError(f"{over} is swept: give its values as values=..., not {over}=...")
    defaults: Dict[str, Values] = {
        "fz": [factor * first["FNOMIN"] for factor in LOAD_FACTORS],
        "gamma": 0.0,
        "kappa": 0.0,
        "alpha": 0.0,
    }
    given = {name: defaults.get(name) if v is None and name != over else v for name, v in given.items()}
    swept = _default_sweep(over, first["FNOMIN"], first["LONGVL"]) if values is None else values
    family = _family(over, np.asarray(swept, dtype=np.float64).ravel(), given, x or over, ys)
    return _draw(items, family, ax)


def _default_sweep(over: str, fnomin: float, longvl: float) -> npt.NDArray[np.float64]:
    start, stop = {
        "kappa": (-0.3, 0.3),
        "alpha": (-15.0 / DEG, 15.0 / DEG),
        "gamma": (-6.0 / DEG, 6.0 / DEG),
        "fz": (0.05 * fnomin, 2.0 * fnomin),
        "vx": (0.0, 2.0 * longvl),
    }[over]
    return np.linspace(start, stop, POINTS)


def _family(
    over: str, values: npt.NDArray[np.float64], given: Mapping[str, Optional[Values]], x: str, ys: Tuple[str, ...]
) -> _Family:
    held = {name: np.atleast_1d(np.asarray(v, dtype=np.float64)).ravel() for name, v in given.items() if v is not None}
    names = [name for name in INPUTS if name in held]
    combos = itertools.product(*(held[name] for name in names))
    curves = tuple({name: float(v) for name, v in zip(names, combo)} for combo in combos)
    return _Family(over, values, curves or ({},), x, ys)


def _evaluate(entry: Entry, family: _Family) -> SteadyState:
    inputs: Dict[str, Any] = family.inputs()
    clash = sorted(set(inputs) & set(entry.inputs))
    if clash:
        raise ValueError(f"the options of {entry.label!r} set {', '.join(clash)}, which this view sets itself")
    fz = inputs.pop("fz")
    return entry.tyre.steady_state(fz, **inputs, **entry.inputs, options=entry.options)


def _describe(name: str, value: float) -> str:
    """``"F_z = 4000 N"``-style text of one held input."""
    q = _QUANTITIES[name]
    if name == "fz":
        return f"{q.symbol} = {value:.0f} N"
    if q.unit == "deg":
        return f"{q.symbol} = {value * q.scale:g}°"
    unit = "" if q.unit == "-" else f" {q.unit}"
    return f"{q.symbol} = {value * q.scale:g}{unit}"


def _axis_label(names: Sequence[str]) -> str:
    quantities = [_QUANTITIES[n] for n in names]
    units = {q.unit for q in quantities}
    if len(quantities) == 1:
        q = quantities[0]
        return f"{q.name} {q.symbol} [{q.unit}]"
    symbols = ", ".join(q.symbol for q in quantities)
    return f"{symbols} [{units.pop()}]" if len(units) == 1 else symbols


def _draw(items: Sequence[Entry], family: _Family, ax: Optional[Axes]) -> Axes:
    ax = new_axes() if ax is None else ax
    varying = [n for n in family.curves[0] if len({c[n] for c in family.curves}) > 1]
    constant = [n for n in family.curves[0] if n not in varying]
    keys = [(j, y) for j in range(len(family.curves)) for y in family.ys]
    key_labels = [
        ", ".join(
            ([_QUANTITIES[y].symbol] if len(family.ys) > 1 else [])
            + [_describe(n, family.curves[j][n]) for n in varying]
        )
        for j, y in keys
    ]
    xq = _QUANTITIES[family.x]
    for i, entry in enumerate(items):
        out = _evaluate(entry, family)
        for k, ((j, y), key_label) in enumerate(zip(keys, key_labels)):
            yq = _QUANTITIES[y]
            label = key_label if len(items) == 1 else f"{entry.label}: {key_label}" if key_label else entry.label
            ax.plot(
                getattr(out, family.x)[:, j] * xq.scale,
                getattr(out, y)[:, j] * yq.scale,
                color=f"C{k % 10}",
                linestyle=LINESTYLES[i % len(LINESTYLES)],
                label=label,
            )
    _legend(ax, items, key_labels)
    ax.set_xlabel(_axis_label([family.x]))
    ax.set_ylabel(_axis_label(family.ys))
    title = " and ".join(_QUANTITIES[y].symbol for y in family.ys) + f" vs {_QUANTITIES[family.x].symbol}"
    conditions = [_describe(n, family.curves[0][n]) for n in constant]
    ax.set_title(", ".join([title] + conditions), loc="left", fontsize="medium")
    ax.set_title(AXES_NOTE, loc="right", fontsize="x-small", color="0.35")
    ax.grid(True, linewidth=0.5, alpha=0.4)
    return ax


def _legend(ax: Axes, items: Sequence[Entry], key_labels: Sequence[str]) -> None:
    """One tyre: the curve labels. Several: the curves by colour, then the tyres by line style."""
    fontsize = "x-small"
    if len(items) == 1:
        if any(key_labels):
            ax.legend(fontsize=fontsize)
        return
    curves = [Line2D([], [], color=f"C{k % 10}", label=label) for k, label in enumerate(key_labels) if label]
    tyres = [
        Line2D([], [], color="0.2", linestyle=LINESTYLES[i % len(LINESTYLES)], label=entry.label)
        for i, entry in enumerate(items)
    ]
    ax.legend(handles=curves + tyres, fontsize=fontsize)


def new_axes(figsize: Tuple[float, float] = (6.4, 4.8)) -> Axes:
    """Axes on a new :class:`~matplotlib.figure.Figure` with an Agg canvas (no pyplot, no display).

    Parameters
    ----------
    figsize : (float, float)
        Width and height of the figure [in].

    Returns
    -------
    matplotlib.axes.Axes
        The Axes.
    """
    fig = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(fig)
    return fig.add_subplot()


def _loads(tyres: Tyres, fz: Optional[Values]) -> Values:
    return entries(tyres)[0].tyre.params["FNOMIN"] if fz is None else fz


def fx_kappa(
    tyres: Tyres,
    fz: Optional[Values] = None,
    gamma: Values = 0.0,
    *,
    alpha: Values = 0.0,
    kappa: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Longitudinal force F_x [kN] against longitudinal slip kappa [-].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    fz : float or sequence of float, optional
        Normal loads [N], one curve each; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    alpha : float or sequence of float
        Slip angles [rad].
    kappa : array_like, optional
        The swept slips [-]; default -0.3..0.3 (see :func:`sweep`).
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "kappa", "fx", values=kappa, fz=fz, gamma=gamma, alpha=alpha, ax=ax)


def fy_alpha(
    tyres: Tyres,
    fz: Optional[Values] = None,
    gamma: Values = 0.0,
    *,
    kappa: Values = 0.0,
    alpha: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Lateral force F_y [kN] against slip angle alpha [deg].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    fz : float or sequence of float, optional
        Normal loads [N], one curve each; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    kappa : float or sequence of float
        Longitudinal slips [-].
    alpha : array_like, optional
        The swept slip angles [rad]; default -15..15 deg (see :func:`sweep`).
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "alpha", "fy", values=alpha, fz=fz, gamma=gamma, kappa=kappa, ax=ax)


def mz_alpha(
    tyres: Tyres,
    fz: Optional[Values] = None,
    gamma: Values = 0.0,
    *,
    kappa: Values = 0.0,
    alpha: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Aligning torque M_z [N m] against slip angle alpha [deg].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    fz : float or sequence of float, optional
        Normal loads [N], one curve each; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    kappa : float or sequence of float
        Longitudinal slips [-].
    alpha : array_like, optional
        The swept slip angles [rad]; default -15..15 deg (see :func:`sweep`).
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "alpha", "mz", values=alpha, fz=fz, gamma=gamma, kappa=kappa, ax=ax)


def mx_alpha(
    tyres: Tyres,
    fz: Optional[Values] = None,
    gamma: Values = 0.0,
    *,
    kappa: Values = 0.0,
    alpha: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Overturning moment M_x [N m] against slip angle alpha [deg].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    fz : float or sequence of float, optional
        Normal loads [N], one curve each; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    kappa : float or sequence of float
        Longitudinal slips [-].
    alpha : array_like, optional
        The swept slip angles [rad]; default -15..15 deg (see :func:`sweep`).
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "alpha", "mx", values=alpha, fz=fz, gamma=gamma, kappa=kappa, ax=ax)


def trail_alpha(
    tyres: Tyres,
    fz: Optional[Values] = None,
    gamma: Values = 0.0,
    *,
    kappa: Values = 0.0,
    alpha: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Pneumatic trail t [mm] against slip angle alpha [deg].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    fz : float or sequence of float, optional
        Normal loads [N], one curve each; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    kappa : float or sequence of float
        Longitudinal slips [-].
    alpha : array_like, optional
        The swept slip angles [rad]; default -15..15 deg (see :func:`sweep`).
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "alpha", "t", values=alpha, fz=fz, gamma=gamma, kappa=kappa, ax=ax)


def mzr_alpha(
    tyres: Tyres,
    fz: Optional[Values] = None,
    gamma: Values = 0.0,
    *,
    kappa: Values = 0.0,
    alpha: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Residual torque M_zr [N m] against slip angle alpha [deg].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    fz : float or sequence of float, optional
        Normal loads [N], one curve each; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    kappa : float or sequence of float
        Longitudinal slips [-].
    alpha : array_like, optional
        The swept slip angles [rad]; default -15..15 deg (see :func:`sweep`).
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "alpha", "mzr", values=alpha, fz=fz, gamma=gamma, kappa=kappa, ax=ax)


def fy_fx(
    tyres: Tyres,
    alpha: Values = COMBINED_ALPHA,
    fz: Optional[Values] = None,
    *,
    gamma: Values = 0.0,
    kappa: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Combined slip: F_y [kN] against F_x [kN] along curves of constant slip angle.

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    alpha : float or sequence of float
        Slip angles of the curves [rad]; default 1, 2, 4, 8 deg.
    fz : float or sequence of float, optional
        Normal load [N]; default FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angle [rad].
    kappa : array_like, optional
        The swept longitudinal slips [-]; default -0.3..0.3.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "kappa", "fy", x="fx", values=kappa, fz=_loads(tyres, fz), gamma=gamma, alpha=alpha, ax=ax)


def fx_fy(
    tyres: Tyres,
    kappa: Values = COMBINED_KAPPA,
    fz: Optional[Values] = None,
    *,
    gamma: Values = 0.0,
    alpha: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Combined slip: F_x [kN] against F_y [kN] along curves of constant longitudinal slip.

    With :func:`fy_fx`, the friction ellipse.

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    kappa : float or sequence of float
        Longitudinal slips of the curves [-].
    fz : float or sequence of float, optional
        Normal load [N]; default FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angle [rad].
    alpha : array_like, optional
        The swept slip angles [rad]; default -15..15 deg.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "alpha", "fx", x="fy", values=alpha, fz=_loads(tyres, fz), gamma=gamma, kappa=kappa, ax=ax)


def mz_fx(
    tyres: Tyres,
    alpha: Values = COMBINED_ALPHA,
    fz: Optional[Values] = None,
    *,
    gamma: Values = 0.0,
    kappa: Optional[npt.ArrayLike] = None,
    ax: Optional[Axes] = None,
) -> Axes:
    """Combined slip: M_z [N m] against F_x [kN] along curves of constant slip angle.

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    alpha : float or sequence of float
        Slip angles of the curves [rad]; default 1, 2, 4, 8 deg.
    fz : float or sequence of float, optional
        Normal load [N]; default FNOMIN of the first tyre.
    gamma : float or sequence of float
        Inclination angle [rad].
    kappa : array_like, optional
        The swept longitudinal slips [-]; default -0.3..0.3.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "kappa", "mz", x="fx", values=kappa, fz=_loads(tyres, fz), gamma=gamma, alpha=alpha, ax=ax)


def kya_fz(tyres: Tyres, gamma: Values = 0.0, *, fz: Optional[npt.ArrayLike] = None, ax: Optional[Axes] = None) -> Axes:
    """Cornering stiffness K_y_alpha [N/deg] (negative in ISO-W) against load F_z [kN].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    fz : array_like, optional
        The swept loads [N]; default 0.05..2 FNOMIN.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "fz", "kya", values=fz, gamma=gamma, ax=ax)


def kxk_fz(tyres: Tyres, gamma: Values = 0.0, *, fz: Optional[npt.ArrayLike] = None, ax: Optional[Axes] = None) -> Axes:
    """Longitudinal slip stiffness K_x_kappa [kN per unit slip] against load F_z [kN].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    fz : array_like, optional
        The swept loads [N]; default 0.05..2 FNOMIN.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "fz", "kxk", values=fz, gamma=gamma, ax=ax)


def mu_fz(tyres: Tyres, gamma: Values = 0.0, *, fz: Optional[npt.ArrayLike] = None, ax: Optional[Axes] = None) -> Axes:
    """Friction coefficients mu_x and mu_y [-] (4.E13, 4.E23) against load F_z [kN].

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    gamma : float or sequence of float
        Inclination angles [rad], one curve each.
    fz : array_like, optional
        The swept loads [N]; default 0.05..2 FNOMIN.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "fz", ("mux", "muy"), values=fz, gamma=gamma, ax=ax)


def radius_fz(
    tyres: Tyres, *, vx: Optional[Values] = None, fz: Optional[npt.ArrayLike] = None, ax: Optional[Axes] = None
) -> Axes:
    """Effective rolling radius R_e and loaded radius R_l [mm] against load F_z [kN] at zero slip.

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    vx : float or sequence of float, optional
        Forward speed [m/s]; default each tyre's LONGVL.
    fz : array_like, optional
        The swept loads [N]; default 0.05..2 FNOMIN.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "fz", ("re", "rl"), values=fz, vx=vx, ax=ax)


def my_vx(
    tyres: Tyres, fz: Optional[Values] = None, *, vx: Optional[npt.ArrayLike] = None, ax: Optional[Axes] = None
) -> Axes:
    """Rolling resistance moment M_y [N m] against forward speed V_x [m/s], free rolling.

    Parameters
    ----------
    tyres : Tyres
        A Tyre, a ``(label, tyre[, options])`` entry, or a list of them (one line style each, with a legend).
    fz : float or sequence of float, optional
        Normal loads [N], one curve each; default ``LOAD_FACTORS`` x FNOMIN of the first tyre.
    vx : array_like, optional
        The swept speeds [m/s]; default 0..2 LONGVL.
    ax : matplotlib.axes.Axes, optional
        The Axes to draw on; default a new figure.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes, one line per tyre and curve.
    """
    return sweep(tyres, "vx", "my", values=vx, fz=fz, ax=ax)


VIEWS: Mapping[str, Callable[..., Axes]] = MappingProxyType(
    {
        "fx_kappa": fx_kappa,
        "fy_alpha": fy_alpha,
        "mz_alpha": mz_alpha,
        "fy_fx": fy_fx,
        "fx_fy": fx_fy,
        "mz_fx": mz_fx,
        "kya_fz": kya_fz,
        "kxk_fz": kxk_fz,
        "mu_fz": mu_fz,
        "trail_alpha": trail_alpha,
        "mzr_alpha": mzr_alpha,
        "mx_alpha": mx_alpha,
        "my_vx": my_vx,
        "radius_fz": radius_fz,
    }
)
"""Every standard view by name, each called as ``view(tyres, ax=...)`` with its defaults."""
DATASHEET_VIEWS = (
    "fx_kappa",
    "fy_alpha",
    "mz_alpha",
    "fy_fx",
    "fx_fy",
    "mz_fx",
    "kya_fz",
    "kxk_fz",
    "mu_fz",
    "trail_alpha",
    "mx_alpha",
    "radius_fz",
)
"""The views of the datasheet, row by row, three to a row."""


def _peak_rows(quantity: str, mu: float, slip: str, at: float, unit: str, inside: bool) -> List[Tuple[str, float, str]]:
    """The datasheet's rows of a peak: its |F|/F_z and its slip; a largest value at an end of the search
    (:attr:`KeyFigures.mux_peak_inside`) is shown as the largest, with no peak."""
    if inside:
        return [(f"peak {quantity}", mu, "-"), (f"  at {slip}", at, unit)]
    return [(f"largest {quantity}", mu, "-"), (f"  at {slip}, no peak", at, unit)]


def key_figure_rows(figures: KeyFigures, tyre: Tyre) -> List[Tuple[str, float, str]]:
    """The datasheet's table of key figures.

    Parameters
    ----------
    figures : KeyFigures
        The key figures of ``tyre``.
    tyre : Tyre
        The tyre, for the values of its file.

    Returns
    -------
    list of (str, float, str)
        (quantity, value in the shown unit, unit) rows.
    """
    return [
        ("load $F_z$ = FNOMIN", figures.fz, "N"),
        ("speed $V_x$ = LONGVL", figures.vx, "m/s"),
        ("pressure $p$ = INFLPRES", figures.p * 1e-3, "kPa"),
        (r"slip stiffness $K_{x\kappa}$", figures.kxk * 1e-3, "kN"),
        (r"cornering stiffness $K_{y\alpha}$", figures.kya_per_deg, "N/deg"),
        (r"camber stiffness $K_{y\gamma}$", figures.kyg_per_deg, "N/deg"),
        *_peak_rows(
            r"$|F_x|/F_z$ ($\alpha$ = 0)",
            figures.mux_peak,
            r"$\kappa$",
            figures.kappa_at_mux_peak,
            "-",
            figures.mux_peak_inside,
        ),
        *_peak_rows(
            r"$|F_y|/F_z$ ($\kappa$ = 0)",
            figures.muy_peak,
            r"$\alpha$",
            figures.alpha_at_muy_peak * DEG,
            "deg",
            figures.muy_peak_inside,
        ),
        (r"relaxation length $\sigma_x$", figures.sigmax * 1e3, "mm"),
        (r"relaxation length $\sigma_y$", figures.sigmay * 1e3, "mm"),
        ("effective rolling radius $R_e$", figures.re * 1e3, "mm"),
        ("loaded radius $R_l$", figures.rl * 1e3, "mm"),
        ("vertical stiffness $C_z$", figures.cz * 1e-3, "N/mm"),
        ("VERTICAL_STIFFNESS (file)", tyre.params["VERTICAL_STIFFNESS"] * 1e-3, "N/mm"),
    ]


def datasheet(tyre: Tyre, name: str = "tyre") -> Figure:
    """A one-page (A4) datasheet of a tyre.

    A table of key figures at the nominal load (from :func:`tyrekit.key_figures`), the file's identity and
    defaulted parameters, and the views of :data:`DATASHEET_VIEWS` at their defaults. Save with
    ``fig.savefig("sheet.png")`` (or .pdf, .svg).

    Parameters
    ----------
    tyre : Tyre
        The tyre.
    name : str
        What heads the page (e.g. the file name).

    Returns
    -------
    matplotlib.figure.Figure
        The page.
    """
    with rc_context({"font.size": DATASHEET_FONT_SIZE}):
        fig = Figure(figsize=DATASHEET_SIZE, layout="constrained")
        FigureCanvasAgg(fig)
        rows = len(DATASHEET_VIEWS) // 3
        grid = fig.add_gridspec(rows + 1, 3, height_ratios=[1.35] + [1.0] * rows)
        fig.suptitle(f"tyrekit datasheet: {name}, {AXES_NOTE}", fontsize="x-large", fontweight="bold")
        _key_figures_panel(fig.add_subplot(grid[0, :2]), tyre)
        _identity_panel(fig.add_subplot(grid[0, 2]), tyre)
        for k, view in enumerate(DATASHEET_VIEWS):
            ax = fig.add_subplot(grid[1 + k // 3, k % 3])
            VIEWS[view](tyre, ax=ax)
            ax.set_title("", loc="right")
            ax.tick_params(labelsize="small")
    return fig


def _key_figures_panel(ax: Axes, tyre: Tyre) -> None:
    ax.axis("off")
    rows = key_figure_rows(key_figures(tyre), tyre)
    half = (len(rows) + 1) // 2
    cells = [[q, f"{v:.4g}", u] for q, v, u in rows]
    for column, part in enumerate((cells[:half], cells[half:])):
        table = ax.table(
            cellText=part,
            colLabels=["key figure", "value", "unit"],
            cellLoc="left",
            colWidths=[0.30, 0.11, 0.07],
            bbox=Bbox.from_bounds(column * 0.5, 0.0, 0.49, 1.0),
        )
        table.auto_set_font_size(False)
        table.set_fontsize(DATASHEET_FONT_SIZE)
        for (r, _), cell in table.get_celld().items():
            cell.set_linewidth(0.3)
            if r == 0:
                cell.set_text_props(fontweight="bold")
    ax.set_title(
        f"key figures at $F_z$ = FNOMIN, $V_x$ = LONGVL, $p$ = INFLPRES, no camber; {AXES_NOTE}",
        loc="left",
        fontsize="small",
    )


def _identity_panel(ax: Axes, tyre: Tyre) -> None:
    ax.axis("off")
    params = tyre.params
    defaulted = ", ".join(tyre.defaulted) or "none"
    lines = [
        f"format {tyre.format}, FITTYP {tyre.given_value('FITTYP')}",
        f"PROPERTY_FILE_FORMAT {tyre.text('PROPERTY_FILE_FORMAT')}",
        f"TYRESIDE {tyre.text('TYRESIDE')}",
        f"FNOMIN {params['FNOMIN']:g} N, R0 {params['UNLOADED_RADIUS'] * 1e3:.1f} mm",
        f"LONGVL {params['LONGVL']:g} m/s, INFLPRES {params['INFLPRES'] * 1e-3:g} kPa",
        "variant mf-tyre (MF-Tyre 6.1.2 forms), limits on",
        "",
        f"defaulted parameters ({len(tyre.defaulted)}):",
        textwrap.fill(defaulted, width=44),
        "",
        "curves: loads 0.5, 1, 1.5 x FNOMIN unless stated;",
        "slip angles in degrees, forces in kN",
    ]
    ax.text(0.0, 1.0, "\n".join(lines), va="top", ha="left", transform=ax.transAxes)
    ax.set_title("file", loc="left", fontsize="small")
