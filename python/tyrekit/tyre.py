"""A tyre in memory (its property file, read by :mod:`tyrekit.io.tir`) and the steady-state Magic Formula
evaluation."""

from __future__ import annotations

import os
from typing import Any, Iterator, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from tyrekit import _core
from tyrekit._arrays import INPUTS, flat, out_table, real_array
from tyrekit.options import DEFAULT, Options, resolve
from tyrekit.result import SteadyState, output_names

PathLike = Union[str, "os.PathLike[str]"]
ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.float64]


class ParamInfo(NamedTuple):
    """One row of the parameter table (crates/tyrekit-core/src/params.rs)."""

    name: str
    """.tir key, upper case."""
    section: str
    """.tir section, without brackets."""
    default: float
    """Value used when a file lacks the key, SI units."""
    unit: str
    """SI unit of the value ("-" for dimensionless)."""
    used: bool
    """Whether the steady-state equations read the parameter."""
    meaning: str
    """What the parameter means, with the equation it enters."""


PARAMETERS: Tuple[ParamInfo, ...] = tuple(ParamInfo(*row) for row in _core.PARAMETERS)
"""Every numeric .tir parameter tyrekit knows, in .tir section order."""


class StraightRunning(NamedTuple):
    """A tyre at straight running (section 4.3.4): offsets, near-origin stiffnesses and their equivalents."""

    alpha_ply: float
    """Equivalent ply-steer slip angle alpha_ply (4.107), (4.108) [rad]."""
    gamma_con: float
    """Equivalent conicity camber gamma_con (4.110), (4.111), on the side the tyre was measured on [rad]."""
    delta_alpha0: float
    """Slip angle offset Delta alpha_o = S_Hf at gamma = phi = 0 (4.115) [rad]."""
    mzr0: float
    """Residual torque at zero side force M_zr0 (4.117) [N m]."""
    delta0: float
    """Slip angle between zero M_z and zero F_y, delta_o = M_zr0 / C_M_alpha (4.109), (4.116) [rad]."""
    c_f_alpha: float
    """Cornering stiffness C_F_alpha = K_y_alpha0 (4.E25) [N/rad]."""
    c_f_gamma: float
    """Camber stiffness C_F_gamma = K_y_gamma0 (4.E30) [N/rad]."""
    c_m_alpha: float
    """Aligning stiffness C_M_alpha = D_t0 K_y_alpha0 (4.E48) [N m/rad]."""
    c_m_gamma: float
    """Camber torque stiffness C_M_gamma, first term of (4.E49) [N m/rad]."""


class Params(Mapping[str, float]):
    """The numeric parameters of one tyre, by .tir key (case-insensitive), SI units: a mapping.

    ``params["PCY1"]`` reads, ``params["PCY1"] = 1.3`` sets, unknown names raise KeyError;
    iteration (and ``keys()``, ``items()``) yields every name of :data:`PARAMETERS` in table order. Changes
    apply to the tyre.
    """

    def __init__(self, core: _core.Tyre) -> None:
        self._core = core

    def __getitem__(self, name: str) -> float:
        return self._core.get(name)

    def __setitem__(self, name: str, value: float) -> None:
        self._core.set(name, float(value))

    def __contains__(self, name: object) -> bool:
        if not isinstance(name, str):
            return False
        try:
            self._core.get(name)
        except KeyError:
            return False
        return True

    def __iter__(self) -> Iterator[str]:
        return (row.name for row in PARAMETERS)

    def __len__(self) -> int:
        return len(PARAMETERS)

    def update(self, values: Mapping[str, float]) -> None:
        """Set several parameters.

        Parameters
        ----------
        values : Mapping[str, float]
            Values by .tir key [SI]; an unknown name raises KeyError, and the names before it stay set.
        """
        for name, value in values.items():
            self[name] = value

    def __repr__(self) -> str:
        return f"<Params of {len(self)} values>"


