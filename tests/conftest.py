"""Shared fixtures: the property files of tests/data."""

from __future__ import annotations

from pathlib import Path

import pytest

import tyrekit

DATA = Path(__file__).parent / "data"
MF61 = DATA / "MagicFormula61_Parameters.tir"
BOOK_APP3 = DATA / "PacejkaBook_App3_205_60R15.tir"
TIR_DATA = Path(__file__).parents[1] / "crates" / "tyrekit-core" / "tests" / "data" / "tir"
"""Every public property file of the project, with their licences (crates/tyrekit-core/tests/data/tir/README.md)."""


@pytest.fixture
def mf61() -> tyrekit.Tyre:
    """The MFeval 4.0 MF 6.1 example tyre, read from its .tir file."""
    return tyrekit.read_tir(MF61)


@pytest.fixture
def default_tyre() -> tyrekit.Tyre:
    """A tyre with every parameter at its table default (needs no file reader)."""
    return tyrekit.Tyre.defaults()
