"""Fitting Magic Formula parameters to measured tyre data: conditioning, the staged fitter, its quality report.

The readers of measured data are in :mod:`tyrekit.io` and re-exported here.

>>> from tyrekit import fit                                          # doctest: +SKIP
>>> data = fit.condition(fit.read_measurements("B1320run21.dat"))   # doctest: +SKIP
>>> result = fit.fit(data, progress=print)                           # doctest: +SKIP
>>> result.write_tir("fitted.tir"); print(result.report.to_text())  # doctest: +SKIP
>>> from tyrekit.views.fit_report import write_pdf                   # doctest: +SKIP
>>> write_pdf(result, "report.pdf")                                 # doctest: +SKIP

Needs the optional dependencies scipy and matplotlib (and h5py for MAT v7.3 files): ``python -m pip install
"tyrekit[fit]"``.
"""

from __future__ import annotations

from tyrekit.fit.condition import (
    Tolerances,
    bin_average,
    compensate_drift,
    condition,
    find_levels,
    free_rolling,
    label,
)
from tyrekit.fit.fitter import FitResult, Progress, StageOutcome, compare, fit, fit_files, load_files
from tyrekit.fit.quality import FitReport, StageMetrics
from tyrekit.fit.settings import Conditioning, FitError, FitSettings
from tyrekit.fit.stages import BOUNDS, CONSTRAINTS, STAGE_NAMES, STAGES, Stage
from tyrekit.io import (
    CHANNELS,
    DataError,
    Dataset,
    DataWarning,
    TtcRun,
    read_csv,
    read_many,
    read_measurements,
    read_ttc_dat,
    read_ttc_mat,
    read_tydex,
    write_ttc_dat,
    write_ttc_mat,
)

__all__ = [
    "BOUNDS",
    "CHANNELS",
    "CONSTRAINTS",
    "Conditioning",
    "Dataset",
    "DataError",
    "DataWarning",
    "FitError",
    "FitReport",
    "FitResult",
    "FitSettings",
    "Progress",
    "STAGES",
    "STAGE_NAMES",
    "Stage",
    "StageMetrics",
    "StageOutcome",
    "Tolerances",
    "TtcRun",
    "bin_average",
    "compare",
    "compensate_drift",
    "condition",
    "find_levels",
    "fit",
    "fit_files",
    "free_rolling",
    "label",
    "load_files",
    "read_csv",
    "read_many",
    "read_measurements",
    "read_ttc_dat",
    "read_ttc_mat",
    "read_tydex",
    "write_ttc_dat",
    "write_ttc_mat",
]
