"""Typed stub of the compiled core ``tyrekit._core`` (crates/tyrekit-py)."""

from __future__ import annotations

import os
from typing import Any, Optional, Sequence, Tuple, final

import numpy as np
import numpy.typing as npt

from tyrekit.options import Options

class TirError(ValueError):
    """A property file that cannot be read."""

    file: str
    line: Optional[int]
    key: Optional[str]
    message: str

OUTPUT_NAMES: Tuple[str, ...]
OUTPUT_UNITS: Tuple[str, ...]
FORCES: Tuple[str, ...]
VARIANTS: Tuple[str, ...]
SLIP_ANGLE_INPUTS: Tuple[str, ...]
CAMBER_INPUTS: Tuple[str, ...]
FORMULATIONS: Tuple[str, ...]
PLY_CONICITY: Tuple[str, ...]
PARAMETERS: Tuple[Tuple[str, str, float, str, bool, str], ...]

def check_options(options: Options) -> None: ...
def tyre_pull(
    front_left: Tuple[Tyre, bool, float],
    front_right: Tuple[Tyre, bool, float],
    rear_left: Tuple[Tyre, bool, float],
    rear_right: Tuple[Tyre, bool, float],
) -> Tuple[float, float, float]: ...

@final
class Tyre:
    @staticmethod
    def from_path(path: str | os.PathLike[str]) -> Tyre: ...
    @staticmethod
    def from_text(text: str, source: str = ...) -> Tyre: ...
    @staticmethod
    def defaults() -> Tyre: ...
    def get(self, name: str) -> float: ...
    def set(self, name: str, value: float) -> None: ...
    @property
    def defaulted(self) -> list[str]: ...
    @property
    def given(self) -> list[str]: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def format(self) -> str: ...
    def text(self, key: str) -> Optional[str]: ...
    def to_tir_string(self) -> str: ...
    def write_tir(self, path: str | os.PathLike[str]) -> None: ...
    def evaluate(
        self,
        fz: npt.NDArray[np.float64],
        kappa: npt.NDArray[np.float64],
        alpha: npt.NDArray[np.float64],
        gamma: npt.NDArray[np.float64],
        phit: npt.NDArray[np.float64],
        vx: npt.NDArray[np.float64],
        p: npt.NDArray[np.float64],
        omega: Optional[npt.NDArray[np.float64]],
        options: Options,
        outputs: Optional[Sequence[str]] = None,
        out: Optional[npt.NDArray[np.float64]] = None,
    ) -> npt.NDArray[np.float64]: ...
    def evaluate_point(
        self,
        fz: object,
        kappa: object,
        alpha: object,
        gamma: object,
        phit: object,
        vx: object,
        p: object,
        omega: object,
        options: Options,
        outputs: Optional[Sequence[str]] = None,
    ) -> Optional[npt.NDArray[np.float64]]: ...
    def evaluate_variants(
        self,
        names: Sequence[str],
        values: npt.NDArray[np.float64],
        fz: npt.NDArray[np.float64],
        kappa: npt.NDArray[np.float64],
        alpha: npt.NDArray[np.float64],
        gamma: npt.NDArray[np.float64],
        phit: npt.NDArray[np.float64],
        vx: npt.NDArray[np.float64],
        p: npt.NDArray[np.float64],
        omega: Optional[npt.NDArray[np.float64]],
        options: Options,
        outputs: Optional[Sequence[str]] = None,
    ) -> npt.NDArray[np.float64]: ...
    def straight_running(self, fz: float, p: float, vx: float) -> dict[str, float]: ...

# --- other models of Pacejka (2012) (crates/tyrekit-py/src/curve.rs, similarity.rs, overturning.rs) -----------

_F = npt.NDArray[np.float64]

LATERAL_ARGUMENTS: Tuple[str, ...]
SLIP_QUANTITIES: Tuple[str, ...]
SIGMA_ABSCISSAE: Tuple[str, ...]
PEAK_BRANCHES: Tuple[str, ...]
CONTACT_DEFINITIONS: Tuple[str, ...]
REFERENCE_QUANTITIES: Tuple[str, ...]
TABLE_4_1: dict[str, Any]
TABLE_4_3_COUPLE: Tuple[float, float, list[float]]
TABLE_4_3_SIDE_FORCE: Tuple[float, float, float, float, float, float, float]

