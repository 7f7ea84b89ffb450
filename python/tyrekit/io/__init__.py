"""Reading and writing what tyrekit works on: tyre property files and measured data.

Property files (.tir): :func:`read_tir`, :func:`parse_tir`. Measured data, into one :class:`Dataset` in
ISO-W axes and SI units (the units of :data:`CHANNELS`): Calspan TTC run files (:func:`read_ttc_dat`,
:func:`read_ttc_mat`, and the writers :func:`write_ttc_dat`, :func:`write_ttc_mat`), TYDEX 1.3
(:func:`read_tydex`), CSV (:func:`read_csv`), any of them by suffix (:func:`read_measurements`,
:func:`read_many`). Points to evaluate (:func:`read_points`) and any CSV table of numbers (:func:`read_table`).
Every reader has a parse twin that takes the file's text (bytes for MAT files): ``parse_tir``,
``parse_ttc_dat``, ``parse_ttc_mat``, ``parse_tydex``, ``parse_csv``, ``parse_points``, ``parse_table``.
Text files are decoded as UTF-8 (a byte-order mark dropped), else as cp1252 with a :class:`DecodingWarning`;
every refusal is a :class:`DataError` naming the file (docs/inputs-and-limits.md#reading-files).
"""

from __future__ import annotations

from tyrekit.io.dataset import Dataset, Dropped, LevelSet, Refused, implausible
from tyrekit.io.errors import DataError, DataWarning, DecodingWarning
from tyrekit.io.measurements import READERS, ColumnMap, parse_csv, read_csv, read_many, read_measurements
from tyrekit.io.points import INPUTS, parse_points, read_points
from tyrekit.io.table import Table, parse_table, read_table
from tyrekit.io.tir import parse_tir, read_tir
from tyrekit.io.ttc import (
    SLIP_CHANNELS,
    TTC_CHANNELS,
    TTC_UNITS,
    TtcRun,
    parse_ttc_dat,
    parse_ttc_mat,
    read_ttc_dat,
    read_ttc_mat,
    write_ttc_dat,
    write_ttc_mat,
)
from tyrekit.io.tydex import TYDEX_CHANNELS, parse_tydex, read_tydex
from tyrekit.io.units import CHANNELS, INCH, KIND_OF_CHANNEL, LB, UNIT_FACTORS, to_si

__all__ = [
    "CHANNELS",
    "ColumnMap",
    "DataError",
    "DataWarning",
    "DecodingWarning",
    "Dataset",
    "Dropped",
    "INCH",
    "INPUTS",
    "KIND_OF_CHANNEL",
    "LB",
    "LevelSet",
    "READERS",
    "Refused",
    "SLIP_CHANNELS",
    "TTC_CHANNELS",
    "TTC_UNITS",
    "TYDEX_CHANNELS",
    "Table",
    "TtcRun",
    "UNIT_FACTORS",
    "implausible",
    "parse_csv",
    "parse_points",
    "parse_table",
    "parse_tir",
    "parse_ttc_dat",
    "parse_ttc_mat",
    "parse_tydex",
    "read_csv",
    "read_many",
    "read_measurements",
    "read_points",
    "read_table",
    "read_tir",
    "read_ttc_dat",
    "read_ttc_mat",
    "read_tydex",
    "to_si",
    "write_ttc_dat",
    "write_ttc_mat",
]
