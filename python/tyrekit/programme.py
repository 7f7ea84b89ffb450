"""Fitting a whole test programme: many tyres, each from its own measurement files, one Dask task per tyre.

>>> from tyrekit.programme import fit_many                                     # doctest: +SKIP
>>> programme = fit_many("manifest.csv", "fitted")                              # a local cluster  # doctest: +SKIP
>>> programme = fit_many({"A": ["a1.dat", "a2.dat"]}, "fitted", client=c)       # an existing one  # doctest: +SKIP

The module stands above :mod:`tyrekit.fit` and :mod:`tyrekit.views`: it fits with the one and draws the
reports and the comparison with the other.

A manifest is a CSV file with the columns ``tyre`` and ``path`` (one row per measurement file; the files of one
tyre are fitted together; paths relative to the manifest's folder) and optionally ``start`` (a ``.tir`` to start
from, relative too) and ``notes``. The fitted files, reports, ``summary.csv`` and the comparison page are written
to the output folder (docs/fitting.md#many-tyres).

Every task fits exactly what :func:`tyrekit.fit.fit_files` fits with the same options, so the written ``.tir``
files are the same whatever the scheduler, the number of workers or the order the tasks run in.
"""

from __future__ import annotations

import csv
import io
import logging
import math
import os
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

from tyrekit.fit.quality import StageMetrics
from tyrekit.fit.settings import Conditioning, FitSettings
from tyrekit.io.dataset import PathLike
from tyrekit.io.text import read_text
from tyrekit.io.tir import read_tir
from tyrekit.key_figures import KeyFigures, key_figures

SUMMARY_KINDS = ("side-slip", "slip-ratio")
"""Kinds of sweep the summary has RMS and R^2 columns for (:func:`tyrekit.fit.condition.sweep_kinds`)."""
SUMMARY_CHANNELS = ("fx", "fy", "mz", "mx", "my")
"""Channels the summary has RMS and R^2 columns for, per kind of sweep."""
SUMMARY_FIGURES = (
    "mux_peak",
    "kappa_at_mux_peak",
    "muy_peak",
    "alpha_at_muy_peak",
    "kxk",
    "kya",
    "kyg",
    "sigmax",
    "sigmay",
    "re",
    "rl",
    "cz",
)
"""Key figures of each fitted tyre at its nominal load (:class:`tyrekit.key_figures.KeyFigures`) in the
summary."""
STATUSES = ("fitted", "up to date", "failed")
"""What became of a tyre: fitted now; its ``.tir`` newer than its data and start, so only evaluated; failed."""


class ManifestError(ValueError):
    """A manifest that cannot be read: missing columns, an empty tyre name or path, a tyre with two starts."""


@dataclass(frozen=True)
class TyreEntry:
    """One tyre of a programme: its name and the files it is fitted from."""

    name: str
    """The tyre's name; the output files are ``<name>.tir``, ``<name>-report.txt`` and ``<name>-report.pdf``."""
    paths: Tuple[str, ...]
    """Its measurement files, fitted together."""
    start: Optional[str] = None
    """A ``.tir`` to start from, or None for the fitter's own start."""
    notes: str = ""
    """Free text from the manifest, copied to the summary."""


@dataclass(frozen=True)
class FitJob:
    """What every task of a programme does: the options of :func:`tyrekit.fit.fit_files` and where to write."""

    out_dir: str
    """Folder of the fitted files and reports."""
    reading: Mapping[str, Any] = field(default_factory=dict)
    """Keyword arguments of :func:`tyrekit.fit.fitter.load_files` (conditioning, slip)."""
    fitting: FitSettings = field(default_factory=FitSettings)
    """How every tyre is fitted (:func:`tyrekit.fit.fit`)."""
    force: bool = False
    """Fit every tyre, even one whose ``.tir`` is newer than its data and start."""
    pdf: bool = True
    """Write each tyre's report as a PDF too (needs matplotlib)."""


@dataclass(frozen=True)
class TyreOutcome:
    """What a task did with one tyre."""

    name: str
    status: str
    """One of :data:`STATUSES`."""
    error: str = ""
    """Why it failed (the exception's type and message), or empty."""
    samples: int = 0
    """Samples fitted."""
    seconds: float = 0.0
    """Wall time of the task."""
    tir: str = ""
    """The fitted ``.tir``, or empty when it failed."""
    summary: Tuple[StageMetrics, ...] = ()
    """RMS, R^2, ... of the fitted tyre on every sample per kind of sweep and channel."""
    figures: Optional[KeyFigures] = None
    """Key figures of the fitted tyre at its nominal load."""
    notes: str = ""