class Tyre:
    """A tyre property file in memory. Create with :func:`read_tir`, :func:`parse_tir` or :meth:`Tyre.defaults`."""

    def __init__(self, core: _core.Tyre) -> None:
        self._core = core

    @classmethod
    def defaults(cls) -> Tyre:
        """A tyre with every parameter at its table default (MF 6.1)."""
        return cls(_core.Tyre.defaults())

    @property
    def core(self) -> _core.Tyre:
        """The compiled tyre this wraps (``tyrekit._core.Tyre``), for the modules of tyrekit that hand a tyre to
        the core themselves (:mod:`tyrekit.similarity`, :func:`tyre_pull`)."""
        return self._core

    @property
    def params(self) -> Params:
        """The numeric parameters by .tir key, readable and settable (SI units)."""
        return Params(self._core)

    @property
    def defaulted(self) -> Tuple[str, ...]:
        """Names of used parameters the file lacked, which took their table default."""
        return tuple(self._core.defaulted)

    @property
    def given(self) -> Tuple[str, ...]:
        """Names of the parameters the file itself gave."""
        return tuple(self._core.given)

    def given_value(self, name: str) -> str:
        """The file's value of a parameter as text (``%g``), or "absent" if the file lacks it.

        Parameters
        ----------
        name : str
            The .tir key.

        Returns
        -------
        str
            The value, or "absent".
        """
        return f"{self.params[name]:g}" if name.upper() in self.given else "absent"

    @property
    def warnings(self) -> Tuple[str, ...]:
        """Non-fatal findings of the reader, each naming its line."""
        return tuple(self._core.warnings)

    @property
    def format(self) -> str:
        """Magic Formula version of the file: "mf61", "mf62", "mf52", "mf50" or "pac2002"."""
        return self._core.format

    def text(self, key: str) -> Optional[str]:
        """The value of a text-valued key such as TYRESIDE or PROPERTY_FILE_FORMAT, unquoted.

        Parameters
        ----------
        key : str
            The .tir key.

        Returns
        -------
        str or None
            The value, or None if the file lacks the key.
        """
        return self._core.text(key)

    def to_tir_string(self) -> str:
        """The .tir property-file text of this tyre.

        Returns
        -------
        str
            The text, as :meth:`write_tir` writes it.

        Raises
        ------
        ValueError
            Naming a parameter that is NaN or infinite, or too large for the file's units
            (docs/tir-format.md#writer-errors).
        """
        return self._core.to_tir_string()

    def write_tir(self, path: PathLike) -> None:
        """Write this tyre as a .tir property file.

        Parameters
        ----------
        path : str or os.PathLike
            Where to write it.

        Raises
        ------
        OSError
            If the file cannot be written.
        ValueError
            Naming a parameter that is NaN or infinite, or too large for the file's units; no file is written
            (docs/tir-format.md#writer-errors).
        """
        self._core.write_tir(os.fspath(path))

    def steady_state(
        self,
        fz: ArrayLike,
        kappa: ArrayLike = 0.0,
        alpha: ArrayLike = 0.0,
        gamma: ArrayLike = 0.0,
        phit: ArrayLike = 0.0,
        vx: Optional[ArrayLike] = None,
        p: Optional[ArrayLike] = None,
        *,
        omega: Optional[ArrayLike] = None,
        outputs: Optional[Sequence[str]] = None,
        options: Optional[Options] = None,
        out: Optional[Array] = None,
        **changes: Any,
    ) -> SteadyState:
        """Steady-state Magic Formula 6.1.2 forces and moments (Pacejka 2012, section 4.3.2, (4.E1)-(4.E78)).

        Inputs are broadcast against each other with numpy rules; scalar inputs give 0-d outputs.
        ISO-W (TYDEX W) contact-point axes, SI units. A point with a NaN or infinite input gets NaN in every
        output (the other points are unaffected); a negative load is lift-off (forces and moments vanish);
        V_x = 0 and huge slips give finite outputs.

        Parameters
        ----------
        fz : array_like
            Normal load F_z [N] (negative is treated as 0, wheel lift-off).
        kappa : array_like
            Longitudinal slip kappa = -V_sx/|V_x| [-] (4.E5).
        alpha : array_like
            Slip angle alpha [rad].
        gamma : array_like
            Inclination (camber) angle gamma [rad].
        phit : array_like
            Turn slip phi_t [1/m] (4.75); used only with ``turn_slip=True``.
        vx : array_like, optional
            Forward speed of the wheel centre V_x [m/s]; default the file's LONGVL.
        p : array_like, optional
            Inflation pressure [Pa]; default the file's INFLPRES.
        omega : array_like, optional
            Wheel spin rate [rad/s]; default estimated from the rolling speed V_x + kappa |V_x| = R_e omega.
        outputs : sequence of str, optional
            Names of :data:`tyrekit.OUTPUT_NAMES` to compute (default all): only what they need is worked out
            (docs/outputs.md#selection), and the result has only those.
        options : Options, optional
            How to evaluate (variant, input forms, limits, turn slip, formulation, ply-steer and conicity,
            threads); default ``Options()``: MF-Tyre forms, limits on.
        out : numpy.ndarray, optional
            Where to write the outputs, as numpy's ``out=``: a writeable C-contiguous float64 array of shape
            ``(k,) + shape`` (k outputs computed, ``shape`` the broadcast shape of the inputs) that shares no memory
            with the inputs. The result's arrays are then views of its rows. A batch evaluated again and again
            into one array does not pay for fresh memory each time (docs/simd.md#out).
        **changes : Any
            Fields of :class:`Options` that override those of ``options``, e.g. ``variant="book"``,
            ``limits=False``, ``turn_slip=True``.

        Returns
        -------
        SteadyState
            One array per output computed (``.fx``, ``.fy``, ``.mz``, ..., ``.kxk``).

        Raises
        ------
        ValueError
            For an option value the core does not accept (the message lists the valid ones), an unknown output
            name (the message lists the outputs), inputs that do not broadcast, parameters the equations
            cannot use (e.g. FNOMIN <= 0), or an ``out`` of another shape, not C-contiguous, read-only or sharing
            memory with an input.
        TypeError
            For a keyword that is neither an input nor a field of :class:`Options`, for an input that is None,
            a masked array, or not real numbers (text, dates and times, objects, complex numbers), and for an
            ``out`` that is not a float64 numpy array.
        """
        chosen = DEFAULT if options is None and not changes else resolve(options, changes)
        names = _core.OUTPUT_NAMES if outputs is None else output_names(outputs)
        picked = None if outputs is None else names
        if out is None:
            # one point of plain numbers: evaluated without arrays, with the model of the last call
            point = self._core.evaluate_point(fz, kappa, alpha, gamma, phit, vx, p, omega, chosen, picked)
            if point is not None:
                return SteadyState(point, names)
        params = self.params
        vx = params["LONGVL"] if vx is None else vx
        p = params["INFLPRES"] if p is None else p
        given = (fz, kappa, alpha, gamma, phit, vx, p) + (() if omega is None else (omega,))
        shape, columns = flat(*(real_array(name, value) for name, value in zip(INPUTS, given)), constants=True)
        fz_, kappa_, alpha_, gamma_, phit_, vx_, p_, *omega_ = columns
        table = None if out is None else out_table(out, (len(names),) + shape)
        rows = self._core.evaluate(
            fz_, kappa_, alpha_, gamma_, phit_, vx_, p_, omega_[0] if omega_ else None, chosen, picked, table
        )
        return SteadyState(rows.reshape((len(names),) + shape) if out is None else out, names)

    def evaluate_table(
        self,
        fz: Array,
        kappa: Array,
        alpha: Array,
        gamma: Array,
        phit: Array,
        vx: Array,
        p: Array,
        *,
        omega: Optional[Array] = None,
        options: Optional[Options] = None,
        outputs: Optional[Sequence[str]] = None,
    ) -> Array:
        """The outputs of N points given as columns, as one (N, k) table: the fast path under
        :meth:`steady_state`, for callers that hold their inputs as columns already (the command line's
        ``eval``, the fitter, :func:`tyrekit.mfeval`).

        Parameters
        ----------
        fz, kappa, alpha, gamma, phit, vx, p : numpy.ndarray
            The inputs of :meth:`steady_state`, each a contiguous 1-D float64 array of N points.
        omega : numpy.ndarray, optional
            Wheel spin rate [rad/s] of every point, contiguous 1-D float64; default estimated.
        options : Options, optional
            How to evaluate; default ``Options()``.
        outputs : sequence of str, optional
            Names of :data:`tyrekit.OUTPUT_NAMES` to compute, in the order of the columns wanted (default all, in
            that order); only what they need is worked out (docs/outputs.md#selection).

        Returns
        -------
        numpy.ndarray
            (N, k) float64 outputs, one column per output: the transpose of the core's C-contiguous (k, N)
            result, so that each column is contiguous.

        Raises
        ------
        ValueError
            For arrays that are not contiguous float64 or not all of N points, an unknown output name (the
            message lists the outputs), or parameters the equations cannot use.
        """
        names = None if outputs is None else list(output_names(outputs))
        rows = self._core.evaluate(fz, kappa, alpha, gamma, phit, vx, p, omega, resolve(options, {}), names)
        table: Array = rows.T
        return table

    def evaluate_variants(
        self,
        names: Sequence[str],
        values: ArrayLike,
        fz: Array,
        kappa: Array,
        alpha: Array,
        gamma: Array,
        phit: Array,
        vx: Array,
        p: Array,
        *,
        omega: Optional[Array] = None,
        options: Optional[Options] = None,
        outputs: Optional[Sequence[str]] = None,
    ) -> Array:
        """The outputs of N points, as :meth:`evaluate_table` gives them, for P variants of this tyre at once: in
        one call of the core, the variants and their points split over the threads together (the
        forward-difference Jacobian of the fitter is one call).

        Parameters
        ----------
        names : sequence of str
            The m parameters (.tir keys, case-insensitive) the variants change.
        values : array_like
            (P, m) values [SI]: variant v has ``names[i]`` at ``values[v, i]`` and every other parameter as this
            tyre has it (which does not change).
        fz, kappa, alpha, gamma, phit, vx, p : numpy.ndarray
            The inputs, each a contiguous 1-D float64 array of N points.
        omega : numpy.ndarray, optional
            Wheel spin rate [rad/s] of every point; default estimated.
        options : Options, optional
            How to evaluate; default ``Options()``.
        outputs : sequence of str, optional
            Names of :data:`tyrekit.OUTPUT_NAMES` to compute, in order (default all); only what they need is worked
            out (docs/outputs.md#selection).

        Returns
        -------
        numpy.ndarray
            (P, k, N) float64: block v is the C-contiguous (k, N) outputs of variant v, row j output ``outputs[j]``.

        Raises
        ------
        KeyError
            For an unknown parameter name.
        ValueError
            For ``values`` not a (P, m) array, inputs that are not contiguous float64 of N points, an unknown output
            name, or a variant whose parameters the equations cannot use.
        """
        table = np.ascontiguousarray(values, dtype=np.float64)
        if table.ndim != 2:
            raise ValueError(f"values must be a (P, m) array, one row per variant, got shape {table.shape}")
        picked = None if outputs is None else list(output_names(outputs))
        return self._core.evaluate_variants(
            list(names), table, fz, kappa, alpha, gamma, phit, vx, p, omega, resolve(options, {}), picked
        )

    def straight_running(
        self, fz: Optional[float] = None, p: Optional[float] = None, vx: Optional[float] = None
    ) -> StraightRunning:
        """Ply-steer and conicity at straight running (Pacejka 2012, section 4.3.4; docs/errata.md#ply-conicity).

        MF-Tyre forms, no limit checks.

        Parameters
        ----------
        fz : float, optional
            Load [N]; default the file's FNOMIN.
        p : float, optional
            Inflation pressure [Pa]; default the file's NOMPRES.
        vx : float, optional
            Forward speed [m/s]; default the file's LONGVL.

        Returns
        -------
        StraightRunning
            The equivalents, offsets and stiffnesses.

        Raises
        ------
        ValueError
            For a load that is not positive (or NaN): the equivalents divide by stiffnesses that vanish with the
            load, and the pneumatic trail's equivalent diverges as 1/F_z (docs/outputs.md#straight-running).
        """
        if fz is not None and not fz > 0.0:
            raise ValueError(f"straight_running: fz = {fz} N: the load must be positive")
        params = self.params
        values = self._core.straight_running(
            float(params["FNOMIN"] if fz is None else fz),
            float(params["NOMPRES"] if p is None else p),
            float(params["LONGVL"] if vx is None else vx),
        )
        return StraightRunning(**values)

    def __repr__(self) -> str:
        return f"<Tyre format={self.format!r} FNOMIN={self.params['FNOMIN']} N>"


