"""The property files shipped inside the package (MFeval 4.0's MF 6.1 example and FSAE default files, BSD-3)."""

from __future__ import annotations

from importlib.resources import files

from tyrekit.io.tir import parse_tir
from tyrekit.tyre import Tyre

EXAMPLE_TIR = "MagicFormula61_Parameters.tir"
"""File name of the bundled example property file (licence: data/LICENSE-MFeval-examples.txt)."""
FSAE_TIR = "FSAE_Defaults.tir"
"""File name of the bundled FSAE default set, the base of :func:`tyrekit.synthetic.fs_tyre` (same licence)."""


def example_tyre() -> Tyre:
    """The bundled MF 6.1 example tyre (255/55 car tyre, FNOMIN 6752 N), read from the package data.

    Returns
    -------
    Tyre
        A new tyre each call (changes to one do not affect the next).
    """
    return bundled_tyre(EXAMPLE_TIR)


def bundled_tyre(name: str) -> Tyre:
    """A property file of the package data, read.

    Parameters
    ----------
    name : str
        Its file name (:data:`EXAMPLE_TIR`, :data:`FSAE_TIR`).

    Returns
    -------
    Tyre
        A new tyre each call.
    """
    text = files("tyrekit").joinpath("data").joinpath(name).read_text(encoding="utf-8")
    return parse_tir(text, source=name)
