"""Calspan TIRF / FSAE TTC run files: the readers (.dat, .mat in MAT v5 and v7.3, each with a parse twin) and
the writers, into and from one :class:`tyrekit.io.Dataset` in ISO-W axes and SI units.

Calspan TIRF / FSAE TTC files use the SAE axes (x forward, y right, z down). The SAE frame is the ISO frame
turned 180 degrees about x, so a component along or about x keeps its sign and one along or about y or z
flips:

========  =============  ======================================================================
TTC       ISO-W          reasoning
========  =============  ======================================================================
FX        fx = +FX       along x: kept (> 0 driving in both)
FY        fy = -FY       along y: flipped
FZ        fz = -FZ       along z: flipped (SAE FZ < 0 under load, ISO normal load > 0)
MX        mx = +MX       about x: kept
MZ        mz = -MZ       about z: flipped
SA        alpha = -SA    a rotation about z: flipped (the force still opposes the lateral sliding)
IA        gamma = +IA    a rotation about x: kept. SAE IA > 0 leans the wheel top to the right
                         (+y_SAE); ISO gamma > 0 is a positive rotation about +x, which also takes
                         the top (+z_ISO) towards -y_ISO, i.e. to the right. Camber thrust points
                         to the side the top leans to: right, so FY_SAE > 0 and fy < 0.
SR, SL    kappa = +SR    (Omega R / V) - 1 in both: > 0 driving
========  =============  ======================================================================
"""

from __future__ import annotations

import contextlib
import io
import os
import struct
import zlib
from dataclasses import dataclass
from typing import TYPE_CHECKING, BinaryIO, Dict, Iterable, Iterator, List, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from tyrekit.io.dataset import Array, Dataset, PathLike, Refused, implausible, screen
from tyrekit.io.errors import DataError
from tyrekit.io.text import read_text
from tyrekit.io.units import KIND_OF_CHANNEL, to_si

if TYPE_CHECKING:
    import h5py

MatFile = Union[str, BinaryIO]
"""A MAT file as a path or as a seekable binary stream."""


TTC_CHANNELS: Dict[str, Tuple[str, float]] = {
    "ET": ("t", 1.0),
    "V": ("vx", 1.0),
    "N": ("omega", 1.0),
    "SA": ("alpha", -1.0),
    "IA": ("gamma", 1.0),
    "RL": ("rl", 1.0),
    "RE": ("re", 1.0),
    "P": ("p", 1.0),
    "FX": ("fx", 1.0),
    "FY": ("fy", -1.0),
    "FZ": ("fz", -1.0),
    "MX": ("mx", 1.0),
    "MZ": ("mz", -1.0),
    "SR": ("kappa", 1.0),
    "AMBTMP": ("t_amb", 1.0),
    "RST": ("t_road", 1.0),
    "TSTI": ("t_inner", 1.0),
    "TSTC": ("t_centre", 1.0),
    "TSTO": ("t_outer", 1.0),
}
"""TTC channel -> (Dataset channel, sign from SAE to ISO-W); the reasoning is in the module docstring."""

TTC_UNITS: Dict[str, str] = {
    "ET": "s",
    "V": "kph",
    "N": "rpm",
    "SA": "deg",
    "IA": "deg",
    "RL": "cm",
    "RE": "cm",
    "P": "kPa",
    "FX": "N",
    "FY": "N",
    "FZ": "N",
    "MX": "N-m",
    "MZ": "N-m",
    "NFX": "none",
    "NFY": "none",
    "RST": "degC",
    "TSTI": "degC",
    "TSTC": "degC",
    "TSTO": "degC",
    "AMBTMP": "degC",
    "SR": "none",
    "SL": "none",
}
"""The channels of a metric TTC run file in their order, with their units (assumed for a .mat file without a
``channel`` unit table)."""


SLIP_CHANNELS = {
    "SL": "the effective rolling radius (the Magic Formula's kappa, 0 where F_x = 0)",
    "SR": "the loaded radius (offset from kappa by R_l / R_e - 1 where F_x = 0)",
}
"""The slip ratios of a TTC file: (Omega R / V) - 1 with the radius each is computed from
(docs/fitting.md#ttc-slip)."""


