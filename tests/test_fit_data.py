"""Measured-data readers: one test per file convention proving the signs, units and refusals."""

from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np
import pytest

import tyrekit
from conftest import BOOK_APP3, MF61
from tyrekit import fit
from tyrekit.fit.fitter import fit as run_fit
from tyrekit.io import implausible
from tyrekit.synthetic import synthetic_run

TTC_NAMES = ["ET", "V", "N", "SA", "IA", "RL", "RE", "P", "FX", "FY", "FZ", "MX", "MZ", "SR", "SL", "AMBTMP"]
TTC_UNITS = ["s", "kph", "rpm", "deg", "deg", "cm", "cm", "kPa", "N", "N", "N", "N-m", "N-m", "none", "none", "degC"]

# Three physical situations in SAE terms (x forward, y right, z down), 1500 N load, 40 km/h, 83 kPa:
#   cornering: SA = +4 deg: the velocity points right of the heading, the patch slides right, so the road
#              pushes the tyre left (FY_SAE < 0) and the aligning torque turns the heading towards the
#              velocity, clockwise seen from above, which is positive about z-down (MZ_SAE > 0);
#   camber:    IA = +3 deg leans the top to the right; the camber thrust points right (FY_SAE > 0);
#   driving:   SR = +0.05, the road pushes the tyre forward (FX > 0).
SITUATIONS: List[Dict[str, float]] = [
    {"SA": 4.0, "IA": 0.0, "SR": 0.0, "FX": 0.0, "FY": -800.0, "MZ": 25.0},
    {"SA": 0.0, "IA": 3.0, "SR": 0.0, "FX": 0.0, "FY": 150.0, "MZ": 0.0},
    {"SA": 0.0, "IA": 0.0, "SR": 0.05, "FX": 1200.0, "FY": 0.0, "MZ": 0.0},
]


def ttc_rows() -> np.ndarray:
    rows = []
    for i, s in enumerate(SITUATIONS):
        values = {
            "ET": 0.01 * i,
            "V": 40.0,
            "N": 600.0,
            "RL": 20.0,
            "RE": 21.0,
            "P": 83.0,
            "FZ": -1500.0,
            "MX": 10.0,
            "SL": s["SR"],
            "AMBTMP": 25.0,
            **s,
        }
        rows.append([values[n] for n in TTC_NAMES])
    return np.array(rows)


def assert_iso_physics(data: fit.Dataset) -> None:
    """The three situations, read into ISO-W, show the physics and agree in sign with the MF model."""
    tyre = tyrekit.read_tir(MF61)
    np.testing.assert_allclose(data["fz"], 1500.0)
    np.testing.assert_allclose(data["vx"], 40 / 3.6)
    np.testing.assert_allclose(data["p"], 83e3)
    cornering, camber, driving = (data.select(np.array([i])) for i in range(3))
    # cornering: ISO alpha < 0 (velocity towards -y), the road pushes towards +y, torque about +z negative
    assert cornering["alpha"][0] == pytest.approx(-math.radians(4.0))
    assert cornering["fy"][0] == 800.0 and cornering["mz"][0] == -25.0
    model = tyre.steady_state(1500.0, alpha=cornering["alpha"], limits=False)
    assert np.sign(model.fy) == np.sign(cornering["fy"]) and np.sign(model.mz) == np.sign(cornering["mz"])
    # camber: ISO gamma > 0 (top towards -y), thrust towards -y
    assert camber["gamma"][0] == pytest.approx(math.radians(3.0)) and camber["fy"][0] == -150.0
    thrust = tyre.steady_state(1500.0, gamma=[camber["gamma"][0], 0.0], limits=False).fy
    assert np.sign(thrust[0] - thrust[1]) == np.sign(camber["fy"][0])
    # driving: kappa > 0 and fx > 0 in both frames
    assert driving["kappa"][0] == 0.05 and driving["fx"][0] == 1200.0
    assert tyre.steady_state(1500.0, kappa=0.05, limits=False).fx > 0
    assert data["mx"][0] == 10.0
    if "rl" in data:
        np.testing.assert_allclose(data["rl"], 0.20)


