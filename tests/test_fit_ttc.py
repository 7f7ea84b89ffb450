"""A Formula Student tyre's TTC-style test pair, fitted end to end by ``tyrekit fit``.

A cornering run (.dat, US units) and a drive/brake run (.mat, metric) in the full TTC channel layout, generated
from a known tyre on the Round-style protocol (loads 50..250 lb, inclination 0/2/4 deg, 10/12/14 psi, 25 mph,
slip-angle sweeps to 12 deg, slip-ratio sweeps to 0.15 at 0/3/6 deg) with 1 % noise and the rig's habits: a
run-up from standstill, scatter of the inclination angle, and a slip ratio that a free-rolling tyre's sweep
shows at large slip angles (from the straight-running radius). The fit must reach the noise: on the samples it
uses, its RMS error in F_x, F_y and M_z may exceed that of the tyre that made the data by 2 % at most.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import tyrekit
from conftest import TIR_DATA

pytest.importorskip("scipy")
from test_cli import run  # noqa: E402
from ttc_files import LB, MPH, PSI, write_ttc_dat, write_ttc_mat  # noqa: E402
from tyrekit import fit  # noqa: E402
from tyrekit.fit.condition import domain_mask  # noqa: E402
from tyrekit.fit.fitter import model_outputs  # noqa: E402
from tyrekit.synthetic import synthetic_run  # noqa: E402

TRUTH = TIR_DATA / "FSAE_Defaults.tir"
LOADS = np.array([50.0, 100.0, 150.0, 200.0, 250.0]) * LB
CAMBERS = np.radians([0.0, 2.0, 4.0])
PRESSURES = np.array([10.0, 12.0, 14.0]) * PSI
RUN_UP = 5.0
"""Seconds from standstill to the test speed at the start of each run."""


def rig_habits(data: fit.Dataset, rate: float, rng: np.random.Generator, cornering: bool) -> fit.Dataset:
    """A run-up from standstill, inclination scatter and, for cornering, the free-rolling slip-ratio drift."""
    m = int(RUN_UP * rate)
    ramp = np.linspace(0.0, 1.0, m)
    channels = {}
    for name, values in data.channels.items():
        head = np.full(m, values[0])
        if name in ("vx", "fz", "fx", "fy", "mz", "mx", "my"):
            head = head * ramp
        channels[name] = np.concatenate([head, values])
    channels["t"] = np.concatenate([np.arange(m) / rate, data["t"] + m / rate])
    channels["gamma"] = channels["gamma"] + math.radians(0.1) * rng.standard_normal(len(channels["t"]))
    if cornering:
        channels["kappa"] = channels["kappa"] - 0.05 * (1 - np.cos(channels["alpha"])) / (
            1 - math.cos(math.radians(12))
        )
    return fit.Dataset(channels, data.source, data.notes)


@pytest.fixture(scope="module")
def fitted_pair(tmp_path_factory: pytest.TempPathFactory):
    truth = tyrekit.read_tir(TRUTH)
    rng = np.random.default_rng(1)
    folder = tmp_path_factory.mktemp("ttc")
    corner = synthetic_run(
        truth, sweep="alpha", loads=LOADS, cambers=CAMBERS, pressures=PRESSURES, speed=25 * MPH, rate=12.0, seed=11
    )
    drive = synthetic_run(
        truth,
        sweep="kappa",
        loads=LOADS[[0, 2, 4]],
        cambers=CAMBERS,
        pressures=PRESSURES[1:],
        speed=25 * MPH,
        slip_angles=np.radians([0.0, 3.0, 6.0]),
        max_slip=0.15,
        rate=20.0,
        seed=12,
    )
    files = [folder / "B9999run4.dat", folder / "B9999run6.mat"]
    write_ttc_dat(rig_habits(corner, 12.0, rng, True), files[0], units="uscs", title="cornering")
    write_ttc_mat(rig_habits(drive, 20.0, rng, False), files[1])
    out = folder / "fitted.tir"
    result = run("fit", *map(str, files), "-o", str(out), timeout=900)
    return truth, files, out, result


def test_fit_of_a_ttc_pair_reaches_the_noise(fitted_pair) -> None:
    truth, files, out, result = fitted_pair
    assert result.returncode == 0, result.stderr
    for stage in ("fx0", "fy0", "mz0", "fx", "fy", "mz", "mx"):
        assert f"{stage}: done" in result.stderr
    assert "my: skipped: no my channel" in result.stdout
    assert "kappa of the free-rolling side-slip sweeps taken as 0" in result.stdout
    fitted = tyrekit.read_tir(out)
    data = fit.free_rolling(fit.condition(fit.read_many(files)), 0.02)
    for domain, channels in (("pure_lat", ("fy", "mz")), ("pure_long", ("fx",)), ("combined", ("fx", "fy", "mz"))):
        samples = data.select(domain_mask(data, domain, math.radians(1.0), 0.02))
        assert len(samples) > 3000
        for channel in channels:
            errors = {
                name: np.sqrt(np.mean((model_outputs(tyre, samples, (channel,))[0] - samples[channel]) ** 2))
                for name, tyre in (("fitted", fitted), ("truth", truth))
            }
            assert errors["fitted"] < 1.02 * errors["truth"], (domain, channel, errors)


def test_ttc_pair_is_read_in_iso_w_si(fitted_pair) -> None:
    _, files, _, _ = fitted_pair
    corner, drive = (fit.read_measurements(f) for f in files)
    assert not any("assumed" in n for n in drive.notes)
    for data in (corner, drive):
        rolling = data["vx"] > 11.0
        assert abs(np.median(data["vx"][rolling]) - 25 * MPH) < 1e-3
        assert np.all(data["fz"][rolling] > 0.8 * LOADS[0])
        np.testing.assert_allclose(fit.find_levels(data["gamma"][rolling], math.radians(0.4)), CAMBERS, atol=2e-3)
    np.testing.assert_allclose(fit.find_levels(corner["p"], 5e3), PRESSURES, rtol=2e-3)
    np.testing.assert_allclose(fit.find_levels(corner["fz"][corner["vx"] > 11.0], 80.0), LOADS, rtol=0.02)
    # ISO-W: a positive slip angle gives a negative side force
    lateral = corner.select((corner["vx"] > 11.0) & (np.abs(corner["alpha"]) > math.radians(2.0)))
    assert np.corrcoef(lateral["alpha"], lateral["fy"])[0, 1] < -0.8
