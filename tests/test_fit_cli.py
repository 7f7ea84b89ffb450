"""``tyrekit fit`` end to end, the Python API's errors and the .tir export round trip."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import tyrekit
from conftest import BOOK_APP3

pytest.importorskip("scipy")
pytest.importorskip("matplotlib")
from test_cli import assert_one_line_error, run  # noqa: E402
from ttc_files import write_ttc_dat  # noqa: E402
from tyrekit import fit  # noqa: E402
from tyrekit.fit.fitter import Progress  # noqa: E402
from tyrekit.fit.fitter import fit as run_fit  # noqa: E402
from tyrekit.fit.settings import FitError  # noqa: E402
from tyrekit.synthetic import synthetic_run  # noqa: E402


def small_run() -> fit.Dataset:
    truth = tyrekit.read_tir(BOOK_APP3)
    return synthetic_run(truth, sweep="alpha", loads=(2000.0, 4000.0, 6000.0), rate=8.0, seed=7)


def test_cli_fit_writes_tir_and_pdf(tmp_path: Path) -> None:
    data_file = tmp_path / "B0000run1.dat"
    write_ttc_dat(small_run(), data_file)
    out, pdf = tmp_path / "fitted.tir", tmp_path / "report.pdf"
    result = run("fit", str(data_file), "-o", str(out), "--report", str(pdf), "--stages", "fy0,mz0", "--fix", "PHY2")
    assert result.returncode == 0, result.stderr
    assert "fy0: done" in result.stderr and "mz0: done" in result.stderr and "iteration 1," not in result.stderr
    assert "RMS/peak" in result.stdout and "PHY2" in result.stdout
    assert pdf.read_bytes().startswith(b"%PDF") and pdf.stat().st_size > 10_000
    fitted = tyrekit.read_tir(out)
    truth = tyrekit.read_tir(BOOK_APP3)
    alpha = np.radians(np.linspace(-10, 10, 41))
    a = truth.steady_state(4000.0, alpha=alpha, vx=11.1, limits=False).fy
    b = fitted.steady_state(4000.0, alpha=alpha, vx=11.1, limits=False).fy
    assert np.max(np.abs(a - b)) < 0.02 * np.max(np.abs(a))


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--stages", "fy9"], "unknown stage 'fy9'"),
        (["--fix", "NOT_A_KEY"], "unknown parameter 'NOT_A_KEY'"),
        (["--max-samples", "5"], "--max-samples"),
    ],
)
def test_cli_fit_user_errors_are_one_line(tmp_path: Path, args: list, fragment: str) -> None:
    data_file = tmp_path / "run.dat"
    write_ttc_dat(small_run(), data_file)
    assert_one_line_error(run("fit", str(data_file), "-o", str(tmp_path / "o.tir"), *args), fragment)


def test_cli_fit_bad_files_are_one_line(tmp_path: Path) -> None:
    assert_one_line_error(run("fit", str(tmp_path / "missing.dat"), "-o", str(tmp_path / "o.tir")), "missing.dat")
    bad = tmp_path / "bad.dat"
    bad.write_text("title\nET\tSA\tFZ\tFY\ns\tdeg\tkgf\tN\n0\t1\t2\t3\n")
    assert_one_line_error(run("fit", str(bad), "-o", str(tmp_path / "o.tir")), "bad.dat: channel FZ")


def test_cli_fit_help_has_an_example() -> None:
    result = run("fit", "--help")
    assert result.returncode == 0 and "example" in result.stdout and "--report" in result.stdout


def test_api_progress_report_and_tir_round_trip(tmp_path: Path) -> None:
    events = []
    result = run_fit(
        fit.condition(small_run()),
        stages=["fy0"],
        fixed=["PCY1"],
        bounds={"PDY1": (0.5, 2.0)},
        loss="soft_l1",
        progress=events.append,
    )
    assert [e.event for e in events][0] == "start" and events[-1].event == "done"
    assert all(isinstance(e, Progress) for e in events) and any(e.event == "iteration" for e in events)
    outcome = result.stages[0]
    assert "PCY1" not in outcome.fitted and ("PCY1", "fixed by the user") in outcome.kept
    assert any("pressure2" in why for _, why in outcome.kept)
    assert 0.5 <= result.tyre.params["PDY1"] <= 2.0
    assert result.tyre.params["PCY1"] == tyrekit.Tyre.defaults().params["PCY1"]
    metric = result.report.metric("fy0")
    assert metric.rms_percent_of_peak < 2.0 and metric.r2 > 0.99 and 0 < metric.total_error < 0.05
    assert result.write_tir(tmp_path / "f.tir") == 0.0
    again = tyrekit.read_tir(tmp_path / "f.tir")
    assert all(again.params[k] == result.tyre.params[k] for k in outcome.fitted)


def test_api_errors() -> None:
    data = fit.condition(small_run())
    with pytest.raises(FitError, match="unknown loss"):
        run_fit(data, loss="l3")
    with pytest.raises(FitError, match="bounds of PDY1"):
        run_fit(data, bounds={"PDY1": (2.0, 1.0)})
    result = run_fit(data, stages=["fx0", "my"])
    assert "fewer than" in result.stages[0].skipped or "no" in result.stages[0].skipped


def test_fit_files_reads_conditions_and_fits(tmp_path: Path) -> None:
    data_file = tmp_path / "B0000run2.dat"
    write_ttc_dat(small_run(), data_file)
    result = fit.fit_files([data_file], conditioning=fit.Conditioning(settle_time=1.0), stages=["fy0"])
    assert any("within 1 s of a change of condition" in n for n in result.report.notes)
    assert result.report.metric("fy0").r2 > 0.99


def test_the_command_line_defaults_are_the_settings_defaults() -> None:
    from tyrekit.cli.fit import fit_settings
    from tyrekit.cli.main import build_parser

    args = build_parser().parse_args(["fit", "run.dat", "-o", "out.tir"])
    reading, fitting = fit_settings(args)
    assert fitting == fit.FitSettings() and reading == {"conditioning": fit.Conditioning(), "slip": "SL"}
    args = build_parser().parse_args(
        ["fit", "run.dat", "-o", "out.tir", "--stages", "fy0,mz0", "--fix", "pky3", "--no-refine", "--settle", "1"]
    )
    reading, fitting = fit_settings(args)
    assert fitting == fit.FitSettings(stages=("fy0", "mz0"), fixed=("PKY3",), refine=False)
    assert reading["conditioning"] == fit.Conditioning(settle_time=1.0)
