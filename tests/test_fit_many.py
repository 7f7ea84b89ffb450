"""``tyrekit fit-many`` and :func:`tyrekit.programme.fit_many` on a Dask cluster of two workers on 127.0.0.1.

Three rig-like Formula Student tyres of different friction (:mod:`tyrekit.synthetic.rig`), one of whose drive/brake
files is cut short: the two good tyres' fitted files must equal, byte for byte, what ``tyrekit fit`` writes for
them alone; the broken one is marked failed with its error; the same files come out without a scheduler
(a local cluster); a rerun only evaluates the fitted tyres.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Dict, List

import numpy as np
import pytest

pytest.importorskip("scipy")
pytest.importorskip("matplotlib")
distributed = pytest.importorskip("distributed")
from test_cli import run  # noqa: E402
from tyrekit import fit  # noqa: E402
from tyrekit.programme import SUMMARY_FIGURES, fit_many, read_manifest, summary_header  # noqa: E402
from tyrekit.synthetic import (  # noqa: E402
    fs_tyre,  # noqa: E402
    rig_cornering,
    rig_drive_brake,
)

SCALE = 0.05
FRICTION = {"soft": 1.1, "hard": 0.9, "broken": 1.0}
OPTIONS = ("--stages", "fy0,mz0", "--no-refine", "--no-pdf")
"""Fit options of every run: two stages keep the test short; the comparison holds for any."""


@pytest.fixture(scope="module")
def programme(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("programme")
    rows = []
    for seed, (name, friction) in enumerate(FRICTION.items()):
        tyre = fs_tyre()
        tyre.params["LMUY"] = friction
        corner, drive = folder / "data" / f"{name}_cornering.mat", folder / "data" / f"{name}_drive.dat"
        corner.parent.mkdir(exist_ok=True)
        fit.write_ttc_mat(rig_cornering(tyre, seed=10 + seed, scale=SCALE), corner)
        fit.write_ttc_dat(rig_drive_brake(tyre, seed=20 + seed, scale=SCALE), drive)
        if name == "broken":
            text = drive.read_text().splitlines()
            drive.write_text("\n".join(text[:2]) + "\n1.0 2.0\n")
        rows += [(name, f"data/{corner.name}", f"{name} tyre"), (name, f"data/{drive.name}", "")]
    with open(folder / "manifest.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["tyre", "path", "notes"])
        writer.writerows(rows)
    return folder


def summary(out: Path) -> Dict[str, Dict[str, str]]:
    with open(out / "summary.csv", newline="") as f:
        return {row["tyre"]: row for row in csv.DictReader(f)}


def test_manifest_groups_files_by_tyre(programme: Path) -> None:
    entries = read_manifest(programme / "manifest.csv")
    assert [e.name for e in entries] == list(FRICTION)
    assert all(len(e.paths) == 2 and all(Path(p).is_file() for p in e.paths) for e in entries)
    assert entries[0].notes == "soft tyre"


def test_bad_manifests_are_refused(tmp_path: Path) -> None:
    for text, message in (
        ("tyre,file\na,x.dat\n", "no column 'path'"),
        ("tyre,path\n,x.dat\n", "line 2: empty tyre"),
        ("tyre,path\n../a,x.dat\n", "cannot name a file"),
        ("", "empty"),
    ):
        (tmp_path / "m.csv").write_text(text)
        result = run("fit-many", str(tmp_path / "m.csv"), "-o", str(tmp_path / "out"))
        assert result.returncode == 2 and message in result.stderr, result.stderr
        assert "Traceback" not in result.stderr


def test_cluster_equals_serial_fits(programme: Path) -> None:
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        address = cluster.scheduler_address
        assert address.startswith("tcp://127.0.0.1:")
        on_cluster = run(
            "fit-many",
            str(programme / "manifest.csv"),
            "-o",
            str(programme / "cluster"),
            "--scheduler",
            address,
            *OPTIONS,
            timeout=600,
        )
    assert on_cluster.returncode == 1, on_cluster.stderr  # one tyre failed
    assert "broken failed" in on_cluster.stderr and "Traceback" not in on_cluster.stderr
    rows = summary(programme / "cluster")
    assert list(rows["soft"]) == summary_header()
    assert rows["broken"]["status"] == "failed" and rows["broken"]["error"]
    for name in ("soft", "hard"):
        assert rows[name]["status"] == "fitted" and rows[name]["error"] == ""
        serial = programme / f"serial_{name}.tir"
        alone = run(
            "fit",
            *(str(programme / "data" / f"{name}_{k}") for k in ("cornering.mat", "drive.dat")),
            "-o",
            str(serial),
            *OPTIONS[:-1],
            timeout=600,
        )
        assert alone.returncode == 0, alone.stderr
        assert (programme / "cluster" / f"{name}.tir").read_bytes() == serial.read_bytes()
        assert float(rows[name]["fy side-slip R2"]) > 0.95
    # the friction the tyres were made with shows in the key figures
    assert float(rows["soft"]["muy_peak"]) > float(rows["hard"]["muy_peak"]) * 1.1
    assert all(rows["soft"][k] for k in SUMMARY_FIGURES)
    for suffix in ("pdf", "png"):
        assert (programme / "cluster" / f"comparison.{suffix}").stat().st_size > 10_000


def test_local_cluster_gives_the_same_files_and_reruns_skip(programme: Path) -> None:
    out = programme / "local"
    first = run("fit-many", str(programme / "manifest.csv"), "-o", str(out), "--workers", "2", *OPTIONS, timeout=600)
    assert first.returncode == 1, first.stderr
    cluster = programme / "cluster"
    if not cluster.is_dir():
        pytest.skip("needs test_cluster_equals_serial_fits")
    for name in ("soft", "hard"):
        assert (out / f"{name}.tir").read_bytes() == (cluster / f"{name}.tir").read_bytes()
    again = run("fit-many", str(programme / "manifest.csv"), "-o", str(out), "--workers", "1", *OPTIONS, timeout=600)
    rows = summary(out)
    assert [rows[n]["status"] for n in FRICTION] == ["up to date", "up to date", "failed"], again.stderr
    before: List[float] = [float(summary(cluster)[n]["fy side-slip RMS"]) for n in ("soft", "hard")]
    np.testing.assert_allclose([float(rows[n]["fy side-slip RMS"]) for n in ("soft", "hard")], before, rtol=1e-12)


def test_api_with_a_mapping(programme: Path, tmp_path: Path) -> None:
    data = programme / "data"
    result = fit_many(
        {"hard": [data / "hard_cornering.mat", data / "hard_drive.dat"]},
        tmp_path,
        workers=1,
        stages=["fy0"],
        refine=False,
        pdf=False,
    )
    outcome = result.outcome("hard")
    assert outcome.status == "fitted" and outcome.samples > 1000 and Path(outcome.tir).is_file()
    assert result.comparison and all(Path(p).is_file() for p in result.comparison)
