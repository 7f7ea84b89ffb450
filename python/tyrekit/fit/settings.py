"""How data are conditioned and fitted: every option of :func:`tyrekit.fit.condition` and :func:`tyrekit.fit.fit`
with its default, written once.

:class:`Conditioning` and :class:`FitSettings` are frozen; :meth:`FitSettings.but` (and ``Conditioning.but``)
gives a copy with some fields changed, checked. A field with a ``flag`` in its metadata is an option of
``tyrekit fit`` and ``tyrekit fit-many``, generated from it (:mod:`tyrekit.cli.fit`): its flag, the value's
placeholder, the help text, the least value of a number and the choices of a text.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Any, Dict, Mapping, Optional, Tuple, TypeVar

from tyrekit.fit.stages import STAGE_NAMES
from tyrekit.tyre import PARAMETERS

LOSSES = ("linear", "soft_l1", "huber", "cauchy", "arctan")
"""The losses of ``scipy.optimize.least_squares`` :func:`tyrekit.fit.fit` takes."""
MAX_SAMPLES = 8000
"""Default of the most samples a stage fits (an even subset of its domain when it has more). The stages are the
refinement's start: on the full-size rig-like pair (135k samples) 8,000 gave the same RMS in every channel to
three digits after the refinement as 15,000, and took 112 s instead of 169 s."""
DRIFTS = ("none", "reference")
"""What :func:`tyrekit.fit.condition` does about the drift of the force and moment channels."""


class FitError(ValueError):
    """A fit that cannot be set up as asked (unknown stage or parameter, no usable data, bad bounds)."""


def _flag(name: str, text: str, metavar: str = "", least: Optional[float] = None, **more: Any) -> Dict[str, Any]:
    """The metadata of a field that is a command-line option."""
    return {"flag": name, "help": text, "metavar": metavar, "least": least, **more}


_Self = TypeVar("_Self", bound="_Changeable")


class _Changeable:
    """What both settings classes share: a changed copy."""

    def but(self: _Self, **changes: Any) -> _Self:
        """A copy with ``changes``, checked (as a new one is).

        Parameters
        ----------
        **changes : Any
            Fields and their new values.

        Returns
        -------
        settings
            The copy, of the same class.

        Raises
        ------
        FitError
            For a value the settings refuse.
        TypeError
            For a name that is not a field.
        """
        return replace(self, **changes)  # type: ignore[type-var]


@dataclass(frozen=True)
class Conditioning(_Changeable):
    """How :func:`tyrekit.fit.condition` labels the samples and drops warm-up, transients and unsettled ones."""

    settle_time: float = field(
        default=0.5, metadata=_flag("--settle", "drop samples within S seconds of a change of condition", "S", 0.0)
    )
    """Samples less than this time [s] after a change of nominal condition within a recording are dropped."""
    warmup_time: float = field(default=0.0, metadata=_flag("--warmup", "drop the first S seconds", "S", 0.0))
    """Samples in the first this many seconds of the data are dropped [s]."""
    warmup_blocks: int = field(
        default=0, metadata=_flag("--warmup-blocks", "drop the first N condition blocks", "N", 0)
    )
    """The first this many condition blocks (e.g. a warm-up sweep) are dropped."""
    downsample: int = field(default=1, metadata=_flag("--downsample", "keep every N-th sample", "N", 1))
    """Keep every this-many-th of the remaining samples (1 keeps all)."""
    drift: str = field(
        default="none",
        metadata=_flag(
            "--drift",
            "'reference': remove the force and moment drift measured by repeated sweeps of one condition",
            choices=DRIFTS,
        ),
    )
    """"none", or "reference" to remove the drift measured by repeated sweeps of a reference condition."""

    def __post_init__(self) -> None:
        _check_least(self)
        if self.drift not in DRIFTS:
            raise FitError(f"drift must be one of {', '.join(DRIFTS)}, got {self.drift!r}")


@dataclass(frozen=True)
class FitSettings(_Changeable):
    """How :func:`tyrekit.fit.fit` fits: the stages, what it may change, the optimiser and the samples it uses."""

    stages: Tuple[str, ...] = field(
        default=STAGE_NAMES,
        metadata=_flag("--stages", f"comma-separated stages to fit (default all: {','.join(STAGE_NAMES)})", "LIST"),
    )
    """Names of the stages to run (:data:`tyrekit.fit.stages.STAGE_NAMES`), in the fixed order."""
    fixed: Tuple[str, ...] = field(
        default=(), metadata=_flag("--fix", "comma-separated .tir keys never fitted", "KEYS")
    )
    """.tir keys never fitted (upper case)."""
    bounds: Mapping[str, Tuple[float, float]] = field(default_factory=dict)
    """(low, high) per .tir key, replacing :data:`tyrekit.fit.stages.BOUNDS` for those keys."""
    loss: str = field(default="linear", metadata=_flag("--loss", "least-squares loss", choices=LOSSES))
    """``least_squares`` loss: "linear" (least squares) or a robust one ("soft_l1", "huber", ...)."""
    f_scale: float = 0.02
    """Residual scale of a robust loss, as a fraction of the channel's peak [-]."""
    max_samples: int = field(
        default=MAX_SAMPLES, metadata=_flag("--max-samples", "largest number of samples per stage fit", "N", 100)
    )
    """Largest number of samples a stage fits (an even subset of its domain when it has more)."""
    max_iterations: int = 150
    """Most residual evaluations of the optimiser per pass of a stage."""
    alpha_pure: float = math.radians(1.0)
    """|alpha| up to which a sample counts as pure longitudinal slip [rad]."""
    kappa_pure: float = 0.02
    """|kappa| up to which a sample counts as pure side slip [-]."""
    refine: bool = field(
        default=True,
        metadata=_flag("--no-refine", "skip the joint refinement of all force and moment parameters after the stages"),
    )
    """After the force and moment stages, fit all their parameters again together (docs/fitting.md#refinement)."""
    refine_samples: int = 20000
    """Largest number of samples the refinement fits (an even subset of all when there are more)."""
    size: Optional[str] = field(
        default=None,
        metadata=_flag(
            "--size",
            "tyre size (16x7.5-10, 205/60R15) or unloaded radius in m for UNLOADED_RADIUS (default: the loaded "
            "radius at zero load, else the size in the file's tyre id)",
            "SIZE",
        ),
    )
    """Tyre size or unloaded radius [m] for the generic start's UNLOADED_RADIUS; ignored with a start tyre."""

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "stages", tuple(self.stages))
        set_(self, "fixed", tuple(k.upper() for k in self.fixed))
        set_(self, "bounds", {k.upper(): (float(lo), float(hi)) for k, (lo, hi) in dict(self.bounds).items()})
        for name in self.stages:
            if name not in STAGE_NAMES:
                raise FitError(f"unknown stage {name!r}; stages: {', '.join(STAGE_NAMES)}")
        known = {row.name for row in PARAMETERS}
        for key in list(self.fixed) + list(self.bounds):
            if key not in known:
                raise FitError(f"unknown parameter {key!r} (a .tir key such as PCX1)")
        for key, (lo, hi) in self.bounds.items():
            if not lo < hi:
                raise FitError(f"bounds of {key}: low {lo} must be below high {hi}")
        if self.loss not in LOSSES:
            raise FitError(f"unknown loss {self.loss!r}; losses: {', '.join(LOSSES)}")
        _check_least(self)


def _check_least(settings: Any) -> None:
    """The numbers of ``settings`` whose fields have a least value are at least that (and not NaN)."""
    for f in fields(settings):
        least = f.metadata.get("least")
        value = getattr(settings, f.name)
        if least is not None and not value >= least:
            raise FitError(f"{f.name} must be at least {least:g}, got {value}")
