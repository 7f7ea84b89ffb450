"""tyrekit studio's session (the state of one tab, without a browser) and its command line.

Files reach a session as a name and bytes; the rig-like pair of :mod:`tyrekit.synthetic.rig` is the data.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Dict

import numpy as np
import pytest

import tyrekit

pytest.importorskip("scipy")
from test_cli import run  # noqa: E402
from tyrekit.checks import check  # noqa: E402
from tyrekit.io import write_ttc_dat, write_ttc_mat  # noqa: E402
from tyrekit.studio import Session  # noqa: E402
from tyrekit.synthetic import (  # noqa: E402
    fs_tyre,  # noqa: E402
    rig_cornering,
    rig_drive_brake,
)

SCALE = 0.1


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> Dict[str, bytes]:
    """A rig-like cornering run (.mat) and drive/brake run (.dat) as the bytes an upload gives."""
    folder = tmp_path_factory.mktemp("studio")
    truth = fs_tyre()
    write_ttc_mat(rig_cornering(truth, seed=5, scale=SCALE), folder / "corner.mat")
    write_ttc_dat(rig_drive_brake(truth, seed=6, scale=SCALE), folder / "drive.dat")
    truth.write_tir(folder / "truth.tir")
    return {p.name: p.read_bytes() for p in folder.iterdir()}


def wait(session: Session, seconds: float = 300.0) -> str:
    """The state the session's fit ends in."""
    assert session.job is not None
    end = time.perf_counter() + seconds
    while session.job.state == "running" and time.perf_counter() < end:
        time.sleep(0.05)
    return session.job.state


def test_files_open_with_what_the_readers_refused(files: Dict[str, bytes]) -> None:
    session = Session()
    for name in ("corner.mat", "drive.dat"):
        assert session.open(name, files[name]).level == "info"
    corner = session.data["corner.mat"]
    assert {r.channel for r in corner.refused} == {"N", "RE", "SR"}
    assert np.all(corner["kappa"] == 0.0)
    blocks = session.blocks()
    assert len(blocks) > 40 and all(b["kept"] for b in blocks)
    assert {b["file"] for b in blocks} == {"corner.mat", "drive.dat"}
    assert session.open("truth.tir", files["truth.tir"]).level == "info"
    assert session.tyre_name == "truth.tir" and session.tyre.params["PKY1"] == -60.0


@pytest.mark.parametrize(
    ("name", "content", "fragment"),
    [
        ("broken.mat", b"MATLAB 5.0 MAT-file" + bytes(200), "broken.mat: not a readable MAT"),
        ("run.xlsx", b"PK\x03\x04", "run.xlsx: unknown file type '.xlsx'"),
        ("bad.tir", b"[MODEL]\nFITTYP = banana\n", "bad.tir"),
        ("empty.csv", b"", "empty.csv"),
    ],
)
def test_a_broken_file_is_a_message_and_changes_nothing(name: str, content: bytes, fragment: str) -> None:
    session = Session()
    before = session.tyre.to_tir_string()
    message = session.open(name, content)
    assert message.level == "error" and fragment in message.text, message
    assert not session.data and not session.tyres and session.tyre.to_tir_string() == before


def test_leaving_blocks_out_leaves_their_samples_out(files: Dict[str, bytes]) -> None:
    session = Session()
    session.open("corner.mat", files["corner.mat"])
    everything = session.kept()
    assert everything is not None
    first, second = (b["block"] for b in session.blocks()[:2])
    session.exclude([int(first), int(second)])
    kept = session.kept()
    assert kept is not None and len(kept) < len(everything)
    assert not np.isin(kept["block"], [first, second]).any()
    assert [b["kept"] for b in session.blocks()[:3]] == [False, False, True]


