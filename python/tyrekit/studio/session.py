"""What one browser tab of the studio holds, apart from the page: the files opened, the data kept, the tyre being
edited with its history, and the fit running in the background (docs/studio.md#session).

Nothing here knows the page: :mod:`tyrekit.studio.app` draws a :class:`Session` and calls its methods. A file
reaches a session only as a name and its bytes (an upload, or a file named on the command line that the server
read once); no request names a path on the machine.
"""

from __future__ import annotations

import io
import math
import os
import tempfile
import threading
import time
import warnings
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from tyrekit._core import TirError
from tyrekit.examples import example_tyre
from tyrekit.io.dataset import Array, Dataset
from tyrekit.io.errors import DataError
from tyrekit.io.measurements import parse_csv
from tyrekit.io.text import decode
from tyrekit.io.tir import parse_tir
from tyrekit.io.ttc import parse_ttc_dat, parse_ttc_mat
from tyrekit.io.tydex import parse_tydex
from tyrekit.tyre import Tyre

if TYPE_CHECKING:
    from tyrekit.fit.settings import FitSettings

DATA_SUFFIXES = (".mat", ".dat", ".tdx", ".csv")
"""Measurement files the studio opens."""
TYRE_SUFFIXES = (".tir",)
"""Property files the studio opens."""
MAX_FILE_BYTES = 200 * 2**20
"""The largest file a session takes [bytes]."""
CURVE_POINTS = 200
"""Points of each model curve."""
SWEPT_KAPPA = 0.02
"""A block whose |kappa| reaches beyond this is a slip-ratio sweep (else a side-slip sweep), for its view."""
INPUTS: Dict[str, Tuple[str, float, float]] = {
    "alpha": ("slip angle [deg]", -15.0, 15.0),
    "kappa": ("slip ratio [-]", -0.3, 0.3),
    "gamma": ("camber [deg]", -6.0, 6.0),
    "fz": ("F_z [FNOMIN]", 0.1, 2.0),
    "p": ("pressure [NOMPRES]", 0.7, 1.3),
}
"""The inputs :meth:`Session.view` sweeps: (axis label, low, high) in the label's unit."""
BLOCK_CHANNELS = ("fx", "fy", "mz")
"""The channels of a block's view, measured and modelled."""


class Cancelled(Exception):
    """Raised inside a fit when its tab asked to stop it."""


@dataclass(frozen=True)
class Message:
    """What the page tells the user about something they did."""

    level: str
    """"info", "warning" or "error"."""
    text: str


@dataclass
class FitJob:
    """A fit running in a background thread: its progress, and its result or error when it ends."""

    settings: "FitSettings"
    """How it fits."""
    state: str = "running"
    """"running", "done", "failed" or "cancelled"."""
    stage: str = ""
    iteration: int = 0
    cost: float = math.nan
    started: float = field(default_factory=time.perf_counter)
    seconds: float = 0.0
    error: str = ""
    warnings: Tuple[str, ...] = ()
    result: Optional[object] = None
    """The :class:`tyrekit.fit.FitResult` of a fit that is done."""
    cancel: threading.Event = field(default_factory=threading.Event)
    thread: Optional[threading.Thread] = None


