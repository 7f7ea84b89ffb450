"""The similarity method (Pacejka 2012, section 4.2), evaluated in the compiled core.

Off-nominal pure slip (4.21)-(4.26), combined slip with kappa as input (4.27)-(4.40) and combined slip with the
longitudinal force as input (4.41)-(4.48), all by stretching and shifting reference pure-slip curves taken at
the nominal load F_zo. The reference is either the Magic Formula curves of Pacejka (2012) with the parameters of
Table 4.1 (:meth:`Similarity.table_4_1`) or a Magic Formula tyre at its FNOMIN (:meth:`Similarity.from_tyre`).

Signs follow the reference: the curves of Pacejka (2012) are in the book's axes (F_y > 0 and M_z < 0 for
alpha > 0), an MF tyre is in ISO-W. SI units: N, N m, rad. Methods take numpy array-likes, broadcast them and
return float64 arrays of the broadcast shape (0-d for scalars).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple, Optional, Tuple

import numpy.typing as npt

from tyrekit import _core
from tyrekit._arrays import Array, columns, flat
from tyrekit.curve import Coefficients
from tyrekit.options import Options, resolve
from tyrekit.tyre import Tyre

LATERAL_ARGUMENTS: Tuple[str, ...] = _core.LATERAL_ARGUMENTS
"""Values of ``lateral_argument``: "angle" (alpha_eq from alpha, as printed in 4.24) or "tangent" (from tan alpha*)."""
SLIP_QUANTITIES: Tuple[str, ...] = _core.SLIP_QUANTITIES
"""Values of ``slip``: "theoretical" (sigma of 4.27a,b) or "practical" (kappa and tan alpha*, Figure 4.8)."""
SIGMA_ABSCISSAE: Tuple[str, ...] = _core.SIGMA_ABSCISSAE
"""Values of ``abscissa``: F_xo read at kappa = sigma/(1 + |sigma|) ("mirror", 4.30a), sigma/(1 - sigma)
("inverse", 4.30) or sigma itself ("direct")."""

_T41 = _core.TABLE_4_1


@dataclass(frozen=True)
class Table41:
    """The parameters of Table 4.1 ("Parameter Values used in Section 4.2"); the defaults are the table's."""

    fz0: float = _T41["fz0"]
    """Nominal load F_zo [N]."""
    a0: float = _T41["a0"]
    """Half the contact length at F_zo, a_o [m]."""
    b: float = _T41["b"]
    """Half the contact width b [m]."""
    r_e: float = _T41["r_e"]
    """Effective rolling radius r_e [m]."""
    cy: float = _T41["cy"]
    """Shape factor C_y of F_yo [-]."""
    ey: float = _T41["ey"]
    """Curvature factor E_y of F_yo [-]."""
    cz: float = _T41["cz"]
    """Shape factor C_z of M_zo [-]."""
    ez: float = _T41["ez"]
    """Curvature factor E_z of M_zo [-]."""
    cx: float = _T41["cx"]
    """Shape factor C_x of F_xo [-]."""
    ex: float = _T41["ex"]
    """Curvature factor E_x of F_xo [-]."""
    mu_y0: float = _T41["mu_y0"]
    """Lateral friction coefficient mu_yo [-]."""
    mu_x0: float = _T41["mu_x0"]
    """Longitudinal friction coefficient mu_xo [-]."""
    c: Tuple[float, ...] = field(default=tuple(_T41["c"]))
    """c_1 .. c_11 (c_5, c_6 [1/rad], c_7 [1/rad^2], the others [-]): (4.9), (4.12), (4.13), (4.20a,b), (4.26),
    (4.32)."""


class Forces(NamedTuple):
    """Combined-slip forces and moment, arrays of the broadcast input shape."""

    fx: Array
    """Longitudinal force F_x [N]."""
    fy: Array
    """Side force F_y [N]."""
    mz: Array
    """Aligning torque M_z [N m]."""


class FxInput(NamedTuple):
    """Side force and aligning torque with the longitudinal force as input, arrays of the broadcast shape."""

    fy: Array
    """Side force F_y [N] (4.45)."""
    mz: Array
    """Aligning torque M_z [N m] (4.47)."""


