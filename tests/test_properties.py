"""Properties Pacejka (2012) states for every Magic Formula tyre, checked with hypothesis on random tyres and inputs.

- Combined slip reduces to pure slip (4.E50, 4.E58: G_xalpha = 1 at alpha = 0, G_ykappa = 1 and S_Vykappa = 0 at
  kappa = 0): the combined-slip coefficients change nothing there.
- A tyre without its asymmetric terms (the shifts S_H, S_V, the sign-dependent curvatures, the residual torque
  offsets) is mirror-symmetric at zero camber: F_y(-alpha) = -F_y(alpha), M_z(-alpha) = -M_z(alpha),
  F_x(-kappa) = -F_x(kappa).
- A NaN input gives NaN in that point's outputs only; random coefficient sets raise nothing.
- The limit checks keep the outputs continuous across the range bounds and the low-speed threshold VXLOW.
"""

from __future__ import annotations

import math
from typing import Dict

import numpy as np
import pytest

import tyrekit
from conftest import TIR_DATA

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

FILES = (
    "MagicFormula61_Parameters.tir",
    "MagicFormula52_Parameters.tir",
    "MagicFormula62_Parameters.tir",
    "PacejkaBook_App3_205_60R15.tir",
    "FSAE_Defaults.tir",
    "chrono_HMMWV_pacejka.tir",
)
COMBINED_X = ("RBX1", "RBX2", "RBX3", "RCX1", "REX1", "REX2", "RHX1")
"""Coefficients of G_xalpha (4.E51)-(4.E57): F_x at alpha = 0 does not depend on them."""
COMBINED_Y = (
    "RBY1",
    "RBY2",
    "RBY3",
    "RBY4",
    "RCY1",
    "REY1",
    "REY2",
    "RHY1",
    "RHY2",
    "RVY1",
    "RVY2",
    "RVY3",
    "RVY4",
    "RVY5",
    "RVY6",
)
"""Coefficients of G_ykappa and S_Vykappa (4.E59)-(4.E67): F_y at kappa = 0 does not depend on them."""
ASYMMETRIC = (
    "PHX1",
    "PHX2",
    "PVX1",
    "PVX2",
    "PEX4",
    "RHX1",
    "PHY1",
    "PHY2",
    "PHY3",
    "PVY1",
    "PVY2",
    "PVY3",
    "PVY4",
    "PEY3",
    "PEY4",
    "RBY3",
    "RHY1",
    "RHY2",
    "RVY1",
    "RVY2",
    "RVY3",
    "RVY4",
    "QHZ1",
    "QHZ2",
    "QHZ3",
    "QHZ4",
    "QDZ6",
    "QDZ7",
    "QDZ8",
    "QDZ9",
    "QEZ4",
    "QEZ5",
)
"""The shifts, sign-dependent curvatures and residual-torque offsets: with these 0 and no camber, the tyre
behaves the same to the left and to the right."""
SETTINGS = settings(max_examples=40, deadline=None, derandomize=True)
TYRES: Dict[str, tyrekit.Tyre] = {}


def tyre(name: str) -> tyrekit.Tyre:
    """A fresh copy of the file ``name`` of the test data."""
    if name not in TYRES:
        TYRES[name] = tyrekit.read_tir(TIR_DATA / name)
    return tyrekit.parse_tir(TYRES[name].to_tir_string(), name)


loads = st.floats(0.3, 1.8)
slips = st.floats(-0.4, 0.4)


@SETTINGS
@given(
    name=st.sampled_from(FILES),
    load=loads,
    slip=slips,
    gamma=st.floats(-0.08, 0.08),
    scale=st.floats(0.5, 2.0),
    variant=st.sampled_from(["mf-tyre", "book"]),
)
def test_pure_slip_is_recovered(name: str, load: float, slip: float, gamma: float, scale: float, variant: str) -> None:
    a, b = tyre(name), tyre(name)
    for key in COMBINED_X + COMBINED_Y:
        b.params[key] = a.params[key] * scale + (0.1 if key.startswith(("RH", "RV")) else 0.0)
    fz = load * a.params["FNOMIN"]
    for t in (a, b):
        assert math.isfinite(float(t.steady_state(fz, kappa=slip, alpha=0.1, variant=variant).fx))
    fx = [float(t.steady_state(fz, kappa=slip, gamma=gamma, variant=variant).fx) for t in (a, b)]
    fy = [float(t.steady_state(fz, alpha=slip, gamma=gamma, variant=variant).fy) for t in (a, b)]
    assert fx[0] == pytest.approx(fx[1], rel=1e-12, abs=1e-9)
    assert fy[0] == pytest.approx(fy[1], rel=1e-12, abs=1e-9)