@dataclass(frozen=True)
class Programme:
    """The outcome of :func:`fit_many`: one :class:`TyreOutcome` per tyre, in manifest order, and the files."""

    outcomes: Tuple[TyreOutcome, ...]
    summary: str
    """Path of ``summary.csv``."""
    comparison: Tuple[str, ...]
    """Paths of the comparison page (``comparison.pdf`` and ``comparison.png``); empty when no tyre was fitted
    or matplotlib is missing."""

    def outcome(self, name: str) -> TyreOutcome:
        """The outcome of a tyre.

        Parameters
        ----------
        name : str
            The tyre's name.

        Returns
        -------
        TyreOutcome
            What its task did.

        Raises
        ------
        KeyError
            If the programme has no such tyre.
        """
        for o in self.outcomes:
            if o.name == name:
                return o
        raise KeyError(name)


def read_manifest(path: PathLike) -> Tuple[TyreEntry, ...]:
    """The tyres of a manifest, in order of first appearance.

    Parameters
    ----------
    path : str or os.PathLike
        The manifest (CSV: tyre, path, and optionally start and notes).

    Returns
    -------
    tuple of TyreEntry
        The tyres.

    Raises
    ------
    ManifestError
        Naming file and line.
    OSError
        If the file cannot be read.
    tyrekit.io.DataError
        For binary data (docs/inputs-and-limits.md#reading-files).
    """
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    reader = csv.reader(io.StringIO(read_text(path), newline=""))
    try:
        rows = list(reader)
    except csv.Error as e:
        raise ManifestError(f"{path}, line {reader.line_num}: {e}") from None
    if not rows:
        raise ManifestError(f"{path}: empty; needs a header with the columns tyre and path")
    header = [h.strip().lower() for h in rows[0]]
    for needed in ("tyre", "path"):
        if needed not in header:
            raise ManifestError(f"{path}, line 1: no column {needed!r} (columns: {', '.join(header)})")
    column = {name: i for i, name in enumerate(header)}
    tyres: Dict[str, Dict[str, Any]] = {}
    for line, row in enumerate(rows[1:], start=2):
        if not any(cell.strip() for cell in row):
            continue
        if len(row) < len(header):
            row = row + [""] * (len(header) - len(row))
        name, data = row[column["tyre"]].strip(), row[column["path"]].strip()
        if not name or not data:
            raise ManifestError(f"{path}, line {line}: empty {'tyre' if not name else 'path'}")
        if any(c in name for c in "/\\") or name in (".", ".."):
            raise ManifestError(f"{path}, line {line}: tyre name {name!r} cannot name a file")
        entry = tyres.setdefault(name, {"paths": [], "start": None, "notes": []})
        entry["paths"].append(os.path.join(folder, data))
        start = row[column["start"]].strip() if "start" in column else ""
        if start:
            start = os.path.join(folder, start)
            if entry["start"] not in (None, start):
                raise ManifestError(f"{path}, line {line}: tyre {name} has two starts, {entry['start']} and {start}")
            entry["start"] = start
        note = row[column["notes"]].strip() if "notes" in column else ""
        if note:
            entry["notes"].append(note)
    if not tyres:
        raise ManifestError(f"{path}: no tyre rows")
    return tuple(TyreEntry(name, tuple(e["paths"]), e["start"], "; ".join(e["notes"])) for name, e in tyres.items())


def entries_of(programme: Union[PathLike, Mapping[str, Sequence[PathLike]]]) -> Tuple[TyreEntry, ...]:
    """The tyres of a programme.

    Parameters
    ----------
    programme : str or os.PathLike or Mapping[str, sequence of str or os.PathLike]
        A manifest (see the module docstring) or a mapping tyre name -> its measurement files.

    Returns
    -------
    tuple of TyreEntry
        The tyres.

    Raises
    ------
    ManifestError
        For a manifest that cannot be read.
    """
    if isinstance(programme, Mapping):
        return tuple(TyreEntry(str(name), tuple(os.fspath(p) for p in paths)) for name, paths in programme.items())
    return read_manifest(programme)


def output_paths(out_dir: PathLike, name: str) -> Dict[str, str]:
    """The files written for a tyre: "tir", "text" (the report) and "pdf".

    Parameters
    ----------
    out_dir : str or os.PathLike
        The folder of the results.
    name : str
        The tyre's name.

    Returns
    -------
    dict of str to str
        The path of each file.
    """
    base = os.path.join(os.fspath(out_dir), name)
    return {"tir": base + ".tir", "text": base + "-report.txt", "pdf": base + "-report.pdf"}


