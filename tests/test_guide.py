"""The user guide's command-line steps, run as written (docs/guide.md), on the rig-like pair it writes.

Every ``tyrekit`` line of the guide's code blocks runs in order in a fresh folder. Two changes, both said here:
the pair is written at a tenth of its size (``--scale 0.1``, so that the fit takes seconds), and ``tyrekit
studio``, which serves until Ctrl-C, is left to the browser tests (tests/test_studio_browser.py), which drive
the same page. The install line (pip) is left out: ``scripts/test`` has installed the package already, editable, and
tests/test_install.py checks that a plain ``pip install .`` carries the C and FMU libraries as well.
"""

from __future__ import annotations

import re
import shlex
from pathlib import Path
from typing import List

import pytest

import tyrekit
from conftest import ROOT, run

pytest.importorskip("scipy")
pytest.importorskip("matplotlib")

GUIDE = ROOT / "docs" / "guide.md"


def guide_commands() -> List[List[str]]:
    """The arguments of every ``tyrekit`` line of the guide's fenced blocks, in order, comments dropped."""
    text = GUIDE.read_text(encoding="utf-8")
    blocks = re.findall(r"^ *```\n(.*?)^ *```", text, flags=re.S | re.M)
    lines = [line.split("#", 1)[0].strip() for block in blocks for line in block.splitlines()]
    return [shlex.split(line)[1:] for line in lines if line.startswith("tyrekit ")]


def test_the_guide_names_the_steps_it_promises() -> None:
    commands = [c[0] for c in guide_commands()]
    assert commands == ["example-data", "studio", "fit", "info", "datasheet", "fmu"], commands


def test_the_guides_command_line_steps_work_as_written(tmp_path: Path) -> None:
    for args in guide_commands():
        if args[0] == "studio":
            continue
        if args[0] == "example-data":
            args = args + ["--scale", "0.1"]
        result = run(*args, cwd=tmp_path, timeout=600.0)
        assert result.returncode == 0, (args, result.stderr[-2000:])
        if args[0] == "fit":
            assert "stages: 8 of 9 fitted" in result.stdout, result.stdout[:500]
        if args[0] == "info":
            assert re.search(r"conditions\s+0 broken", result.stdout), result.stdout
    for name in ("fitted.tir", "report.pdf", "sheet.pdf", "tyre.fmu"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert (tmp_path / "report.pdf").read_bytes().startswith(b"%PDF")
    assert tyrekit.read_tir(tmp_path / "fitted.tir").params["FNOMIN"] > 0
