"""Shared fixtures: the property files of tests/data."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Dict, Optional

import numpy as np
import numpy.typing as npt
import pytest

import tyrekit

DATA = Path(__file__).parent / "data"
MF61 = DATA / "MagicFormula61_Parameters.tir"
BOOK_APP3 = DATA / "PacejkaBook_App3_205_60R15.tir"
ROOT = Path(__file__).resolve().parents[1]
TIR_DATA = ROOT / "crates" / "tyrekit-core" / "tests" / "data" / "tir"
"""Every public property file of the project, with their licences (crates/tyrekit-core/tests/data/tir/README.md)."""


@pytest.fixture
def mf61() -> tyrekit.Tyre:
    """The MFeval 4.0 MF 6.1 example tyre, read from its .tir file."""
    return tyrekit.read_tir(MF61)


@pytest.fixture
def default_tyre() -> tyrekit.Tyre:
    """A tyre with every parameter at its table default (needs no file reader)."""
    return tyrekit.Tyre.defaults()


def run(*args: str, cwd: Optional[Path] = None, timeout: float = 120.0) -> subprocess.CompletedProcess:
    """The ``tyrekit`` command line with ``args``, as a user would run it (this Python, a new process), stopped
    after ``timeout`` seconds (a hang guard, not a speed test)."""
    return subprocess.run(
        [sys.executable, "-m", "tyrekit", *args], capture_output=True, text=True, timeout=timeout, cwd=cwd
    )


def clean_env() -> Dict[str, str]:
    """This environment without PYTHONPATH, which could point a new environment at the source tree."""
    return {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}


def fresh_venv(path: Path) -> Path:
    """A new virtual environment at ``path`` (of this Python, with its own pip); returns its ``bin`` directory."""
    subprocess.run([sys.executable, "-m", "venv", str(path)], check=True, timeout=120)
    return path / "bin"


def pip_install(bin_dir: Path, *requirements: str, env: Dict[str, str]) -> None:
    """``pip install`` into the environment of ``bin_dir``; fails the test with pip's output if it fails."""
    installed = subprocess.run(
        [str(bin_dir / "python"), "-m", "pip", "install", "--disable-pip-version-check", *requirements],
        capture_output=True,
        text=True,
        timeout=900,
        env=env,
    )
    assert installed.returncode == 0, installed.stdout + installed.stderr


def readme_block(section: str, language: str = "") -> str:
    """The first fenced block of ``language`` (```` ```python ````; "" for a bare fence) in README's section ``section``
    (a ``## `` heading), so that tests run the README as written."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    body = text.split(f"\n## {section}\n", 1)[1].split("\n## ", 1)[0]
    return body.split(f"\n```{language}\n", 1)[1].split("\n```", 1)[0]


def assert_one_line_error(result: subprocess.CompletedProcess, *fragments: str) -> None:
    """A user mistake: exit status 2 and one line ``tyrekit: error: ...`` holding every fragment, no traceback."""
    assert result.returncode == 2, result
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tyrekit: error: "), result.stderr
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def assert_same_evaluation(actual: npt.ArrayLike, expected: npt.ArrayLike) -> None:
    """``actual`` and ``expected`` are the same points evaluated, one on the scalar path (one point, the C ABI, the
    FMU) and one through the batch kernel: equal to 1e-13 relative, NaN where NaN (docs/simd.md#agreement)."""
    np.testing.assert_allclose(actual, expected, rtol=1e-13, atol=1e-11)
