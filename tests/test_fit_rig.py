"""The realistic Calspan TTC rig runs (``tyrekit.synthetic.rig``) against the statistics of the real pair they imitate.

The generated runs are written with the package's writers and read back with its readers, and checked as a
user of real rig files would: blocks found by the gaps in ET, nominal levels as per-block medians. The expected
numbers are those measured on the real cornering + drive/brake pair, written out here rather than taken from
the module's constants.
"""

from __future__ import annotations

import math
from typing import Dict, List, Union

import numpy as np
import pytest

pytest.importorskip("scipy")
from tyrekit import fit  # noqa: E402
from tyrekit.synthetic import fs_tyre, rig, rig_cornering, rig_drive_brake  # noqa: E402

SCALE = 0.2
CHANNELS = "ET V N SA IA RL RE P FX FY FZ MX MZ NFX NFY RST TSTI TSTC TSTO AMBTMP SR SL".split()
UNITS = "s kph rpm deg deg cm cm kPa N N N N-m N-m none none degC degC degC degC degC none none".split()
PRESSURES = [83.0, 70.0, 97.0]
CAMBERS = [0.0, 1.6, 3.2]
CORNERING_LOADS = [2730.0, 2200.0, 1640.0, 520.0, 2740.0, 1080.0]
DRIVE_BRAKE_LOADS = [515.0, 1640.0, 2170.0, 2730.0]
DRIVE_BRAKE_SLIP_ANGLES = [0.0, -2.4, -4.8]
SPEED = 40.0 / 3.6


def blocks(et: np.ndarray) -> List[np.ndarray]:
    """Sample indices of each block: the runs of samples between gaps of ET of over a second."""
    return np.split(np.arange(len(et)), np.flatnonzero(np.diff(et) > 1.0) + 1)


def rolling(data: fit.Dataset, block: np.ndarray) -> np.ndarray:
    """The samples of ``block`` at the test speed (the run-up left out)."""
    return block[data["vx"][block] > 0.98 * SPEED]


@pytest.fixture(scope="module")
def pair(tmp_path_factory: pytest.TempPathFactory) -> Dict[str, Union[fit.Dataset, fit.TtcRun]]:
    """Both runs at SCALE, written as .mat and .dat and read back (kappa from SL, and from SR: "<run>.sr"); the
    runs themselves as "<run>.run"."""
    folder = tmp_path_factory.mktemp("rig")
    tyre = fs_tyre()
    runs = {
        "corner": rig_cornering(tyre, seed=3, scale=SCALE),
        "drive": rig_drive_brake(tyre, seed=4, scale=SCALE),
    }
    out: Dict[str, Union[fit.Dataset, fit.TtcRun]] = {}
    for name, run in runs.items():
        fit.write_ttc_mat(run, folder / f"{name}.mat")
        fit.write_ttc_dat(run, folder / f"{name}.dat")
        out[name] = fit.read_ttc_mat(folder / f"{name}.mat", slip="SL")
        out[f"{name}.dat"] = fit.read_ttc_dat(folder / f"{name}.dat", slip="SL")
        out[f"{name}.sr"] = fit.read_ttc_mat(folder / f"{name}.mat", slip="SR")
    return {**out, **{f"{name}.run": run for name, run in runs.items()}}


def test_full_size_pair_has_the_real_blocks() -> None:
    tyre = fs_tyre()
    corner, drive = rig_cornering(tyre), rig_drive_brake(tyre)
    assert 130_000 < len(corner) + len(drive) < 142_000
    for run, count, durations in ((corner, 48, (12.49, 12.51)), (drive, 139, (2.99, 7.01))):
        assert list(run.columns) == CHANNELS and [run.units[k] for k in CHANNELS] == UNITS
        assert all(np.all(np.isfinite(v)) for v in run.columns.values())
        et = run.columns["ET"]
        parts = blocks(et)
        assert len(parts) == count
        assert np.allclose(np.diff(et)[np.diff(et) < 1.0], 0.01)
        gaps = np.diff(et)[np.diff(et) > 1.0]
        assert gaps.min() > 2.0 and gaps.max() < 20.1
        lengths = np.array([len(b) for b in parts[1:]]) / 100.0
        assert durations[0] < lengths.min() and lengths.max() < durations[1]
        assert run.columns["V"][0] < 1.0 and abs(np.median(run.columns["V"]) - 40.0) < 0.01