@SETTINGS
@given(
    name=st.sampled_from(FILES),
    load=loads,
    slip=st.floats(0.0, 0.4),
    kappa=st.floats(-0.2, 0.2),
    variant=st.sampled_from(["mf-tyre", "book"]),
)
def test_symmetric_tyre_is_mirror_symmetric(name: str, load: float, slip: float, kappa: float, variant: str) -> None:
    t = tyre(name)
    for key in ASYMMETRIC:
        t.params[key] = 0.0
    fz = load * t.params["FNOMIN"]
    side = t.steady_state(fz, alpha=np.array([slip, -slip]), variant=variant, limits=False)
    scale = abs(float(side.fy[0])) + 1.0
    assert float(side.fy[0]) == pytest.approx(-float(side.fy[1]), abs=1e-9 * scale)
    assert float(side.mz[0]) == pytest.approx(-float(side.mz[1]), abs=1e-9 * (abs(float(side.mz[0])) + 1.0))
    drive = t.steady_state(fz, kappa=np.array([kappa, -kappa]), variant=variant, limits=False)
    assert float(drive.fx[0]) == pytest.approx(-float(drive.fx[1]), abs=1e-9 * (abs(float(drive.fx[0])) + 1.0))
    combined = t.steady_state(fz, kappa=kappa, alpha=np.array([slip, -slip]), variant=variant, limits=False)
    assert float(combined.fy[0]) == pytest.approx(-float(combined.fy[1]), abs=1e-9 * (abs(float(combined.fy[0])) + 1.0))
    assert float(combined.fx[0]) == pytest.approx(float(combined.fx[1]), abs=1e-9 * (abs(float(combined.fx[0])) + 1.0))


@SETTINGS
@given(
    name=st.sampled_from(FILES),
    seed=st.integers(0, 2**32 - 1),
    spread=st.floats(0.0, 0.5),
    limits=st.booleans(),
    turn_slip=st.booleans(),
)
def test_random_coefficients_raise_nothing_and_nan_stays_put(
    name: str, seed: int, spread: float, limits: bool, turn_slip: bool
) -> None:
    t = tyre(name)
    rng = np.random.default_rng(seed)
    for row in tyrekit.PARAMETERS:
        if row.section.endswith("_COEFFICIENTS") and row.name[:1] in "PQRS":
            t.params[row.name] = t.params[row.name] * (1.0 + spread * rng.uniform(-1.0, 1.0))
    n = 64
    fz = t.params["FNOMIN"] * rng.uniform(0.2, 2.0, n)
    kappa, alpha = rng.uniform(-0.5, 0.5, n), rng.uniform(-0.4, 0.4, n)
    gamma, phit = rng.uniform(-0.1, 0.1, n), rng.uniform(-0.2, 0.2, n)
    vx = rng.uniform(0.5, 40.0, n)
    bad = rng.choice(n, 6, replace=False)
    inputs = [fz, kappa, alpha, gamma, phit, vx]
    for k, i in enumerate(bad):
        inputs[k % len(inputs)] = inputs[k % len(inputs)].copy()
        inputs[k % len(inputs)][i] = np.nan
    clean = np.setdiff1d(np.arange(n), bad)
    out = t.steady_state(*inputs, limits=limits, turn_slip=turn_slip)
    alone = t.steady_state(*(v[clean] for v in inputs), limits=limits, turn_slip=turn_slip)
    for name_ in tyrekit.OUTPUT_NAMES:
        values = getattr(out, name_)
        assert np.all(np.isnan(values[bad])), name_
        np.testing.assert_array_equal(values[clean], getattr(alone, name_), err_msg=name_)


@pytest.mark.parametrize("name", FILES)
@pytest.mark.parametrize(
    "channel,low,high",
    [
        ("fz", "FZMIN", "FZMAX"),
        ("kappa", "KPUMIN", "KPUMAX"),
        ("alpha", "ALPMIN", "ALPMAX"),
        ("gamma", "CAMMIN", "CAMMAX"),
        ("vx", "VXLOW", None),
    ],
)
def test_limits_are_continuous(name: str, channel: str, low: str, high: str) -> None:
    t = tyre(name)
    base = {"fz": t.params["FNOMIN"], "kappa": 0.05, "alpha": 0.05, "gamma": 0.01, "vx": t.params["LONGVL"]}
    for key in (low, high):
        if key is None:
            continue
        edge = t.params[key]
        step = 1e-7 * max(abs(edge), 1e-3)
        inputs = dict(base)
        inputs[channel] = np.array([edge - step, edge, edge + step])
        out = (
            t.steady_state(inputs.pop("fz"), **inputs)
            if channel != "fz"
            else t.steady_state(inputs.pop("fz"), **{k: v for k, v in inputs.items()})
        )
        for output in ("fx", "fy", "mz", "mx", "my"):
            values = getattr(out, output)
            span = max(float(np.max(np.abs(values))), 10.0)
            assert np.all(np.isfinite(values)), (key, output, values)
            assert np.ptp(values) < 1e-4 * span, (key, output, values)
