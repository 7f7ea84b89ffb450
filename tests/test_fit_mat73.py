"""Calspan TTC run files in MATLAB's MAT v7.3 format (HDF5) read as their MAT v5 twins are.

The files are written with h5py the way MATLAB's ``save -v7.3`` lays them out: a 512-byte userblock holding the
MAT header text, one dataset or group per variable with its ``MATLAB_class``, the dimensions reversed (MATLAB is
column-major), char arrays as UTF-16 codes, cell arrays and struct-array fields as object references into
``#refs#``.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Dict, List, Mapping, Optional

import numpy as np
import pytest

import tyrekit
from conftest import MF61

pytest.importorskip("scipy")
h5py = pytest.importorskip("h5py")
from ttc_files import ttc_columns, write_ttc_mat  # noqa: E402
from tyrekit import fit  # noqa: E402
from tyrekit.synthetic import synthetic_run  # noqa: E402

HEADER = "MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Mar  3 10:00:00 2025 HDF5 schema 1.00 ."
"""The header text MATLAB writes at the start of the userblock (116 bytes with its padding)."""


def write_mat73(path: Path, variables: Mapping[str, object]) -> None:
    """``variables`` as MATLAB's ``save -v7.3`` writes them.

    A str is a 1xN char array, a 2-D float array a double matrix of that (MATLAB) shape, a list a 1xK cell array,
    a dict a scalar struct and a list of dicts a 1xK struct array.
    """
    with h5py.File(path, "w", userblock_size=512, libver="earliest") as f:
        refs = f.create_group("#refs#")
        empty = refs.create_dataset("a", data=np.zeros(2, dtype=np.uint64))
        empty.attrs["MATLAB_class"] = np.bytes_("canonical empty")
        empty.attrs["MATLAB_empty"] = np.uint8(1)
        for name, value in variables.items():
            _write(f, name, value, refs)
    with open(path, "r+b") as f:
        f.write(HEADER.ljust(116).encode("ascii") + bytes(8) + b"\x00\x02IM")


def _write(group: h5py.Group, name: str, value: object, refs: h5py.Group) -> None:
    """One MATLAB value as the dataset or group ``name`` of ``group``; cell elements go into ``refs``."""
    if isinstance(value, dict):
        struct = group.create_group(name)
        _struct_attributes(struct, list(value))
        for field, item in value.items():
            _write(struct, field, item, refs)
    elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        struct = group.create_group(name)
        _struct_attributes(struct, list(value[0]))
        for field in value[0]:
            group[f"{name}/{field}"] = _references([v[field] for v in value], refs)
    elif isinstance(value, list):
        group[name] = _references(value, refs)
        group[name].attrs["MATLAB_class"] = np.bytes_("cell")
    elif isinstance(value, str):
        group[name] = np.frombuffer(value.encode("utf-16-le"), dtype="<u2")[:, None]
        group[name].attrs["MATLAB_class"] = np.bytes_("char")
        group[name].attrs["MATLAB_int_decode"] = np.int32(2)
    else:
        group[name] = np.asarray(value, dtype=np.float64).T
        group[name].attrs["MATLAB_class"] = np.bytes_("double")


def _struct_attributes(struct: h5py.Group, fields: List[str]) -> None:
    """The class and the field names MATLAB gives a struct group."""
    struct.attrs["MATLAB_class"] = np.bytes_("struct")
    names = np.empty(len(fields), dtype=object)
    names[:] = [np.array(list(f), dtype="S1") for f in fields]
    struct.attrs.create("MATLAB_fields", names, dtype=h5py.vlen_dtype(np.dtype("S1")))


def _references(values: List[object], refs: h5py.Group) -> np.ndarray:
    """Each of ``values`` written into ``refs`` (named as MATLAB names them), as a 1xK array of references."""
    out = np.empty((len(values), 1), dtype=h5py.ref_dtype)
    for i, value in enumerate(values):
        number, ref_name = len(refs), ""
        while number or not ref_name:
            number, digit = divmod(number, 26)
            ref_name = "abcdefghijklmnopqrstuvwxyz"[digit] + ref_name
        _write(refs, ref_name, value, refs)
        out[i, 0] = refs[ref_name].ref
    return out


def write_ttc_mat73(
    data: fit.Dataset, path: Path, units: str = "si", channel: Optional[str] = "struct", vectors: str = "column"
) -> None:
    """The MAT v7.3 twin of :func:`ttc_files.write_ttc_mat`: the same channels, unit table, tireid and testid.

    ``channel`` lays out the unit table as one struct of two cell arrays ("struct"), a struct array ("struct
    array"), or leaves it out (None); ``vectors`` makes each channel an Nx1 ("column") or a 1xN ("row") vector.
    """
    columns, unit_names = ttc_columns(data, units)
    variables: Dict[str, object] = {k: v[:, None] if vectors == "column" else v[None, :] for k, v in columns.items()}
    if channel == "struct":
        variables["channel"] = {"name": list(columns), "units": unit_names}
    elif channel == "struct array":
        variables["channel"] = [{"name": n, "units": u} for n, u in zip(columns, unit_names)]
    variables.update(tireid="synthetic", testid="Drive/Brake/Combined")
    write_mat73(path, variables)


@pytest.fixture(scope="module")
def run() -> fit.Dataset:
    """A short drive/brake run of the MF 6.1 example tyre."""
    return synthetic_run(
        tyrekit.read_tir(MF61), sweep="kappa", loads=[2000.0, 4000.0], slip_angles=np.radians([0, 3]), rate=10.0, seed=3
    )


def assert_same_reading(v73: fit.Dataset, v5: fit.Dataset) -> None:
    """The same channels, bit for bit, and the same notes but for the file names."""
    assert v73.names == v5.names
    for k in v5.names:
        np.testing.assert_array_equal(v73[k], v5[k], err_msg=k)
    assert [n.replace(v73.source, "") for n in v73.notes] == [n.replace(v5.source, "") for n in v5.notes]


@pytest.mark.parametrize("units", ["si", "uscs"])
@pytest.mark.parametrize("vectors", ["column", "row"])
def test_mat73_reads_as_its_v5_twin(run: fit.Dataset, tmp_path: Path, units: str, vectors: str) -> None:
    write_ttc_mat(run, tmp_path / "B9999run6.mat", units)
    write_ttc_mat73(run, tmp_path / "B9999run7.mat", units, vectors=vectors)
    v5 = fit.read_measurements(tmp_path / "B9999run6.mat")
    v73 = fit.read_measurements(tmp_path / "B9999run7.mat")
    assert_same_reading(v73, v5)
    assert f"{v73.source}: tireid synthetic" in v73.notes
    assert f"{v73.source}: testid Drive/Brake/Combined" in v73.notes
    np.testing.assert_allclose(v73["fz"], run["fz"], rtol=1e-12)
    np.testing.assert_allclose(v73["alpha"], run["alpha"], rtol=1e-12)


def test_mat73_struct_array_unit_table(run: fit.Dataset, tmp_path: Path) -> None:
    write_ttc_mat(run, tmp_path / "v5.mat", "uscs")
    write_ttc_mat73(run, tmp_path / "v73.mat", "uscs", channel="struct array")
    assert_same_reading(fit.read_ttc_mat(tmp_path / "v73.mat"), fit.read_ttc_mat(tmp_path / "v5.mat"))


def test_mat73_without_unit_table_assumes_metric_units(run: fit.Dataset, tmp_path: Path) -> None:
    write_ttc_mat(run, tmp_path / "v5.mat", "si")
    write_ttc_mat73(run, tmp_path / "v73.mat", "si", channel=None)
    v5, v73 = fit.read_ttc_mat(tmp_path / "v5.mat"), fit.read_ttc_mat(tmp_path / "v73.mat")
    for k in v5.names:
        np.testing.assert_array_equal(v73[k], v5[k], err_msg=k)
    assert any("metric TTC units assumed" in n for n in v73.notes)


def test_truncated_mat73_file_names_the_file(run: fit.Dataset, tmp_path: Path) -> None:
    path = tmp_path / "B9999cut.mat"
    write_ttc_mat73(run, path)
    whole = path.read_bytes()
    path.write_bytes(whole[: len(whole) // 2])
    with pytest.raises(fit.DataError, match=re.escape(path.name) + ".*MAT v7.3"):
        fit.read_ttc_mat(path)


def test_empty_hdf5_file_names_the_file(tmp_path: Path) -> None:
    path = tmp_path / "B9999empty.mat"
    h5py.File(path, "w").close()
    with pytest.raises(fit.DataError, match=re.escape(path.name) + ": no FZ channel"):
        fit.read_measurements(path)


def test_mat73_without_h5py_says_how_to_install_it(
    run: fit.Dataset, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "B9999run7.mat"
    write_ttc_mat73(run, path)
    monkeypatch.setitem(sys.modules, "h5py", None)
    with pytest.raises(fit.DataError, match=re.escape(path.name) + r".*python -m pip install h5py"):
        fit.read_ttc_mat(path)


def test_zero_byte_mat_file_names_the_file(tmp_path: Path) -> None:
    path = tmp_path / "B9999zero.mat"
    path.write_bytes(b"")
    with pytest.raises(fit.DataError, match=re.escape(path.name) + ": not a readable MAT v5 file"):
        fit.read_ttc_mat(path)