def write_ttc_dat(path: Path, names: List[str] = TTC_NAMES, units: List[str] = TTC_UNITS) -> None:
    lines = ["Run 8: synthetic cornering, drive and camber samples", "\t".join(names), "\t".join(units)]
    lines += ["\t".join(f"{v:g}" for v in row) for row in ttc_rows()]
    path.write_text("\n".join(lines) + "\n")


def test_ttc_dat_signs_and_units(tmp_path: Path) -> None:
    path = tmp_path / "run8.dat"
    write_ttc_dat(path)
    data = fit.read_ttc_dat(path)
    assert_iso_physics(data)
    assert data["omega"][0] == pytest.approx(600 * 2 * math.pi / 60)
    assert any("synthetic cornering" in n for n in data.notes)


def test_ttc_dat_english_units_are_converted(tmp_path: Path) -> None:
    path = tmp_path / "run8_usc.dat"
    units = [
        "s",
        "mph",
        "rpm",
        "deg",
        "deg",
        "in",
        "in",
        "psi",
        "lb",
        "lb",
        "lb",
        "ft-lb",
        "ft-lb",
        "none",
        "none",
        "degF",
    ]
    write_ttc_dat(path, units=units)
    data = fit.read_ttc_dat(path)
    np.testing.assert_allclose(data["fz"], 1500 * 4.4482216152605)
    np.testing.assert_allclose(data["p"], 83 * 6894.757293168361)
    np.testing.assert_allclose(data["vx"], 40 * 0.44704)
    np.testing.assert_allclose(data["rl"], 20 * 0.0254)
    np.testing.assert_allclose(data["t_amb"], (25 - 32) * 5 / 9)


def test_ttc_dat_unknown_unit_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "bad.dat"
    units = list(TTC_UNITS)
    units[TTC_NAMES.index("FY")] = "kgf"
    write_ttc_dat(path, units=units)
    with pytest.raises(fit.DataError, match="bad.dat: channel FY: unit 'kgf'"):
        fit.read_ttc_dat(path)


def test_ttc_mat_signs_and_units(tmp_path: Path) -> None:
    scipy_io = pytest.importorskip("scipy.io")
    rows = ttc_rows()
    variables = {n: rows[:, j].reshape(-1, 1) for j, n in enumerate(TTC_NAMES)}
    variables["channel"] = {"name": np.array(TTC_NAMES, dtype=object), "units": np.array(TTC_UNITS, dtype=object)}
    variables["tireid"] = "Hoosier 43075 16x7.5-10 R25B"
    variables["testid"] = "Cornering"
    path = tmp_path / "B1654run8.mat"
    scipy_io.savemat(path, variables)
    data = fit.read_measurements(path)
    assert_iso_physics(data)
    assert any("R25B" in n for n in data.notes)
    del variables["channel"]
    scipy_io.savemat(path, variables)
    assumed = fit.read_ttc_mat(path)
    np.testing.assert_array_equal(assumed["fy"], data["fy"])
    assert any("assumed" in n for n in assumed.notes)


def test_ttc_slip_channel_choice(tmp_path: Path) -> None:
    path = tmp_path / "run.dat"
    write_ttc_dat(path)
    assert fit.read_ttc_dat(path, slip="SL")["kappa"][2] == 0.05
    assert any("kappa from SL" in n for n in fit.read_ttc_dat(path, slip="SL").notes)


TYDEX = """\
**HEADER
RELEASE  Release of TYDEX-Format                   1.3
**CONSTANTS
!---------!-----------------------------!---------!---------!
INFLPRES  Inflation pressure              kPa       83
TESTRIG   Test rig                                  DEMO
**MEASURCHANNELS
!---------!-----------------------------!---------!---------!
RUNTIME   Time                            s         1
TRAVVEL   Travel velocity                 km/h      1
SLIPANGL  Slip angle                      deg       1
INCLANGL  Inclination angle               deg       1
LONGSLIP  Longitudinal slip               %         1
FZW       Normal force                    N         10
FXW       Longitudinal force              N         1
FYW       Lateral force                   N         1
MXW       Overturning moment              Nm        1
MZW       Aligning moment                 Nm        1
TEMPTYRE  Tread temperature               degC      1
**MEASURDATA
0.00 40 -4 0 0 150 0 800 10 -25 40
0.01 40 0 3 0 150 0 -150 10 0 40
0.02 40 0 0 5 150 1200 0 10 0 40
**END
"""