def test_both_writers_give_what_the_run_holds(pair) -> None:
    for name in ("corner", "drive"):
        run, data, text = pair[f"{name}.run"], pair[name], pair[f"{name}.dat"]
        assert len(data) == len(run) == len(text)
        assert any("Synthetic 16x7.5-10, 7 in rim" in note for note in data.notes + text.notes)
        np.testing.assert_allclose(data["fz"], -run.columns["FZ"])
        np.testing.assert_allclose(data["alpha"], -np.radians(run.columns["SA"]))
        np.testing.assert_allclose(data["kappa"], run.columns["SL"])
        if name == "drive":
            np.testing.assert_allclose(pair[f"{name}.sr"]["kappa"], run.columns["SR"])
            np.testing.assert_allclose(data["re"], run.columns["RE"] / 100)
        for channel in ("fx", "fy", "fz", "mz", "mx", "alpha", "gamma", "kappa", "p", "vx", "rl", "t_inner"):
            scale = np.max(np.abs(data[channel]))
            np.testing.assert_allclose(text[channel], data[channel], rtol=1e-6, atol=1e-6 * scale)
    assert pair["corner.run"].testid == "Cornering" and pair["drive.run"].testid == "Drive/Brake/Combined"


def test_nominal_levels_are_the_real_ones(pair) -> None:
    corner, drive = pair["corner"], pair["drive"]
    expected = [(p, ia, fz) for p in PRESSURES for ia in CAMBERS for fz in CORNERING_LOADS][:48]
    medians = [[np.median(corner[c][rolling(corner, b)]) for c in ("p", "gamma", "fz")] for b in blocks(corner["t"])]
    np.testing.assert_allclose(np.array(medians) * [1e-3, 180 / math.pi, 1], expected, rtol=0.015, atol=0.05)
    medians = np.array(
        [[np.median(drive[c][rolling(drive, b)]) for c in ("p", "gamma", "alpha", "fz")] for b in blocks(drive["t"])]
    ) * [1e-3, 180 / math.pi, -180 / math.pi, 1]
    nearest = []
    for column, levels in enumerate((PRESSURES, CAMBERS, DRIVE_BRAKE_SLIP_ANGLES, DRIVE_BRAKE_LOADS)):
        nearest.append(np.array(levels)[np.argmin(np.abs(medians[:, column, None] - levels), axis=1)])
        np.testing.assert_allclose(medians[:, column], nearest[-1], rtol=0.015, atol=0.05)
        assert set(nearest[-1]) == set(levels)
    pressures = nearest[0]
    assert list(pressures[np.flatnonzero(np.diff(pressures)) + 1]) == PRESSURES[1:]


def test_sweeps_reach_the_real_slips(pair) -> None:
    corner, drive = pair["corner"], pair["drive"]
    for b in blocks(corner["t"]):
        sa = np.degrees(-corner["alpha"][b])
        assert 9.5 < sa.max() < 10.0 and -10.0 < sa.min() < -9.5
        assert np.argmax(sa) < np.argmin(sa)
    for b in blocks(drive["t"]):
        kappa = drive["kappa"][b]
        assert 0.15 <= kappa.max() < 0.21 and -0.21 < kappa.min() <= -0.15
    assert np.all(np.abs(corner["kappa"]) < 0.005)


def test_load_wanders_with_the_swept_force(pair) -> None:
    for name, channel, span in (("drive", "fx", (0.07, 0.11)), ("corner", "fy", (0.03, 0.07))):
        data = pair[name]
        high = [rolling(data, b) for b in blocks(data["t"]) if np.median(data["fz"][b]) > 2600]
        assert len(high) >= 8
        for b in high:
            load = data["fz"][b]
            low, top = load.min() / np.median(load) - 1, load.max() / np.median(load) - 1
            assert span[0] < -low < span[1] and span[0] < top < span[1], (name, low, top)
            assert abs(np.corrcoef(load, data[channel][b])[0, 1]) > 0.9


def test_cornering_wheel_speed_is_blanked(pair) -> None:
    columns, corner = pair["corner.run"].columns, pair["corner"]
    moving = columns["V"] > 10.0
    assert np.all(np.abs(columns["N"]) < 1.0) and np.all(columns["N"] != 0)
    assert np.all((np.abs(columns["RE"][moving]) > 200.0))
    assert columns["RE"].min() < -1e5 and columns["RE"].max() > 1e5
    assert np.all(columns["SR"] == -1.0)
    assert np.all((corner["rl"] > 0.17) & (corner["rl"] < 0.21))
    # the free-rolling wheel's slip ratio is written as exactly -0, as the real rig writes it
    assert np.all(columns["SL"] == 0.0) and np.all(np.signbit(columns["SL"]))
    # the readers refuse all three, keep SL (data: the wheel rolled freely) and read kappa from it even when
    # asked for SR
    assert {r.channel for r in corner.refused} == {"N", "RE", "SR"}
    assert np.all(corner["kappa"] == 0.0)
    assert "omega" not in corner and "re" not in corner
    np.testing.assert_allclose(pair["corner.sr"]["kappa"], columns["SL"])
    assert any("slip channel SR refused, kappa read from SL" in n for n in pair["corner.sr"].notes)