def _from_ttc(
    source: str,
    columns: Mapping[str, Array],
    units: Mapping[str, str],
    slip: str,
    notes: Tuple[str, ...],
    tyre_id: str = "",
) -> Dataset:
    """A Dataset from TTC channels (SAE axes) with their units; ``slip`` is the TTC channel read as kappa.

    Implausible channels (:func:`implausible`) are refused. If the ``slip`` channel is absent or refused, the
    other slip ratio is read, and a note says so.
    """
    if slip not in SLIP_CHANNELS:
        raise DataError(f"{source}: slip channel must be one of {', '.join(SLIP_CHANNELS)}, got {slip!r}")
    for required in ("FZ", "SA"):
        if required not in columns:
            raise DataError(f"{source}: no {required} channel; found {', '.join(columns)}")
    mapping = dict(TTC_CHANNELS)
    del mapping["SR"]
    converted: Dict[str, Array] = {}
    names: Dict[str, str] = {}
    for name, (channel, sign) in list(mapping.items()) + [(k, ("kappa_" + k, 1.0)) for k in SLIP_CHANNELS]:
        if name in columns:
            kind = KIND_OF_CHANNEL[channel] if channel in KIND_OF_CHANNEL else "ratio"
            converted[channel] = sign * to_si(
                np.asarray(columns[name], dtype=np.float64), units.get(name, ""), kind, f"{source}: channel {name}"
            )
            names[channel] = name
    slips = {k: converted.pop("kappa_" + k) for k in SLIP_CHANNELS if "kappa_" + k in converted}
    refused = list(screen(source, converted, names))
    for name, values in list(slips.items()):
        why = implausible("kappa", values, converted)
        if why:
            refused.append(Refused(source, name, why))
            del slips[name]
    if slip in slips:
        chosen = slip
    else:
        chosen = next(iter(slips), "")
        why = "refused" if slip in columns else "absent"
        notes += (
            f"{source}: slip channel {slip} {why}, "
            + (f"kappa read from {chosen}" if chosen else "no other slip ratio: no kappa"),
        )
    if chosen:
        converted["kappa"] = slips[chosen]
        notes += (f"{source}: kappa from {chosen}, the slip ratio from {SLIP_CHANNELS[chosen]}",)
    return Dataset(
        converted,
        source,
        notes + (f"{source}: TTC SAE axes converted to ISO-W",),
        tyre_id=tyre_id,
        refused=tuple(refused),
    )


def read_ttc_dat(path: PathLike, *, slip: str = "SL") -> Dataset:
    """Read a Calspan TTC ASCII run file (.dat): a title line, a line of channel names, a line of units, rows.

    Names and units are tab-separated (whitespace also accepted). Units are read from the units line and
    converted to SI (kph, mph, kPa, psi, deg, cm, in, N, lb, N-m, ft-lb are known); SAE axes are converted to
    ISO-W as the module docstring explains. Channels no rolling tyre can give (blanked, constant, impossible
    radii: :func:`tyrekit.io.implausible`) are refused and listed in :attr:`Dataset.refused`. The title line is
    the tyre id.

    Parameters
    ----------
    path : str or os.PathLike
        The .dat file.
    slip : str
        The TTC channel read as kappa: "SL" (the slip from the effective rolling radius, which is the Magic
        Formula's kappa) or "SR" (from the loaded radius); the other one is taken, with a note, if it is absent
        or refused.

    Returns
    -------
    Dataset
        The TTC channels in ISO-W axes and SI units.

    Raises
    ------
    OSError
        If the file cannot be read.
    DataError
        Naming the file: binary data, no line of channel names, units that do not match the names, rows that are not
        numbers, no FZ or SA channel, or a unit that is not known.

    Warns
    -----
    DecodingWarning
        For a file that is not UTF-8, read as cp1252 (docs/inputs-and-limits.md#reading-files).
    """
    name = os.fspath(path)
    return parse_ttc_dat(read_text(name), name, slip=slip)


