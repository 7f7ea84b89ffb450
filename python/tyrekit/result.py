"""The result of a steady-state evaluation: one named array per output quantity."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Dict, Mapping, Sequence, Tuple

import numpy as np
import numpy.typing as npt

from tyrekit import _core

if TYPE_CHECKING:
    import pandas

Array = npt.NDArray[np.float64]
POSITIONS: Mapping[str, int] = {name: i for i, name in enumerate(_core.OUTPUT_NAMES)}
"""The position of every output in :data:`tyrekit.OUTPUT_NAMES`."""


def output_names(outputs: Sequence[str]) -> Tuple[str, ...]:
    """Check the names of outputs to compute.

    Parameters
    ----------
    outputs : sequence of str
        Names of :data:`tyrekit.OUTPUT_NAMES`, in the order wanted (one name may be given as a str).

    Returns
    -------
    tuple of str
        The names.

    Raises
    ------
    ValueError
        For a name that is not an output (the message lists the outputs), a repeated one, or none at all.
    """
    names = (outputs,) if isinstance(outputs, str) else tuple(outputs)
    unknown = [n for n in names if n not in POSITIONS]
    if unknown:
        raise ValueError(f"unknown output {unknown[0]!r}; outputs: {', '.join(_core.OUTPUT_NAMES)}")
    if len(set(names)) != len(names) or not names:
        raise ValueError(f"outputs must name each output once and at least one, got {names!r}")
    return names


@dataclass(eq=False, init=False, repr=False)
class SteadyState:
    """Steady-state forces, moments and extras, ISO-W (TYDEX W) contact-point axes, SI units.

    Every attribute is a float64 array shaped like the broadcast inputs, a view of one row of the core's (k, N)
    result; scalar inputs give numpy float64 scalars (shape ()), as numpy's own functions do.
    The order of the attributes is :data:`tyrekit.OUTPUT_NAMES` (MFeval's output order without iKya).
    A point whose inputs are not numbers gives NaN in every output of that point only.
    An evaluation asked for some outputs only (``outputs=`` of :meth:`tyrekit.Tyre.steady_state`) has those
    (:attr:`names`); asking for another raises AttributeError.
    """

    fx: Array
    """Longitudinal force F_x [N], > 0 driving (4.E50)."""
    fy: Array
    """Lateral force F_y [N] (4.E58)."""
    fz: Array
    """Normal load F_z [N]: the input, negative values replaced by 0."""
    mx: Array
    """Overturning couple M_x [N m] (4.E69)."""
    my: Array
    """Rolling resistance moment M_y [N m], < 0 rolling forward (4.E70)."""
    mz: Array
    """Aligning torque M_z [N m] (4.E71)."""
    kappa: Array
    """Longitudinal slip used [-]: the input after low-speed scaling, not range-clamped."""
    alpha: Array
    """Slip angle [rad]: the input (0 where V_x = 0)."""
    gamma: Array
    """Inclination angle [rad]: the input."""
    phit: Array
    """Turn slip used [1/m]."""
    vx: Array
    """Forward speed of the wheel centre [m/s]."""
    p: Array
    """Inflation pressure used [Pa] (range-clamped with limits on)."""
    re: Array
    """Effective rolling radius R_e [m]."""
    rho: Array
    """Radial tyre deflection rho_z [m]."""
    two_a: Array
    """Contact patch length 2a [m]."""
    t: Array
    """Pneumatic trail t [m] (4.E73)."""
    mux: Array
    """Longitudinal friction coefficient mu_x [-] (4.E13)."""
    muy: Array
    """Lateral friction coefficient mu_y [-] (4.E23)."""
    omega: Array
    """Wheel spin rate [rad/s] (given, or estimated from the rolling speed V_x + kappa abs(V_x) = R_e omega)."""
    rl: Array
    """Loaded radius R_l [m]."""
    two_b: Array
    """Contact patch width 2b [m]."""
    mzr: Array
    """Residual aligning torque M_zr [N m] (4.E75)."""
    cx: Array
    """Longitudinal carcass stiffness [N/m]."""
    cy: Array
    """Lateral carcass stiffness [N/m]."""
    cz: Array
    """Vertical stiffness [N/m]."""
    kya: Array
    """Cornering stiffness K_y_alpha [N/rad] (4.E25)."""
    sigmax: Array
    """Longitudinal relaxation length [m]."""
    sigmay: Array
    """Lateral relaxation length [m]."""
    kxk: Array
    """Longitudinal slip stiffness K_x_kappa [N] (4.E15)."""

    def __init__(self, rows: Array, names: Sequence[str] = _core.OUTPUT_NAMES) -> None:
        """The outputs ``names`` from their values, one row each.

        Parameters
        ----------
        rows : numpy.ndarray
            (k, ...) float64 values: row j, of the shape of every output, is output ``names[j]``.
        names : sequence of str
            Names of :data:`tyrekit.OUTPUT_NAMES` (default all of them, in order).
        """
        self._rows = rows
        self._positions = POSITIONS if names is _core.OUTPUT_NAMES else {n: j for j, n in enumerate(names)}

    @classmethod
    def from_table(cls, table: Array, shape: Tuple[int, ...], names: Sequence[str] = _core.OUTPUT_NAMES) -> SteadyState:
        """Build from an (N, k) table, one column per output; each output is a column reshaped to ``shape``.

        Parameters
        ----------
        table : numpy.ndarray
            (N, k) outputs, as :meth:`tyrekit.Tyre.evaluate_table` gives them.
        shape : tuple of int
            The shape of every output (N points in all; ``()`` gives numpy scalars).
        names : sequence of str
            The output of each column (default all of :data:`tyrekit.OUTPUT_NAMES`, in order).

        Returns
        -------
        SteadyState
            The outputs.
        """
        table = np.asarray(table, dtype=np.float64)
        return cls(table.T.reshape((table.shape[1],) + tuple(shape)), names)

    if not TYPE_CHECKING:

        def __getattr__(self, name: str) -> Array:
            # Called for an attribute not set yet: an output, the first time it is asked for.
            positions = self.__dict__.get("_positions", {})
            if name in positions:
                value = self.__dict__["_rows"][positions[name]]
                self.__dict__[name] = value
                return value
            if name in POSITIONS:
                raise AttributeError(
                    f"output {name!r} was not computed: the evaluation asked for {', '.join(self.names)} only "
                    f"(pass outputs=(..., {name!r}) to compute it)"
                )
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    def __repr__(self) -> str:
        return f"SteadyState(shape={self.shape}, outputs={', '.join(self.names)})"

    @property
    def names(self) -> Tuple[str, ...]:
        """Names of the outputs computed, in order."""
        return tuple(self._positions)

    @property
    def units(self) -> Tuple[str, ...]:
        """Units of the outputs, in the order of :attr:`names`."""
        return tuple(_core.OUTPUT_UNITS[POSITIONS[n]] for n in self._positions)

    @property
    def shape(self) -> Tuple[int, ...]:
        """Shape of every output array (the broadcast shape of the inputs)."""
        shape: Tuple[int, ...] = self._rows.shape[1:]
        return shape

    def as_dict(self) -> Dict[str, Array]:
        """The outputs computed as a new ``{name: array}`` dict, in order.

        Returns
        -------
        dict of str to numpy.ndarray
            Every output computed, by name.
        """
        return {name: getattr(self, name) for name in self._positions}

    def to_pandas(self) -> pandas.DataFrame:
        """The outputs as a pandas DataFrame with one column per output and one row per point (inputs raveled).

        Returns
        -------
        pandas.DataFrame
            The outputs.

        Raises
        ------
        ImportError
            If pandas is not installed.
        """
        try:
            import pandas
        except ImportError as e:
            raise ImportError("SteadyState.to_pandas() needs pandas: python -m pip install pandas") from e
        return pandas.DataFrame({name: np.ravel(values) for name, values in self.as_dict().items()})