def test_drive_brake_slips_from_both_radii(pair) -> None:
    drive, run = pair["drive"], pair["drive.run"]
    free = (np.abs(drive["fx"]) < 50) & (drive["vx"] > 0.98 * SPEED)
    assert np.sum(free) > 50
    difference = (run.columns["SR"] - run.columns["SL"])[free]
    low, middle, high = np.percentile(difference, [1, 50, 99])
    assert -0.013 < low and high < -0.005 and -0.011 < middle < -0.007
    np.testing.assert_allclose(drive["omega"] * drive["re"], drive["vx"])
    moving = drive["vx"] > 0.98 * SPEED
    effective = (drive["vx"] * (1 + drive["kappa"]) / drive["omega"])[moving]
    assert np.all((effective > drive["rl"][moving]) & (effective < 1.02 * drive["rl"][moving]))


def test_temperatures_are_the_real_ones(pair) -> None:
    for name in ("corner", "drive"):
        data = pair[name]
        for channel in ("t_inner", "t_centre", "t_outer"):
            assert 48.0 < data[channel].min() and data[channel].max() < 74.0
            assert data[channel].max() - data[channel].min() > 12.0
        assert np.all(np.abs(data["t_amb"] - 25.0) < 1.0) and np.all(np.abs(data["t_road"] - 30.0) < 2.0)
        assert np.mean(data["t_centre"][-500:]) > np.mean(data["t_centre"][:500]) + 3.0


def test_friction_follows_the_temperature(monkeypatch: pytest.MonkeyPatch) -> None:
    tyre = fs_tyre()
    warm = rig_cornering(tyre, scale=SCALE, noise=0.0)
    monkeypatch.setattr(rig, "FRICTION_TEMPERATURE", (61.0, 0.0))
    fixed = rig_cornering(tyre, scale=SCALE, noise=0.0)
    ratio = np.array(
        [
            np.max(np.abs(warm.columns["FY"][b])) / np.max(np.abs(fixed.columns["FY"][b]))
            for b in blocks(warm.columns["ET"])
        ]
    )
    assert ratio.max() - ratio.min() > 0.03 and np.all(np.abs(ratio - 1) < 0.06)
    assert tyre.params["LMUY"] == 1.0


def half_hysteresis(run: fit.TtcRun, channel: str) -> float:
    """RMS of half the difference of ``channel`` between the rising and the falling slip angle, in 0.5 deg bins,
    over the blocks after the first (the run-up)."""
    edges = np.arange(-8.0, 8.01, 0.5)
    halves = []
    for b in blocks(run.columns["ET"])[1:]:
        sa, values = run.columns["SA"][b], run.columns[channel][b]
        rising = (np.arange(len(b)) < np.argmax(sa)) | (np.arange(len(b)) > np.argmin(sa))
        means = [
            [np.mean(values[(rising == up) & (sa >= lo) & (sa < hi)]) for lo, hi in zip(edges[:-1], edges[1:])]
            for up in (True, False)
        ]
        halves.append((np.array(means[0]) - np.array(means[1])) / 2)
    return float(np.sqrt(np.mean(np.concatenate(halves) ** 2)))


def test_slip_angle_hysteresis_is_the_real_one() -> None:
    tyre = fs_tyre()
    unlagged = rig_cornering(tyre, noise=0.0, sigma_alpha=0.0)
    assert half_hysteresis(unlagged, "FY") < 15.0 and half_hysteresis(unlagged, "MZ") < 0.8
    assert 25.0 < half_hysteresis(rig_cornering(tyre, noise=0.0), "FY") < 40.0
    run = rig_cornering(tyre)
    assert 30.0 < half_hysteresis(run, "FY") < 45.0 and 1.0 < half_hysteresis(run, "MZ") < 3.0


def test_runs_are_deterministic_and_scale_is_checked() -> None:
    tyre = fs_tyre()
    one, two, other = (rig_drive_brake(tyre, seed=s, scale=0.05) for s in (1, 1, 2))
    assert all(np.array_equal(one.columns[k], two.columns[k]) for k in CHANNELS)
    assert not np.array_equal(one.columns["FX"], other.columns["FX"])
    for scale in (0.0, 1.5):
        with pytest.raises(ValueError, match="scale"):
            rig_cornering(tyre, scale=scale)


def test_run_needs_units_for_every_channel() -> None:
    with pytest.raises(ValueError, match="units"):
        fit.TtcRun({"ET": np.zeros(3), "FZ": np.zeros(3)}, {"ET": "s"}, "tyre", "test")


def intercept(data: fit.Dataset) -> float:
    """The constant of a least-squares fit of M_x on (1, F_y, F_z, gamma F_z), as measured on the real pair."""
    basis = np.column_stack([np.ones(len(data)), data["fy"], data["fz"], data["gamma"] * data["fz"]])
    return float(np.linalg.lstsq(basis, data["mx"], rcond=None)[0][0])


def test_each_run_has_its_own_mx_zero(pair) -> None:
    corner, drive = intercept(pair["corner"]), intercept(pair["drive"])
    assert -15.0 < corner < -5.0 and -70.0 < drive < -50.0
    assert -60.0 < drive - corner < -40.0
