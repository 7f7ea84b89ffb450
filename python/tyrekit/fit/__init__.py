"""Fitting Magic Formula parameters to measured tyre data: readers, conditioning, the staged fitter, reports.

>>> from tyrekit import fit                                          # doctest: +SKIP
>>> data = fit.condition(fit.read_measurements("B1320run21.dat"))   # doctest: +SKIP
>>> result = fit.fit(data)                                           # doctest: +SKIP
>>> result.tyre.write_tir("fitted.tir"); print(result.report.to_text())  # doctest: +SKIP

Needs the optional dependencies scipy and matplotlib: ``python -m pip install "tyrekit[fit]"``.
"""

from __future__ import annotations

from tyrekit.fit.condition import Tolerances, bin_average, condition, find_levels, label
from tyrekit.fit.data import (
    CHANNELS,
    Dataset,
    DataError,
    read_csv,
    read_many,
    read_measurements,
    read_ttc_dat,
    read_ttc_mat,
    read_tydex,
)

__all__ = [
    "CHANNELS",
    "Dataset",
    "DataError",
    "Tolerances",
    "bin_average",
    "condition",
    "find_levels",
    "label",
    "read_csv",
    "read_many",
    "read_measurements",
    "read_ttc_dat",
    "read_ttc_mat",
    "read_tydex",
]
