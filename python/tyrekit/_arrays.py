"""Broadcasting of numpy inputs to the flat contiguous float64 arrays the compiled core takes."""

from __future__ import annotations

from typing import List, Tuple

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]


def flat(*values: npt.ArrayLike) -> Tuple[Tuple[int, ...], List[Array]]:
    """The broadcast shape of ``values`` and each value as a contiguous 1-D float64 array of that many points.

    ValueError if the values do not broadcast against each other.
    """
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in values))
    return arrays[0].shape, [np.ascontiguousarray(a.ravel(), dtype=np.float64) for a in arrays]


def columns(table: Array, shape: Tuple[int, ...]) -> Tuple[Array, ...]:
    """The columns of an (N, M) core result, each reshaped to ``shape``."""
    return tuple(np.ascontiguousarray(table[:, j]).reshape(shape) for j in range(table.shape[1]))