class Pull(NamedTuple):
    """What running straight ahead asks of a vehicle (section 4.3.4, "Tire Pull"), ISO-W."""

    steering_torque: float
    """Torque about the vertical axis holding the front wheels straight [N m]."""
    steer_angle: float
    """Front-wheel steer angle needed, counter-clockwise positive [rad]."""
    slip_angle: float
    """Vehicle slip angle, that of the rear wheels [rad]."""


Wheel = Tuple[Tyre, float, bool]
"""(tyre, load [N], mirrored): mirrored = mounted on the other side of the car than it was measured on."""


def mirrored_on(tyre: Tyre, side: str) -> bool:
    """Whether a tyre mounted on a side of the car runs mirrored to its TYRESIDE.

    Parameters
    ----------
    tyre : Tyre
        The tyre, whose file says the side it was measured on (TYRESIDE).
    side : str
        "left" or "right".

    Returns
    -------
    bool
        True if ``side`` is the other side (pass ``ply_conicity="effective-mirrored"``, or the wheel's mirrored
        flag to :func:`tyre_pull`).

    Raises
    ------
    ValueError
        If ``side`` is neither, or the file does not say LEFT or RIGHT (then say whether it is mirrored yourself).
    """
    if side.lower() not in ("left", "right"):
        raise ValueError(f"side={side!r} is not 'left' or 'right'")
    measured = (tyre.text("TYRESIDE") or "").strip().lower()
    if measured not in ("left", "right"):
        raise ValueError(
            f"the property file's TYRESIDE is {tyre.text('TYRESIDE')!r}, not LEFT or RIGHT: "
            "say whether the tyre is mirrored"
        )
    return measured != side.lower()


def tyre_pull(front: Tuple[Wheel, Wheel], rear: Tuple[Wheel, Wheel]) -> Pull:
    """Steering torque and steer angle a two-axle vehicle needs to run straight, from ply-steer and conicity.

    Each axle's side forces sum to zero in the linear near-origin model of section 4.3.4 (docs/errata.md#ply-conicity),
    with each wheel's stiffnesses at its load and the file's nominal pressure and speed; conicity reverses on a
    mirrored wheel, ply-steer does not.

    Parameters
    ----------
    front : (Wheel, Wheel)
        The (left, right) front wheels, each (tyre, load [N], mirrored).
    rear : (Wheel, Wheel)
        The (left, right) rear wheels.

    Returns
    -------
    Pull
        Steering torque, steer angle and vehicle slip angle.
    """
    wheels = [(tyre.core, bool(mirrored), float(fz)) for tyre, fz, mirrored in (*front, *rear)]
    return Pull(*_core.tyre_pull(*wheels))
