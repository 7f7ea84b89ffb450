"""The Magic Formula's conditions checked over a file's own range (tyrekit.checks, ``tyrekit info``)."""

from __future__ import annotations

import pytest

import tyrekit
from conftest import TIR_DATA, run
from tyrekit.checks import check


def broken(name: str) -> dict:
    return {f.condition.split(" (")[0]: f for f in check(tyrekit.read_tir(TIR_DATA / name))}


def test_a_file_without_longitudinal_force_breaks_its_conditions() -> None:
    # OpenTire's Model_Unstable.tir: PCX1 = PDX1 = PDX2 = PKX1 = PKX2 = 0, so F_x is 0 everywhere
    found = broken("Model_Unstable.tir")
    assert {"C_x > 0", "mu_x > 0", "K_xkappa > 0"} <= set(found)
    assert found["mu_x > 0"].where == "F_z 0 .. 16000 N" and found["mu_x > 0"].worst == 0.0


def test_the_load_where_the_slip_stiffness_turns_negative() -> None:
    # K_xkappa = F_z (PKX1 + PKX2 dfz) ... (4.E15) changes sign at dfz = -PKX1 / PKX2
    tyre = tyrekit.read_tir(TIR_DATA / "FSAE_Defaults.tir")
    p = tyre.params
    zero = p["FNOMIN"] * (1.0 - p["PKX1"] / p["PKX2"])
    found = broken("FSAE_Defaults.tir")
    assert set(found) == {"K_xkappa > 0"}
    low = float(found["K_xkappa > 0"].where.split()[1])
    step = (p["FZMAX"] - p["FZMIN"]) / 20
    assert zero <= low < zero + step


@pytest.mark.parametrize("name", ["MagicFormula61_Parameters.tir", "PacejkaBook_App3_205_60R15.tir"])
def test_well_made_files_break_none(name: str) -> None:
    assert check(tyrekit.read_tir(TIR_DATA / name)) == ()


def test_info_prints_the_list() -> None:
    result = run("info", str(TIR_DATA / "Model_Unstable.tir"))
    assert result.returncode == 0, result.stderr
    assert "conditions      7 broken at F_z 0 .. 16000 N" in result.stdout
    assert "  K_xkappa > 0 (4.E15): fails at F_z 0 .. 16000 N (worst margin 0)" in result.stdout
