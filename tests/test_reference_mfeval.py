"""tyrekit against MFeval 4.0.0's outputs (tests/data/REFERENCE_README.md), modes 111, 121 and 211.

Every row outside the turn-slip groups, one mfeval call per (file, mode): evaluation is per point, so
batching changes nothing. Tolerance |ours - ref| <= 1e-6 |ref| + 1e-6 on all 29 compared columns (iKya excluded).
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
        (f, m) for f in ("MagicFormula61_Parameters", "PacejkaBook_App3_205_60R15") for m in (111, 121, 211)
    }
    assert all(len(c.groups) > 0 and "turnslip" not in " ".join(c.groups) for c in CASES)
