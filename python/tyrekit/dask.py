"""Steady-state evaluations too large for one machine's memory: dask arrays in, dask arrays out, each block
through the compiled core (:meth:`tyrekit.Tyre.steady_state`).

>>> import dask.array as da, tyrekit, tyrekit.dask                                     # doctest: +SKIP
>>> alpha = da.random.uniform(-0.2, 0.2, size=10**9, chunks=10**7)                    # doctest: +SKIP
>>> out = tyrekit.dask.steady_state(tyrekit.example_tyre(), 4000.0, alpha=alpha)       # doctest: +SKIP
>>> out["fy"].max().compute()                                                          # doctest: +SKIP

Needs dask (``python -m pip install "tyrekit[dask]"``); runs on whatever scheduler dask is set to use, a
``distributed.Client`` too. The tyre travels to the workers as its ``.tir`` text and is parsed once per worker
process and tyre.
"""

from __future__ import annotations

import functools
from typing import Any, Dict, Optional, Sequence

import dask.array as da
import numpy as np
import numpy.typing as npt

from tyrekit import _core
from tyrekit.io.tir import parse_tir
from tyrekit.options import Options, resolve
from tyrekit.result import output_names
from tyrekit.tyre import Tyre


def steady_state(
    tyre: Tyre,
    fz: Any,
    kappa: Any = 0.0,
    alpha: Any = 0.0,
    gamma: Any = 0.0,
    phit: Any = 0.0,
    vx: Any = None,
    p: Any = None,
    *,
    outputs: Optional[Sequence[str]] = None,
    options: Optional[Options] = None,
    **changes: Any,
) -> Dict[str, da.Array]:
    """Lazy :meth:`tyrekit.Tyre.steady_state` over dask arrays.

    Parameters
    ----------
    tyre : Tyre
        The tyre.
    fz, kappa, alpha, gamma, phit, vx, p : dask.array.Array or array_like
        Inputs as for :meth:`tyrekit.Tyre.steady_state` (SI, ISO-W): dask arrays, numpy arrays or numbers,
        broadcast against each other and chunked like the broadcast dask inputs (``vx`` and ``p`` default to the
        file's LONGVL and INFLPRES).
    outputs : sequence of str, optional
        Names of :data:`tyrekit.OUTPUT_NAMES` to return (default all); all of them share one evaluation per block,
        which works out only what they need (docs/outputs.md#selection).
    options : Options, optional
        How to evaluate; default ``Options()``.
    **changes : Any
        Fields of :class:`tyrekit.Options` that override those of ``options`` (``variant``, ``limits``, ...).

    Returns
    -------
    dict of str to dask.array.Array
        Each output by name, a lazy float64 array of the broadcast shape.

    Raises
    ------
    ValueError
        For an unknown output name, an option the core does not accept, or inputs that do not broadcast.
    """
    names = output_names(outputs) if outputs is not None else tuple(_core.OUTPUT_NAMES)
    params = tyre.params
    values = [
        fz,
        kappa,
        alpha,
        gamma,
        phit,
        params["LONGVL"] if vx is None else vx,
        params["INFLPRES"] if p is None else p,
    ]
    arrays = da.broadcast_arrays(
        *[v if isinstance(v, da.Array) else da.from_array(np.asarray(v, dtype=np.float64)) for v in values]
    )
    chosen = resolve(options, changes)
    table = da.map_blocks(
        _block,
        *arrays,
        tir=tyre.to_tir_string(),
        names=names,
        options=chosen,
        dtype=np.float64,
        new_axis=arrays[0].ndim,
        chunks=arrays[0].chunks + ((len(names),),),
        meta=np.empty((0,) * (arrays[0].ndim + 1), dtype=np.float64),
    )
    return {name: table[..., k] for k, name in enumerate(names)}


def _block(
    *inputs: npt.NDArray[np.float64], tir: str, names: Sequence[str], options: Options
) -> npt.NDArray[np.float64]:
    """The outputs ``names`` of one block of inputs (only they are computed), stacked along a new last axis."""
    result = _tyre(tir).steady_state(*inputs, outputs=names, options=options)
    return np.stack([getattr(result, name) for name in names], axis=-1)


@functools.lru_cache(maxsize=8)
def _tyre(tir: str) -> Tyre:
    """The tyre of ``.tir`` text, parsed once per process."""
    return parse_tir(tir, "dask")
