"""Every subcommand on bad inputs: one line ``tyrekit: error: ...`` on stderr, exit status 2, no traceback
(docs/inputs-and-limits.md#command-errors).

The commands run in this process through :func:`tyrekit.cli.main` (fast), a few through a real interpreter. Which
commands exist is read from the parser, so a new command without bad-input cases fails the coverage test.
"""

from __future__ import annotations

import argparse
import os
import re
from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np
import pytest

from conftest import MF61, run
from tyrekit.cli.main import build_parser, main
from tyrekit.io import TtcRun, write_ttc_dat, write_ttc_mat

GOOD_POINTS = "fz,alpha\n4000,0.05\n"
NUMBER_OPTIONS = ("nan", "inf", "-1", "x")
"""Values of numeric options that are refused: NaN, infinity, a negative number, no number."""


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> Dict[str, Path]:
    """Good and bad inputs, by name."""
    folder = tmp_path_factory.mktemp("inputs")
    n = 300
    run_ = TtcRun(
        {
            "ET": np.arange(n) * 0.01,
            "SA": np.linspace(-8, 8, n),
            "FZ": np.full(n, -1000.0),
            "FY": np.linspace(-900, 900, n),
        },
        {"ET": "s", "SA": "deg", "FZ": "N", "FY": "N"},
        "tyre",
        "test",
    )
    paths = {
        "tir": MF61,
        "folder": folder,
        "missing": folder / "missing.tir",
        "points": folder / "points.csv",
        "dat": folder / "run.dat",
        "mat": folder / "run.mat",
    }
    paths["points"].write_text(GOOD_POINTS)
    write_ttc_dat(run_, paths["dat"])
    write_ttc_mat(run_, paths["mat"])
    garbage = np.random.default_rng(5).bytes(4000)
    for suffix in ("tir", "csv", "dat", "mat", "tdx"):
        paths[f"empty.{suffix}"] = folder / f"empty.{suffix}"
        paths[f"empty.{suffix}"].write_bytes(b"")
        paths[f"garbage.{suffix}"] = folder / f"garbage.{suffix}"
        paths[f"garbage.{suffix}"].write_bytes(garbage)
    mat = paths["mat"].read_bytes()
    paths["truncated.mat"] = folder / "truncated.mat"
    paths["truncated.mat"].write_bytes(mat[: len(mat) // 2])
    paths["fittyp52.tir"] = folder / "fittyp52.tir"
    paths["fittyp52.tir"].write_text(re.sub(r"FITTYP\s*=\s*61", "FITTYP = 52", MF61.read_text()))
    paths["short.dat"] = folder / "short.dat"
    paths["short.dat"].write_text("title\nET\tSA\tFZ\n")
    paths["manifest"] = folder / "manifest.csv"
    paths["manifest"].write_text(f"tyre,path\nA,{paths['dat']}\n")
    return paths


def cases(f: Dict[str, Path], out: Path) -> List[Tuple[str, List[str], str]]:
    """(command, arguments, a text the error line must hold: the file named, or the option)."""
    tir, points = str(f["tir"]), str(f["points"])
    bad_tirs = ("missing", "folder", "empty.tir", "garbage.tir", "fittyp52.tir")
    rows: List[Tuple[str, List[str], str]] = []
    for bad in bad_tirs:
        name = f[bad].name
        rows += [
            ("info", [str(f[bad])], name),
            ("eval", [str(f[bad]), "-i", points, "-o", str(out / "o.csv")], name),
            ("plot", [str(f[bad]), "-o", str(out / "p.png")], name),
            ("plot", [tir, "--compare", str(f[bad]), "-o", str(out / "p.png")], name),
            ("datasheet", [str(f[bad]), "-o", str(out / "d.png")], name),
            ("fmu", [str(f[bad]), "-o", str(out / "t.fmu")], ""),  # without the built FMU library, that is said first
            ("fit", [str(f["dat"]), "-o", str(out / "f.tir"), "--start", str(f[bad])], name),
        ]
    for bad in ("missing", "folder", "empty.csv", "garbage.csv"):
        rows.append(("eval", [tir, "-i", str(f[bad]), "-o", str(out / "o.csv")], f[bad].name))
    rows.append(("eval", [tir, "-i", points, "-o", str(f["folder"])], f["folder"].name))
    for bad in ("empty.dat", "garbage.dat", "short.dat", "empty.mat", "garbage.mat", "truncated.mat"):
        rows += [
            ("fit", [str(f[bad]), "-o", str(out / "f.tir")], f[bad].name),
            ("fit", [str(f["dat"]), str(f[bad]), "-o", str(out / "f.tir")], f[bad].name),
        ]
    for bad in ("empty.tdx", "garbage.tdx", "empty.csv", "garbage.csv", "missing", "folder"):
        rows.append(("fit", [str(f[bad]), "-o", str(out / "f.tir")], f[bad].name))
    rows.append(("fit", [str(f["dat"]), "-o", str(f["folder"])], "-o"))
    for option in ("--settle", "--warmup", "--max-samples", "--warmup-blocks", "--downsample"):
        for value in NUMBER_OPTIONS:
            rows.append(("fit", [str(f["dat"]), "-o", str(out / "f.tir"), option, value], option))
    rows += [
        ("fit", [str(f["dat"]), "-o", str(out / "f.tir"), "--stages", "fy9"], "fy9"),
        ("fit", [str(f["dat"]), "-o", str(out / "f.tir"), "--slip", "XX"], "--slip"),
        ("fit", [str(f["dat"])], "--output"),
    ]
    for bad in ("missing", "folder", "empty.csv", "garbage.csv"):
        rows.append(("fit-many", [str(f[bad]), "-o", str(out / "many")], ""))
    rows += [
        ("fit-many", [str(f["manifest"]), "-o", str(out / "many"), "--settle", "nan"], "--settle"),
        ("fit-many", [str(f["manifest"]), "-o", str(out / "many"), "--workers", "x"], "--workers"),
    ]
    for bad in ("missing", "folder", "garbage.mat", "empty.dat", "garbage.tir"):  # checked before the server starts
        rows.append(("studio", ["--no-browser", str(f[bad])], f[bad].name))
    for value in NUMBER_OPTIONS:
        rows += [
            ("example-data", [str(out / "ttc"), "--scale", value], "--scale"),
            ("studio", ["--no-browser", "--port", value], "--port"),
            ("eval", [tir, "-i", points, "-o", str(out / "o.csv"), "--threads", value], "--threads"),
            ("plot", [tir, "-o", str(out / "p.png"), "--fz", value], "--fz"),
            ("curve", ["--b", value, "--c", "1.3", "--d", "4000", "--e", "-0.5"], ""),
        ]
    rows += [
        ("eval", [tir, "-i", points], "--output"),
        ("eval", [tir, "-i", points, "-o", str(out / "o.csv"), "--variant", "nonsense"], "--variant"),
        ("plot", [tir, "-o", str(out / "p.txt")], "p.txt"),
        ("plot", [tir, "-o", str(out / "p.png"), "--sweep", "speed"], "--sweep"),
        ("plot", [tir, "-o", str(out / "p.png"), "--y", "nonsense"], "--y"),
        ("datasheet", [tir, "-o", str(out / "d.txt")], "d.txt"),
        ("datasheet", [tir], "--output"),
        ("demo", ["-o", tir], f["tir"].name),
        ("example-data", [tir], f["tir"].name),
        ("example-data", [], "DIR"),
        ("curve", [], "coefficients"),
        ("curve", ["--b", "10", "--peak", "4000"], ""),
        ("curve", ["--peak", "1", "--asymptote", "2", "--peak-position", "0.1", "--slope", "10"], ""),
        ("fmu", [tir], "--output"),
        ("capi-path", ["--include", "--lib"], "--lib"),
        ("capi-path", ["--bogus"], "--bogus"),
        ("info", [], "TIR"),
        ("", ["nonsense"], "nonsense"),
        ("", [], "COMMAND"),
    ]
    return rows


def subcommands() -> List[str]:
    """The subcommands the parser has (what ``tyrekit --help`` lists)."""
    actions = [a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction)]  # noqa: SLF001
    return sorted(actions[0].choices)


def test_every_subcommand_has_bad_input_cases(files: Dict[str, Path], tmp_path: Path) -> None:
    covered = {command for command, _, _ in cases(files, tmp_path) if command}
    assert covered == set(subcommands())


def test_bad_inputs_are_one_line_and_status_2(
    files: Dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    capsys.readouterr()
    for command, args, fragment in cases(files, tmp_path):
        argv = ([command] if command else []) + args
        status = main(argv)
        err = capsys.readouterr().err
        lines = err.splitlines()
        assert status == 2, (argv, err)
        assert len(lines) == 1 and lines[0].startswith("tyrekit: error: "), (argv, err)
        assert "Traceback" not in err and fragment in lines[0], (argv, err)
    assert not os.path.exists(tmp_path / "f.tir")  # no fit ran on bad input


def test_the_error_line_through_a_real_interpreter(files: Dict[str, Path], tmp_path: Path) -> None:
    for args in (
        ["fit", str(files["truncated.mat"]), "-o", str(tmp_path / "f.tir")],
        ["fit", str(files["dat"]), "-o", str(tmp_path / "f.tir"), "--settle", "nan"],
        ["info", str(files["garbage.tir"])],
        ["eval", str(files["tir"]), "-i", str(files["points"]), "-o", str(tmp_path / "o.csv"), "--threads", "x"],
    ):
        result = run(*args)
        assert result.returncode == 2, result.stderr
        assert len(result.stderr.splitlines()) == 1 and result.stderr.startswith("tyrekit: error: "), result.stderr
        assert result.stdout == ""


def test_a_bom_and_cp1252_are_read_not_refused(files: Dict[str, Path], tmp_path: Path) -> None:
    """The BOM a spreadsheet writes and a cp1252 degree sign in a title are no errors: the run goes on, and the
    fallback is one warning line."""
    bom = tmp_path / "bom.csv"
    bom.write_bytes(b"\xef\xbb\xbf" + GOOD_POINTS.encode())
    assert run("eval", str(files["tir"]), "-i", str(bom), "-o", str(tmp_path / "o.csv")).returncode == 0
    assert (tmp_path / "o.csv").read_text().startswith("fz_in,alpha_in,")
    cp1252 = tmp_path / "run.dat"
    text = files["dat"].read_text()
    cp1252.write_bytes(text.replace("tyre", "tyre at 25\N{DEGREE SIGN}C", 1).encode("cp1252"))
    result = run("fit", str(cp1252), "-o", str(tmp_path / "f.tir"), "--stages", "fy0", "--no-refine", "--no-condition")
    assert result.returncode == 0, result.stderr
    # (the fit of these made-up samples warns of its own peak too: only the reading of the file is asked about here)
    warnings = [line for line in result.stderr.splitlines() if "warning" in line and str(cp1252) in line]
    assert warnings == [f"tyrekit: warning: {cp1252}:1: not UTF-8 (byte 0xb0); read as cp1252"]
