"""``tyrekit fmu`` (docs/embedding.md#fmu): fmpy validates the FMU, co-simulation and model exchange with an input
table give ``steady_state`` at the same inputs (relaxation off), parameters and options reach the model, and with
relaxation on a step of slip angle rises over the distance sigma_y (docs/embedding.md#relaxation)."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from typing import Any, Dict, List

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy", reason="fmpy is in the test extra")
from fmpy.validation import validate_fmu  # noqa: E402

import tyrekit  # noqa: E402
from conftest import MF61, assert_one_line_error, assert_same_evaluation, readme_block, run  # noqa: E402

INPUTS = ("fz_in", "kappa_in", "alpha_in", "gamma_in", "phit_in", "vx_in", "p_in")
KINDS = ("CoSimulation", "ModelExchange")


@pytest.fixture(scope="module")
def fmu(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The FMU of the MF 6.1 example tyre, written by the command line."""
    path = tmp_path_factory.mktemp("fmu") / "tyre.fmu"
    result = run("fmu", str(MF61), "-o", str(path))
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == str(path)
    return path


def simulate(
    fmu: Path, kind: str, signals: np.ndarray, start_values: Dict[str, Any], stop: float, interval: float
) -> np.ndarray:
    """fmpy's simulation of ``kind`` recording the inputs and every output."""
    return fmpy.simulate_fmu(
        str(fmu),
        fmi_type=kind,
        input=signals,
        start_values=start_values,
        output=[*INPUTS, *tyrekit.OUTPUT_NAMES],
        stop_time=stop,
        output_interval=interval,
        relative_tolerance=1e-10,
    )


def table(signals: Dict[str, np.ndarray], time: np.ndarray) -> np.ndarray:
    """An fmpy input table of every input."""
    rows = np.zeros(len(time), dtype=[("time", np.float64)] + [(name, np.float64) for name in INPUTS])
    rows["time"] = time
    for name, values in signals.items():
        rows[name] = values
    return rows


def outputs(result: np.ndarray) -> np.ndarray:
    return np.stack([result[name] for name in tyrekit.OUTPUT_NAMES], axis=1)


def steady_state(tyre: tyrekit.Tyre, inputs: List[np.ndarray], **options: Any) -> np.ndarray:
    out = tyre.steady_state(*inputs, **options)
    return np.stack([getattr(out, name) for name in tyrekit.OUTPUT_NAMES], axis=1)


def test_fmpy_finds_no_problem(fmu: Path) -> None:
    assert validate_fmu(str(fmu)) == []


def test_the_model_description_declares_inputs_outputs_units_and_parameters(fmu: Path, mf61: tyrekit.Tyre) -> None:
    md = fmpy.read_model_description(str(fmu))
    by_name = {v.name: v for v in md.modelVariables}
    assert [v.name for v in md.modelVariables if v.causality == "input"] == list(INPUTS)
    assert tuple(v.name for v in md.modelVariables if v.causality == "output") == tyrekit.OUTPUT_NAMES
    for name, unit in zip(tyrekit.OUTPUT_NAMES, tyrekit.OUTPUT_UNITS):
        assert by_name[name].unit == (None if unit == "-" else unit), name
    assert by_name["fz_in"].unit == "N" and by_name["alpha_in"].unit == "rad" and by_name["p_in"].unit == "Pa"
    scaling = [row.name for row in tyrekit.PARAMETERS if row.used and row.section == "SCALING_COEFFICIENTS"]
    assert len(scaling) > 25
    for name in ["FNOMIN", "INFLPRES", *scaling]:
        variable = by_name[name]
        assert variable.causality == "parameter" and float(variable.start) == mf61.params[name], name
    assert by_name["FNOMIN"].unit == "N" and by_name["INFLPRES"].unit == "Pa" and by_name["LMUY"].unit is None
    options = {
        name: by_name[name].type
        for name in (
            "variant",
            "slip_angle",
            "camber",
            "formulation",
            "ply_conicity",
            "limits",
            "turn_slip",
            "relaxation",
        )
    }
    assert set(options.values()) == {"Integer", "Boolean"}
    assert by_name["relaxation"].start == "false" and by_name["limits"].start == "true"
    assert md.numberOfContinuousStates == 2
    assert md.coSimulation.modelIdentifier == md.modelExchange.modelIdentifier == "tyre"
    with zipfile.ZipFile(fmu) as z:
        assert sorted(z.namelist()) == [
            "binaries/linux64/tyre.so",
            "modelDescription.xml",
            "resources/MagicFormula61_Parameters.tir",
        ]
        assert z.read("resources/MagicFormula61_Parameters.tir") == MF61.read_bytes()


@pytest.mark.parametrize("kind", KINDS)
def test_a_simulation_gives_the_steady_state_at_the_same_inputs(fmu: Path, mf61: tyrekit.Tyre, kind: str) -> None:
    t = np.linspace(0.0, 1.0, 21)
    signals = table(
        {
            "fz_in": 2000 + 6000 * t,
            "kappa_in": -0.15 + 0.3 * t,
            "alpha_in": 0.2 * np.sin(6 * t),
            "gamma_in": 0.03 * np.cos(3 * t),
            "phit_in": 0.0 * t,
            "vx_in": 25 - 20 * t,
            "p_in": 200_000 + 60_000 * t,
        },
        t,
    )
    result = simulate(fmu, kind, signals, {}, stop=1.0, interval=0.01)
    assert len(result) >= 101 and np.ptp(result["alpha_in"]) > 0.3 and np.ptp(result["fz_in"]) > 5000
    expected = steady_state(mf61, [result[name] for name in INPUTS])
    assert_same_evaluation(outputs(result), expected)