def test_edits_redraw_undo_and_reset() -> None:
    session = Session()
    loads = [3000.0]
    before = session.curves("alpha", "fy", loads)[1][0]
    pdy1 = session.tyre.params["PDY1"]
    session.set_parameter("pdy1", 2 * pdy1)
    after = session.curves("alpha", "fy", loads)[1][0]
    # the peak side force scales with mu_y = PDY1 (4.E23) at the nominal load, camber and pressure
    assert np.max(np.abs(after)) > 1.5 * np.max(np.abs(before))
    session.set_parameter("PCY1", 1.4)
    assert session.undo() == "PCY1" and session.tyre.params["PDY1"] == 2 * pdy1
    session.reset()
    assert session.tyre.params["PDY1"] == pdy1
    assert session.undo() == "PDY1" and session.tyre.params["PDY1"] == 2 * pdy1
    for key, value, fragment in (("PDY9", 1.0, "no parameter"), ("PDY1", math.nan, "not a finite number")):
        with pytest.raises(ValueError, match=fragment):
            session.set_parameter(key, value)
    with pytest.raises(ValueError, match="FNOMIN"):
        session.set_parameter("FNOMIN", -5.0)
    assert session.tyre.params["FNOMIN"] > 0


def test_the_exported_tir_reads_back_as_the_edited_tyre(tmp_path: Path) -> None:
    session = Session()
    session.set_parameter("PKY1", -30.0)
    path = tmp_path / "edited.tir"
    path.write_text(session.tir_text())
    again = tyrekit.read_tir(path)
    assert again.params["PKY1"] == -30.0
    alpha = np.radians(np.linspace(-10.0, 10.0, 21))
    np.testing.assert_array_equal(
        again.steady_state(4000.0, alpha=alpha).fy, session.tyre.steady_state(4000.0, alpha=alpha).fy
    )


def test_a_fit_runs_in_the_background_and_can_be_cancelled(files: Dict[str, bytes]) -> None:
    session = Session()
    with pytest.raises(ValueError, match="open a measurement file first"):
        session.start_fit(["fy0"])
    session.open("corner.mat", files["corner.mat"])
    session.start_fit(["fy0", "mz0"])
    with pytest.raises(ValueError, match="a fit is running"):
        session.start_fit(["fy0"])
    assert wait(session) == "done", session.job
    assert session.tyre_name.startswith("fitted") and session.tyre_name in session.tyres
    report = session.job.result.report  # type: ignore[union-attr]
    assert report.metric("fy0").r2 > 0.99
    session.start_fit(["fy0", "mz0", "mx"])
    session.cancel_fit()
    assert wait(session) == "cancelled"
    with pytest.raises(ValueError, match="unknown stage"):
        session.start_fit(["fz9"])


def test_the_command_line_names_the_studio() -> None:
    result = run("studio", "--help")
    assert result.returncode == 0 and "127.0.0.1" in result.stdout and "--no-browser" in result.stdout


def test_a_block_is_measured_against_the_tyre_at_its_own_samples(files: Dict[str, bytes]) -> None:
    session = Session()
    for name in ("corner.mat", "drive.dat", "truth.tir"):
        session.open(name, files[name])
    by_file: Dict[str, int] = {}
    for b in session.blocks():
        by_file.setdefault(str(b["file"]), int(b["block"]))
    for name, sweep, channel in (("corner.mat", "alpha", "fy"), ("drive.dat", "kappa", "fx")):
        swept, slip, channels = session.block(by_file[name])
        assert swept == sweep and np.ptp(slip) > (0.1 if sweep == "alpha" else 0.05)
        measured, model = channels[channel]
        # the tyre that made the rig-like data, at the block's measured inputs: off by the rig's artefacts only
        assert np.sqrt(np.mean((model - measured) ** 2)) < 0.08 * np.max(np.abs(measured))
    with pytest.raises(ValueError, match="no block 99999"):
        session.block(99999)


