"""A tyre's parameters checked against the Magic Formula's conditions over the file's own operating range.

The conditions are the fitter's (:data:`tyrekit.fit.stages.CONSTRAINTS`: mu > 0, K_xkappa > 0, E <= 1, D_t > 0,
B_t > 0, ...), written once there and evaluated here at loads across FZMIN .. FZMAX and cambers across
CAMMIN .. CAMMAX, as MFeval's ``coefficientCheck`` does for its own list. ``tyrekit info`` prints the result.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

import numpy as np

from tyrekit.fit.stages import CONSTRAINTS, range_levels
from tyrekit.tyre import Tyre


@dataclass(frozen=True)
class Failure:
    """A condition the parameters break somewhere in the file's range."""

    condition: str
    """The condition and its equation, e.g. "K_xkappa > 0 (4.E15)"."""
    worst: float
    """Its most negative margin (the condition asks for >= 0)."""
    where: str
    """The load range it fails at."""

    def __str__(self) -> str:
        return f"{self.condition}: fails at {self.where} (worst margin {self.worst:.4g})"


def check(tyre: Tyre) -> Tuple[Failure, ...]:
    """The conditions the tyre's parameters break at loads FZMIN .. FZMAX and cambers CAMMIN .. CAMMAX.

    A condition written "> 0" is broken at a margin of 0 (a friction or slip stiffness of 0 leaves no force), one
    written "<= 1" only below 0.

    Parameters
    ----------
    tyre : Tyre
        The tyre.

    Returns
    -------
    tuple of Failure
        One per condition broken; empty if every one holds.
    """
    p = tyre.params
    loads, levels = range_levels(p)
    failures = []
    for stage in CONSTRAINTS.values():
        for condition, margin in stage:
            g = np.asarray(margin(p, levels), dtype=np.float64)
            broken = g <= 0 if " > " in condition else g < 0  # "mu_x > 0" is strict, "E_x <= 1" is not
            if not np.any(broken):
                continue
            bad = np.any(broken.reshape(len(loads), -1), axis=1)
            at = loads[bad]
            failures.append(Failure(condition, float(g.min()), f"F_z {at.min():g} .. {at.max():g} N"))
    return tuple(failures)
