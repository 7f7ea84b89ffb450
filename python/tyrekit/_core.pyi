"""Typed stub of the compiled core ``tyrekit._core`` (crates/tyrekit-py)."""

from __future__ import annotations

import os
from typing import Optional, Tuple

import numpy as np
import numpy.typing as npt

class TirError(ValueError):
    """A property file that cannot be read."""

    file: str
    line: Optional[int]
    key: Optional[str]
    message: str

OUTPUT_NAMES: Tuple[str, ...]
OUTPUT_UNITS: Tuple[str, ...]
VARIANTS: Tuple[str, ...]
SLIP_ANGLE_INPUTS: Tuple[str, ...]
CAMBER_INPUTS: Tuple[str, ...]
FORMULATIONS: Tuple[str, ...]
PLY_CONICITY: Tuple[str, ...]
PARAMETERS: Tuple[Tuple[str, str, float, str, bool, str], ...]

def check_options(
    variant: str = ...,
    slip_angle: Optional[str] = ...,
    camber: Optional[str] = ...,
    limits: bool = ...,
    turn_slip: bool = ...,
    formulation: Optional[str] = ...,
    ply_conicity: Optional[str] = ...,
) -> None: ...

def tyre_pull(
    front_left: Tuple[_Tyre, bool, float],
    front_right: Tuple[_Tyre, bool, float],
    rear_left: Tuple[_Tyre, bool, float],
    rear_right: Tuple[_Tyre, bool, float],
) -> Tuple[float, float, float]: ...

class _Tyre:
    @staticmethod
    def from_path(path: str | os.PathLike[str]) -> _Tyre: ...
    @staticmethod
    def from_text(text: str, source: str = ...) -> _Tyre: ...
    @staticmethod
    def defaults() -> _Tyre: ...
    def get(self, name: str) -> float: ...
    def set(self, name: str, value: float) -> None: ...
    @property
    def defaulted(self) -> list[str]: ...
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
        omega: Optional[npt.NDArray[np.float64]] = ...,
        *,
        variant: str = ...,
        slip_angle: Optional[str] = ...,
        camber: Optional[str] = ...,
        limits: bool = ...,
        turn_slip: bool = ...,
        formulation: Optional[str] = ...,
        ply_conicity: Optional[str] = ...,
        threads: Optional[int] = ...,
    ) -> npt.NDArray[np.float64]: ...
    def straight_running(self, fz: float, p: float, vx: float) -> dict[str, float]: ...