class MomentTerms(NamedTuple):
    """The aligning-torque terms of (4.26), (4.32), (4.40), (4.48)."""

    c7: float
    """c_7 [1/rad^2]: decay of the residual torque with slip, 1/(1 + c_7 alpha^2)."""
    c9: float
    """c_9 [-]: moment arm c_9 a_o F_y/F_zo of F_x."""
    c10: float
    """c_10 [-]: moment arm c_10 a_o of F_x."""
    c11: float
    """c_11 [1/rad]: moment arm c_11 b gamma of F_x."""
    a0: float
    """Half the contact length at F_zo, a_o [m]."""
    b: float
    """Half the contact width b [m]."""


NO_MOMENT_TERMS = MomentTerms(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
"""Aligning-torque terms all zero: no decay of the residual torque, no F_x moment arms."""


class Similarity:
    """A similarity model: reference pure-slip curves at F_zo, their stiffness laws and the moment terms.

    Create with :meth:`table_4_1`, :meth:`from_tyre`, :meth:`exercise_4_1` or :meth:`exercise_4_2`; the first
    two take the model's options (``lateral_argument``, ``slip``, ``abscissa``, ``lock_eps``, ``n``).
    """

    def __init__(self, core: _core.Similarity) -> None:
        self._core = core

    @classmethod
    def table_4_1(
        cls,
        table: Optional[Table41] = None,
        *,
        lateral_argument: str = "angle",
        slip: str = "theoretical",
        abscissa: str = "mirror",
        lock_eps: float = 1e-3,
        n: float = 4.0,
    ) -> Similarity:
        """The reference curves (4.6)-(4.14), (4.20a,b) of Pacejka (2012) with the parameters of a Table 4.1.

        Parameters
        ----------
        table : Table41, optional
            The parameters; default Table 4.1 (F_zo = 3000 N, C_y = 1.3, ...).
        lateral_argument : str
            "angle" (alpha_eq from alpha, as printed in 4.24) or "tangent" (from tan alpha*).
        slip : str
            Slip quantities of the combined model: "theoretical" (4.27a,b) or "practical" (kappa, tan alpha*).
        abscissa : str
            With theoretical slip, how F_xo of kappa is read against sigma: "mirror" (4.30a), "inverse" (4.30) or
            "direct".
        lock_eps : float
            The small positive quantity added to 1 + kappa in (4.27a,b) against wheel lock [-].
        n : float
            Exponent of (4.42a) (Pacejka (2012) suggests 2-8) [-].

        Returns
        -------
        Similarity
            The model.

        Raises
        ------
        ValueError
            For parameters the equations cannot use.
        """
        t = Table41() if table is None else table
        if len(t.c) != 11:
            raise ValueError(f"Table41.c has {len(t.c)} values; c_1 .. c_11 are 11")
        return cls(
            _core.Similarity.table_4_1(
                t.fz0,
                t.a0,
                t.b,
                t.r_e,
                t.cy,
                t.ey,
                t.cz,
                t.ez,
                t.cx,
                t.ex,
                t.mu_y0,
                t.mu_x0,
                [float(v) for v in t.c],
                lateral_argument,
                slip,
                abscissa,
                float(lock_eps),
                float(n),
            )
        )

    @classmethod
    def from_tyre(
        cls,
        tyre: Tyre,
        *,
        vx: Optional[float] = None,
        options: Optional[Options] = None,
        terms: MomentTerms = NO_MOMENT_TERMS,
        lateral_argument: str = "angle",
        slip: str = "theoretical",
        abscissa: str = "mirror",
        lock_eps: float = 1e-3,
        n: float = 4.0,
        **changes: Any,
    ) -> Similarity:
        """An MF tyre as the reference (crates/tyrekit-core/src/similarity/mf_reference.rs).

        F_xo, F_yo, M_zo at F_zo = FNOMIN, zero camber and turn slip, the file's INFLPRES; C_F_kappa and
        C_F_alpha from the engine's K_x_kappa, K_y_alpha, the other stiffnesses by central differences. ISO-W
        signs.

        Parameters
        ----------
        tyre : Tyre
            The reference tyre.
        vx : float, optional
            Forward speed of the reference curves [m/s]; default the file's LONGVL.
        options : Options, optional
            How the tyre is evaluated; default ``Options(limits=False)``, so that the stretched slips may leave
            the file's ranges.
        terms : MomentTerms
            The aligning-torque terms; default all zero (no decay of the residual torque, no F_x moment arms).
        lateral_argument : str
            "angle" (alpha_eq from alpha, as printed in 4.24) or "tangent" (from tan alpha*).
        slip : str
            Slip quantities of the combined model: "theoretical" (4.27a,b) or "practical" (kappa, tan alpha*).
        abscissa : str
            With theoretical slip, how F_xo of kappa is read against sigma: "mirror" (4.30a), "inverse" (4.30) or
            "direct".
        lock_eps : float
            The small positive quantity added to 1 + kappa in (4.27a,b) against wheel lock [-].
        n : float
            Exponent of (4.42a) (Pacejka (2012) suggests 2-8) [-].
        **changes : Any
            Fields of :class:`tyrekit.Options` that override those of ``options`` (e.g. ``variant="book"``).

        Returns
        -------
        Similarity
            The model.

        Raises
        ------
        ValueError
            For an option the core does not accept or parameters the reference cannot use.
        """
        speed = tyre.params["LONGVL"] if vx is None else vx
        chosen = resolve(options, changes, default=Options(limits=False))
        return cls(
            _core.Similarity.mf(
                tyre.core,
                float(speed),
                chosen,
                *terms,
                lateral_argument,
                slip,
                abscissa,
                float(lock_eps),
                float(n),
            )
        )

    @classmethod
    def exercise_4_1(cls) -> Exercise41:
        """Exercise 4.1's model and data (crates/tyrekit-core/src/similarity/exercises.rs).

        Figure 4.35, which holds C_y, E_y and the shape of C_F_alpha(F_z), is not in the transcription of
        Pacejka (2012) used here; the stand-ins are Table 4.1's C_y = 1.3, E_y = -1, c_2 = 1.33, with c_1 chosen
        so that C_F_alpha(F_zo) = 400 N/deg (see :data:`EXERCISE_4_1_STAND_INS`).
        """
        model, (fz1, mu1, g1, fx1), (fz2, mu2, g2), alphas = _core.Similarity.exercise_4_1()
        return Exercise41(cls(model), fz1, mu1, g1, fx1, fz2, mu2, g2, tuple(alphas))

    @classmethod
    def exercise_4_2(cls) -> Exercise42:
        """Exercise 4.2's curves from their features (Figures 4.36, 4.37) and the similarity model built on them
        (abscissa tan alpha, theoretical slip with (4.30a)); crates/tyrekit-core/src/similarity/exercises.rs."""
        model, (fx, fy, mz), loads, load3, alphas3 = _core.Similarity.exercise_4_2()
        return Exercise42(
            cls(model), Coefficients(*fx), Coefficients(*fy), Coefficients(*mz), tuple(loads), load3, tuple(alphas3)
        )

    @property
    def kind(self) -> str:
        """ "curves" (the Magic Formula curves of section 4.2 of Pacejka (2012)) or "mf" (an MF tyre)."""
        return self._core.kind

    @property
    def fz0(self) -> float:
        """Nominal load F_zo of the reference [N]."""
        return self._core.nominal[0]

    @property
    def mu_x0(self) -> float:
        """Longitudinal friction coefficient mu_xo of the reference [-]."""
        return self._core.nominal[1]

    @property
    def mu_y0(self) -> float:
        """Lateral friction coefficient mu_yo of the reference [-] (the mu_o of section 4.2.3)."""
        return self._core.nominal[2]

    @property
    def terms(self) -> MomentTerms:
        """The aligning-torque terms."""
        return MomentTerms(*self._core.terms)

    @property
    def stiffness_factors(self) -> Optional[Tuple[float, float, float]]:
        """(B_xo, B_yo, B_zo) of the curves of section 4.2 (4.7), (4.11) [1/rad]; None for an MF reference."""
        factors = self._core.curve_factors()
        return None if factors is None else factors[0]

    @property
    def peak_factors(self) -> Optional[Tuple[float, float, float]]:
        """(D_xo, D_yo, D_zo) of the curves of section 4.2 (4.8), (4.12) [N, N, N m]; None for an MF reference."""
        factors = self._core.curve_factors()
        return None if factors is None else factors[1]

    def _reference(self, quantity: str, x: npt.ArrayLike) -> Array:
        shape, (xs,) = flat(x)
        return self._core.reference(quantity, xs).reshape(shape)

    def fx0(self, kappa: npt.ArrayLike) -> Array:
        """Reference F_xo at pure longitudinal slip and F_zo ((4.6) for F_x).

        Parameters
        ----------
        kappa : array_like
            Longitudinal slip [-].

        Returns
        -------
        numpy.ndarray
            F_xo [N], shaped like ``kappa``.
        """
        return self._reference("fx0", kappa)

    def fy0(self, alpha: npt.ArrayLike) -> Array:
        """Reference F_yo at pure side slip and F_zo (4.6).

        Parameters
        ----------
        alpha : array_like
            Slip angle [rad].

        Returns
        -------
        numpy.ndarray
            F_yo [N], shaped like ``alpha``.
        """
        return self._reference("fy0", alpha)

    def mz0(self, alpha: npt.ArrayLike) -> Array:
        """Reference M_zo at pure side slip and F_zo (4.10).

        Parameters
        ----------
        alpha : array_like
            Slip angle [rad].

        Returns
        -------
        numpy.ndarray
            M_zo [N m], shaped like ``alpha``.
        """
        return self._reference("mz0", alpha)

    def c_f_kappa(self, fz: npt.ArrayLike) -> Array:
        """Longitudinal slip stiffness C_F_kappa(F_z) (4.20b).

        Parameters
        ----------
        fz : array_like
            Load F_z [N].

        Returns
        -------
        numpy.ndarray
            C_F_kappa [N], shaped like ``fz``.
        """
        return self._reference("c_f_kappa", fz)

    def c_f_alpha(self, fz: npt.ArrayLike) -> Array:
        """Cornering stiffness C_F_alpha(F_z) (4.9).

        Parameters
        ----------
        fz : array_like
            Load F_z [N].

        Returns
        -------
        numpy.ndarray
            C_F_alpha [N/rad], shaped like ``fz``.
        """
        return self._reference("c_f_alpha", fz)

    def c_m_alpha(self, fz: npt.ArrayLike) -> Array:
        """Aligning stiffness C_M_alpha(F_z) = t C_F_alpha (4.13).

        Parameters
        ----------
        fz : array_like
            Load F_z [N].

        Returns
        -------
        numpy.ndarray
            C_M_alpha [N m/rad], shaped like ``fz``.
        """
        return self._reference("c_m_alpha", fz)

    def c_f_gamma(self, fz: npt.ArrayLike) -> Array:
        """Camber stiffness C_F_gamma(F_z) (4.20a).

        Parameters
        ----------
        fz : array_like
            Load F_z [N].

        Returns
        -------
        numpy.ndarray
            C_F_gamma [N/rad], shaped like ``fz``.
        """
        return self._reference("c_f_gamma", fz)

    def c_m_gamma(self, fz: npt.ArrayLike) -> Array:
        """Camber moment stiffness C_M_gamma(F_z) (4.20a).

        Parameters
        ----------
        fz : array_like
            Load F_z [N].

        Returns
        -------
        numpy.ndarray
            C_M_gamma [N m/rad], shaped like ``fz``.
        """
        return self._reference("c_m_gamma", fz)

    def trail(self, fz: npt.ArrayLike) -> Array:
        """Pneumatic trail t(F_z) = C_M_alpha/C_F_alpha (4.13), (4.14).

        Parameters
        ----------
        fz : array_like
            Load F_z [N].

        Returns
        -------
        numpy.ndarray
            t [m], shaped like ``fz``.
        """
        return self._reference("trail", fz)

    def _load(self, fz: Optional[npt.ArrayLike]) -> npt.ArrayLike:
        return self.fz0 if fz is None else fz

    def fx_pure(
        self,
        kappa: npt.ArrayLike,
        *,
        fz: Optional[npt.ArrayLike] = None,
        mu_x: Optional[npt.ArrayLike] = None,
    ) -> Array:
        """F_x at pure longitudinal slip (4.21), (4.22).

        Parameters
        ----------
        kappa : array_like
            Longitudinal slip [-].
        fz : array_like, optional
            Load F_z [N]; default F_zo (<= 0 gives 0).
        mu_x : array_like, optional
            Friction coefficient mu_x [-]; default mu_xo.

        Returns
        -------
        numpy.ndarray
            F_x [N], of the broadcast shape.
        """
        mu = self.mu_x0 if mu_x is None else mu_x
        shape, cols = flat(self._load(fz), mu, self.mu_y0, 0.0, kappa)
        return self._core.fx_pure(*cols).reshape(shape)

    def fy_pure(
        self,
        alpha: npt.ArrayLike,
        *,
        fz: Optional[npt.ArrayLike] = None,
        mu_y: Optional[npt.ArrayLike] = None,
        gamma: npt.ArrayLike = 0.0,
    ) -> Array:
        """F_y at pure side slip with camber (4.23), (4.24).

        The camber shifts the curve by S_Hy = (C_F_gamma/C_F_alpha) gamma (4.17).

        Parameters
        ----------
        alpha : array_like
            Slip angle [rad].
        fz : array_like, optional
            Load F_z [N]; default F_zo.
        mu_y : array_like, optional
            Friction coefficient mu_y [-]; default mu_yo.
        gamma : array_like
            Camber [rad].

        Returns
        -------
        numpy.ndarray
            F_y [N], of the broadcast shape.
        """
        mu = self.mu_y0 if mu_y is None else mu_y
        shape, cols = flat(self._load(fz), self.mu_x0, mu, gamma, alpha)
        return self._core.fy_pure(*cols).reshape(shape)

    def mz_pure(
        self,
        alpha: npt.ArrayLike,
        *,
        fz: Optional[npt.ArrayLike] = None,
        mu_y: Optional[npt.ArrayLike] = None,
        gamma: npt.ArrayLike = 0.0,
    ) -> Array:
        """M_z at pure side slip with camber (4.25), (4.26).

        The residual torque (C_M_gamma + t C_F_gamma) gamma/(1 + c_7 alpha^2) (4.26) is added.

        Parameters
        ----------
        alpha : array_like
            Slip angle [rad].
        fz : array_like, optional
            Load F_z [N]; default F_zo.
        mu_y : array_like, optional
            Friction coefficient mu_y [-]; default mu_yo.
        gamma : array_like
            Camber [rad].

        Returns
        -------
        numpy.ndarray
            M_z [N m], of the broadcast shape.
        """
        mu = self.mu_y0 if mu_y is None else mu_y
        shape, cols = flat(self._load(fz), self.mu_x0, mu, gamma, alpha)
        return self._core.mz_pure(*cols).reshape(shape)

    def combined(
        self,
        kappa: npt.ArrayLike,
        alpha: npt.ArrayLike,
        *,
        fz: Optional[npt.ArrayLike] = None,
        mu_x: Optional[npt.ArrayLike] = None,
        mu_y: Optional[npt.ArrayLike] = None,
        gamma: npt.ArrayLike = 0.0,
    ) -> Forces:
        """F_x, F_y, M_z at longitudinal slip and slip angle together (4.27)-(4.40).

        Parameters
        ----------
        kappa : array_like
            Longitudinal slip [-].
        alpha : array_like
            Slip angle [rad].
        fz : array_like, optional
            Load F_z [N]; default F_zo.
        mu_x, mu_y : array_like, optional
            Friction coefficients [-]; default mu_xo, mu_yo.
        gamma : array_like
            Camber [rad].

        Returns
        -------
        Forces
            F_x, F_y, M_z, of the broadcast shape.
        """
        mx = self.mu_x0 if mu_x is None else mu_x
        my = self.mu_y0 if mu_y is None else mu_y
        shape, cols = flat(self._load(fz), mx, my, gamma, kappa, alpha)
        return Forces(*columns(self._core.combined(*cols), shape))

    def fx_input(
        self,
        fx: npt.ArrayLike,
        alpha: npt.ArrayLike,
        *,
        fz: Optional[npt.ArrayLike] = None,
        mu: Optional[npt.ArrayLike] = None,
        gamma: npt.ArrayLike = 0.0,
    ) -> FxInput:
        """F_y and M_z with the longitudinal force as input (4.41)-(4.48).

        F_x must lie within [-mu F_z, mu F_z] (NaN outside); at |F_x| = mu F_z the side force is 0.

        Parameters
        ----------
        fx : array_like
            Longitudinal force F_x [N].
        alpha : array_like
            Slip angle [rad].
        fz : array_like, optional
            Load F_z [N]; default F_zo.
        mu : array_like, optional
            One friction coefficient for both directions [-]; default mu_yo.
        gamma : array_like
            Camber [rad].

        Returns
        -------
        FxInput
            F_y and M_z, of the broadcast shape.
        """
        m = self.mu_y0 if mu is None else mu
        shape, cols = flat(self._load(fz), m, gamma, fx, alpha)
        return FxInput(*columns(self._core.fx_input(*cols), shape))

    def fx_input_cornering_stiffness(
        self, fx: npt.ArrayLike, *, fz: Optional[npt.ArrayLike] = None, mu: Optional[npt.ArrayLike] = None
    ) -> Array:
        """Cornering stiffness under a longitudinal force, C_F_alpha(mu, F_z, F_x) (4.42), (4.42a).

        mu F_z at wheel lock (F_x = -mu F_z), 0 at wheel spin (F_x = mu F_z).

        Parameters
        ----------
        fx : array_like
            Longitudinal force F_x [N].
        fz : array_like, optional
            Load F_z [N]; default F_zo.
        mu : array_like, optional
            Friction coefficient [-]; default mu_yo.

        Returns
        -------
        numpy.ndarray
            C_F_alpha [N/rad], of the broadcast shape.
        """
        m = self.mu_y0 if mu is None else mu
        shape, cols = flat(self._load(fz), m, fx)
        return self._core.fx_input_cornering_stiffness(*cols).reshape(shape)

    def __repr__(self) -> str:
        return f"<Similarity kind={self.kind!r} F_zo={self.fz0} N mu_xo={self.mu_x0} mu_yo={self.mu_y0}>"


EXERCISE_4_1_STAND_INS = (
    "Figure 4.35 (C_y, E_y and the shape of C_F_alpha(F_z)) is missing from the transcription of Pacejka (2012) "
    "used here; stand-ins: Table 4.1's C_y = 1.3, E_y = -1 and c_2 = 1.33 in (4.9), c_1 chosen so that "
    "C_F_alpha(F_zo) = 400 N/deg, C_F_gamma = c_5 F_z with 50 N/deg at F_zo"
)
"""What :meth:`Similarity.exercise_4_1` assumes in place of the missing Figure 4.35 data."""


class Exercise41(NamedTuple):
    """Exercise 4.1: side force with F_x as input (4.41)-(4.46), n = 4 in (4.42a)."""

    model: Similarity
    """F_zo = 3000 N, mu_o = 0.8, C_F_alpha_o = 400 N/deg, C_F_gamma_o = 50 N/deg (+ stand-ins)."""
    part1_fz: float
    """Part 1 load F_z = 4000 N."""
    part1_mu: float
    """Part 1 friction mu = 0.9."""
    part1_gamma: float
    """Part 1 camber gamma = 4 deg [rad]."""
    part1_fx: float
    """Part 1 longitudinal force F_x = 2000 N."""
    part2_fz: float
    """Part 2 load F_z = F_zo [N]."""
    part2_mu: float
    """Part 2 friction mu = mu_o."""
    part2_gamma: float
    """Part 2 camber 0 [rad]."""
    part2_alphas: Tuple[float, ...]
    """Part 2 slip angles 2, 4, 6, 8 deg [rad]."""


class Exercise42(NamedTuple):
    """Exercise 4.2: Magic Formula reference curves from their features, then the similarity method."""

    model: Similarity
    """The similarity model on these curves (F_zo = 4000 N)."""
    fx: Coefficients
    """Part 1: B, C, D, E of F_xo(kappa)."""
    fy: Coefficients
    """Part 1: B, C, D, E of F_yo(tan alpha)."""
    mz: Coefficients
    """Part 1: B, C, D, E of M_zo(tan alpha) (B < 0 as in 4.11)."""
    loads: Tuple[float, ...]
    """Part 2 loads 2000, 4000, 6000 N."""
    combined_load: float
    """Part 3 load 6000 N."""
    combined_alphas: Tuple[float, ...]
    """Part 3 slip angles 2 and 8 deg [rad]."""
