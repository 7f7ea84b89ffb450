"""The evaluation options: one frozen dataclass, read by the compiled core in one place.

:class:`Options` mirrors ``tyrekit_core::mf::Options`` (crates/tyrekit-core/src/mf/variant.rs) field for field,
plus ``threads``, which says how the binding splits a batch and never changes an answer. The binding
(crates/tyrekit-py/src/lib.rs, ``parse_options``) turns it into the core's options; its valid values are the
core's names (crates/tyrekit-core/src/mf/options.rs: :data:`VARIANTS`, :data:`SLIP_ANGLE_INPUTS`, ...). The text
of each field, in its ``metadata``, is both the documentation below and the help of the command line's flags
(:mod:`tyrekit.cli.options`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Dict, Mapping, Optional, Tuple

from tyrekit import _core

VARIANTS: Tuple[str, ...] = _core.VARIANTS
"""Values of :attr:`Options.variant`."""
SLIP_ANGLE_INPUTS: Tuple[str, ...] = _core.SLIP_ANGLE_INPUTS
"""Values of :attr:`Options.slip_angle` (besides None, the variant's own)."""
CAMBER_INPUTS: Tuple[str, ...] = _core.CAMBER_INPUTS
"""Values of :attr:`Options.camber` (besides None, the variant's own)."""
FORMULATIONS: Tuple[str, ...] = _core.FORMULATIONS
"""Values of :attr:`Options.formulation` (besides None, the file's own)."""
PLY_CONICITY: Tuple[str, ...] = _core.PLY_CONICITY
"""Values of :attr:`Options.ply_conicity` (besides None, which is 'as-fitted')."""


def _about(text: str, choices: Tuple[str, ...] = ()) -> Dict[str, Any]:
    """The ``metadata`` of a field: its description and, for a text field, its valid values."""
    return {"help": text, "choices": choices}


@dataclass(frozen=True)
class Options:
    variant: str = field(
        default="mf-tyre",
        metadata=_about(
            "equation set: 'mf-tyre' (the forms of TNO's MF-Tyre 6.1.2 solver, which .tir files are fitted with) "
            "or 'book' (the printed equations of Pacejka 2012, 4.E1-4.E78)",
            VARIANTS,
        ),
    )
    slip_angle: Optional[str] = field(
        default=None,
        metadata=_about(
            "how alpha enters as alpha*: 'angle' (alpha* = alpha) or 'tangent' (alpha* = tan(alpha) sgn(V_x), "
            "4.E3); None: the variant's own ('angle' for mf-tyre, 'tangent' for book)",
            SLIP_ANGLE_INPUTS,
        ),
    )
    camber: Optional[str] = field(
        default=None,
        metadata=_about(
            "how gamma enters as gamma*: 'angle' (gamma* = gamma) or 'sine' (gamma* = sin(gamma), 4.E4); "
            "None: the variant's own ('angle' for mf-tyre, 'sine' for book)",
            CAMBER_INPUTS,
        ),
    )
    limits: bool = field(
        default=True,
        metadata=_about(
            "clip the inputs to the file's ranges (FZMIN/FZMAX, KPUMIN/KPUMAX, ALPMIN/ALPMAX, CAMMIN/CAMMAX, "
            "PRESMIN/PRESMAX) and use the low-speed model below VXLOW"
        ),
    )
    turn_slip: bool = field(
        default=False,
        metadata=_about("the turn-slip and spin extension (4.75)-(4.106): the zeta factors from phi_t and camber"),
    )
    formulation: Optional[str] = field(
        default=None,
        metadata=_about(
            "Magic Formula version of the equations: 'mf61', 'mf62' (MF 6.2 vertical model) or 'mf52' (MF 5.2 "
            "forms of S_Hy, M_z, M_y, contact patch, relaxation lengths); None: the file's own (mf61 -> mf61, "
            "mf62 -> mf62, mf52, mf50 and pac2002 -> mf52)",
            FORMULATIONS,
        ),
    )
    ply_conicity: Optional[str] = field(
        default=None,
        metadata=_about(
            "None or 'as-fitted' (the straight-running offsets as fitted), 'effective' (ply-steer and conicity as "
            "the effective slip angle and camber of (4.118)-(4.121), worked out at nominal conditions) or "
            "'effective-mirrored' (the same for the tyre mounted on the other side of the car than it was measured "
            "on: gamma_con changes sign; see tyrekit.mirrored_on)",
            PLY_CONICITY,
        ),
    )
    threads: Optional[int] = field(
        default=None,
        metadata=_about(
            "threads to evaluate a batch on; None: all cores for large batches (2 000 points a thread or more), "
            "one otherwise. Every point is evaluated on its own, so the answers do not depend on it"
        ),
    )

    def __post_init__(self) -> None:
        threads = self.threads
        if threads is not None and (isinstance(threads, bool) or not isinstance(threads, int) or threads < 1):
            raise ValueError(f"threads={threads!r} is not a whole number >= 1 or None")
        _core.check_options(self)

    def replace(self, **changes: Any) -> Options:
        """A copy with some fields changed, checked like a new one.

        Parameters
        ----------
        **changes : Any
            New values of fields, by name (``limits=False``, ...).

        Returns
        -------
        Options
            The changed options.

        Raises
        ------
        TypeError
            For a name that is not a field.
        ValueError
            For a value the field does not accept.
        """
        return dataclasses.replace(self, **changes)


DEFAULT = Options()
"""``Options()``, the options of a call given none: one object, so that the core reuses the model it built for
it."""
OPTION_FIELDS: Tuple[str, ...] = tuple(f.name for f in dataclasses.fields(Options))
"""Names of the fields of :class:`Options`, in order."""


def resolve(options: Optional[Options], changes: Mapping[str, Any], default: Optional[Options] = None) -> Options:
    """The options a call evaluates with: ``options`` (default ``default``, else ``Options()``) with ``changes``.

    Parameters
    ----------
    options : Options or None
        The options given, or None.
    changes : Mapping[str, Any]
        Fields given as keyword arguments, which override those of ``options``.
    default : Options or None
        The options of a call that is given none (``Options()`` if None).

    Returns
    -------
    Options
        The options to evaluate with.

    Raises
    ------
    TypeError
        For a name that is not a field.
    ValueError
        For a value the field does not accept.
    """
    base = options if options is not None else default if default is not None else DEFAULT
    return base.replace(**changes) if changes else base


def _docstring() -> str:
    """The class docstring of :class:`Options`, with a Parameters section from the fields' metadata."""
    lines = [
        "How a tyre is evaluated: the equation variant, input forms, limits, turn slip, version, ply-steer and",
        "conicity, and threads. Frozen; checked on construction against the valid values of the compiled core.",
        "",
        "Parameters",
        "----------",
    ]
    for f in dataclasses.fields(Options):
        kind = str(f.type).replace("Optional[", "").rstrip("]")
        optional = " or None" if str(f.type).startswith("Optional[") else ""
        lines += [f"{f.name} : {kind}{optional}, default {f.default!r}", f"    {f.metadata['help']}."]
        if f.metadata["choices"]:
            lines += [f"    One of {', '.join(repr(c) for c in f.metadata['choices'])}."]
    lines += [
        "",
        "Raises",
        "------",
        "ValueError",
        "    For a value a field does not accept; the message names the field, the value and the valid ones.",
    ]
    return "\n".join(lines)


Options.__doc__ = _docstring()
