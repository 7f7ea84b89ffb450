"""The command line, run as a user would: ``python -m tyrekit ...`` in a subprocess."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import List

import numpy as np
import pytest

import tyrekit
from conftest import MF61, assert_one_line_error, run

EXAMPLES = Path(__file__).parent.parent / "examples"


@pytest.mark.parametrize("command", [[], ["eval"], ["info"]])
def test_help_has_an_example(command: List[str]) -> None:
    result = run(*command, "--help")
    assert result.returncode == 0
    assert "usage: tyrekit" in result.stdout and "example" in result.stdout


def test_eval_round_trip(tmp_path: Path) -> None:
    out = tmp_path / "out.csv"
    result = run("eval", str(MF61), "--input", str(EXAMPLES / "points.csv"), "--output", str(out))
    assert result.returncode == 0, result.stderr
    with open(EXAMPLES / "points.csv", newline="") as f:
        given = list(csv.DictReader(f))
    with open(out, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
    assert reader.fieldnames == [f"{c}_in" for c in ("fz", "kappa", "alpha", "gamma", "vx")] + list(
        tyrekit.OUTPUT_NAMES
    )
    assert len(rows) == len(given)
    tyre = tyrekit.read_tir(MF61)
    expected = tyre.steady_state(
        [float(r["fz"]) for r in given],
        kappa=[float(r["kappa"]) for r in given],
        alpha=[float(r["alpha"]) for r in given],
        gamma=[float(r["gamma"]) for r in given],
        vx=[float(r["vx"]) for r in given],
    )
    written_fy = np.array([float(r["fy"]) for r in rows])
    np.testing.assert_array_equal(written_fy, expected.fy)
    assert np.isfinite(written_fy).all()
    assert all(float(r["p"]) == tyre.params["INFLPRES"] for r in rows)


def test_eval_degrees_and_case_insensitive_columns(tmp_path: Path) -> None:
    points = tmp_path / "deg.csv"
    points.write_text("FZ,Alpha,GAMMA\n5000,4,1\n5000,-4,0\n")
    out = tmp_path / "out.csv"
    result = run("eval", str(MF61), "-i", str(points), "-o", str(out), "--degrees", "--no-limits")
    assert result.returncode == 0, result.stderr
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["alpha"]) for r in rows] == [np.radians(4.0), np.radians(-4.0)]
    assert float(rows[0]["gamma"]) == np.radians(1.0)


def test_eval_missing_tir_is_one_line(tmp_path: Path) -> None:
    result = run(
        "eval", str(tmp_path / "missing.tir"), "-i", str(EXAMPLES / "points.csv"), "-o", str(tmp_path / "o.csv")
    )
    assert_one_line_error(result, "missing.tir")


def test_eval_missing_csv_is_one_line(tmp_path: Path) -> None:
    result = run("eval", str(MF61), "-i", str(tmp_path / "nope.csv"), "-o", str(tmp_path / "o.csv"))
    assert_one_line_error(result, "nope.csv")


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("fz,slip\n4000,0.1\n", "unknown column 'slip'"),
        ("kappa,alpha\n0.1,0\n", "no fz column"),
        ("fz,kappa\n4000,abc\n", ":2: column kappa: not a number"),
        ("fz,kappa\n4000,0.1\n4000\n", ":3: 1 fields"),
        ("", "empty file"),
        ("fz,fz\n1,2\n", "more than once"),
    ],
)
def test_eval_bad_csv_is_one_line(tmp_path: Path, text: str, fragment: str) -> None:
    points = tmp_path / "bad.csv"
    points.write_text(text)
    result = run("eval", str(MF61), "-i", str(points), "-o", str(tmp_path / "o.csv"))
    assert_one_line_error(result, fragment)


def test_eval_turn_slip(tmp_path: Path) -> None:
    out = tmp_path / "o.csv"
    result = run("eval", str(MF61), "-i", str(EXAMPLES / "points.csv"), "-o", str(out), "--turn-slip")
    assert result.returncode == 0, result.stderr
    assert out.read_text().count("\n") > 1


def test_malformed_tir_is_one_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.tir"
    bad.write_text("[MODEL]\nFITTYP = 61\nLONGVL = sixteen\n")
    assert_one_line_error(run("info", str(bad)), "bad.tir")
    assert_one_line_error(
        run("eval", str(bad), "-i", str(EXAMPLES / "points.csv"), "-o", str(tmp_path / "o.csv")), "bad.tir"
    )


def test_info_missing_file_is_one_line(tmp_path: Path) -> None:
    assert_one_line_error(run("info", str(tmp_path / "missing.tir")), "missing.tir")


def test_info_reports_key_figures() -> None:
    result = run("info", str(EXAMPLES / "MagicFormula61_Parameters.tir"))
    assert result.returncode == 0, result.stderr
    text = result.stdout
    for fragment in (
        "format          mf61",
        "FITTYP          61",
        "FNOMIN          6752 N",
        "Kxk",
        "N/deg",
        "peak mu_x",
        "peak mu_y",
        "defaulted",
    ):
        assert fragment in text, fragment
    figures = tyrekit.key_figures(tyrekit.read_tir(MF61))
    assert np.isfinite([figures.kxk, figures.kya, figures.mux_peak, figures.muy_peak]).all()
    assert 0.5 < figures.mux_peak < 3.0 and 0.5 < figures.muy_peak < 3.0
    assert -1.0 <= figures.kappa_at_mux_peak <= 1.0 and abs(figures.alpha_at_muy_peak) <= np.radians(30.0)


def test_usage_error_exits_2() -> None:
    result = run("eval")
    assert result.returncode == 2 and "Traceback" not in result.stderr


def test_eval_outputs_writes_only_those_columns(tmp_path: Path) -> None:
    everything, some = tmp_path / "all.csv", tmp_path / "some.csv"
    points = str(EXAMPLES / "points.csv")
    assert run("eval", str(MF61), "-i", points, "-o", str(everything)).returncode == 0
    result = run("eval", str(MF61), "-i", points, "-o", str(some), "--outputs", "mz,fx,rl")
    assert result.returncode == 0, result.stderr
    with open(everything, newline="") as f:
        full = list(csv.DictReader(f))
    with open(some, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
    inputs = [f"{c}_in" for c in ("fz", "kappa", "alpha", "gamma", "vx")]
    assert reader.fieldnames == inputs + ["mz", "fx", "rl"]
    assert rows == [{k: r[k] for k in inputs + ["mz", "fx", "rl"]} for r in full]


def test_eval_unknown_output_is_one_line(tmp_path: Path) -> None:
    result = run(
        "eval", str(MF61), "-i", str(EXAMPLES / "points.csv"), "-o", str(tmp_path / "o.csv"), "--outputs", "fx,Mz"
    )
    assert_one_line_error(result, "--outputs", "unknown output 'Mz'", "fx, fy, fz")


def test_example_data_writes_a_ttc_pair_the_fitter_reads(tmp_path: Path) -> None:
    result = run("example-data", str(tmp_path / "ttc"), "--scale", "0.05")
    assert result.returncode == 0, result.stderr
    paths = [tmp_path / "ttc" / name for name in ("cornering.mat", "drivebrake.mat", "truth.tir")]
    assert result.stdout.split() == [str(p) for p in paths]
    from tyrekit.io import read_many

    data = read_many(paths[:2])
    # the free-rolling cornering run's SL of -0 is kept as kappa = 0 beside the drive/brake run's slip ratio
    assert "kappa" in data and np.all(np.isfinite(data["kappa"]))
    assert np.ptp(data["kappa"]) > 0.1 and np.ptp(np.degrees(data["alpha"])) > 15.0
    assert tyrekit.read_tir(paths[2]).params["FNOMIN"] == 1100.0
    assert_one_line_error(run("example-data", str(tmp_path), "--scale", "2"), "--scale 2", "(0, 1]")
