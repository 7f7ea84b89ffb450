"""``tyrekit.dask.steady_state``: lazy, blockwise, and the same numbers as ``Tyre.steady_state``."""

from __future__ import annotations

import numpy as np
import pytest

import tyrekit

da = pytest.importorskip("dask.array")
import tyrekit.dask as tkd  # noqa: E402


def test_blocks_give_the_numbers_of_one_call() -> None:
    tyre = tyrekit.example_tyre()
    rng = np.random.default_rng(7)
    alpha, kappa = rng.uniform(-0.3, 0.3, 50_001), rng.uniform(-0.3, 0.3, 50_001)
    alpha[123] = np.nan
    out = tkd.steady_state(
        tyre,
        4000.0,
        kappa=da.from_array(kappa, chunks=7_000),
        alpha=da.from_array(alpha, chunks=10_000),
        outputs=("fx", "fy", "mz"),
        limits=False,
    )
    assert set(out) == {"fx", "fy", "mz"} and out["fy"].numblocks[0] > 5
    ref = tyre.steady_state(4000.0, kappa=kappa, alpha=alpha, limits=False)
    for name, lazy in out.items():
        np.testing.assert_array_equal(lazy.compute(), getattr(ref, name))
    assert np.isnan(out["fy"][123].compute()) and np.isfinite(out["fy"][124].compute())


def test_broadcasts_numbers_and_arrays() -> None:
    tyre = tyrekit.example_tyre()
    fz = da.from_array(np.full((3, 4), 4000.0), chunks=(2, 2))
    out = tkd.steady_state(tyre, fz, kappa=np.linspace(0.0, 0.1, 4), gamma=0.02)
    assert len(out) == len(tyrekit.OUTPUT_NAMES) and out["fx"].shape == (3, 4)
    np.testing.assert_array_equal(
        out["fx"].compute(), tyre.steady_state(np.full((3, 4), 4000.0), kappa=np.linspace(0.0, 0.1, 4), gamma=0.02).fx
    )


def test_unknown_output_is_refused() -> None:
    with pytest.raises(ValueError, match="unknown output 'force'"):
        tkd.steady_state(tyrekit.example_tyre(), 4000.0, outputs=("fx", "force"))