def parse_ttc_dat(text: str, source: str = "<string>", *, slip: str = "SL") -> Dataset:
    """Parse the text of a Calspan TTC ASCII run file; :func:`read_ttc_dat` of text.

    Parameters
    ----------
    text : str
        The file's text.
    source : str
        What the text is, in messages and notes.
    slip : str
        The TTC channel read as kappa, "SL" or "SR" (see :func:`read_ttc_dat`).

    Returns
    -------
    Dataset
        The TTC channels in ISO-W axes and SI units.

    Raises
    ------
    DataError
        As :func:`read_ttc_dat`.
    """
    head = text.splitlines(keepends=True)[:6]
    names_line = next((i for i, line in enumerate(head) if _looks_like_ttc_names(line)), None)
    if names_line is None:
        raise DataError(f"{source}: no line of TTC channel names (ET, SA, FZ, ...) in the first lines")
    names = _split_fields(head[names_line])
    unit_fields = _split_fields(head[names_line + 1], len(names)) if names_line + 1 < len(head) else []
    if len(unit_fields) != len(names):
        raise DataError(f"{source}:{names_line + 2}: {len(unit_fields)} units for {len(names)} channels")
    try:
        table = np.loadtxt(io.StringIO(text), skiprows=names_line + 2, ndmin=2)
    except ValueError as e:
        raise DataError(f"{source}: numeric rows expected after the units line: {e}") from None
    if table.shape[1] != len(names):
        raise DataError(f"{source}:{names_line + 3}: {table.shape[1]} columns for {len(names)} channel names")
    columns = {n: table[:, j] for j, n in enumerate(names)}
    units = dict(zip(names, unit_fields))
    title = head[names_line - 1].strip() if names_line else ""
    notes = (f"{source}: {title}",) if title else ()
    return _from_ttc(source, columns, units, slip, notes, title)


def _looks_like_ttc_names(line: str) -> bool:
    tokens = set(_split_fields(line))
    return len(tokens & {"ET", "SA", "FZ", "FY", "FX", "IA"}) >= 3


def _split_fields(line: str, expected: Optional[int] = None) -> List[str]:
    """Tab-separated fields of a header line; whitespace-separated if tabs do not give ``expected`` fields."""
    stripped = line.rstrip("\r\n")
    fields_ = [f.strip() for f in stripped.split("\t")]
    while fields_ and fields_[-1] == "":
        fields_.pop()
    if expected is not None and len(fields_) != expected:
        fields_ = stripped.split()
    elif expected is None and len(fields_) <= 1:
        fields_ = stripped.split()
    return fields_


MAT73_HEADER = b"MATLAB 7.3 MAT-file"
"""How the 128-byte header text of a MAT v7.3 file (in the HDF5 userblock) begins."""

MAT73_CLASSES = (
    "double",
    "single",
    "int8",
    "uint8",
    "int16",
    "uint16",
    "int32",
    "uint32",
    "int64",
    "uint64",
    "logical",
    "char",
    "cell",
    "",
)
"""MATLAB_class attributes of the MAT v7.3 datasets read ("" for a dataset written without one)."""

HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
"""The HDF5 superblock signature: at offset 0, 512, 1024, 2048, ... (after a userblock)."""


def read_ttc_mat(path: PathLike, *, slip: str = "SL") -> Dataset:
    """Read a Calspan TTC run file saved by MATLAB (.mat): one variable per channel plus metadata.

    Both MAT formats are read: MAT v5 (MATLAB's default) through scipy, and MAT v7.3 (HDF5, what
    ``save -v7.3`` writes and MATLAB needs for variables over 2 GB) through h5py. A v7.3 file is told by the
    ``MATLAB 7.3 MAT-file`` text of its header or by an HDF5 signature; both give the same channels, units and
    notes.

    Parameters
    ----------
    path : str or os.PathLike
        The .mat file.
    slip : str
        The TTC channel read as kappa, as for :func:`read_ttc_dat` (default "SL"); the other one is taken,
        with a note, if it is absent or refused.

    Returns
    -------
    Dataset
        The TTC channels in ISO-W axes and SI units (the module docstring gives the signs). Units come from the
        ``channel`` struct (fields ``name`` and ``units``: one struct of two lists, or a struct array) when
        present; without it the metric TTC units (:data:`TTC_UNITS`) are assumed and a note says so.
        ``tireid`` is the tyre id; ``tireid``, ``testid`` and ``source`` go into the notes. Channels no rolling
        tyre can give are refused (:func:`tyrekit.io.implausible`).

    Raises
    ------
    DataError
        Naming the file: not a readable MAT file (or a truncated or corrupt one), h5py missing for a v7.3 file,
        no FZ or SA channel, or a unit that is not known.
    """
    name = os.fspath(path)
    return _from_mat(name, name, slip)


