"""The install from source (README's install by hand, docs/embedding.md#wheel): ``python -m pip install .`` into a
fresh virtual environment gives a package that carries the C library, its header and the FMU's model library, so
that ``tyrekit capi-path`` and ``tyrekit fmu`` work from any directory; the sdist holds the whole workspace that
the build backend builds; the backend builds the libraries as maturin's arguments build the extension (zig and
glibc), or refuses. pip builds a local directory in place, so the install reuses cargo's release build in
target/ (about 10 s with pip's cache warm; ``[tool.maturin] use-base-python`` keeps a new venv from rebuilding pyo3).
A build from the sdist compiles everything anew (about 2 minutes here), so only the sdist's contents are tested."""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import tarfile
from pathlib import Path
from types import ModuleType
from typing import Optional

import pytest

from conftest import ROOT, clean_env, fresh_venv, pip_install

WORKSPACE = {"tyrekit-core", "tyrekit-py", "tyrekit-capi", "tyrekit-fmu"}


def test_pip_install_of_the_checkout_carries_both_libraries_and_the_header(tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    bin_dir = fresh_venv(venv)
    env = clean_env()
    pip_install(bin_dir, str(ROOT), env=env)
    assert not (ROOT / "python" / "tyrekit" / "native").exists(), "the build backend removes what it staged"

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()

    def tyrekit(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(bin_dir / "tyrekit"), *args], capture_output=True, text=True, timeout=300, cwd=elsewhere, env=env
        )

    paths = tyrekit("capi-path")
    assert paths.returncode == 0, paths.stderr
    dirs = dict(line.split(" ", 1) for line in paths.stdout.splitlines())
    include, lib = Path(dirs["include"]), Path(dirs["lib"])
    assert include.is_relative_to(venv) and lib.is_relative_to(venv), paths.stdout
    assert (include / "tyrekit.h").is_file()
    assert (lib / "libtyrekit.so").is_file() and (lib / "libtyrekit_fmu.so").is_file()
    fmu = tyrekit("fmu", str(ROOT / "examples" / "MagicFormula61_Parameters.tir"), "-o", "t.fmu")
    assert fmu.returncode == 0 and (elsewhere / "t.fmu").is_file(), fmu.stderr


def test_the_sdist_holds_the_whole_workspace(tmp_path: Path) -> None:
    # maturin's hooks run the maturin beside this Python (the test extra has it).
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    code = (
        "import sys; sys.path.insert(0, 'backend'); import tyrekit_build; print(tyrekit_build.build_sdist(sys.argv[1]))"
    )
    built = subprocess.run(
        [sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True, timeout=300, cwd=ROOT, env=env
    )
    assert built.returncode == 0, built.stdout + built.stderr
    sdist = tmp_path / built.stdout.strip().splitlines()[-1]
    with tarfile.open(sdist) as tar:
        tar.extractall(tmp_path, **({"filter": "data"} if hasattr(tarfile, "data_filter") else {}))
    [top] = [p for p in tmp_path.iterdir() if p.is_dir()]
    for needed in ["backend/tyrekit_build.py", "Cargo.lock", "crates/tyrekit-capi/include/tyrekit.h"]:
        assert (top / needed).is_file(), needed
    metadata = subprocess.run(
        [
            "cargo",
            "metadata",
            "--offline",
            "--no-deps",
            "--format-version",
            "1",
            "--manifest-path",
            str(top / "Cargo.toml"),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    assert {package["name"] for package in json.loads(metadata.stdout)["packages"]} == WORKSPACE


@pytest.fixture(scope="module")
def backend() -> ModuleType:
    """backend/tyrekit_build.py, imported as pip imports it (maturin is in the test extra)."""
    pytest.importorskip("maturin", reason="the build backend wraps maturin's (python -m pip install maturin)")
    spec = importlib.util.spec_from_file_location("tyrekit_build", ROOT / "backend" / "tyrekit_build.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(
    "args, zig, glibc",
    [
        ("", False, None),
        ("--compatibility off", False, None),
        ("--zig --compatibility manylinux2014 --features x", True, "2.17"),
        ("--target-dir t --zig --compatibility=manylinux_2_28", True, "2.28"),
    ],
)
def test_the_backend_builds_the_libraries_as_maturin_builds_the_extension(
    backend: ModuleType, args: str, zig: bool, glibc: Optional[str]
) -> None:
    build = backend.build_of({"maturin.build-args": args})
    assert (build.zig, build.glibc, build.target) == (zig, glibc, None)
    extra = ["ziglang", "cargo-zigbuild"] if zig else []
    requires = backend.get_requires_for_build_wheel({"maturin.build-args": args})
    assert [r.split(">")[0] for r in requires if not r.startswith("puccinialin")] == extra


@pytest.mark.parametrize(
    "args, message",
    [
        ("--compatibility manylinux2014", "add --zig"),
        ("--zig", "name it, e.g. --compatibility manylinux2014"),
        ("--zig --compatibility musllinux_1_2", "glibc only"),
    ],
)
def test_the_backend_refuses_a_tag_its_libraries_would_not_hold_to(
    backend: ModuleType, args: str, message: str
) -> None:
    with pytest.raises(SystemExit, match=message):
        backend.build_of({"maturin.build-args": args})
