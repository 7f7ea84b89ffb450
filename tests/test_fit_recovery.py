"""Recovery: data generated from a known .tir on a realistic protocol, with noise of 1 % of the peak and a
slow drift, fitted from generic start values, gives curves within 1 % of the peak across the data range.

The protocol sweeps every load, camber and pressure (cambers and pressures the slow outer loops, as rigs run
them) and repeats the first condition after every third sweep and at the end: the reference sweeps from which
conditioning measures and removes the drift. Without them a drift that runs with the camber order is the
same, to the data, as a camber effect (combined M_z then 1.1-1.5 % of its peak over three noise seeds)."""

from __future__ import annotations

from typing import Dict, Sequence

import numpy as np
import pytest

import tyrekit
from conftest import BOOK_APP3, MF61

pytest.importorskip("scipy")
from tyrekit import fit  # noqa: E402
from tyrekit.fit.fitter import fit as run_fit  # noqa: E402
from tyrekit.synthetic import synthetic_run  # noqa: E402

TOLERANCE = 0.01
"""Largest |fitted - true| over the data range, as a fraction of the largest |true| there."""
RATE = 15.0
"""Samples per second of the cornering runs (8 s sweeps: 120 samples per sweep, 0.4 deg apart)."""
REFERENCE_EVERY = 3
"""The first condition is swept again after every this many sweeps."""
RATE_KAPPA = 30.0
"""Samples per second of the drive/brake runs: 240 per sweep, 0.004 apart in kappa, so that the steep part
of F_x(kappa) near the origin (the peak lies near kappa = 0.1) is sampled as a real rig samples it."""


def protocol(truth: tyrekit.Tyre) -> Dict[str, Sequence[float]]:
    fz0, p0 = truth.params["FNOMIN"], truth.params["NOMPRES"]
    return {
        "loads": (0.5 * fz0, fz0, 1.5 * fz0),
        "cambers": tuple(np.radians([0.0, 2.0, 4.0])),
        "pressures": (0.85 * p0, p0, 1.15 * p0),
    }


def worst_error(truth: tyrekit.Tyre, fitted: tyrekit.Tyre, channel: str, grid: Dict[str, np.ndarray]) -> float:
    """max |fitted - truth| / max |truth| of ``channel`` over the broadcast ``grid`` of inputs (the data range)."""
    a = getattr(truth.steady_state(vx=11.1, limits=False, **grid), channel)
    b = getattr(fitted.steady_state(vx=11.1, limits=False, **grid), channel)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(a)))


def condition_grid(levels: Dict[str, Sequence[float]], **slips: np.ndarray) -> Dict[str, np.ndarray]:
    """Every measured condition (load, camber, pressure) broadcast against the slip sweeps."""
    fz, gamma, p = np.meshgrid(levels["loads"], levels["cambers"], levels["pressures"], indexing="ij")
    grid = {"fz": fz[..., None], "gamma": gamma[..., None], "p": p[..., None]}
    grid.update({k: v for k, v in slips.items()})
    return grid


def test_recovers_pure_longitudinal_force() -> None:
    truth = tyrekit.read_tir(MF61)
    levels = protocol(truth)
    run = synthetic_run(truth, sweep="kappa", rate=RATE_KAPPA, seed=3, reference_every=REFERENCE_EVERY, **levels)
    result = run_fit(fit.condition(run, drift="reference"), stages=["fx0"])
    kappa = np.linspace(-0.25, 0.25, 101)
    error = worst_error(truth, result.tyre, "fx", condition_grid(levels, kappa=kappa))
    assert error < TOLERANCE, error
    assert result.report.metric("fx0").r2 > 0.999


def test_recovers_pure_lateral_force_and_aligning_torque() -> None:
    truth = tyrekit.read_tir(MF61)
    levels = protocol(truth)
    run = synthetic_run(truth, sweep="alpha", rate=RATE, seed=4, reference_every=REFERENCE_EVERY, **levels)
    result = run_fit(fit.condition(run, drift="reference"), stages=["fy0", "mz0"])
    alpha = np.radians(np.linspace(-12.0, 12.0, 97))
    grid = condition_grid(levels, alpha=alpha)
    errors = {c: worst_error(truth, result.tyre, c, grid) for c in ("fy", "mz")}
    assert max(errors.values()) < TOLERANCE, errors


@pytest.mark.parametrize("refine", [True, False])
def test_recovers_combined_slip(refine: bool) -> None:
    truth = tyrekit.read_tir(BOOK_APP3)
    levels = protocol(truth)
    levels["pressures"] = levels["pressures"][1:2]
    cornering = synthetic_run(truth, sweep="alpha", rate=RATE, seed=5, reference_every=REFERENCE_EVERY, **levels)
    drive_brake = synthetic_run(
        truth,
        sweep="kappa",
        rate=RATE_KAPPA,
        seed=6,
        slip_angles=np.radians([0.0, 3.0, 6.0]),
        reference_every=REFERENCE_EVERY,
        **levels,
    )
    data = fit.condition(fit.Dataset.concat([cornering, drive_brake]), drift="reference")
    result = run_fit(data, stages=["fx0", "fy0", "mz0", "fx", "fy", "mz"], refine=refine)
    kappa = np.linspace(-0.25, 0.25, 101)
    grid = condition_grid(levels, kappa=kappa[None, :], alpha=np.radians([0.0, 3.0, 6.0])[:, None])
    grid.update({k: v[..., None] for k, v in grid.items() if k in ("fz", "gamma", "p")})
    errors = {c: worst_error(truth, result.tyre, c, grid) for c in ("fx", "fy", "mz")}
    assert max(errors.values()) < TOLERANCE, errors
    mz0 = next(s for s in result.stages if s.stage == "mz0")
    # the M_z0 terms are fitted once more after the arm s of combined M_z: by the refinement, all together, or
    # without it by the refit of REFITS
    assert ("refitted after mz" in mz0.message) is not refine
    assert any(s.stage == "refine" for s in result.stages) is refine
    assert ("QBZ5", "data lack camber_signs2") in mz0.kept
    # the book tyre's residual torque slope is q_Bz9 alone (q_Bz10 = 0): the M_z0 stage chose that description
    assert "QBZ9" in mz0.fitted and any(key == "QBZ10" for key, _ in mz0.kept), mz0


def test_reference_sweeps_remove_the_drift() -> None:
    """Noise-free runs with and without drift: after compensation the drift left varies by less than 15 % of
    the drift's own range (what stays is the drift at the first reference sweep, an offset common to the run,
    and the error of interpolating linearly between the reference sweeps)."""
    truth = tyrekit.read_tir(MF61)
    levels = protocol(truth)
    clean, drifting = (
        synthetic_run(
            truth, sweep="alpha", rate=RATE, noise=0.0, drift=drift, reference_every=REFERENCE_EVERY, **levels
        )
        for drift in (0.0, 0.005)
    )
    clean = fit.condition(clean)
    raw, compensated = fit.condition(drifting), fit.condition(drifting, drift="reference")
    assert any("compensated by 10 sweeps of one reference condition" in n for n in compensated.notes)
    for channel in ("fy", "mz", "mx"):
        drift = np.ptp(raw[channel] - clean[channel])
        assert drift > 0.009 * np.max(np.abs(clean[channel]))
        assert np.ptp(compensated[channel] - clean[channel]) < 0.15 * drift, channel
