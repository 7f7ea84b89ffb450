"""tyrekit: Magic Formula tyre models with a compiled core.

>>> import numpy as np, tyrekit
>>> tyre = tyrekit.read_tir("examples/MagicFormula61_Parameters.tir")   # doctest: +SKIP
>>> out = tyre.steady_state(4000.0, alpha=np.radians([-4.0, 0.0, 4.0]))  # doctest: +SKIP
>>> out.fy, out.mz                                                       # doctest: +SKIP

Axes are ISO-W (TYDEX W-axis, contact point), units SI throughout.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

from tyrekit._core import FORCES, OUTPUT_NAMES, OUTPUT_UNITS, TirError
from tyrekit.compat import MFEVAL_COLUMNS, mfeval
from tyrekit.examples import example_tyre
from tyrekit.io.tir import parse_tir, read_tir
from tyrekit.key_figures import KeyFigures, key_figures
from tyrekit.options import Options
from tyrekit.result import SteadyState
from tyrekit.tyre import (
    PARAMETERS,
    ParamInfo,
    Params,
    Pull,
    StraightRunning,
    Tyre,
    mirrored_on,
    tyre_pull,
)

try:
    __version__ = version("tyrekit")
except PackageNotFoundError:
    __version__ = "unknown"

__all__ = [
    "FORCES",
    "KeyFigures",
    "MFEVAL_COLUMNS",
    "OUTPUT_NAMES",
    "OUTPUT_UNITS",
    "Options",
    "PARAMETERS",
    "ParamInfo",
    "Params",
    "Pull",
    "StraightRunning",
    "SteadyState",
    "TirError",
    "Tyre",
    "example_tyre",
    "key_figures",
    "mfeval",
    "mirrored_on",
    "parse_tir",
    "read_tir",
    "tyre_pull",
]
