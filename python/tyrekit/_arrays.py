"""Broadcasting of numpy inputs to the flat contiguous float64 arrays the compiled core takes."""

from __future__ import annotations

from typing import Any, List, Tuple

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]

INPUTS: Tuple[str, ...] = ("fz", "kappa", "alpha", "gamma", "phit", "vx", "p", "omega")
"""The inputs of :meth:`tyrekit.Tyre.steady_state`, in its order."""
NUMBER_KINDS = "biuf"
"""numpy dtype kinds of the values an input may have: booleans, integers, floats."""


def real_array(name: str, value: object) -> npt.NDArray[Any]:
    """``value`` as a numpy array of real numbers, for the input ``name`` (docs/inputs-and-limits.md#input-types).

    TypeError for None, a masked array (whose mask the core would not see) and values that are not real numbers:
    text, dates and times, Python objects, complex numbers. The caller converts to float64.
    """
    if value is None:
        raise TypeError(f"{name}: None is not a number (NaN marks a missing value)")
    if isinstance(value, np.ma.MaskedArray):
        raise TypeError(f"{name}: a masked array; pass value.filled(np.nan) to evaluate masked points as NaN")
    array = np.asarray(value)
    if array.dtype.kind not in NUMBER_KINDS:
        raise TypeError(f"{name}: values of type {array.dtype} are not real numbers")
    return array


def flat(*values: npt.ArrayLike, constants: bool = False) -> Tuple[Tuple[int, ...], List[Array]]:
    """The broadcast shape of ``values`` and each value as a contiguous 1-D float64 array of that many points.

    With ``constants``, a value of one element stays an array of one element (for the compiled core, which takes
    it as that value at every point, docs/simd.md#constant-inputs) instead of being copied to every point.
    ValueError if the values do not broadcast against each other.
    """
    arrays = [np.asarray(v, dtype=np.float64) for v in values]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    points = int(np.prod(shape))
    return shape, [
        a.reshape(1)
        if constants and a.size == 1 and points > 0
        else np.ascontiguousarray(np.broadcast_to(a, shape).ravel(), dtype=np.float64)
        for a in arrays
    ]


def out_table(out: object, shape: Tuple[int, ...]) -> Array:
    """``out`` of :meth:`tyrekit.Tyre.steady_state` as the (k, N) table the compiled core writes, a view of it.

    TypeError if it is not a float64 numpy array; ValueError if its shape is not ``shape`` ((k,) and the broadcast
    shape of the inputs) or it is not C-contiguous (a reshape would then write into a copy). The core refuses one
    that is read-only or shares memory with an input.
    """
    if not isinstance(out, np.ndarray) or out.dtype != np.float64:
        kind = out.dtype if isinstance(out, np.ndarray) else type(out).__name__
        raise TypeError(f"out: a float64 numpy array is needed, not {kind}")
    if out.shape != shape:
        raise ValueError(f"out has shape {out.shape}, the outputs asked for at these points need {shape}")
    if not out.flags.c_contiguous:
        raise ValueError("out is not C-contiguous")
    table: Array = out.reshape(shape[0], int(np.prod(shape[1:], dtype=np.int64)))
    return table


def columns(table: Array, shape: Tuple[int, ...]) -> Tuple[Array, ...]:
    """The columns of an (N, M) core result, each reshaped to ``shape``."""
    return tuple(np.ascontiguousarray(table[:, j]).reshape(shape) for j in range(table.shape[1]))