def parse_ttc_mat(data: bytes, source: str = "<bytes>", *, slip: str = "SL") -> Dataset:
    """Parse the bytes of a Calspan TTC MATLAB run file (MAT v5 or v7.3); :func:`read_ttc_mat` of bytes.

    Parameters
    ----------
    data : bytes
        The file's contents.
    source : str
        What the bytes are, in messages and notes.
    slip : str
        The TTC channel read as kappa, "SL" or "SR" (see :func:`read_ttc_dat`).

    Returns
    -------
    Dataset
        The TTC channels in ISO-W axes and SI units.

    Raises
    ------
    DataError
        As :func:`read_ttc_mat`.
    """
    return _from_mat(io.BytesIO(data), source, slip)


def _from_mat(file: MatFile, name: str, slip: str) -> Dataset:
    """The Dataset of a TTC MAT file given as a path or a binary stream; ``name`` names it."""
    variables, units = _read_mat73(file, name) if _is_mat73(file) else _read_mat5(file, name)
    columns = {
        k: np.atleast_1d(np.asarray(v, dtype=np.float64))
        for k, v in variables.items()
        if (k in TTC_CHANNELS or k == "SL") and _is_numeric(v)
    }
    notes: Tuple[str, ...] = tuple(
        f"{name}: {key} {_text(variables[key])}" for key in ("tireid", "testid", "source") if key in variables
    )
    if not units:
        units = dict(TTC_UNITS)
        notes += (f"{name}: no channel unit table; metric TTC units assumed (kph, kPa, deg, cm, N, N-m)",)
    return _from_ttc(name, columns, units, slip, notes, _text(variables["tireid"]) if "tireid" in variables else "")


def _is_mat73(file: MatFile) -> bool:
    """Whether ``file`` is a MAT v7.3 file: the v7.3 header text, or the HDF5 signature where HDF5 looks for it."""
    with _opened(file) as f:
        f.seek(0)
        if f.read(len(MAT73_HEADER)) == MAT73_HEADER:
            return True
        size = f.seek(0, io.SEEK_END)
        offset = 0
        while offset + len(HDF5_SIGNATURE) <= size:
            f.seek(offset)
            if f.read(len(HDF5_SIGNATURE)) == HDF5_SIGNATURE:
                return True
            offset = max(512, 2 * offset)
    return False


@contextlib.contextmanager
def _opened(file: MatFile) -> Iterator[BinaryIO]:
    """A binary stream of ``file``: the path opened (and closed after), or the stream itself, rewound after."""
    if isinstance(file, str):
        with open(file, "rb") as f:
            yield f
    else:
        yield file
        file.seek(0)


def _read_mat5(file: MatFile, name: str) -> Tuple[Dict[str, object], Dict[str, str]]:
    """The variables of a MAT v5 file (as scipy reads them) but ``channel``, and the ``channel`` unit table."""
    from scipy.io import loadmat

    with _opened(file) as f:
        data = f.read()
    _check_mat5(data, name)
    try:
        raw = loadmat(io.BytesIO(data), squeeze_me=True, struct_as_record=False)
    except Exception as e:  # scipy's parser raises what the bytes lead it to (IndexError, OSError, zlib.error, ...)
        raise DataError(f"{name}: not a readable MAT v5 file: {_reason(e)}") from None
    units = _mat_units(raw.pop("channel", None))
    return raw, units


MAT5_DATA_TYPES = frozenset({1, 2, 3, 4, 5, 6, 7, 9, 12, 13, 16, 17, 18})
"""The types of MAT v5 data elements that hold numbers or text (miINT8 .. miUTF32)."""
MAT5_MATRIX, MAT5_COMPRESSED = 14, 15
"""The types of a matrix element (a variable, a cell, a field) and of a compressed one."""
MAT5_ELEMENTS_OF_CLASS = {4: 1, 5: 3, **{c: 1 for c in range(6, 16)}}
"""The data elements after its name of a matrix of each MATLAB class (char, sparse, the numbers), one more if it
is complex; cells (1), structs (2) and objects (3) hold matrices."""


