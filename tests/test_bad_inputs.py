"""Broken inputs for every public reader and the command line: only the contract is checked
(docs/inputs-and-limits.md#reading-files).

Valid files (the bundled .tir files, the points example, TTC .dat and .mat runs in MAT v5, plain and compressed,
TYDEX, measured CSV, a manifest) are truncated, bit-flipped, spliced with random bytes, given huge lines or bytes
of other encodings, or replaced by random bytes or nothing. A reader may read the result, or refuse it with a
documented error whose message names the file: DataError, TirError, ManifestError (ValueErrors) or OSError. Any
other exception (an IndexError, a UnicodeDecodeError, a PanicException, which derives from BaseException) fails,
and so would a crash of the interpreter.
"""

from __future__ import annotations

import tempfile
import warnings
from pathlib import Path
from typing import Callable, Dict, List, Tuple

import numpy as np
import pytest

import tyrekit
from conftest import BOOK_APP3, MF61, ROOT
from test_fit_data import TYDEX
from tyrekit import io as tio
from tyrekit.cli.main import main
from tyrekit.programme import ManifestError, read_manifest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

EXPECTED = (tio.DataError, tyrekit.TirError, ManifestError, OSError)
"""What a reader may raise for a broken file."""
HUGE = 200_000
"""Characters of a huge line: beyond the CSV module's field limit (131,072)."""


def _ttc_files() -> Dict[str, bytes]:
    """A TTC run written by the package's writers as .dat and .mat (MAT v5), and the .mat compressed."""
    from scipy.io import loadmat, savemat

    n = 200
    run = tio.TtcRun(
        {
            "ET": np.arange(n) * 0.01,
            "V": np.full(n, 40.0),
            "SA": np.linspace(-8, 8, n),
            "IA": np.zeros(n),
            "FZ": np.full(n, -1000.0),
            "FY": np.linspace(-900, 900, n),
        },
        {"ET": "s", "V": "kph", "SA": "deg", "IA": "deg", "FZ": "N", "FY": "N"},
        "Hoosier 43075 16x7.5-10 R25B",
        "Cornering",
    )
    with tempfile.TemporaryDirectory() as folder:
        dat, mat, compressed = (Path(folder) / name for name in ("run.dat", "run.mat", "z.mat"))
        tio.write_ttc_dat(run, dat)
        tio.write_ttc_mat(run, mat)
        savemat(compressed, {k: v for k, v in loadmat(mat).items() if not k.startswith("__")}, do_compression=True)
        return {".dat": dat.read_bytes(), ".mat": mat.read_bytes(), "z.mat": compressed.read_bytes()}


TTC = _ttc_files()
SEEDS: List[Tuple[str, bytes]] = [
    (".tir", MF61.read_bytes()),
    (".tir", BOOK_APP3.read_bytes()),
    (".tir", (ROOT / "examples" / "MagicFormula61_Parameters.tir").read_bytes()),
    ("points.csv", (ROOT / "examples" / "points.csv").read_bytes()),
    (".csv", b"FZ,fy,alpha,kappa\n4000,-800,0.05,0\n4100,,0.06,0.01\n3900,-700,0.04,0.02\n"),
    (".tdx", TYDEX.encode()),
    (".dat", TTC[".dat"]),
    (".mat", TTC[".mat"]),
    (".mat", TTC["z.mat"]),
    ("manifest.csv", b"tyre,path,notes\nA,run.dat,first\nB,other.tdx,\n"),
]
"""(kind, valid bytes) of every reader's file."""


def readers(kind: str) -> List[Callable[[Path], object]]:
    """The public readers of a file of ``kind``."""
    if kind == ".tir":
        return [tyrekit.read_tir, tio.read_tir]
    if kind == "points.csv":
        return [tio.read_points, tio.read_table]
    if kind == "manifest.csv":
        return [read_manifest]
    by_suffix = {".csv": tio.read_csv, ".tdx": tio.read_tydex, ".dat": tio.read_ttc_dat, ".mat": tio.read_ttc_mat}
    return [by_suffix[kind], tio.read_measurements]


def suffix(kind: str) -> str:
    return kind[kind.index(".") :]


def check_readers(path: Path, kind: str) -> None:
    """Every reader of ``kind`` reads ``path`` or refuses it as the contract says."""
    for reader in readers(kind):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                reader(path)
        except EXPECTED as e:
            assert path.name in str(e), f"{reader.__name__}: {type(e).__name__} without the file name: {e}"
        except BaseException as e:  # noqa: BLE001 - the contract: nothing else escapes, a panic neither
            pytest.fail(f"{reader.__name__}({path.name}): {type(e).__name__}: {e}")