def test_checks_name_each_tyre_and_the_conditions_it_breaks(files: Dict[str, bytes]) -> None:
    session = Session()
    session.open("truth.tir", files["truth.tir"])
    broken = files["truth.tir"].decode().replace("PDY1", "PDY1 = -1.0 $", 1).encode()
    session.open("broken-mu.tir", broken)
    rows = session.checks()
    assert {r["tyre"] for r in rows} == {"broken-mu.tir (edited)", "truth.tir", "broken-mu.tir"}
    truth = [r for r in rows if r["tyre"] == "truth.tir"]
    assert [r["condition"] for r in truth] == ["every condition holds"]
    assert any(r["condition"].startswith("mu_y > 0") for r in rows if r["tyre"] == "broken-mu.tir")


def test_the_fit_is_compared_and_its_report_and_the_datasheet_export(files: Dict[str, bytes]) -> None:
    session = Session()
    with pytest.raises(ValueError, match="run a fit first"):
        session.report_pdf()
    assert session.datasheet_pdf().startswith(b"%PDF")
    session.open("corner.mat", files["corner.mat"])
    session.open("truth.tir", files["truth.tir"])
    with pytest.raises(ValueError, match="not opened: other.tir"):
        session.start_fit(["fy0"], compare_with=["other.tir"])
    session.start_fit(["fy0"], compare_with=["truth.tir"])
    assert wait(session) == "done", session.job
    report = session.job.result.report  # type: ignore[union-attr]
    assert [name for name, _ in report.compared] == ["truth.tir"]
    assert session.report_pdf().startswith(b"%PDF")


def test_a_fit_keeps_the_conditions_across_the_range_it_declares(tmp_path: Path) -> None:
    # this pair's F_y0 and M_z0 fit, kept to the constraints at the data's load steps alone, broke E_y <= 1
    # between the highest step and FZMAX and E_t <= 1 at FZMIN
    truth = fs_tyre()
    write_ttc_mat(rig_cornering(truth, seed=7, scale=SCALE), tmp_path / "corner.mat")
    write_ttc_dat(rig_drive_brake(truth, seed=8, scale=SCALE), tmp_path / "drive.dat")
    session = Session()
    for name in ("corner.mat", "drive.dat"):
        session.open(name, (tmp_path / name).read_bytes())
    session.start_fit(["fy0", "mz0"])
    assert wait(session) == "done", session.job
    assert check(session.tyre) == ()


def test_any_output_against_any_input() -> None:
    session = Session()
    fnomin = session.tyre.params["FNOMIN"]
    x, fz = session.view("fz", "fz")
    assert x[0] == pytest.approx(0.1) and x[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(fz, x * fnomin, rtol=1e-12)  # the load given is the load the model returns
    alpha, fy = session.view("alpha", "fy")
    zero = np.argmin(np.abs(alpha))
    assert fy[zero + 5] < fy[zero - 5]  # K_yalpha < 0 in ISO-W: F_y falls through alpha = 0
    with pytest.raises(ValueError, match="no input 'speed'"):
        session.view("speed", "fy")
    with pytest.raises(ValueError, match="unknown output"):
        session.view("alpha", "force")


def test_fixed_parameters_keep_the_start_value(files: Dict[str, bytes]) -> None:
    session = Session()
    session.open("corner.mat", files["corner.mat"])
    session.open("truth.tir", files["truth.tir"])
    session.set_parameter("PDY1", 1.7)
    with pytest.raises(ValueError, match="PXY9"):
        session.start_fit(["fy0"], fixed=["PXY9"])
    session.start_fit(["fy0"], start_from_edited=True, fixed=["PDY1"])
    assert wait(session) == "done", session.job
    assert session.tyre.params["PDY1"] == 1.7 and session.tyre.params["PKY1"] != -60.0


def test_the_slider_spans_the_fitters_bounds_and_holds_the_value() -> None:
    pytest.importorskip("panel")
    from tyrekit.studio.app import slider_range

    assert slider_range("PKY1", -60.0) == (-300.0, 0.0)  # K_yalpha < 0 in ISO-W: the fitter's bound
    assert slider_range("PEY1", 1.4) == (-20.0, 1.4)  # a value outside the bound stays reachable
    assert slider_range("PDY2", -0.1) == (-1.1, 0.9)  # unbounded: +- max(|value|, 1)
