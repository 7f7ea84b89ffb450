"""``tyrekit fit`` on a rig-like Calspan pair (:mod:`tyrekit.synthetic.rig`) with no options, end to end.

A cornering run (.dat) and a drive/brake run (.mat) of a known Formula Student tyre, with the artefacts of the
real files: blocks cut by gaps in time, five and four load levels that wander with the forces by +-5 and +-9 %,
the blanked wheel speed of the cornering file (N about 0, SR = -1, RE far beyond any radius, SL exactly -0), SR
offset from SL, an M_x zero of each run's own, hysteresis of the slip and a friction level that follows the tyre
temperature. The fit must find every level, refuse the blanked channels, keep the free-rolling SL and the
drive/brake run's slip ratio through the join, fit every stage the data hold, start from a physical radius and
reach the noise: on every fitted sample of each kind of sweep, its RMS error in F_x, F_y and M_z may exceed that
of the tyre that made the data by 2 % at most; each run's M_x offset must be found, and M_x less it followed
(R^2 > 0.9).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Dict, Tuple

import numpy as np
import pytest

import tyrekit

pytest.importorskip("scipy")
pytest.importorskip("matplotlib")
from test_cli import run  # noqa: E402
from tyrekit import fit  # noqa: E402
from tyrekit.fit.condition import sweep_kinds  # noqa: E402
from tyrekit.synthetic import (  # noqa: E402
    fs_tyre,  # noqa: E402
    rig_cornering,
    rig_drive_brake,
)

SCALE = 0.2
CORNERING_LOADS = [520.0, 1080.0, 1640.0, 2200.0, 2740.0]
DRIVE_BRAKE_LOADS = [515.0, 1640.0, 2170.0, 2730.0]


@pytest.fixture(scope="module")
def fitted(tmp_path_factory: pytest.TempPathFactory) -> Tuple[tyrekit.Tyre, Tuple[Path, Path], Path, object]:
    truth = fs_tyre()
    folder = tmp_path_factory.mktemp("rig_fit")
    files = (folder / "B2356run4.dat", folder / "B2356run6.mat")
    fit.write_ttc_dat(rig_cornering(truth, seed=21, scale=SCALE), files[0])
    fit.write_ttc_mat(rig_drive_brake(truth, seed=22, scale=SCALE), files[1])
    out = folder / "fitted.tir"
    result = run("fit", *map(str, files), "-o", str(out), "--report", str(folder / "report.pdf"), timeout=900)
    return truth, files, out, result


def levels_in(report: str, name: str) -> np.ndarray:
    """The load levels the report lists for file ``name``."""
    match = re.search(rf"levels: \S*{name}: fz: \[([^\]]*)\] N \(blocks\)", report)
    assert match, report
    return np.array([float(v) for v in match.group(1).split(",")])


def test_levels_refusals_and_slip(fitted) -> None:
    _, files, _, result = fitted
    assert result.returncode == 0, result.stderr
    np.testing.assert_allclose(levels_in(result.stdout, files[0].name), CORNERING_LOADS, rtol=0.03)
    np.testing.assert_allclose(levels_in(result.stdout, files[1].name), DRIVE_BRAKE_LOADS, rtol=0.03)
    for channel in ("N", "SR", "RE"):
        assert f"{files[0].name}: channel {channel} refused" in result.stdout
    assert f"{files[1].name}: channel" not in result.stdout
    assert f"{files[0].name}: channel SL" not in result.stdout
    assert "kappa from SL" in result.stdout
    warned = [line for line in result.stderr.splitlines() if "warning" in line]
    assert warned[0] == "tyrekit: warning: stage my (My, rolling resistance) not fitted: no my channel in the data"
    # The generating tyre's F_y peaks at 12.3 deg at its FNOMIN, beyond the rig's +-9.75 deg: so does the fit's,
    # and the fit says so (docs/fitting.md#extrapolated-peaks); its F_x peak lies inside the slips swept.
    [peak] = warned[1:]
    assert "|F_y|/F_z" in peak and "beyond" in peak and "measured alpha -9.75 .. 9.7" in peak, peak
    assert "stages: 8 of 9 fitted; not fitted: my" in result.stdout
    assert re.search(r"UNLOADED_RADIUS = 0\.203\d* m \(loaded radius extrapolated to zero load\)", result.stdout)
    assert "refine: done" in result.stderr and "iteration 1," not in result.stderr


def errors(tyre: tyrekit.Tyre, data: fit.Dataset) -> Dict[Tuple[str, str], Tuple[float, float]]:
    """(kind of sweep, channel) -> (RMS error, R^2) of ``tyre`` on ``data``."""
    out = {}
    for kind, mask in sweep_kinds(data):
        part = data.select(mask)
        model = tyre.steady_state(
            part["fz"],
            kappa=part["kappa"],
            alpha=part["alpha"],
            gamma=part["gamma"],
            vx=part["vx"],
            p=part["p"],
            limits=False,
        )
        for channel in ("fx", "fy", "mz", "mx"):
            residual = getattr(model, channel) - part[channel]
            spread = np.sum((part[channel] - part[channel].mean()) ** 2)
            out[kind, channel] = (float(np.sqrt(np.mean(residual**2))), float(1 - np.sum(residual**2) / spread))
    return out


def reported_offsets(report: str) -> Dict[str, float]:
    """File name -> the M_x offset the report gives for it [N m]."""
    found = re.findall(r"offset: \S*?([^/\s]+): mx offset ([-+][\d.e+-]+) N m \(removed\)", report)
    return {name: float(value) for name, value in found}


def test_fit_reaches_the_noise(fitted) -> None:
    truth, files, out, result = fitted
    assert result.returncode == 0, result.stderr
    offsets = reported_offsets(result.stdout)
    assert set(offsets) == {files[0].name, files[1].name}, result.stdout
    # the generator's zeros (rig.CORNERING_OFFSETS, rig.DRIVE_BRAKE_OFFSETS: -10 and -70 N m)
    assert abs(offsets[files[0].name] + 10.0) < 1.5 and abs(offsets[files[1].name] + 70.0) < 1.5, offsets
    data = fit.free_rolling(fit.condition(fit.read_many(files)), 0.02)
    runs = data.files()
    data = data.with_channels({"mx": data["mx"] - np.where(runs == 0, *(offsets[f.name] for f in files))})
    mine, theirs = errors(tyrekit.read_tir(out), data), errors(truth, data)
    for key in (
        ("side-slip", "fy"),
        ("side-slip", "mz"),
        ("slip-ratio", "fx"),
        ("slip-ratio", "fy"),
        ("slip-ratio", "mz"),
    ):
        assert mine[key][0] < 1.02 * theirs[key][0], (key, mine[key], theirs[key])
    for kind in ("side-slip", "slip-ratio"):
        assert mine[kind, "mx"][1] > 0.9, mine
