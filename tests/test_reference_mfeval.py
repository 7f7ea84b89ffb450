"""tyrekit against MFeval 4.0.0's outputs (tests/data/REFERENCE_README.md), every row of both files.

Modes 111, 121 and 211 (the groups without turn slip) on all 29 compared columns (iKya excluded); the
turn-slip modes 112 and 212 (the turnslip_* groups) on all but M_z and M_zr, where tyrekit follows Pacejka (2012)
and MFeval has a defect (docs/mfeval.md#kzgr0; see mfeval_reference.BOOK_NOT_MFEVAL). One mfeval call per
(file, mode): evaluation is per point, so batching changes nothing. Tolerance |ours - ref| <= 1e-6 |ref| + 1e-6.
"""

from __future__ import annotations

import pytest

from mfeval_reference import ABS_TOL, REL_TOL, Case, cases, evaluate, failures

CASES = list(cases())


@pytest.mark.parametrize("case", CASES, ids=[f"{c.file}-{c.mode}" for c in CASES])
def test_matches_mfeval(case: Case) -> None:
    ours = evaluate(case)
    assert ours.shape == case.expected.shape
    problems = failures(case, ours)
    assert not problems, f"{case.file} mode {case.mode}, tolerance {REL_TOL:g}|ref| + {ABS_TOL:g}:\n" + "\n".join(
        problems
    )


def test_reference_has_every_mode_of_both_files() -> None:
    assert {(c.file, c.mode) for c in CASES} == {
        (f, m) for f in ("MagicFormula61_Parameters", "PacejkaBook_App3_205_60R15") for m in (111, 121, 211, 112, 212)
    }
    for c in CASES:
        turn_slip = c.mode % 10 == 2
        assert len(c.groups) > 0 and all(g.startswith("turnslip_") == turn_slip for g in c.groups)
        assert len(c.compared) == (27 if turn_slip else 29)