def _check_mat5(data: bytes, name: str) -> None:
    """DataError unless the data elements of a MAT v5 file are what scipy's reader will read.

    scipy's reader trusts the tags: given a matrix tag where it reads numbers, or a type it does not know, it
    crashes the interpreter (a segmentation fault) instead of raising (docs/inputs-and-limits.md#reading-files).
    So every variable is walked first: each element of a known type, within its parent, and each matrix made of
    the elements its class has. A file without the v5 header is left to scipy (MAT v4, or one it refuses).
    """
    order = {b"IM": "<", b"MI": ">"}.get(data[126:128]) if len(data) >= 128 else None
    if order is None:
        return
    try:
        for pos, kind, body in _mat5_elements(data[128:], order):
            if kind == MAT5_COMPRESSED:
                try:
                    body = zlib.decompress(body)
                except zlib.error as e:
                    raise ValueError(f"the compressed variable at byte {128 + pos}: {e}") from None
                kind, body = next(((k, b) for _, k, b in _mat5_elements(body, order)), (-1, b""))
            if kind != MAT5_MATRIX:
                raise ValueError(f"the variable at byte {128 + pos} is no matrix (data type {kind})")
            _check_matrix(body, order)
    except (ValueError, RecursionError) as e:
        raise DataError(f"{name}: not a readable MAT v5 file: {e}") from None


def _mat5_elements(data: bytes, order: str) -> Iterator[Tuple[int, int, bytes]]:
    """(offset, type, contents) of each MAT v5 data element filling ``data``; ValueError for one that does not
    fit."""
    pos = 0
    while pos < len(data):
        if len(data) - pos < 8:
            raise ValueError(f"{len(data) - pos} stray bytes at byte {pos} of {len(data)}")
        first, size = struct.unpack_from(order + "II", data, pos)
        if first >> 16:  # a small element: type and size in the first 4 bytes, at most 4 bytes of data
            kind, size, start, end = first & 0xFFFF, first >> 16, pos + 4, pos + 8
            if size > 4:
                raise ValueError(f"a small data element of {size} bytes at byte {pos}")
        else:
            kind, start = first, pos + 8
            end = start + size + (0 if kind == MAT5_COMPRESSED else -size % 8)
        if start + size > len(data):
            raise ValueError(f"a data element of {size} bytes at byte {pos} of {len(data)}")
        yield pos, kind, data[start : start + size]
        pos = end


def _check_matrix(body: bytes, order: str) -> None:
    """ValueError unless a matrix element's contents are flags, dimensions, name and what its class holds."""
    if not body:
        return  # an empty matrix (an empty cell)
    parts = list(_mat5_elements(body, order))
    if len(parts) < 3 or any(kind not in MAT5_DATA_TYPES for _, kind, _ in parts[:3]):
        raise ValueError("a matrix without its flags, dimensions and name")
    flags, dims = parts[0][2], parts[1][2]
    if len(flags) < 8 or len(dims) < 8 or len(dims) % 4:
        raise ValueError(f"a matrix with {len(flags)} bytes of flags and {len(dims)} of dimensions")
    word = struct.unpack_from(order + "I", flags)[0]
    klass, complex_ = word & 0xFF, bool(word & 0x800)
    count = int(np.prod(struct.unpack(f"{order}{len(dims) // 4}i", dims), dtype=np.int64))
    rest = parts[3:]
    if klass in MAT5_ELEMENTS_OF_CLASS:
        expected = MAT5_ELEMENTS_OF_CLASS[klass] + complex_
        if len(rest) != expected:
            raise ValueError(f"a matrix of class {klass} with {len(rest)} data elements, not {expected}")
        odd = [kind for _, kind, _ in rest if kind not in MAT5_DATA_TYPES]
        if odd:
            raise ValueError(f"a matrix of class {klass} with data of type {odd[0]}, which holds no numbers")
        return
    if klass == 1:
        matrices = rest
    elif klass in (2, 3):
        head = klass  # a struct's field name length and names; an object's class name before them
        if len(rest) < head or any(kind not in MAT5_DATA_TYPES for _, kind, _ in rest[:head]):
            raise ValueError("a struct without its field names")
        length = struct.unpack_from(order + "i", rest[head - 2][2].ljust(4, b"\0"))[0]
        names = len(rest[head - 1][2])
        if length <= 0 or names % length:
            raise ValueError(f"a struct of {names} bytes of field names {length} bytes long")
        count *= names // length
        matrices = rest[head:]
    else:
        raise ValueError(f"a variable of MATLAB class {klass}, which tyrekit does not read")
    if len(matrices) != count or any(kind != MAT5_MATRIX for _, kind, _ in matrices):
        raise ValueError(f"a cell or struct of {count} elements with {len(matrices)} matrices")
    for _, _, contents in matrices:
        _check_matrix(contents, order)


