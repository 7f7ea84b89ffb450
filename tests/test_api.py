"""The Python API: Tyre, params, steady_state, SteadyState, mfeval shim, round trips."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
import pytest

import tyrekit
from conftest import MF61, TIR_DATA, assert_same_evaluation

FORCES = ("fx", "fy", "mz")


# --- parameters -----------------------------------------------------------------------------------------------


def test_params_get_set_case_insensitive(default_tyre: tyrekit.Tyre) -> None:
    params = default_tyre.params
    params["PCY1"] = 1.7
    assert params["pcy1"] == 1.7
    assert default_tyre.params["PCY1"] == 1.7
    assert "PCY1" in params and "pcy1" in params and "NOT_A_KEY" not in params


def test_params_unknown_name_is_key_error_with_close_names(default_tyre: tyrekit.Tyre) -> None:
    with pytest.raises(KeyError, match="PCY1"):
        default_tyre.params["PCY11"]
    with pytest.raises(KeyError):
        default_tyre.params["NOT_A_KEY"] = 1.0


def test_params_iterate_over_the_parameter_table(default_tyre: tyrekit.Tyre) -> None:
    names = list(default_tyre.params)
    assert names == [row.name for row in tyrekit.PARAMETERS]
    assert len(default_tyre.params) == len(names) == len(set(names))
    assert {"FNOMIN", "LONGVL", "INFLPRES", "PCY1", "QSY1"} <= set(names)
    assert dict(default_tyre.params.items())["FNOMIN"] == next(
        r.default for r in tyrekit.PARAMETERS if r.name == "FNOMIN"
    )


def test_parameter_table_rows() -> None:
    row = next(r for r in tyrekit.PARAMETERS if r.name == "FNOMIN")
    assert (row.section, row.unit, row.used) == ("VERTICAL", "N", True)
    assert row.meaning


def test_read_tir_reads_the_file(mf61: tyrekit.Tyre) -> None:
    assert mf61.format == "mf61"
    assert mf61.params["FNOMIN"] == 6752.0
    assert mf61.params["FITTYP"] == 61.0
    assert isinstance(mf61.defaulted, tuple) and isinstance(mf61.warnings, tuple)


def test_read_tir_missing_file_is_os_error(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="nope.tir"):
        tyrekit.read_tir(tmp_path / "nope.tir")


def test_malformed_tir_is_tir_error_with_location() -> None:
    with pytest.raises(tyrekit.TirError) as info:
        tyrekit.parse_tir("[MODEL]\nFITTYP = 61\nLONGVL = sixteen\n", "bad.tir")
    assert isinstance(info.value, ValueError)
    assert info.value.file == "bad.tir"
    assert info.value.line == 3
    assert info.value.key == "LONGVL"


def test_write_tir_round_trip(mf61: tyrekit.Tyre, tmp_path: Path) -> None:
    mf61.params["PCY1"] = 1.2345678901234567
    out = tmp_path / "copy.tir"
    mf61.write_tir(out)
    again = tyrekit.read_tir(out)
    assert again.format == mf61.format
    for name in mf61.params:
        assert again.params[name] == mf61.params[name], name
    from_text = tyrekit.parse_tir(mf61.to_tir_string(), "copy")
    assert dict(from_text.params.items()) == dict(mf61.params.items())


# --- steady_state: shapes, options ----------------------------------------------------------------------------


def test_steady_state_result_fields_are_the_output_names() -> None:
    assert tuple(f.name for f in dataclasses.fields(tyrekit.SteadyState)) == tyrekit.OUTPUT_NAMES
    assert len(tyrekit.OUTPUT_NAMES) == len(tyrekit.OUTPUT_UNITS) == 29


def test_scalar_inputs_give_0d_results(default_tyre: tyrekit.Tyre) -> None:
    out = default_tyre.steady_state(4000.0)
    assert out.shape == ()
    assert all(np.shape(v) == () for v in out.as_dict().values())


def test_inputs_broadcast(default_tyre: tyrekit.Tyre) -> None:
    fz = np.array([2000.0, 4000.0, 6000.0])[:, None]
    alpha = np.radians(np.linspace(-10, 10, 5))[None, :]
    out = default_tyre.steady_state(fz, alpha=alpha, kappa=0.01, vx=20.0, omega=None)
    assert out.shape == (3, 5)
    assert out.names == tyrekit.OUTPUT_NAMES and out.units == tyrekit.OUTPUT_UNITS
    assert list(out.as_dict()) == list(tyrekit.OUTPUT_NAMES)
    assert all(v.shape == (3, 5) and v.dtype == np.float64 for v in out.as_dict().values())
    assert default_tyre.steady_state([1000.0, 2000.0], omega=[50.0, 60.0]).shape == (2,)


def test_broadcast_equals_pointwise(mf61: tyrekit.Tyre) -> None:
    alpha = np.radians(np.linspace(-10, 10, 7))
    grid = mf61.steady_state(5000.0, alpha=alpha, kappa=0.02)
    for i, a in enumerate(alpha):
        point = mf61.steady_state(5000.0, alpha=a, kappa=0.02)
        assert point.fy == grid.fy[i] and point.mz == grid.mz[i]


@pytest.mark.parametrize("changes", [{}, {"turn_slip": True}])
def test_constant_inputs_equal_the_same_values_spread_bit_for_bit(mf61: tyrekit.Tyre, changes: dict) -> None:
    """A constant input is handed to the core as one value (docs/simd.md#constant-inputs), not copied to every
    point: the answers are those of the copies, whatever the shapes."""
    rng = np.random.default_rng(11)
    fz = rng.uniform(1000.0, 8000.0, (3, 13))
    alpha = rng.uniform(-0.3, 0.3, (1, 13))
    constants = dict(kappa=np.float64(0.04), gamma=np.array([[0.02]]), vx=np.array([18.0]), p=210000)
    spread = {name: np.full(fz.shape, float(np.asarray(value).item())) for name, value in constants.items()}
    ours = mf61.steady_state(fz, alpha=alpha, **constants, **changes)
    theirs = mf61.steady_state(fz, alpha=np.broadcast_to(alpha, fz.shape), **spread, **changes)
    assert ours.shape == theirs.shape == (3, 13)
    for name in tyrekit.OUTPUT_NAMES:
        assert np.array_equal(getattr(ours, name), getattr(theirs, name), equal_nan=True), name
    assert mf61.steady_state(np.zeros((0, 2)), vx=20.0).shape == (0, 2)


def test_defaults_are_longvl_and_inflpres(mf61: tyrekit.Tyre) -> None:
    out = mf61.steady_state(5000.0, alpha=0.05)
    assert out.vx == mf61.params["LONGVL"]
    assert out.p == mf61.params["INFLPRES"]
    explicit = mf61.steady_state(5000.0, alpha=0.05, vx=mf61.params["LONGVL"], p=mf61.params["INFLPRES"])
    assert explicit.fy == out.fy


@pytest.mark.parametrize(
    "changes",
    [{}, {"limits": False}, {"variant": "book"}, {"turn_slip": True}, {"formulation": "mf52"}, {"formulation": "mf62"}],
)
def test_selected_outputs_equal_the_full_evaluation_bit_for_bit(mf61: tyrekit.Tyre, changes: dict) -> None:
    rng = np.random.default_rng(7)
    inputs = dict(
        fz=rng.uniform(-500.0, 9000.0, 40),
        kappa=rng.uniform(-0.5, 0.5, 40),
        alpha=rng.uniform(-0.5, 0.5, 40),
        gamma=rng.uniform(-0.15, 0.15, 40),
        phit=rng.uniform(-0.3, 0.3, 40),
        vx=rng.uniform(-5.0, 30.0, 40),
    )
    full = mf61.steady_state(**inputs, **changes)
    point = {k: float(v[3]) for k, v in inputs.items()}
    full_point = mf61.steady_state(**point, **changes)
    for outputs in [("fx",), ("fy",), ("mz", "fx"), ("re",), ("rl", "cz"), ("sigmax",), ("two_a",), tyrekit.FORCES]:
        some = mf61.steady_state(**inputs, outputs=outputs, **changes)
        assert some.names == tuple(outputs)
        one = mf61.steady_state(**point, outputs=outputs, **changes)
        for name in outputs:
            np.testing.assert_array_equal(getattr(some, name).view(np.int64), getattr(full, name).view(np.int64))
            assert np.float64(getattr(one, name)).view(np.int64) == np.float64(getattr(full_point, name)).view(np.int64)
            assert_same_evaluation(getattr(one, name), getattr(full, name)[3])
        table = mf61.evaluate_table(
            *(np.ascontiguousarray(inputs[k]) for k in ("fz", "kappa", "alpha", "gamma", "phit", "vx")),
            np.full(40, mf61.params["INFLPRES"]),
            options=tyrekit.Options(**changes),
            outputs=outputs,
        )
        assert table.shape == (40, len(outputs))
        for j, name in enumerate(outputs):
            np.testing.assert_array_equal(table[:, j], getattr(full, name))


def test_an_output_not_asked_for_is_attribute_error(mf61: tyrekit.Tyre) -> None:
    out = mf61.steady_state(5000.0, alpha=[0.0, 0.1], outputs=("fy", "mz"))
    assert out.names == ("fy", "mz") and out.units == ("N", "N m") and list(out.as_dict()) == ["fy", "mz"]
    assert out.shape == (2,)
    with pytest.raises(AttributeError, match="'fx' was not computed.*fy, mz"):
        _ = out.fx
    assert not hasattr(out, "rl")
    with pytest.raises(AttributeError, match="no attribute 'force'"):
        _ = out.force  # type: ignore[attr-defined]


@pytest.mark.parametrize("outputs", [("fx", "Fy"), ("fx", "fx"), (), "force"])
def test_bad_outputs_are_value_error_listing_the_outputs(mf61: tyrekit.Tyre, outputs: object) -> None:
    with pytest.raises(ValueError, match="outputs"):
        mf61.steady_state(5000.0, outputs=outputs)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="outputs"):
        mf61.steady_state([5000.0], outputs=outputs)  # type: ignore[arg-type]


def test_outputs_are_views_of_one_block(mf61: tyrekit.Tyre) -> None:
    out = mf61.steady_state(np.full((3, 4), 5000.0), alpha=0.05)
    assert out.fx.shape == (3, 4) and out.fx.flags.c_contiguous
    assert out.fx.base is not None and out.fx.base is out.mz.base  # rows of one (29, N) block, not copies


@pytest.mark.parametrize("outputs", [None, ("fy", "mz"), tyrekit.FORCES])
@pytest.mark.parametrize("shape", [(), (7,), (3, 1001)])
def test_out_is_written_whole_and_is_the_result(mf61: tyrekit.Tyre, outputs: tuple | None, shape: tuple) -> None:
    rng = np.random.default_rng(11)
    inputs = dict(fz=rng.uniform(0.0, 9000.0, shape), kappa=0.05, alpha=rng.uniform(-0.3, 0.3, shape), gamma=0.02)
    fresh = mf61.steady_state(**inputs, outputs=outputs)
    k = len(fresh.names)
    for fill in (np.nan, 1e300, -0.0):  # nothing of what was there survives
        out = np.full((k,) + shape, fill)
        result = mf61.steady_state(**inputs, outputs=outputs, out=out)
        assert result.names == fresh.names and result.shape == shape
        for j, name in enumerate(fresh.names):
            value = getattr(result, name)
            assert np.shares_memory(value, out[j]) if shape else value == out[j]  # numpy scalars of one point
            bits = np.asarray(getattr(fresh, name)).view(np.int64)
            np.testing.assert_array_equal(np.asarray(value).view(np.int64), bits)


def test_out_of_another_shape_type_layout_or_writeability_is_refused(mf61: tyrekit.Tyre) -> None:
    alpha = np.linspace(-0.2, 0.2, 11)
    with pytest.raises(ValueError, match=r"shape \(29, 10\).*need \(29, 11\)"):
        mf61.steady_state(4000.0, alpha=alpha, out=np.empty((29, 10)))
    with pytest.raises(ValueError, match=r"need \(2, 11\)"):
        mf61.steady_state(4000.0, alpha=alpha, outputs=("fx", "fy"), out=np.empty((29, 11)))
    with pytest.raises(TypeError, match="float64.*float32"):
        mf61.steady_state(4000.0, alpha=alpha, out=np.empty((29, 11), dtype=np.float32))
    with pytest.raises(TypeError, match="float64.*list"):
        mf61.steady_state(4000.0, alpha=alpha, out=[0.0] * 29)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="C-contiguous"):
        mf61.steady_state(4000.0, alpha=alpha, out=np.empty((11, 29)).T)
    read_only = np.empty((29, 11))
    read_only.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        mf61.steady_state(4000.0, alpha=alpha, out=read_only)
    shared = np.zeros((29, 11))
    shared[2] = alpha
    with pytest.raises(ValueError, match="shares memory with an input"):
        mf61.steady_state(4000.0, alpha=shared[2], out=shared)
    np.testing.assert_array_equal(shared[2], alpha)  # refused before anything was written


def test_a_parameter_set_after_an_evaluation_is_used_by_the_next(mf61: tyrekit.Tyre) -> None:
    before = mf61.steady_state(5000.0, alpha=0.05).fy
    mf61.params["PDY1"] = 2.0 * mf61.params["PDY1"]
    after = mf61.steady_state(5000.0, alpha=0.05).fy
    again = tyrekit.parse_tir(mf61.to_tir_string(), "copy").steady_state(5000.0, alpha=0.05).fy
    assert after != before and after == again


def test_one_point_of_numbers_is_a_numpy_scalar_as_an_array_of_one(mf61: tyrekit.Tyre) -> None:
    one = mf61.steady_state(5000, kappa=0.05, alpha=0.03, gamma=0.01, vx=20.0, p=2.2e5, omega=60.0)
    array = mf61.steady_state(np.float64(5000.0), kappa=0.05, alpha=0.03, gamma=0.01, vx=20.0, p=2.2e5, omega=60.0)
    assert all(type(v) is np.float64 for v in one.as_dict().values())
    assert one.as_dict().keys() == array.as_dict().keys()
    for name, value in one.as_dict().items():
        assert_same_evaluation(value, getattr(array, name))


def test_mismatched_shapes_are_value_error(default_tyre: tyrekit.Tyre) -> None:
    with pytest.raises(ValueError):
        default_tyre.steady_state(np.ones(3), alpha=np.ones(4))


def test_parameters_the_model_cannot_use_are_value_error_naming_the_keys() -> None:
    tyre = tyrekit.example_tyre()
    tyre.params["ALPMIN"] = 1.0
    with pytest.raises(ValueError, match=r"ALPMIN = 1, ALPMAX = 0\.96: the lower end of the range exceeds"):
        tyre.steady_state(4000.0)
    with pytest.raises(ValueError, match="ALPMIN"):
        tyre.steady_state(np.full(5000, 4000.0), alpha=0.1, threads=4)
    tyre.steady_state(4000.0, limits=False)  # without limit checks the range bounds nothing
    tyre.params["ALPMIN"] = -0.96
    tyre.params["CAMMAX"] = float("nan")
    with pytest.raises(ValueError, match="CAMMAX = NaN: must be a finite number"):
        tyre.steady_state(4000.0, limits=False)


def test_more_threads_than_points_give_the_same_answers(mf61: tyrekit.Tyre) -> None:
    alpha = np.linspace(-0.2, 0.2, 7)
    one = mf61.steady_state(4000.0, alpha=alpha, threads=1)
    many = mf61.steady_state(4000.0, alpha=alpha, threads=1000)
    assert np.array_equal(one.fy, many.fy)


def test_a_parameter_no_file_can_hold_is_value_error_and_no_file(tmp_path: Path) -> None:
    tyre = tyrekit.example_tyre()
    tyre.params["PCX1"] = float("nan")
    with pytest.raises(ValueError, match="PCX1: NaN is not a finite number"):
        tyre.to_tir_string()
    target = tmp_path / "nan.tir"
    with pytest.raises(ValueError, match="PCX1"):
        tyre.write_tir(target)
    assert not target.exists()


def test_reading_a_directory_is_is_a_directory_error(tmp_path: Path) -> None:
    with pytest.raises(IsADirectoryError):
        tyrekit.read_tir(tmp_path)
    with pytest.raises(FileNotFoundError):
        tyrekit.read_tir(tmp_path / "missing.tir")


def test_unknown_keyword_is_type_error(default_tyre: tyrekit.Tyre) -> None:
    with pytest.raises(TypeError):
        default_tyre.steady_state(4000.0, slipangle=0.1)  # type: ignore[call-arg]


@pytest.mark.parametrize(
    ("option", "value", "valid"),
    [("variant", "tno", "mf-tyre"), ("slip_angle", "tan", "tangent"), ("camber", "sin", "sine")],
)
def test_bad_option_is_value_error_listing_valid_ones(
    default_tyre: tyrekit.Tyre, option: str, value: str, valid: str
) -> None:
    with pytest.raises(ValueError, match=valid):
        default_tyre.steady_state(4000.0, **{option: value})


def test_variant_defaults_for_slip_and_camber_forms(mf61: tyrekit.Tyre) -> None:
    alpha, gamma = 0.2, 0.05
    book = mf61.steady_state(5000.0, alpha=alpha, gamma=gamma, variant="book")
    explicit = mf61.steady_state(5000.0, alpha=alpha, gamma=gamma, variant="book", slip_angle="tangent", camber="sine")
    assert book.fy == explicit.fy
    tno = mf61.steady_state(5000.0, alpha=alpha, gamma=gamma)
    tno_tan = mf61.steady_state(5000.0, alpha=alpha, gamma=gamma, slip_angle="tangent", camber="sine")
    assert np.isfinite(tno.fy) and tno.fy != tno_tan.fy


def test_turn_slip_without_spin_changes_nothing(default_tyre: tyrekit.Tyre) -> None:
    # Section 4.3.3: at phi = 0 (phi_t = 0, gamma = 0) every zeta is 1.
    alpha = np.radians(np.linspace(-10, 10, 11))
    off = default_tyre.steady_state(4000.0, kappa=0.05, alpha=alpha)
    on = default_tyre.steady_state(4000.0, kappa=0.05, alpha=alpha, turn_slip=True)
    for name in ("fx", "fy", "mz", "mx", "t", "mzr"):
        np.testing.assert_allclose(getattr(on, name), getattr(off, name), rtol=1e-12, atol=1e-12)
    turning = default_tyre.steady_state(4000.0, alpha=alpha, phit=0.05, turn_slip=True)
    assert np.all(np.isfinite(turning.mz)) and not np.allclose(turning.fy, off.fy)


def test_to_pandas(default_tyre: tyrekit.Tyre) -> None:
    pytest.importorskip("pandas")
    frame = default_tyre.steady_state(4000.0, alpha=np.zeros((2, 3))).to_pandas()
    assert list(frame.columns) == list(tyrekit.OUTPUT_NAMES)
    assert len(frame) == 6


def test_to_pandas_without_pandas_says_so(default_tyre: tyrekit.Tyre, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match="pip install pandas"):
        default_tyre.steady_state(4000.0).to_pandas()


# --- steady_state: odd inputs ---------------------------------------------------------------------------------


def test_nan_input_gives_nan_at_that_point_only(mf61: tyrekit.Tyre) -> None:
    alpha = np.array([0.02, np.nan, 0.05])
    out = mf61.steady_state(np.array([5000.0, 5000.0, np.nan, 5000.0])[:, None], alpha=alpha)
    bad = np.isnan(alpha)[None, :] | np.array([False, False, True, False])[:, None]
    for name in FORCES:
        values = getattr(out, name)
        assert np.isnan(values[bad]).all(), name
        assert np.isfinite(values[~bad]).all(), name


@pytest.mark.parametrize("fz", [0.0, -500.0])
def test_zero_and_negative_load_give_zero_forces(mf61: tyrekit.Tyre, fz: float) -> None:
    out = mf61.steady_state(fz, kappa=0.1, alpha=0.1)
    assert out.fz == 0.0
    assert abs(out.fx) < 1e-6 and abs(out.fy) < 1e-6


@pytest.mark.parametrize("limits", [True, False])
def test_standstill_does_not_crash(mf61: tyrekit.Tyre, limits: bool) -> None:
    out = mf61.steady_state(5000.0, kappa=0.05, alpha=0.05, vx=0.0, limits=limits)
    if limits:
        assert all(np.isfinite(getattr(out, name)) for name in FORCES)
    else:
        assert all(np.isfinite(getattr(out, name)) or np.isnan(getattr(out, name)) for name in FORCES)


def test_huge_slip_is_clipped_with_limits(mf61: tyrekit.Tyre) -> None:
    out = mf61.steady_state(5000.0, kappa=[-1e6, 1e6, 0.0], alpha=[0.0, 0.0, 1e3])
    for name in FORCES:
        assert np.isfinite(getattr(out, name)).all(), name


@pytest.mark.parametrize("limits", [True, False])
def test_infinite_inputs_do_not_crash(mf61: tyrekit.Tyre, limits: bool) -> None:
    out = mf61.steady_state(
        [5000.0, 5000.0, np.inf, 5000.0], kappa=[np.inf, 0.0, 0.0, 0.0], alpha=[0.0, -np.inf, 0.0, 0.05], limits=limits
    )
    for name in FORCES:
        values = getattr(out, name)
        assert not np.isinf(values[:3]).any(), name
        assert np.isfinite(values[3]), name


# --- mfeval shim ----------------------------------------------------------------------------------------------


def _mfeval_inputs(n: int = 4) -> np.ndarray:
    return np.column_stack(
        [
            np.full(n, 5000.0),
            np.linspace(-0.1, 0.1, n),
            np.linspace(-0.1, 0.1, n),
            np.zeros(n),
            np.zeros(n),
            np.full(n, 16.7),
        ]
    )


@pytest.mark.parametrize("shape", [(4,), (4, 5), (4, 9), (2, 4, 6), ()])
def test_mfeval_rejects_bad_input_shapes(default_tyre: tyrekit.Tyre, shape: tuple) -> None:
    with pytest.raises(ValueError, match="N, 6..8"):
        tyrekit.mfeval(default_tyre, np.ones(shape), 111)


@pytest.mark.parametrize("mode", [11, 311, 131, 113, 1111, -111, "111", 111.0, True])
def test_mfeval_rejects_bad_modes(default_tyre: tyrekit.Tyre, mode: object) -> None:
    with pytest.raises(ValueError, match="use_mode"):
        tyrekit.mfeval(default_tyre, _mfeval_inputs(), mode)  # type: ignore[arg-type]


@pytest.mark.parametrize("mode", [112, 212])
def test_mfeval_turn_slip_modes_match_steady_state(default_tyre: tyrekit.Tyre, mode: int) -> None:
    inputs = _mfeval_inputs()
    out = tyrekit.mfeval(default_tyre, inputs, mode)
    direct = default_tyre.steady_state(
        inputs[:, 0],
        inputs[:, 1],
        inputs[:, 2],
        inputs[:, 3],
        inputs[:, 4],
        inputs[:, 5],
        limits=mode < 200,
        turn_slip=True,
    )
    np.testing.assert_array_equal(out[:, tyrekit.MFEVAL_COLUMNS.index("Fy")], direct.fy)


def test_mfeval_columns_and_ikya(default_tyre: tyrekit.Tyre) -> None:
    inputs = _mfeval_inputs()
    out = tyrekit.mfeval(default_tyre, inputs, 111)
    assert out.shape == (4, 30) and len(tyrekit.MFEVAL_COLUMNS) == 30
    assert tyrekit.MFEVAL_COLUMNS[28] == "iKya" and np.isnan(out[:, 28]).all()
    ours = default_tyre.steady_state(*inputs.T)
    table = np.column_stack([getattr(ours, name) for name in tyrekit.OUTPUT_NAMES])
    np.testing.assert_array_equal(np.delete(out, 28, axis=1), table)


def test_mfeval_accepts_a_path_and_empty_input() -> None:
    assert tyrekit.mfeval(MF61, np.empty((0, 7)), 211).shape == (0, 30)
    assert tyrekit.mfeval(str(MF61), _mfeval_inputs(2), 121).shape == (2, 30)


def test_mfeval_zero_pressure_means_inflpres_per_point(mf61: tyrekit.Tyre) -> None:
    inputs = _mfeval_inputs()
    inflpres = mf61.params["INFLPRES"]
    given = np.column_stack([inputs, np.full(4, inflpres)])
    mixed = np.column_stack([inputs, [0.0, inflpres, 0.0, 1.1 * inflpres]])
    a, b = tyrekit.mfeval(mf61, given, 111), tyrekit.mfeval(mf61, mixed, 111)
    np.testing.assert_array_equal(a[[0, 1, 2]], b[[0, 1, 2]])
    np.testing.assert_array_equal(a, tyrekit.mfeval(mf61, inputs, 111))
    assert b[3, 11] == 1.1 * inflpres and b[0, 11] == inflpres


def test_mfeval_zero_omega_means_estimate_per_point(mf61: tyrekit.Tyre) -> None:
    inputs = np.column_stack([_mfeval_inputs(), np.full(4, mf61.params["INFLPRES"]), np.zeros(4)])
    estimated = tyrekit.mfeval(mf61, inputs, 111)
    np.testing.assert_array_equal(estimated, tyrekit.mfeval(mf61, inputs[:, :7], 111))
    inputs[1, 7] = 55.0
    mixed = tyrekit.mfeval(mf61, inputs, 111)
    np.testing.assert_array_equal(mixed[[0, 2, 3]], estimated[[0, 2, 3]])
    np.testing.assert_array_equal(mixed[1], tyrekit.mfeval(mf61, inputs[[1]], 111)[0])
    assert np.isclose(mixed[1, 18], 55.0, rtol=0, atol=1e-12)


def test_mfeval_tens_digit_two_is_tangent_and_sine_with_mf_tyre_forms(mf61: tyrekit.Tyre) -> None:
    inputs = _mfeval_inputs()
    inputs[:, 3] = 0.05
    out = tyrekit.mfeval(mf61, inputs, 121)
    ours = mf61.steady_state(*inputs.T, variant="mf-tyre", slip_angle="tangent", camber="sine")
    np.testing.assert_array_equal(out[:, 1], ours.fy)


def test_formulation_follows_the_file_and_can_be_overridden() -> None:
    # The MF 6.2 example differs from the MF 6.1 one by its vertical-model parameters only (docs/outputs.md#mf62).
    mf62 = tyrekit.read_tir(TIR_DATA / "MagicFormula62_Parameters.tir")
    assert mf62.format == "mf62"
    own = mf62.steady_state(6752.0, alpha=0.05, gamma=0.03)
    as61 = mf62.steady_state(6752.0, alpha=0.05, gamma=0.03, formulation="mf61")
    # MF 6.2 takes the scalar path, MF 6.1 the batch kernel, equal to 1e-13 (docs/simd.md#agreement)
    assert own.fy == pytest.approx(as61.fy, rel=1e-13) and own.mz == pytest.approx(as61.mz, rel=1e-13)
    assert own.rl != as61.rl and own.rl < own.re + 0.05
    with pytest.raises(ValueError, match="formulation"):
        mf62.steady_state(6752.0, formulation="mf6")


def test_mf52_file_evaluates_with_its_forms() -> None:
    mf52 = tyrekit.read_tir(TIR_DATA / "MagicFormula52_Parameters.tir")
    assert mf52.format == "mf52" and set(mf52.defaulted) == {"Q_A1", "Q_A2"}
    out = mf52.steady_state(mf52.params["FNOMIN"], kappa=0.05, alpha=np.radians([-4.0, 4.0]), turn_slip=True, phit=0.01)
    assert np.all(np.isfinite(out.fy)) and out.fy[0] > 0 > out.fy[1]
    assert np.all(out.two_b == mf52.params["WIDTH"])  # MF 5.2 contact width (docs/outputs.md#contact-patch)


def test_straight_running_equivalents_and_effective_inputs(mf61: tyrekit.Tyre) -> None:
    s = mf61.straight_running()
    assert s.delta_alpha0 == pytest.approx(s.alpha_ply + s.c_f_gamma / s.c_f_alpha * s.gamma_con, rel=1e-12)
    fnomin = mf61.params["FNOMIN"]
    origin = mf61.steady_state(
        fnomin, alpha=-s.alpha_ply, gamma=-s.gamma_con, p=mf61.params["NOMPRES"], ply_conicity="effective", limits=False
    )
    assert abs(float(origin.fy)) < 1e-4 * fnomin
    mirrored = mf61.steady_state(
        fnomin,
        alpha=-s.alpha_ply,
        gamma=s.gamma_con,
        p=mf61.params["NOMPRES"],
        ply_conicity="effective-mirrored",
        limits=False,
    )
    assert abs(float(mirrored.fy)) < 1e-4 * fnomin  # on the other side zero effective camber is at +gamma_con
    with pytest.raises(ValueError, match="ply_conicity"):
        mf61.steady_state(fnomin, ply_conicity="yes")


def test_tyre_pull_and_mounting_side(mf61: tyrekit.Tyre) -> None:
    assert mf61.text("TYRESIDE") == "RIGHT"
    assert tyrekit.mirrored_on(mf61, "left") and not tyrekit.mirrored_on(mf61, "Right")
    with pytest.raises(ValueError):
        tyrekit.mirrored_on(mf61, "front")
    load = mf61.params["FNOMIN"]
    left, right = (mf61, load, True), (mf61, load, False)
    pull = tyrekit.tyre_pull((left, right), (left, right))
    assert abs(pull.steering_torque) < 1e-9 and pull.steer_angle == 0.0
    assert pull.slip_angle == pytest.approx(-mf61.straight_running(load).alpha_ply, rel=1e-12)
    same = tyrekit.tyre_pull((right, right), (left, right))
    assert same.steering_torque == pytest.approx(-2.0 * mf61.straight_running(load).mzr0, rel=1e-9)


@pytest.mark.parametrize("name", ["MagicFormula62_Parameters.tir", "MagicFormula52_Parameters.tir"])
@pytest.mark.parametrize("mode", [111, 121, 211, 112, 212])
def test_mf62_and_mf52_files_evaluate_in_every_mode(name: str, mode: int) -> None:
    tyre = tyrekit.read_tir(TIR_DATA / name)
    fz0 = tyre.params["FNOMIN"]
    kappa, alpha = np.meshgrid(np.linspace(-0.2, 0.2, 5), np.radians(np.linspace(-10, 10, 5)))
    n = kappa.size
    inputs = np.column_stack(
        [
            np.full(n, fz0),
            kappa.ravel(),
            alpha.ravel(),
            np.full(n, 0.03),
            np.full(n, 0.01 if mode % 10 == 2 else 0.0),
            np.full(n, tyre.params["LONGVL"]),
        ]
    )
    out = tyrekit.mfeval(tyre, inputs, mode)
    columns = [tyrekit.MFEVAL_COLUMNS.index(c) for c in ("Fx", "Fy", "Mz", "Mx", "My", "Rl", "rho", "Cz")]
    assert np.all(np.isfinite(out[:, columns]))
    # physical R_l below the free radius (docs/outputs.md#vertical-62), ISO-W signs of the forces
    assert np.all(out[:, tyrekit.MFEVAL_COLUMNS.index("Rl")] < tyre.params["UNLOADED_RADIUS"] * 1.01)
    fy = out[:, tyrekit.MFEVAL_COLUMNS.index("Fy")].reshape(kappa.shape)
    assert np.all(fy[-1, 2] < 0.0 < fy[0, 2])  # positive slip angle: force to the right


def test_variants_are_the_tyre_evaluated_with_each_row_of_values(mf61: tyrekit.Tyre) -> None:
    n = 50
    columns = [np.full(n, 4000.0), np.linspace(-0.2, 0.2, n), np.linspace(0.1, -0.1, n), np.full(n, 0.02)]
    columns += [np.zeros(n), np.full(n, 20.0), np.full(n, 2.2e5)]
    names = ("PCY1", "pdy1", "QBZ1")
    start = [mf61.params[k] for k in names]
    values = np.array([start, [1.1 * v for v in start], [start[0], start[1], 2.0 * start[2]]])
    got = mf61.evaluate_variants(names, values, *columns, outputs=("mz", "fy"))
    assert got.shape == (3, 2, n)
    assert [mf61.params[k] for k in names] == start  # the tyre itself is left as it is
    for row, block in zip(values, got):
        changed = tyrekit.parse_tir(mf61.to_tir_string(), "copy")
        changed.params.update(dict(zip(names, row)))
        np.testing.assert_array_equal(block.T, changed.evaluate_table(*columns, outputs=("mz", "fy")))
    with pytest.raises(KeyError, match="NOT_A_KEY"):
        mf61.evaluate_variants(["NOT_A_KEY"], [[1.0]], *columns)
    with pytest.raises(ValueError, match="must be positive"):
        mf61.evaluate_variants(["FNOMIN"], [[-1.0]], *columns)
    with pytest.raises(ValueError, match=r"\(P, m\)"):
        mf61.evaluate_variants(["FNOMIN"], [1.0], *columns)