def up_to_date(entry: TyreEntry, out_dir: PathLike) -> bool:
    """Whether a tyre's fitted ``.tir`` exists and is newer than each of its measurement files and its start.

    Parameters
    ----------
    entry : TyreEntry
        The tyre.
    out_dir : str or os.PathLike
        The folder of the results.

    Returns
    -------
    bool
        True if it need not be fitted again.
    """
    tir = output_paths(out_dir, entry.name)["tir"]
    if not os.path.isfile(tir):
        return False
    inputs = list(entry.paths) + ([entry.start] if entry.start else [])
    return all(os.path.getmtime(tir) > os.path.getmtime(p) for p in inputs)


def fit_tyre(entry: TyreEntry, job: FitJob) -> TyreOutcome:
    """Fit one tyre as :func:`tyrekit.fit.fit_files` does and write its ``.tir`` and reports.

    When the tyre is :func:`up_to_date`, the existing ``.tir`` is evaluated on its data instead. Never raises: a
    failure is an outcome.

    Parameters
    ----------
    entry : TyreEntry
        The tyre.
    job : FitJob
        The options of every task and where to write.

    Returns
    -------
    TyreOutcome
        What was done, with the measures and key figures, or the error.
    """
    from tyrekit.fit.fitter import assess, fit, load_files
    from tyrekit.views.fit_report import write_pdf

    clock = time.perf_counter()
    paths = output_paths(job.out_dir, entry.name)
    try:
        data = load_files(entry.paths, **job.reading)
        if not job.force and up_to_date(entry, job.out_dir):
            tyre = read_tir(paths["tir"])
            summary = assess(tyre, data, job.fitting.kappa_pure)[0]
            status = "up to date"
        else:
            result = fit(data, job.fitting, start=read_tir(entry.start) if entry.start else None)
            result.write_tir(paths["tir"])
            with open(paths["text"], "w", encoding="utf-8") as f:
                f.write(result.report.to_text() + "\n")
            if job.pdf:
                write_pdf(result, paths["pdf"])
            tyre, summary, status = result.tyre, result.report.summary, "fitted"
        return TyreOutcome(
            entry.name,
            status,
            samples=len(data),
            seconds=time.perf_counter() - clock,
            tir=paths["tir"],
            summary=summary,
            figures=key_figures(tyre),
            notes=entry.notes,
        )
    except Exception as e:  # a task reports every failure of its tyre instead of stopping the programme
        where = traceback.extract_tb(e.__traceback__)[-1]
        return TyreOutcome(
            entry.name,
            "failed",
            error=f"{type(e).__name__}: {e} (at {Path(where.filename).name}:{where.lineno})",
            seconds=time.perf_counter() - clock,
            notes=entry.notes,
        )


def fit_many(
    programme: Union[PathLike, Mapping[str, Sequence[PathLike]]],
    out_dir: PathLike,
    client: Optional[Any] = None,
    *,
    workers: Optional[int] = None,
    force: bool = False,
    pdf: bool = True,
    progress: Optional[Callable[[TyreOutcome, int, int], None]] = None,
    conditioning: Union[Conditioning, bool, None] = None,
    slip: str = "SL",
    settings: Optional[FitSettings] = None,
    **changes: Any,
) -> Programme:
    """Fit every tyre of a programme, one Dask task per tyre, and write the summary and the comparison page.

    Parameters
    ----------
    programme : str or os.PathLike or Mapping[str, sequence of str or os.PathLike]
        A manifest (see the module docstring) or a mapping tyre name -> its measurement files.
    out_dir : str or os.PathLike
        Folder for ``<tyre>.tir``, ``<tyre>-report.txt``/``.pdf``, ``summary.csv`` and ``comparison.*`` (made if
        missing).
    client : distributed.Client, optional
        The client to submit to; default: a local cluster of ``workers`` worker processes, one thread each, on
        127.0.0.1, closed when done.
    workers : int, optional
        Worker processes of the local cluster (default the number of cores); ignored with ``client``.
    force : bool
        Refit tyres whose ``.tir`` is newer than their data and start (which are otherwise only evaluated).
    pdf : bool
        Write each tyre's report as a PDF too (needs matplotlib).
    progress : callable, optional
        Called with (outcome, tyres done, tyres) as each tyre finishes.
    conditioning : Conditioning or bool, optional
        How every tyre's files are conditioned (:func:`tyrekit.fit.fitter.load_files`).
    slip : str
        The TTC slip ratio read as kappa, "SL" or "SR".
    settings : FitSettings, optional
        How every tyre is fitted (:func:`tyrekit.fit.fit`); default its defaults.
    **changes : Any
        Fields of ``settings`` changed for this programme (stages, fixed, refine, ...).

    Returns
    -------
    Programme
        An outcome per tyre, in the order of the programme; a failed tyre does not stop the others.

    Raises
    ------
    ManifestError
        For a manifest that cannot be read.
    ImportError
        Naming the extra, without dask.distributed.
    """
    try:
        from distributed import Client, LocalCluster
    except ImportError as e:
        raise ImportError(
            f"fitting many tyres needs dask.distributed: python -m pip install 'tyrekit[dask]' ({e})"
        ) from None
    entries = entries_of(programme)
    os.makedirs(out_dir, exist_ok=True)
    fitting = (settings or FitSettings()).but(**changes)
    job = FitJob(os.fspath(out_dir), {"conditioning": conditioning, "slip": slip}, fitting, force, pdf)
    if client is not None:
        return _run(entries, job, client, progress)
    with (
        LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            silence_logs=logging.ERROR,
        ) as cluster,
        Client(cluster) as local,
    ):
        return _run(entries, job, local, progress)