def _read_mat73(file: MatFile, name: str) -> Tuple[Dict[str, object], Dict[str, str]]:
    """The variables of a MAT v7.3 (HDF5) file but ``channel``, as the v5 reader gives them (numbers as arrays,
    char arrays as str, cell arrays as object arrays), and the ``channel`` unit table."""
    try:
        import h5py
    except ImportError:
        raise DataError(
            f"{name}: a MAT v7.3 (HDF5) file needs h5py: python -m pip install h5py (or the tyrekit[fit] extra)"
        ) from None
    try:
        with h5py.File(file, "r") as f:
            variables = {
                key: _h5_value(node) for key, node in f.items() if not key.startswith("#") and key != "channel"
            }
            channel = f.get("channel")
            units = _h5_units(channel) if isinstance(channel, h5py.Group) else {}
    except Exception as e:  # h5py raises what the HDF5 library and the bytes lead it to
        raise DataError(f"{name}: not a readable MAT v7.3 (HDF5) file: {_reason(e)}") from None
    return {k: v for k, v in variables.items() if v is not None}, units


REASON_LENGTH = 200
"""The longest text of a MAT parser's exception quoted in a DataError."""


def _reason(e: Exception) -> str:
    """What a MAT parser's exception says, with its type when the text alone does not say (e.g. "index out of
    range"), cut to :data:`REASON_LENGTH` characters."""
    text = " ".join(str(e).split())
    reason = f"{type(e).__name__}: {text}" if text else type(e).__name__
    return reason if len(reason) <= REASON_LENGTH else reason[:REASON_LENGTH] + "..."


def _h5_units(channel: h5py.Group) -> Dict[str, str]:
    """``{name: unit}`` from a TTC ``channel`` struct of a MAT v7.3 file: one struct whose fields are cell arrays,
    or a struct array (its fields are then references to each element's value)."""
    if "name" not in channel or "units" not in channel:
        return {}
    return _unit_table([(_h5_value(channel["name"]), _h5_value(channel["units"]))])


def _h5_value(node: h5py.HLObject) -> object:
    """One MAT v7.3 variable or cell as the v5 reader gives it, in MATLAB's element order; None for a struct
    or a class other than numbers, logicals, char and cell (string and other objects are opaque in the file).

    MATLAB writes its column-major arrays with the dimensions reversed, so the C order of the HDF5 dataset is
    MATLAB's element order. A cell array is a dataset of object references (a struct array's fields are too).
    """
    import h5py

    if not isinstance(node, h5py.Dataset):
        return None
    matlab_class = node.attrs.get("MATLAB_class", b"")
    matlab_class = matlab_class.decode() if isinstance(matlab_class, bytes) else str(matlab_class)
    if matlab_class not in MAT73_CLASSES:
        return None
    if node.attrs.get("MATLAB_empty", 0):
        return "" if matlab_class == "char" else np.zeros(0, dtype=object if matlab_class == "cell" else np.float64)
    data = node[()]
    if h5py.check_dtype(ref=node.dtype) is not None:
        values = [_h5_value(node.file[ref]) for ref in np.ravel(data)]
        cells = np.empty(len(values), dtype=object)
        cells[:] = values
        return cells
    if matlab_class == "char":
        return _h5_text(np.asarray(data))
    return np.ravel(data)