def curve_sine(b: float, c: float, d: float, e: float, sh: float, sv: float, delta_e: float, x: _F) -> _F: ...
def curve_cosine(b: float, c: float, d: float, e: float, sh: float, sv: float, x: _F) -> _F: ...
def curve_sine_sharp(b: float, c: float, d: float, e: float, h: float, x: _F) -> _F: ...
def curve_sine_psatan(b: float, c: float, d: float, e: float, x: _F) -> _F: ...
def psatan(x: _F) -> _F: ...
def curve_weighting(b: float, c: float, e: float, sh: float, x: _F) -> _F: ...
def cornering_stiffness(p1: float, p2: float, p3: float, fz: _F, gamma: _F) -> _F: ...
def lock_forces(fx0_locked: float, alpha: _F) -> _F: ...
def sine_features(b: float, c: float, d: float, e: float) -> Tuple[float, float, float, float]: ...
def sine_coefficients(
    peak: float, asymptote: float, peak_position: float, slope: float, branch: str = ...
) -> Tuple[float, float, float, float]: ...
def cosine_features(b: float, c: float, d: float, e: float) -> Tuple[float, float, float, float]: ...
def cosine_coefficients(
    peak: float, asymptote: float, zero_crossing: float, peak_curvature: float
) -> Tuple[float, float, float, float]: ...
def side_slip_couple(fz0: float, r0: float, q: list[float], fz: _F, fy: _F) -> _F: ...
def table43_side_force(
    fz0: float, mu_y: float, cy: float, ey: float, pky1: float, pky2: float, pky4: float, fz: _F, alpha: _F
) -> _F: ...
def circular_contact(definition: str, r_o: float, r_c: float, rho_z: _F, gamma: _F, fz: _F, fy: _F) -> _F: ...
def aligning_torque_from_axle(m_za: _F, m_ya: _F, f_xa: _F, r: _F, gamma: _F) -> _F: ...
def aligning_torque_from_axle_and_my(m_y: _F, m_za: _F, gamma: _F) -> _F: ...
def free_rolling_fx(m_z: _F, m_y: _F, r: _F, gamma: _F) -> _F: ...

@final
class Similarity:
    @staticmethod
    def table_4_1(
        fz0: float,
        a0: float,
        b: float,
        r_e: float,
        cy: float,
        ey: float,
        cz: float,
        ez: float,
        cx: float,
        ex: float,
        mu_y0: float,
        mu_x0: float,
        c: list[float],
        lateral_argument: str,
        slip: str,
        abscissa: str,
        lock_eps: float,
        n: float,
    ) -> Similarity: ...
    @staticmethod
    def mf(
        tyre: Tyre,
        vx: float,
        options: Options,
        c7: float,
        c9: float,
        c10: float,
        c11: float,
        a0: float,
        b: float,
        lateral_argument: str,
        slip: str,
        abscissa: str,
        lock_eps: float,
        n: float,
    ) -> Similarity: ...
    @staticmethod
    def exercise_4_1() -> Tuple[
        Similarity, Tuple[float, float, float, float], Tuple[float, float, float], list[float]
    ]: ...
    @staticmethod
    def exercise_4_2() -> Tuple[Similarity, list[list[float]], list[float], float, list[float]]: ...
    @property
    def kind(self) -> str: ...
    @property
    def nominal(self) -> Tuple[float, float, float]: ...
    @property
    def terms(self) -> Tuple[float, float, float, float, float, float]: ...
    def curve_factors(
        self,
    ) -> Optional[Tuple[Tuple[float, float, float], Tuple[float, float, float]]]: ...
    def reference(self, quantity: str, x: _F) -> _F: ...
    def fx_pure(self, fz: _F, mu_x: _F, mu_y: _F, gamma: _F, kappa: _F) -> _F: ...
    def fy_pure(self, fz: _F, mu_x: _F, mu_y: _F, gamma: _F, alpha: _F) -> _F: ...
    def mz_pure(self, fz: _F, mu_x: _F, mu_y: _F, gamma: _F, alpha: _F) -> _F: ...
    def combined(self, fz: _F, mu_x: _F, mu_y: _F, gamma: _F, kappa: _F, alpha: _F) -> _F: ...
    def fx_input(self, fz: _F, mu: _F, gamma: _F, fx: _F, alpha: _F) -> _F: ...
    def fx_input_cornering_stiffness(self, fz: _F, mu: _F, fx: _F) -> _F: ...