def _run(
    entries: Sequence[TyreEntry], job: FitJob, client: Any, progress: Optional[Callable[[TyreOutcome, int, int], None]]
) -> Programme:
    """Submit a :func:`fit_tyre` task per tyre to ``client``, collect the outcomes, write summary and comparison."""
    from distributed import as_completed

    futures = [
        client.submit(fit_tyre, e, job, key=f"tyrekit-fit-{i}-{e.name}", pure=False) for i, e in enumerate(entries)
    ]
    done: Dict[str, TyreOutcome] = {}
    for future in as_completed(futures):
        outcome = future.result()
        done[outcome.name] = outcome
        if progress is not None:
            progress(outcome, len(done), len(entries))
    outcomes = tuple(done[e.name] for e in entries)
    summary = write_summary(outcomes, os.path.join(job.out_dir, "summary.csv"))
    return Programme(outcomes, summary, _comparison(outcomes, job.out_dir))


def summary_header() -> List[str]:
    """The columns of ``summary.csv``.

    Returns
    -------
    list of str
        The column names.
    """
    measures = [
        f"{channel} {kind} {what}" for kind in SUMMARY_KINDS for channel in SUMMARY_CHANNELS for what in ("RMS", "R2")
    ]
    return ["tyre", "status", "error", "samples", "seconds"] + measures + list(SUMMARY_FIGURES) + ["notes"]


def write_summary(outcomes: Sequence[TyreOutcome], path: PathLike) -> str:
    """Write ``summary.csv``.

    A row per tyre with its status, error, samples, the RMS and R^2 of every channel per kind of sweep (empty
    where the data have none) and its key figures at the nominal load (SI units).

    Parameters
    ----------
    outcomes : sequence of TyreOutcome
        The tyres.
    path : str or os.PathLike
        Where to write it.

    Returns
    -------
    str
        The path written.
    """
    path = os.fspath(path)
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(summary_header())
        for o in outcomes:
            by = {(m.stage, m.channel): m for m in o.summary}
            measures = []
            for kind in SUMMARY_KINDS:
                for channel in SUMMARY_CHANNELS:
                    m = by.get((kind, channel))
                    measures += [_number(m.rms), _number(m.r2)] if m is not None else ["", ""]
            figures = [_number(getattr(o.figures, k)) if o.figures is not None else "" for k in SUMMARY_FIGURES]
            writer.writerow([o.name, o.status, o.error, o.samples, f"{o.seconds:.2f}"] + measures + figures + [o.notes])
    return path


def _number(value: float) -> str:
    return repr(float(value)) if math.isfinite(value) else ""


def _comparison(outcomes: Sequence[TyreOutcome], out_dir: str) -> Tuple[str, ...]:
    """Write the comparison page of the tyres with a ``.tir`` (needs matplotlib); the paths written."""
    tyres = [(o.name, read_tir(o.tir)) for o in outcomes if o.tir]
    if not tyres:
        return ()
    try:
        from tyrekit.views.comparison import write_comparison
    except ImportError:
        return ()
    return write_comparison(tyres, os.path.join(out_dir, "comparison"))


__all__ = [
    "FitJob",
    "ManifestError",
    "Programme",
    "TyreEntry",
    "TyreOutcome",
    "fit_many",
    "fit_tyre",
    "read_manifest",
    "write_summary",
]