def _h5_text(codes: npt.NDArray[np.uint16]) -> str:
    """A MATLAB char array from its UTF-16 codes; the rows of a char matrix are joined by spaces."""
    rows = codes.T if codes.ndim == 2 and min(codes.shape) > 1 else np.ravel(codes)[None, :]
    return " ".join(row.astype("<u2").tobytes().decode("utf-16-le", errors="replace") for row in rows)


def _is_numeric(value: object) -> bool:
    return isinstance(value, np.ndarray) and value.dtype.kind in "fiu" or isinstance(value, (int, float))


def _text(value: object) -> str:
    if isinstance(value, np.ndarray):
        return " ".join(str(v) for v in value.ravel())
    return str(value)


def _mat_units(channel: object) -> Dict[str, str]:
    """``{name: unit}`` from a TTC ``channel`` struct as scipy reads it: one struct with name/units lists, or a
    struct array."""
    if channel is None:
        return {}
    items = channel.ravel().tolist() if isinstance(channel, np.ndarray) else [channel]
    return _unit_table([(getattr(item, "name", []), getattr(item, "units", [])) for item in items])


def _unit_table(pairs: Iterable[Tuple[object, object]]) -> Dict[str, str]:
    """``{name: unit}`` from pairs of (channel names, their units), each a str or a list of them."""
    units: Dict[str, str] = {}
    for names, unit_list in pairs:
        names_ = np.atleast_1d(np.asarray(names, dtype=object)).tolist()
        units_ = np.atleast_1d(np.asarray(unit_list, dtype=object)).tolist()
        units.update({str(n).strip(): str(u).strip() for n, u in zip(names_, units_)})
    return units


@dataclass(frozen=True, eq=False)
class TtcRun:
    """The recorded channels of one TTC run: SAE axes, each channel in the unit ``units`` names."""

    columns: Dict[str, Array]
    """Channel name -> values, in the file's channel order."""
    units: Dict[str, str]
    """Channel name -> unit, for every channel of ``columns``."""
    tireid: str
    """The tyre, e.g. "Hoosier 43075 16x7.5-10 R25B, 7 in rim" (the size gives the unloaded radius)."""
    testid: str
    """The test, e.g. "Cornering" or "Drive/Brake/Combined"."""

    def __post_init__(self) -> None:
        if set(self.units) != set(self.columns):
            raise ValueError(f"TtcRun: units for {sorted(self.units)}, channels {sorted(self.columns)}")
        lengths = {len(v) for v in self.columns.values()}
        if len(lengths) > 1:
            raise ValueError(f"TtcRun: channels of different lengths {sorted(lengths)}")

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0


def write_ttc_mat(run: TtcRun, path: PathLike) -> None:
    """Write a run as a TTC MATLAB run file (MAT v5); needs scipy.

    One N x 1 column per channel, the ``channel`` struct of cell arrays ``name`` and ``units``, ``tireid`` and
    ``testid``.

    Parameters
    ----------
    run : TtcRun
        The channels (SAE axes) and their units.
    path : str or os.PathLike
        Where to write the file.
    """
    from scipy.io import savemat

    channel = np.zeros((1,), dtype=[("name", object), ("units", object)])
    channel[0]["name"] = np.array(list(run.columns), dtype=object)
    channel[0]["units"] = np.array([run.units[k] for k in run.columns], dtype=object)
    table = {k: np.asarray(v, dtype=np.float64)[:, None] for k, v in run.columns.items()}
    savemat(os.fspath(path), {**table, "channel": channel, "tireid": run.tireid, "testid": run.testid})


def write_ttc_dat(run: TtcRun, path: PathLike) -> None:
    """Write a run as a TTC ASCII run file.

    A title line (file name, testid, tireid), a line of channel names, a line of units, then one row per sample;
    tab-separated.

    Parameters
    ----------
    run : TtcRun
        The channels (SAE axes) and their units.
    path : str or os.PathLike
        Where to write the file.
    """
    name = os.fspath(path)
    head = [
        f"Run Input: {os.path.basename(name)}\t{run.testid}\t{run.tireid}",
        "\t".join(run.columns),
        "\t".join(run.units[k] for k in run.columns),
    ]
    with open(name, "w") as f:
        f.write("\n".join(head) + "\n")
        np.savetxt(f, np.column_stack(list(run.columns.values())), fmt="%.7g", delimiter="\t")