def test_tydex_iso_axes_units_and_factors(tmp_path: Path) -> None:
    path = tmp_path / "run.tdx"
    path.write_text(TYDEX)
    data = fit.read_measurements(path)
    assert_iso_physics(data)  # W-axis values kept; FZW factor 10, LONGSLIP %, INFLPRES from the constants
    assert any("TEMPTYRE" in n for n in data.notes)


def test_tydex_unknown_unit_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "bad.tdx"
    path.write_text(
        TYDEX.replace("FYW       Lateral force                   N  ", "FYW       Lateral force                   kp ")
    )
    with pytest.raises(fit.DataError, match="FYW: unit 'kp'"):
        fit.read_tydex(path)


def test_csv_with_a_column_map_flips_sae_signs(tmp_path: Path) -> None:
    path = tmp_path / "run.csv"
    rows = ttc_rows()
    path.write_text(",".join(TTC_NAMES) + "\n" + "\n".join(",".join(f"{v:g}" for v in r) for r in rows) + "\n")
    deg = math.pi / 180
    column_map = {
        "t": "ET",
        "vx": ("V", 1 / 3.6),
        "alpha": ("SA", -deg),
        "gamma": ("IA", deg),
        "p": ("P", 1e3),
        "fx": "FX",
        "fy": ("FY", -1.0),
        "fz": ("FZ", -1.0),
        "mx": "MX",
        "mz": ("MZ", -1.0),
        "kappa": "SR",
    }
    assert_iso_physics(fit.read_csv(path, column_map))
    with pytest.raises(fit.DataError, match="no column 'SLIP'"):
        fit.read_csv(path, {"fz": "FZ", "kappa": "SLIP"})


def test_csv_in_channel_names_needs_no_map(tmp_path: Path) -> None:
    path = tmp_path / "iso.csv"
    path.write_text("FZ,alpha,fy\n1500,0.05,-900\n")
    data = fit.read_measurements(path)
    assert data["fy"][0] == -900.0 and data["alpha"][0] == 0.05


def test_unknown_suffix_is_refused(tmp_path: Path) -> None:
    with pytest.raises(fit.DataError, match="unknown measurement file type '.xlsx'"):
        fit.read_measurements(tmp_path / "run.xlsx")


def test_concat_makes_time_continuous() -> None:
    a = fit.Dataset({"t": np.array([0.0, 1.0]), "fz": np.array([1.0, 2.0]), "fy": np.array([3.0, 4.0])}, "a")
    b = fit.Dataset({"t": np.array([5.0, 6.0]), "fz": np.array([1.0, 2.0])}, "b")
    with pytest.warns(fit.DataWarning, match="b: has no channel fy, which other files of the join have"):
        joined = fit.Dataset.concat([a, b])
    np.testing.assert_array_equal(joined["t"], [0.0, 1.0, 2.0, 3.0])
    np.testing.assert_array_equal(joined["fy"], [3.0, 4.0, np.nan, np.nan])


def test_a_slip_ratio_of_zero_is_data_where_the_wheel_rolls_freely() -> None:
    n = 200
    vx, fz = np.full(n, 11.0), np.full(n, 1500.0)
    free = {"vx": vx, "fz": fz, "fx": np.linspace(-30.0, 20.0, n)}
    driven = {"vx": vx, "fz": fz, "fx": np.linspace(-1500.0, 1500.0, n)}
    assert implausible("kappa", np.full(n, -0.0), free) == ""
    assert "not a free-rolling wheel" in implausible("kappa", np.zeros(n), driven)
    assert implausible("kappa", np.full(n, 0.01), free) == "constant at 0.01"
    assert implausible("fx", np.zeros(n), free) == "constant at 0"


