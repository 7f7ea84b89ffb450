"""``tyrekit.fit.compare``: a compared tyre measured on the fit's samples, and one fitted in the other lateral
signs (slip angle, F_y and M_z reversed, as a fit to SAE-signed data read as ISO is) recognised and measured in
those (docs/fitting.md#lateral-signs)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import tyrekit
from conftest import MF61

pytest.importorskip("scipy")
from tyrekit import fit  # noqa: E402
from tyrekit.fit.fitter import LATERAL_SIGNS, compare  # noqa: E402
from tyrekit.fit.fitter import fit as run_fit  # noqa: E402
from tyrekit.synthetic import synthetic_run  # noqa: E402


def cornering(truth: tyrekit.Tyre, reversed_signs: bool) -> fit.Dataset:
    """Side-slip sweeps of ``truth`` at three cambers (noise 1 % of the peak), in ISO-W or with the lateral signs
    reversed."""
    fz0 = truth.params["FNOMIN"]
    run = synthetic_run(
        truth, sweep="alpha", loads=(0.6 * fz0, fz0), cambers=tuple(np.radians([0.0, 2.0, 4.0])), rate=10.0, seed=7
    )
    return run.with_channels({c: -run[c] for c in LATERAL_SIGNS}) if reversed_signs else run


def fy_rows(result: fit.FitResult) -> dict:
    """Compared name -> the F_y RMS of the side-slip sweeps."""
    return {name: next(m.rms for m in ms if m.channel == "fy") for name, ms in result.report.compared}


@pytest.mark.parametrize("reversed_signs", [False, True])
def test_a_tyre_is_compared_in_the_signs_it_was_fitted_in(reversed_signs: bool) -> None:
    truth = tyrekit.read_tir(MF61)
    data = cornering(truth, reversed_signs)
    result = run_fit(fit.condition(data), stages=["fy0"])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        compared = fy_rows(compare(result, {"truth.tir": truth}))
    noise = 0.01 * np.percentile(np.abs(data["fy"]), 99)
    name = "truth.tir (lateral signs reversed)" if reversed_signs else "truth.tir"
    assert list(compared) == [name]
    # the tyre that made the data, measured in the data's signs, is off by the noise alone
    assert compared[name] < 1.5 * noise
    said = [str(w.message) for w in caught if issubclass(w.category, fit.DataWarning)]
    assert len(said) == (1 if reversed_signs else 0), said
    if reversed_signs:
        assert said[0].startswith("truth.tir: F_y RMS") and "other lateral signs" in said[0]