class Session:
    """The state of one studio tab.

    Parameters
    ----------
    tyre : Tyre, optional
        The tyre edited at the start; default the bundled example (MFeval's MF 6.1 file).
    """

    def __init__(self, tyre: Optional[Tyre] = None) -> None:
        self.data: Dict[str, Dataset] = {}
        """Measurement files opened, by name, as read (SI, ISO-W)."""
        self.tyres: Dict[str, Tyre] = {}
        """Property files opened (and fitted), by name, as read."""
        start = tyre if tyre is not None else example_tyre()
        self.tyre_name = "example (MagicFormula61_Parameters.tir)" if tyre is None else "start"
        self.tyre: Tyre = _copy(start)
        """The tyre the views draw and the parameter table edits."""
        self.reference: Tyre = _copy(start)
        """The values "reset" returns to: the tyre as opened or fitted."""
        self.history: List[Tuple[str, float]] = []
        """(parameter, value before) of every edit, the last one last."""
        self.excluded: set[int] = set()
        """Condition blocks of the conditioned data left out of the fit and the views."""
        self.messages: List[Message] = []
        self.job: Optional[FitJob] = None
        self.result: Optional[object] = None
        """The :class:`tyrekit.fit.FitResult` of the last fit that ended, for its report."""
        self._conditioned: Optional[Dataset] = None
        self._lock = threading.Lock()

    # -- files -------------------------------------------------------------------------------------------------

    def open(self, name: str, content: bytes) -> Message:
        """Open a file from its name and bytes: a measurement file (.mat, .dat, .tdx, .csv) or a .tir.

        Parameters
        ----------
        name : str
            The file's name (only its suffix and its base name are used).
        content : bytes
            Its contents.

        Returns
        -------
        Message
            What was opened, or why not ("error": the session is unchanged).
        """
        base = os.path.basename(name) or "file"
        suffix = os.path.splitext(base)[1].lower()
        try:
            if len(content) > MAX_FILE_BYTES:
                raise DataError(f"{base}: {len(content)} bytes, more than the studio's {MAX_FILE_BYTES} a file")
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                if suffix in TYRE_SUFFIXES:
                    tyre = parse_tir(decode(content, base), base)
                    self.tyres[base] = tyre
                    self.use_tyre(base)
                    what = f"{base}: {tyre.format} property file, FNOMIN {tyre.params['FNOMIN']:g} N"
                elif suffix in DATA_SUFFIXES:
                    dataset = _parse_data(base, suffix, content)
                    self.data[base] = dataset
                    self._conditioned = None
                    self.excluded.clear()
                    refused = f", {len(dataset.refused)} channels refused" if dataset.refused else ""
                    what = f"{base}: {len(dataset)} samples, {len(dataset.names)} channels{refused}"
                else:
                    known = ", ".join(DATA_SUFFIXES + TYRE_SUFFIXES)
                    raise DataError(f"{base}: unknown file type {suffix or '(none)'!r}; the studio opens {known}")
        except (DataError, TirError, ValueError, OSError) as e:
            return self._say("error", " ".join(str(e).split()) or type(e).__name__)
        for w in caught:
            self._say("warning", str(w.message))
        return self._say("info", f"opened {what}")

    def close(self, name: str) -> None:
        """Forget a file opened.

        Parameters
        ----------
        name : str
            Its name.
        """
        if self.data.pop(name, None) is not None:
            self._conditioned = None
            self.excluded.clear()
        self.tyres.pop(name, None)

    def use_tyre(self, name: str) -> None:
        """Edit a property file opened (or fitted) from now on; its values are what "reset" returns to.

        Parameters
        ----------
        name : str
            Its name in :attr:`tyres`.
        """
        self.tyre = _copy(self.tyres[name])
        self.reference = _copy(self.tyres[name])
        self.tyre_name = name
        self.history.clear()

    def conditioned(self) -> Optional[Dataset]:
        """The measurement files joined and conditioned (:func:`tyrekit.fit.load_files`' steps), cached; None
        without measurement files, or if conditioning fails (the message says why).

        Returns
        -------
        Dataset or None
            Every block, the excluded ones too.
        """
        if self._conditioned is None and self.data:
            from tyrekit.fit.condition import condition

            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                try:
                    joined = Dataset.concat(list(self.data.values()))
                    self._conditioned = condition(joined)
                except (DataError, ValueError) as e:
                    self._say("error", f"conditioning: {e}")
            for w in caught:
                self._say("warning", str(w.message))
        return self._conditioned

    def kept(self) -> Optional[Dataset]:
        """The conditioned samples less the excluded blocks: what the fit uses.

        Returns
        -------
        Dataset or None
            The samples, or None without data.
        """
        data = self.conditioned()
        if data is None or not self.excluded:
            return data
        return data.select(~np.isin(data["block"], sorted(self.excluded)))

    def blocks(self) -> List[Dict[str, Union[int, float, str]]]:
        """One row per condition block of the conditioned data: number, file, samples, nominal conditions.

        Returns
        -------
        list of dict
            ``block``, ``file``, ``samples``, ``fz``, ``gamma_deg``, ``p_kpa``, ``kept``.
        """
        data = self.conditioned()
        if data is None:
            return []
        names = list(self.data)
        rows: List[Dict[str, Union[int, float, str]]] = []
        ids, first, counts = np.unique(data["block"], return_index=True, return_counts=True)
        for block, i, n in zip(ids, first, counts):
            rows.append(
                {
                    "block": int(block),
                    "file": names[int(data.files()[i])] if len(names) > 1 else names[0],
                    "samples": int(n),
                    "fz": round(float(data.get("fz_nom", np.nan)[i]), 1),
                    "gamma_deg": round(math.degrees(float(data.get("gamma_nom", 0.0)[i])), 2),
                    "p_kpa": round(float(data.get("p_nom", np.nan)[i]) / 1e3, 1),
                    "kept": int(block) not in self.excluded,
                }
            )
        return rows

    def exclude(self, blocks: Sequence[int]) -> None:
        """Leave these condition blocks out of the fit and the views (and put back every other one).

        Parameters
        ----------
        blocks : sequence of int
            Block numbers (:meth:`blocks`).
        """
        self.excluded = {int(b) for b in blocks}

    # -- the tyre ----------------------------------------------------------------------------------------------

    def set_parameter(self, name: str, value: float) -> None:
        """Change one parameter of the edited tyre; the edit can be undone.

        Parameters
        ----------
        name : str
            A .tir key (any case).
        value : float
            Its new value.

        Raises
        ------
        ValueError
            For an unknown key, a value that is not a finite number, or one the equations cannot use (the tyre
            keeps its old value).
        """
        key = name.strip().upper()
        if key not in self.tyre.params:
            raise ValueError(f"no parameter {name!r} (a .tir key such as PDY1)")
        if not math.isfinite(value):
            raise ValueError(f"{key}: {value} is not a finite number")
        old = self.tyre.params[key]
        self.tyre.params[key] = float(value)
        try:
            self.tyre.steady_state(self.tyre.params["FNOMIN"], alpha=0.05, kappa=0.05)
        except ValueError as e:
            self.tyre.params[key] = old
            raise ValueError(f"{key} = {value:g}: {e}") from None
        self.history.append((key, old))

    def undo(self) -> Optional[str]:
        """Take back the last edit.

        Returns
        -------
        str or None
            The parameter restored, None if there was no edit.
        """
        if not self.history:
            return None
        key, old = self.history.pop()
        self.tyre.params[key] = old
        return key

    def reset(self, name: Optional[str] = None) -> None:
        """Return one parameter (or every one) to its value in the tyre as opened or fitted; can be undone.

        Parameters
        ----------
        name : str, optional
            A .tir key; default all.
        """
        keys = [name.strip().upper()] if name else list(self.tyre.params)
        for key in keys:
            if self.tyre.params[key] != self.reference.params[key]:
                self.history.append((key, self.tyre.params[key]))
                self.tyre.params[key] = self.reference.params[key]

    def curves(
        self, sweep: str, output: str, loads: Sequence[float], tyre: Optional[Tyre] = None
    ) -> Tuple[Array, List[Array]]:
        """Model curves of one output against a slip at several loads, at zero camber and the tyre's nominal
        pressure and speed; limits off.

        Parameters
        ----------
        sweep : str
            "alpha" (-15 .. 15 deg) or "kappa" (-0.3 .. 0.3).
        output : str
            An output name ("fx", "fy", "mz", ...).
        loads : sequence of float
            The loads [N].
        tyre : Tyre, optional
            Default the edited tyre.

        Returns
        -------
        slip : numpy.ndarray
            The slips [rad or -].
        values : list of numpy.ndarray
            One curve per load.
        """
        chosen = self.tyre if tyre is None else tyre
        span = math.radians(15.0) if sweep == "alpha" else 0.3
        slip = np.linspace(-span, span, CURVE_POINTS)
        fz = np.repeat(np.asarray(loads, dtype=np.float64), CURVE_POINTS)
        slips = np.tile(slip, len(loads))
        zero = np.zeros_like(slips)
        alpha, kappa = (slips, zero) if sweep == "alpha" else (zero, slips)
        result = chosen.steady_state(fz, kappa=kappa, alpha=alpha, outputs=(output,), limits=False)
        values = np.asarray(getattr(result, output)).reshape(len(loads), CURVE_POINTS)
        return slip, list(values)

    def view(self, swept: str, output: str, tyre: Optional[Tyre] = None) -> Tuple[Array, Array]:
        """Any output against any input of :data:`INPUTS`, the others at FNOMIN, zero slip and camber, NOMPRES
        and LONGVL; limits off.

        Parameters
        ----------
        swept : str
            The input swept (a key of :data:`INPUTS`).
        output : str
            An output name (:data:`tyrekit.OUTPUT_NAMES`).
        tyre : Tyre, optional
            Default the edited tyre.

        Returns
        -------
        x : numpy.ndarray
            The input in the unit of its label in :data:`INPUTS`.
        y : numpy.ndarray
            The output [SI].

        Raises
        ------
        ValueError
            For an unknown input or output.
        """
        if swept not in INPUTS:
            raise ValueError(f"no input {swept!r}: one of {', '.join(INPUTS)}")
        chosen = self.tyre if tyre is None else tyre
        p = chosen.params
        _, low, high = INPUTS[swept]
        x = np.linspace(low, high, CURVE_POINTS)
        scale = {"alpha": math.pi / 180.0, "gamma": math.pi / 180.0, "fz": p["FNOMIN"], "p": p["NOMPRES"]}
        inputs: Dict[str, Union[float, Array]] = {"fz": p["FNOMIN"], "p": p["NOMPRES"], "vx": p["LONGVL"]}
        inputs[swept] = x * scale.get(swept, 1.0)
        result = chosen.steady_state(outputs=(output,), limits=False, **inputs)  # type: ignore[arg-type]
        return x, np.broadcast_to(np.asarray(getattr(result, output), dtype=np.float64), x.shape)

    def block(self, number: int) -> Tuple[str, Array, Dict[str, Tuple[Array, Array]]]:
        """One condition block, measured and modelled by the edited tyre at the block's own samples (load, slips,
        camber, pressure and speed as measured).

        Parameters
        ----------
        number : int
            The block (:meth:`blocks`).

        Returns
        -------
        sweep : str
            The slip swept: "kappa" if |kappa| reaches beyond :data:`SWEPT_KAPPA`, else "alpha".
        slip : numpy.ndarray
            Its values [rad or -], in the order measured.
        channels : dict
            Per channel of :data:`BLOCK_CHANNELS` the data have: (measured, model).

        Raises
        ------
        ValueError
            Without data, or for a block that is not there.
        """
        from tyrekit.fit.fitter import model_outputs

        data = self.conditioned()
        if data is None or not np.any(data["block"] == number):
            raise ValueError(f"no block {number}")
        part = data.select(data["block"] == number)
        kappa = part.get("kappa", 0.0)
        sweep = "kappa" if np.nanmax(np.abs(kappa)) > SWEPT_KAPPA else "alpha"
        channels = [c for c in BLOCK_CHANNELS if c in part]
        model = model_outputs(self.tyre, part, channels)
        return sweep, part.get(sweep, 0.0), {c: (part[c], m) for c, m in zip(channels, model)}

    def checks(self) -> List[Dict[str, str]]:
        """The Magic Formula conditions that the edited tyre and every property file opened break over the file's
        own load and camber range (:func:`tyrekit.checks.check`).

        Returns
        -------
        list of dict
            ``tyre``, ``range``, ``condition``, ``worst``, ``where``: a row per condition broken, or one row
            saying that every condition holds.
        """
        from tyrekit.checks import check

        rows: List[Dict[str, str]] = []
        for name, tyre in [(f"{self.tyre_name} (edited)", self.tyre)] + list(self.tyres.items()):
            p = tyre.params
            span = (
                f"F_z {p['FZMIN']:g} .. {p['FZMAX']:g} N, camber {math.degrees(p['CAMMIN']):.3g} .. "
                f"{math.degrees(p['CAMMAX']):.3g} deg"
            )
            failures = check(tyre)
            rows += [
                {"tyre": name, "range": span, "condition": f.condition, "worst": f"{f.worst:.4g}", "where": f.where}
                for f in failures
            ] or [{"tyre": name, "range": span, "condition": "every condition holds", "worst": "", "where": ""}]
        return rows

    def report_pdf(self) -> bytes:
        """The last fit's report (:func:`tyrekit.views.fit_report.write_pdf`) as PDF bytes.

        Returns
        -------
        bytes
            The PDF.

        Raises
        ------
        ValueError
            Before a fit has ended.
        """
        from tyrekit.views.fit_report import write_pdf

        if self.result is None:
            raise ValueError("run a fit first: the report is the fit's")
        with tempfile.TemporaryDirectory(prefix="tyrekit-studio-") as folder:
            path = os.path.join(folder, "report.pdf")
            write_pdf(self.result, path)  # type: ignore[arg-type]
            with open(path, "rb") as f:
                return f.read()

    def datasheet_pdf(self) -> bytes:
        """The edited tyre's one-page datasheet (:func:`tyrekit.views.plot.datasheet`) as PDF bytes.

        Returns
        -------
        bytes
            The PDF.
        """
        from tyrekit.views.plot import datasheet

        out = io.BytesIO()
        datasheet(self.tyre, self.tyre_name).savefig(out, format="pdf")
        return out.getvalue()

    def tir_text(self) -> str:
        """The edited tyre as a .tir file, read back to check that it gives the same forces.

        Returns
        -------
        str
            The file's text.

        Raises
        ------
        ValueError
            If the text read back differs from the tyre (it never should).
        """
        text = self.tyre.to_tir_string()
        again = parse_tir(text, "export")
        alpha = np.radians(np.linspace(-12.0, 12.0, 25))
        fz = self.tyre.params["FNOMIN"]
        a = self.tyre.steady_state(fz, alpha=alpha, kappa=0.05 * np.sign(alpha), outputs=("fx", "fy", "mz"))
        b = again.steady_state(fz, alpha=alpha, kappa=0.05 * np.sign(alpha), outputs=("fx", "fy", "mz"))
        for channel in ("fx", "fy", "mz"):
            if not np.array_equal(getattr(a, channel), getattr(b, channel)):
                raise ValueError(f"the exported .tir gives another {channel}")
        return text

    # -- the fit -----------------------------------------------------------------------------------------------

    def start_fit(
        self,
        stages: Sequence[str],
        start_from_edited: bool = False,
        compare_with: Sequence[str] = (),
        fixed: Sequence[str] = (),
    ) -> FitJob:
        """Fit the kept samples in a background thread; :attr:`job` follows it.

        Parameters
        ----------
        stages : sequence of str
            Stage names (:data:`tyrekit.fit.stages.STAGE_NAMES`).
        start_from_edited : bool
            Start from the edited tyre instead of the fitter's own start sized from the data.
        compare_with : sequence of str
            Property files opened (:attr:`tyres`) measured beside the fit on the same samples
            (:func:`tyrekit.fit.compare`).
        fixed : sequence of str
            .tir keys kept at the start's value (the ``fixed`` of :func:`tyrekit.fit.fit`).

        Returns
        -------
        FitJob
            The job, running.

        Raises
        ------
        ValueError
            Without measurement data, while another fit runs, for an unknown stage or a tyre not opened.
        """
        from tyrekit.fit.settings import FitSettings

        data = self.kept()
        if data is None or len(data) == 0:
            raise ValueError("open a measurement file first")
        if self.job is not None and self.job.state == "running":
            raise ValueError("a fit is running: wait for it or cancel it")
        settings = FitSettings(stages=tuple(stages), fixed=tuple(fixed))
        missing = [name for name in compare_with if name not in self.tyres]
        if missing:
            raise ValueError(f"not opened: {', '.join(missing)}")
        job = FitJob(settings)
        start = _copy(self.tyre) if start_from_edited else None
        others = {name: self.tyres[name] for name in compare_with}
        job.thread = threading.Thread(
            target=self._fit, args=(job, data, start, others), daemon=True, name="tyrekit-fit"
        )
        self.job = job
        job.thread.start()
        return job

    def cancel_fit(self) -> None:
        """Ask the running fit to stop at its next iteration (it ends "cancelled")."""
        if self.job is not None:
            self.job.cancel.set()

    def _fit(self, job: FitJob, data: Dataset, start: Optional[Tyre], others: Dict[str, Tyre]) -> None:
        from tyrekit.fit.fitter import Progress, compare, fit

        def progress(event: Progress) -> None:
            if job.cancel.is_set():
                raise Cancelled()
            job.stage, job.iteration, job.cost = event.stage, event.iteration, event.cost
            job.seconds = time.perf_counter() - job.started

        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                result = fit(data, job.settings, start=start, progress=progress)
                if others:
                    result = compare(result, others)
            job.warnings = tuple(dict.fromkeys(str(w.message) for w in caught))
            name = f"fitted {time.strftime('%H:%M:%S')}.tir"
            with self._lock:
                self.tyres[name] = result.tyre
                self.use_tyre(name)
            job.result = result
            self.result = result
            job.state = "done"
        except Cancelled:
            job.state = "cancelled"
        except Exception as e:  # the fit's errors reach the page as text; the session and the server go on
            job.error = f"{type(e).__name__}: {' '.join(str(e).split())}"
            job.state = "failed"
        job.seconds = time.perf_counter() - job.started

    def _say(self, level: str, text: str) -> Message:
        message = Message(level, text)
        self.messages.append(message)
        return message


def _parse_data(name: str, suffix: str, content: bytes) -> Dataset:
    """A measurement file from its bytes, by its suffix, with the reader the command line uses."""
    if suffix == ".mat":
        return parse_ttc_mat(content, name)
    text = decode(content, name)
    if suffix == ".dat":
        return parse_ttc_dat(text, name)
    if suffix == ".tdx":
        return parse_tydex(text, name)
    return parse_csv(text, name)


def _copy(tyre: Tyre) -> Tyre:
    """An independent copy of a tyre (its parameters can be changed without touching the original)."""
    return parse_tir(tyre.to_tir_string(), "studio copy")