def write_csv(data: fit.Dataset, path: Path, channels: Tuple[str, ...]) -> None:
    """``channels`` of ``data`` as a CSV of columns named like them (ISO-W, SI)."""
    np.savetxt(
        path, np.column_stack([data[c] for c in channels]), delimiter=",", header=",".join(channels), comments=""
    )


CSV_CHANNELS = ("t", "fz", "kappa", "alpha", "gamma", "vx", "fx", "fy", "mz")


def test_a_kappa_column_at_zero_survives_a_csv_join_and_both_sweeps_are_fitted(tmp_path: Path) -> None:
    truth = tyrekit.read_tir(BOOK_APP3)
    loads = (2000.0, 4000.0, 6000.0)
    cornering = synthetic_run(truth, sweep="alpha", loads=loads, rate=10.0, seed=3)
    braking = synthetic_run(truth, sweep="kappa", loads=loads, rate=10.0, seed=4)
    assert np.all(cornering["kappa"] == 0.0)
    write_csv(cornering, tmp_path / "alpha.csv", CSV_CHANNELS)
    write_csv(braking, tmp_path / "kappa.csv", CSV_CHANNELS)
    alone = fit.read_csv(tmp_path / "alpha.csv")
    assert "kappa" in alone and not alone.refused
    with warnings.catch_warnings():
        warnings.simplefilter("error", fit.DataWarning)
        joined = fit.read_many([tmp_path / "alpha.csv", tmp_path / "kappa.csv"])
    np.testing.assert_array_equal(joined["kappa"], np.concatenate([cornering["kappa"], braking["kappa"]]))
    result = run_fit(fit.condition(joined), stages=["fx0", "fy0"], refine=False)
    assert [o.skipped for o in result.stages] == ["", ""]
    assert result.report.metric("fx0").r2 > 0.99 and result.report.metric("fy0").r2 > 0.99


def test_a_join_fills_a_known_kappa_and_warns_of_an_unknown_one() -> None:
    n = 300
    common = {"t": np.arange(n) * 0.1, "fz": np.full(n, 1500.0), "alpha": np.linspace(-0.1, 0.1, n)}
    swept = fit.Dataset({**common, "kappa": np.linspace(-0.2, 0.2, n), "fx": np.linspace(-1500, 1500, n)}, "db")
    free = fit.Dataset({**common, "fx": np.linspace(-40.0, 10.0, n)}, "cornering")
    driven = fit.Dataset({**common, "fx": np.linspace(-1500, 1500, n)}, "braking")
    joined = fit.Dataset.concat([free, swept])
    assert np.all(joined["kappa"][:n] == 0.0)
    assert any("cornering: no slip ratio; kappa = 0 filled in" in note for note in joined.notes)
    with pytest.warns(fit.DataWarning, match="braking: has no channel kappa"):
        joined = fit.Dataset.concat([driven, swept])
    assert np.all(np.isnan(joined["kappa"][:n])) and np.all(np.isfinite(joined["kappa"][n:]))
    with pytest.warns(fit.DataWarning, match=f"{n} samples without a finite kappa left out of the fit"):
        result = run_fit(joined, stages=["fx0"], refine=False)
    assert result.stages[0].samples <= n


def test_a_stage_without_its_sweeps_warns_and_says_what_it_lacked() -> None:
    truth = tyrekit.read_tir(BOOK_APP3)
    data = fit.condition(synthetic_run(truth, sweep="alpha", loads=(2000.0, 4000.0), rate=8.0, seed=5))
    with pytest.warns(
        fit.DataWarning,
        match=r"stage fx0 \(Fx, pure longitudinal slip\) not fitted: 0 samples of "
        r"slip-ratio sweeps \(kappa swept within a block\) at alpha ~ 0",
    ):
        result = run_fit(data, stages=["fx0", "fy0"], refine=False)
    assert result.report.lines().__next__() == "stages: 1 of 2 fitted; not fitted: fx0"
