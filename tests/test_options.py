"""tyrekit.Options: the one options type, its check, and every caller that takes it."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import tyrekit
from conftest import MF61, assert_same_evaluation, run
from tyrekit.similarity import Similarity


def test_defaults_are_mf_tyre_with_limits() -> None:
    options = tyrekit.Options()
    assert (options.variant, options.limits, options.turn_slip) == ("mf-tyre", True, False)
    assert None is options.slip_angle is options.camber is options.formulation is options.ply_conicity


@pytest.mark.parametrize(
    ("field", "value", "valid"),
    [
        ("variant", "tno", "mf-tyre"),
        ("slip_angle", "tan", "tangent"),
        ("camber", "sin", "sine"),
        ("formulation", "mf6", "mf62"),
        ("ply_conicity", "yes", "effective-mirrored"),
    ],
)
def test_a_bad_value_is_refused_on_construction(field: str, value: str, valid: str) -> None:
    with pytest.raises(ValueError, match=f"{field}=.*{valid}"):
        tyrekit.Options(**{field: value})
    with pytest.raises(ValueError, match=valid):
        tyrekit.Options().replace(**{field: value})


@pytest.mark.parametrize("threads", [0, -1, 1.5, True, "2"])
def test_threads_must_be_a_whole_number_of_at_least_one(threads: object) -> None:
    with pytest.raises(ValueError, match="threads="):
        tyrekit.Options(threads=threads)  # type: ignore[arg-type]


def test_options_are_frozen_and_compare_by_value() -> None:
    options = tyrekit.Options(limits=False)
    with pytest.raises(dataclasses.FrozenInstanceError):
        options.limits = True  # type: ignore[misc]
    assert options == tyrekit.Options().replace(limits=False) and options != tyrekit.Options()
    assert hash(options) == hash(tyrekit.Options(limits=False))


def test_docstring_documents_every_field() -> None:
    doc = tyrekit.Options.__doc__ or ""
    for f in dataclasses.fields(tyrekit.Options):
        assert f"\n{f.name} : " in doc, f.name


def test_steady_state_takes_options_and_keyword_fields(mf61: tyrekit.Tyre) -> None:
    alpha = np.radians([-6.0, 0.0, 6.0])
    book = tyrekit.Options(variant="book")
    by_options = mf61.steady_state(4000.0, alpha=alpha, options=book)
    by_keywords = mf61.steady_state(4000.0, alpha=alpha, variant="book")
    np.testing.assert_array_equal(by_options.fy, by_keywords.fy)
    overridden = mf61.steady_state(4000.0, alpha=alpha, options=book, variant="mf-tyre")
    np.testing.assert_array_equal(overridden.fy, mf61.steady_state(4000.0, alpha=alpha).fy)
    assert not np.array_equal(by_options.fy, overridden.fy)


def test_evaluate_table_is_steady_state_by_columns(mf61: tyrekit.Tyre) -> None:
    n = 5
    columns = [
        np.full(n, 4000.0),
        np.linspace(-0.1, 0.1, n),
        np.linspace(-0.1, 0.1, n),
        np.zeros(n),
        np.zeros(n),
        np.full(n, 20.0),
        np.full(n, mf61.params["INFLPRES"]),
    ]
    options = tyrekit.Options(limits=False, turn_slip=True, threads=2)
    table = mf61.evaluate_table(*columns, options=options)
    out = mf61.steady_state(*columns, options=options)
    np.testing.assert_array_equal(table[:, tyrekit.OUTPUT_NAMES.index("mz")], out.mz)


def test_the_mfeval_modes_are_options(mf61: tyrekit.Tyre) -> None:
    inputs = np.array([[4000.0, 0.05, 0.1, 0.02, 0.0, 20.0]])
    out = tyrekit.mfeval(mf61, inputs, 222)
    ours = mf61.steady_state(
        *inputs.T, options=tyrekit.Options(slip_angle="tangent", camber="sine", limits=False, turn_slip=True)
    )
    assert out[0, tyrekit.MFEVAL_COLUMNS.index("Fy")] == ours.fy[0]


def test_the_similarity_reference_takes_options(mf61: tyrekit.Tyre) -> None:
    default = Similarity.from_tyre(mf61)
    explicit = Similarity.from_tyre(mf61, options=tyrekit.Options(limits=False))
    by_keyword = Similarity.from_tyre(mf61, limits=False)
    book = Similarity.from_tyre(mf61, variant="book")
    alpha = np.radians([2.0, 8.0])
    np.testing.assert_array_equal(default.fy0(alpha), explicit.fy0(alpha))
    np.testing.assert_array_equal(default.fy0(alpha), by_keyword.fy0(alpha))
    assert not np.array_equal(default.fy0(alpha), book.fy0(alpha))


def test_every_field_is_a_flag_of_eval(tmp_path: Path) -> None:
    text = run("eval", "--help").stdout
    for flag in (
        "--variant",
        "--slip-angle",
        "--camber",
        "--no-limits",
        "--turn-slip",
        "--formulation",
        "--ply-conicity",
        "--threads",
    ):
        assert flag in text, flag
    points = tmp_path / "p.csv"
    points.write_text("fz,alpha\n4000,0.05\n")
    out = tmp_path / "o.csv"
    result = run(
        "eval",
        str(MF61),
        "-i",
        str(points),
        "-o",
        str(out),
        "--ply-conicity",
        "effective",
        "--threads",
        "1",
        "--no-limits",
    )
    assert result.returncode == 0, result.stderr
    written = float(out.read_text().splitlines()[1].split(",")[2 + tyrekit.OUTPUT_NAMES.index("fy")])
    tyre = tyrekit.read_tir(MF61)
    assert_same_evaluation(written, tyre.steady_state(4000.0, alpha=0.05, ply_conicity="effective", limits=False).fy)


def test_plot_entries_take_options_or_keywords(mf61: tyrekit.Tyre) -> None:
    pytest.importorskip("matplotlib")
    from tyrekit.views import plot

    by_options, by_keywords = plot.entries(
        [("a", mf61, tyrekit.Options(variant="book")), ("b", mf61, {"variant": "book", "vx": 10.0})]
    )
    assert by_options.options == by_keywords.options == tyrekit.Options(variant="book")
    assert by_options.inputs == {} and by_keywords.inputs == {"vx": 10.0}
    ax = plot.fy_alpha([by_options, by_keywords], fz=4000.0)
    slow = mf61.steady_state(4000.0, alpha=np.radians(ax.lines[1].get_xdata()), vx=10.0, variant="book")
    np.testing.assert_allclose(ax.lines[1].get_ydata(), slow.fy * 1e-3)