def test_parameters_options_and_the_default_pressure_reach_the_model(fmu: Path, mf61: tyrekit.Tyre) -> None:
    t = np.linspace(0.0, 0.5, 6)
    signals = table(
        {"fz_in": 5000 + 0 * t, "kappa_in": 0.05 * t, "alpha_in": 0.1 * t, "phit_in": 0.5 * t, "vx_in": 15 + 0 * t}, t
    )
    changes = {"LMUY": 0.8, "FNOMIN": 5000.0, "INFLPRES": 250_000.0}
    start = {**changes, "variant": 1, "limits": False, "turn_slip": True}
    result = simulate(fmu, "CoSimulation", signals, start, stop=0.5, interval=0.05)
    assert np.all(result["p_in"] == 0.0), "p_in is 0, so the pressure is INFLPRES"
    mf61.params.update(changes)
    inputs = [result[name] for name in INPUTS[:-1]]
    expected = steady_state(mf61, inputs, variant="book", limits=False, turn_slip=True)
    assert_same_evaluation(outputs(result), expected)
    assert np.all(result["p"] == 250_000.0)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("vx", [8.0, 25.0])
def test_with_relaxation_a_slip_angle_step_rises_over_sigma_y(
    fmu: Path, mf61: tyrekit.Tyre, kind: str, vx: float
) -> None:
    step_time, alpha, stop = 0.1, 0.05, 0.1 + 5.0 / vx  # 5 m rolled after the step, some ten sigma_y
    time = np.array([0.0, step_time, step_time, stop])
    signals = table(
        {
            "fz_in": 4000.0 + 0 * time,
            "alpha_in": np.array([0.0, 0.0, alpha, alpha]),
            "vx_in": vx + 0 * time,
            "p_in": 240_000.0 + 0 * time,
        },
        time,
    )
    result = fmpy.simulate_fmu(
        str(fmu),
        fmi_type=kind,
        input=signals,
        start_values={"relaxation": True},
        stop_time=stop,
        output_interval=0.002,
        relative_tolerance=1e-10,
        output=[*INPUTS, "alpha", "alpha_relaxed", "sigmay", "fy"],
    )
    after = result["time"] > step_time + 1e-12
    sigma_y = result["sigmay"][after]
    assert np.ptp(sigma_y) < 1e-14 and 0.1 < sigma_y[0] < 1.0, "sigma_y of the load, constant over the step"
    distance = vx * (result["time"][after] - step_time)
    expected = alpha * (1.0 - np.exp(-distance / sigma_y))
    tolerance = 1e-12 if kind == "CoSimulation" else 1e-7 * alpha  # exact solution / CVode
    assert np.max(np.abs(result["alpha"][after] - expected)) < tolerance
    assert np.all(result["alpha"][~after] == 0.0) and np.all(result["alpha_relaxed"] == result["alpha"])
    assert result["alpha"][-1] > 0.99 * alpha, "settled after many relaxation lengths"
    at = [result["alpha"] if name == "alpha_in" else result[name] for name in INPUTS]
    assert_same_evaluation(result["fy"], mf61.steady_state(*at).fy)  # the force of the relaxed slip angle


def test_a_parameter_the_model_cannot_use_is_an_fmi_error_with_its_message(fmu: Path) -> None:
    messages: List[bytes] = []

    def logger(environment: Any, instance: bytes, status: int, category: bytes, message: bytes) -> None:
        messages.append(message)

    with pytest.raises(Exception, match="fmi2SetReal"):
        fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", start_values={"FNOMIN": 0.0}, stop_time=0.1, logger=logger)
    assert messages == [b"invalid parameters: FNOMIN = 0: must be positive"]


def test_a_broken_or_missing_file_gives_no_fmu(tmp_path: Path) -> None:
    broken = tmp_path / "broken.tir"
    broken.write_text(re.sub(r"(?m)^FNOMIN\s*=\s*[0-9.]+", "FNOMIN = 0", MF61.read_text()))
    result = run("fmu", str(broken), "-o", str(tmp_path / "x.fmu"))
    assert_one_line_error(result, "FNOMIN = 0")
    assert_one_line_error(run("fmu", str(tmp_path / "none.tir"), "-o", str(tmp_path / "y.fmu")), "none.tir")
    assert not (tmp_path / "x.fmu").exists() and not (tmp_path / "y.fmu").exists()


def test_the_readme_simulates_the_fmu_as_written(fmu: Path, tmp_path: Path) -> None:
    shutil.copy(fmu, tmp_path / "tyre.fmu")
    result = subprocess.run(
        [sys.executable, "-c", readme_block("FMU", "python")], cwd=tmp_path, capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr
    assert -6000.0 < float(result.stdout.split()[-1]) < -1000.0, "a lateral force at 4 degrees"
