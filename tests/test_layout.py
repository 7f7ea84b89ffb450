"""The package layout: no old module path is kept; the public names stay where they are."""

from __future__ import annotations

import subprocess
import sys

import pytest

import tyrekit
from tyrekit import fit

REMOVED_MODULES = [
    "tyrekit.plot",
    "tyrekit.figures",
    "tyrekit.views.key_figures",
    "tyrekit.fit.data",
    "tyrekit.fit.report",
]
"""Old module paths, removed before any release (tyrekit.views.plot, tyrekit.key_figures, tyrekit.io,
tyrekit.fit.quality and tyrekit.views.fit_report hold what they re-exported)."""


@pytest.mark.parametrize("old", REMOVED_MODULES)
def test_no_old_module_path_is_kept(old: str) -> None:
    code = f"import importlib.util; print(importlib.util.find_spec({old!r}) is None)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and result.stdout.strip() == "True", result.stderr


@pytest.mark.parametrize("name", ["figures", "write_pdf"])
def test_the_report_drawing_is_in_views_only(name: str) -> None:
    from tyrekit.views import fit_report

    assert callable(getattr(fit_report, name))
    with pytest.raises(AttributeError):
        getattr(fit, name)


def test_the_public_names_stay() -> None:
    for name in tyrekit.__all__:
        assert hasattr(tyrekit, name), name
    for name in fit.__all__:
        assert hasattr(fit, name), name
    assert {"Options", "Tyre", "read_tir", "key_figures", "KeyFigures", "mfeval"} <= set(tyrekit.__all__)
    assert {"read_ttc_dat", "Dataset", "DataError", "write_ttc_mat", "TtcRun", "FitReport"} <= set(fit.__all__)