@st.composite
def broken(draw: st.DrawFn) -> Tuple[str, bytes]:
    """(kind, bytes) of a broken copy of a valid file."""
    kind, data = draw(st.sampled_from(SEEDS))
    how = draw(st.sampled_from(("truncate", "flip", "splice", "huge", "encoding", "random", "empty")))
    if how == "truncate":
        return kind, data[: draw(st.integers(0, len(data)))]
    if how == "flip":
        flipped = bytearray(data)
        for _ in range(draw(st.integers(1, 16))):
            at = draw(st.integers(0, len(data) - 1))
            flipped[at] ^= 1 << draw(st.integers(0, 7))
        return kind, bytes(flipped)
    at = draw(st.integers(0, len(data)))
    if how == "splice":
        return kind, data[:at] + draw(st.binary(min_size=1, max_size=64)) + data[at:]
    if how == "huge":
        return kind, data[:at] + draw(st.sampled_from((b"1", b"x", b"'", b",", b"\t"))) * HUGE + data[at:]
    if how == "encoding":
        other = draw(st.sampled_from(("cp1252", "latin-1", "utf-16", "utf-8-sig")))
        return kind, data[:at] + "25 \N{DEGREE SIGN}C \N{MICRO SIGN}m".encode(other) + data[at:]
    if how == "random":
        return kind, draw(st.binary(min_size=1, max_size=2048))
    return kind, b""


@settings(max_examples=2000, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=broken())
def test_readers_keep_the_contract(case: Tuple[str, bytes], tmp_path: Path) -> None:
    kind, data = case
    path = tmp_path / f"broken{suffix(kind)}"
    path.write_bytes(data)
    check_readers(path, kind)


@pytest.mark.parametrize("kind", sorted({kind for kind, _ in SEEDS}))
def test_the_valid_files_are_read(kind: str, tmp_path: Path) -> None:
    """The seeds themselves are valid: each reader reads them (so the broken copies test refusals of broken files)."""
    for index, (seed_kind, data) in enumerate(SEEDS):
        if seed_kind == kind:
            path = tmp_path / f"seed{index}{suffix(kind)}"
            path.write_bytes(data)
            for reader in readers(kind):
                reader(path)


@pytest.mark.parametrize("kind", sorted({kind for kind, _ in SEEDS}))
def test_every_prefix_of_the_valid_files(kind: str, tmp_path: Path) -> None:
    """Every truncation of each valid file at 97 evenly spread lengths (and the first 64)."""
    for index, (seed_kind, data) in enumerate(SEEDS):
        if seed_kind != kind:
            continue
        lengths = sorted(set(range(64)) | set(np.linspace(0, len(data), 97).astype(int).tolist()))
        for n in lengths:
            path = tmp_path / f"cut{index}-{n}{suffix(kind)}"
            path.write_bytes(data[:n])
            check_readers(path, kind)


def test_a_directory_and_a_missing_file(tmp_path: Path) -> None:
    for index, kind in enumerate(sorted({kind for kind, _ in SEEDS})):
        folder = tmp_path / f"folder{index}{suffix(kind)}"
        folder.mkdir()
        for reader in readers(kind):
            with pytest.raises(IsADirectoryError, match=folder.name):
                reader(folder)
            with pytest.raises(FileNotFoundError, match="missing"):
                reader(tmp_path / f"missing{suffix(kind)}")


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=broken())
def test_the_command_line_never_shows_a_traceback(
    case: Tuple[str, bytes], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The commands that read each kind of file, on a broken one: success, or one error line and status 2."""
    kind, data = case
    hypothesis.assume(kind != "manifest.csv")  # read_manifest is checked above; fit-many would start a cluster
    path = tmp_path / f"broken{suffix(kind)}"
    path.write_bytes(data)
    out = tmp_path / "out"
    out.mkdir(exist_ok=True)
    if kind == ".tir":
        argv = ["info", str(path)]
    elif kind == "points.csv":
        argv = ["eval", str(MF61), "-i", str(path), "-o", str(out / "o.csv")]
    else:
        argv = ["fit", str(path), "-o", str(out / "f.tir"), "--stages", "fy0", "--no-refine", "--max-samples", "100"]
    capsys.readouterr()
    status = main(argv)
    err = capsys.readouterr().err
    assert "Traceback" not in err
    if status != 0:
        errors = [line for line in err.splitlines() if line.startswith("tyrekit: error: ")]
        assert status == 2 and len(errors) == 1 and err.splitlines()[-1] == errors[0], err
