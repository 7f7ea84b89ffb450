"""The staged least-squares fitter over the compiled Magic Formula evaluator.

Each stage (see :mod:`tyrekit.fit.stages`) fits its parameter group to one measured channel with the groups of
earlier stages fixed, by ``scipy.optimize.least_squares`` (trust-region reflective, bounds). The model is
evaluated in the MF-Tyre variant with limits off (the inputs are measurements; clipping would flatten the
gradients) at the measured F_z, kappa, alpha, gamma, V_x and p of every sample of the stage, in one call of
the core per residual evaluation, which works out only the channels the residuals compare
(docs/outputs.md#selection); the Jacobian is by forward differences, all its columns in one call of the core
(:meth:`tyrekit.Tyre.evaluate_variants`, one variant of the tyre per free parameter).
"""

from __future__ import annotations

import contextlib
import math
import os
import time
import warnings
from dataclasses import dataclass, field, replace
from typing import (
    Any,
    Callable,
    ContextManager,
    Dict,
    Iterator,
    List,
    Mapping,
    Optional,
    Sequence,
    Tuple,
    Union,
)

import numpy as np
import numpy.typing as npt

from tyrekit.fit.condition import condition_groups, domain_mask, free_rolling, sweep_kinds
from tyrekit.fit.offsets import overlap_offsets, remove, run_constants
from tyrekit.fit.quality import FitReport, StageMetrics, WorstBlock, extrapolated_peaks, stage_metrics, summarise
from tyrekit.fit.settings import Conditioning, FitError, FitSettings
from tyrekit.fit.stages import (
    ALTERNATIVES,
    BOUNDS,
    CONSTRAINTS,
    NEEDS,
    PASSES,
    REFITS,
    STAGES,
    Alternative,
    Constraint,
    Levels,
    Stage,
    range_levels,
    stage,
)
from tyrekit.fit.start import generic_start, seeds_for, set_ranges
from tyrekit.io.dataset import Array, Dataset, Mask, PathLike
from tyrekit.io.errors import DataWarning
from tyrekit.io.tir import parse_tir, read_tir
from tyrekit.options import Options
from tyrekit.tyre import Tyre

MIN_SAMPLES = 50
"""A stage with fewer samples than this is skipped."""
PENALTY_WEIGHT = 30.0
"""Weight of a constraint violation, per unit violation, relative to one sample's scaled residual x sqrt(n)."""
PENALTY_MARGIN = 1e-5
"""The margin g >= PENALTY_MARGIN the penalty asks of every constraint: a penalty settles where it balances the
fit's pull, a little inside what it penalises (E_t at 1 + 1e-6 on the rig-like pair with a margin of 0), and the
conditions (:func:`tyrekit.checks.check`) ask for g >= 0 exactly."""
DIFF_STEP = 1e-6
"""Relative forward-difference step of the Jacobian (absolute below |x| = 0.1)."""
FTOL = 1e-7
"""Relative decrease of the cost below which a pass stops. At 1e-9 the M_z0 stage of a TTC-like cornering and
drive/brake pair crept on for 477 iterations (68 s) without a visible gain; the recovery tests end the same at
1e-7, while 1e-6 stopped one of them early (F_y 0.77 -> 2.1 % of its peak)."""
STALL_ITERATIONS = 10
STALL_DECREASE = 1e-5
"""A pass also stops when its last :data:`STALL_ITERATIONS` iterations lowered the cost by less than this
fraction of it, together. At FTOL alone, a step at a time, the M_z0 stage of the full-size rig-like pair crept
on for 466 iterations (60 s) and the M_x stage 150 (35 s) for the last 1 % of their cost."""
FIT_OPTIONS = Options(limits=False)
"""How the model is evaluated against the measurements: MF-Tyre forms, limits off (see the module docstring)."""
REFINED_STAGES = ("fx0", "fy0", "mz0", "fx", "fy", "mz")
"""Stages whose fitted parameters the refinement (:func:`refine`) fits again, all together."""
REFINE_TARGETS: Tuple[Tuple[str, Tuple[str, ...]], ...] = (
    ("side-slip", ("fy", "mz")),
    ("slip-ratio", ("fx", "fy", "mz")),
)
"""Per kind of sweep, the channels the refinement compares. F_x of the side-slip sweeps of a free-rolling tyre is
left out: it is the rolling resistance and the rig's offset more than the model's longitudinal force."""
REFINE_ITERATIONS = 60
"""Most residual evaluations of the refinement's optimiser (each iteration also takes a Jacobian). It usually
stops before, when the cost stalls (:data:`STALL_DECREASE`): after 18 iterations on the full-size rig-like
pair. Real data start it further from its end than rig-like data, whose stages already reach the noise."""
DOMAINS = {
    "pure_long": "slip-ratio sweeps (kappa swept within a block) at alpha ~ 0",
    "pure_lat": "side-slip sweeps at kappa ~ 0",
    "combined": "slip-ratio sweeps (kappa swept within a block)",
    "lateral": "side-slip sweeps",
    "all": "samples",
}
"""What the samples of each stage domain (:func:`tyrekit.fit.condition.domain_mask`) are, for the message of a
stage skipped for want of them."""
MODEL_INPUTS = ("fz", "kappa", "alpha", "gamma", "vx", "p")
"""The channels the model is evaluated at (those present)."""
RUN_OFFSETS = ("mx",)
"""Stages whose residuals are compared less their mean per run (the least-squares zero offset of each run's
transducer, docs/fitting.md#offsets)."""
LATERAL_SIGNS = ("alpha", "fy", "mz")
"""The channels whose signs differ between data taken in SAE lateral signs and ISO-W (camber and M_x keep theirs),
reversed together when a compared tyre was fitted in the other signs (:func:`compare`)."""
MIRRORED_GAIN = 1.5
"""How many times smaller a compared tyre's F_y error must be in the other lateral signs for :func:`compare` to
measure it in those: far from the few per cent by which the signs of an asymmetric tyre's offsets change a fit
made in the right ones."""
ALTERNATIVE_SAMPLES = 4000
"""Samples (an even subset of the stage's) on which the alternatives of a stage
(:data:`tyrekit.fit.stages.ALTERNATIVES`) are fitted and compared; the chosen one is then fitted on all of the
stage's samples from the values it reached."""


@dataclass(frozen=True)
class Progress:
    """What the fitter reports to a ``progress`` callback: a stage starting, iterating or done."""

    stage: str
    """Stage name ("fx0", ...)."""
    event: str
    """"start", "iteration" or "done"."""
    iteration: int
    """Iterations (Jacobian evaluations) so far."""
    nfev: int
    """Model evaluations so far in this stage (residuals and Jacobian columns)."""
    cost: float
    """Half the sum of squared scaled residuals at the current point."""
    message: str = ""
    """For "start": what is fitted on how many samples; for "done": the optimiser's status."""


ProgressCallback = Callable[[Progress], None]


@dataclass(frozen=True)
class StageOutcome:
    """What one stage did."""

    stage: str
    title: str
    fitted: Tuple[str, ...]
    """Parameters fitted."""
    kept: Tuple[Tuple[str, str], ...]
    """(parameter, reason) of the stage's parameters left at their start values."""
    samples: int
    """Samples of the stage's domain."""
    used: int
    """Samples in the least-squares problem (a subset when the domain has more than ``max_samples``)."""
    iterations: int
    nfev: int
    cost_start: float
    cost_end: float
    seconds: float
    skipped: str = ""
    """Why the stage did not run ("" if it ran)."""
    message: str = ""
    """The optimiser's status message."""
    passed_over: Tuple[str, ...] = ()
    """Keys of the alternatives (:data:`tyrekit.fit.stages.ALTERNATIVES`) not chosen, held at 0; a refit keeps
    them there and fits the chosen alternative only."""


@dataclass
class FitResult:
    """The fitted tyre, the quality report and what each stage did."""

    tyre: Tyre
    report: FitReport
    stages: Tuple[StageOutcome, ...]
    data: Dataset
    """The samples fitted."""
    alpha_pure: float
    """|alpha| up to which samples counted as pure longitudinal slip [rad]."""
    kappa_pure: float
    """|kappa| up to which samples counted as pure side slip [-]."""
    notes: Tuple[str, ...] = field(default_factory=tuple)

    def write_tir(self, path: PathLike) -> float:
        """Write the fitted tyre, read it back and compare.

        Parameters
        ----------
        path : str or os.PathLike
            Where to write the .tir.

        Returns
        -------
        float
            The largest difference of F_x, F_y, M_z between the written and the in-memory tyre over the fitted
            samples [N or N m] (0 for a faithful file).
        """
        self.tyre.write_tir(path)
        again = read_tir(path)
        return float(
            max(
                np.nanmax(np.abs(a - b)) if a.size else 0.0
                for a, b in zip(
                    model_outputs(self.tyre, self.data, ("fx", "fy", "mz")),
                    model_outputs(again, self.data, ("fx", "fy", "mz")),
                )
            )
        )


class _Inputs:
    """The model inputs of a set of samples, as contiguous float64 arrays, and their evaluation."""

    def __init__(self, data: Dataset, fnomin_tyre: Tyre) -> None:
        params = fnomin_tyre.params
        n = len(data)
        self.columns = [
            np.ascontiguousarray(c, dtype=np.float64)
            for c in (
                data["fz"],
                data.get("kappa", 0.0),
                data.get("alpha", 0.0),
                data.get("gamma", 0.0),
                np.zeros(n),
                data.get("vx", params["LONGVL"]),
                data.get("p", params["INFLPRES"]),
            )
        ]

    def evaluate(self, tyre: Tyre, channels: Sequence[str]) -> Array:
        """(n, k) outputs ``channels`` (only they are worked out), MF-Tyre variant, limits off."""
        return tyre.evaluate_table(*self.columns, options=FIT_OPTIONS, outputs=channels)

    def variants(self, tyre: Tyre, names: Sequence[str], values: Array, channels: Sequence[str]) -> Array:
        """(P, k, n) outputs ``channels`` of the P variants of ``tyre`` with ``names`` at the rows of ``values``."""
        return tyre.evaluate_variants(names, values, *self.columns, options=FIT_OPTIONS, outputs=channels)


def model_outputs(tyre: Tyre, data: Dataset, channels: Sequence[str]) -> List[Array]:
    """The model's ``channels`` at every sample of ``data``, as the fit evaluates them (MF-Tyre forms, limits off;
    speed and pressure the tyre's LONGVL and INFLPRES where the data have none).

    Parameters
    ----------
    tyre : Tyre
        The tyre.
    data : Dataset
        The samples (``fz`` and whichever of kappa, alpha, gamma, vx, p they have).
    channels : sequence of str
        Output names ("fx", "fy", "mz", ...).

    Returns
    -------
    list of numpy.ndarray
        One array per channel, a value per sample.
    """
    table = _Inputs(data, tyre).evaluate(tyre, channels)
    return [table[:, j] for j in range(len(channels))]


def levels_of(data: Dataset, fnomin: float) -> Levels:
    """The load, camber, pressure and speed steps present in the data.

    Parameters
    ----------
    data : Dataset
        The samples.
    fnomin : float
        The nominal load the load steps are relative to [N].

    Returns
    -------
    Levels
        The steps.
    """

    def steps(channel: str) -> Array:
        keys, _ = condition_groups(data, (channel,))
        return np.asarray(keys[np.isfinite(keys[:, 0]), 0])

    return Levels(
        dfz=(steps("fz") - fnomin) / fnomin, gamma=steps("gamma"), pressure=len(steps("p")), speed=len(steps("vx"))
    )


def fit(
    dataset: Dataset,
    settings: Optional[FitSettings] = None,
    *,
    start: Optional[Tyre] = None,
    progress: Optional[ProgressCallback] = None,
    **changes: Any,
) -> FitResult:
    """Fit Magic Formula parameters to measured data, stage by stage.

    Parameters
    ----------
    dataset : Dataset
        Measured (preferably conditioned) samples, ISO-W, SI; needs ``fz`` and the channels of the stages.
        Side-slip sweeps of a free-rolling tyre are fitted at kappa = 0
        (:func:`tyrekit.fit.condition.free_rolling`).
    settings : FitSettings, optional
        How to fit (:class:`tyrekit.fit.settings.FitSettings`: stages, fixed keys, bounds, loss, samples,
        refinement, ...); default its defaults. The stages run in the fixed order, and without the refinement a
        stage listed in :data:`tyrekit.fit.stages.REFITS` is fitted again after the later stage it depends on.
    start : Tyre, optional
        Starting tyre; its values are the start of every fitted parameter and the value of every other one
        (FNOMIN, R0, ...). Default: :func:`tyrekit.fit.start.generic_start` of the data, with each stage's seeds
        read from the curves (peak, slope, asymptote per load step).
    progress : callable, optional
        Called with a :class:`Progress` when a stage starts, at each iteration and when it is done.
    **changes : Any
        Fields of ``settings`` changed for this fit (``stages=["fy0"]``, ``refine=False``, ...).

    Returns
    -------
    FitResult
        The fitted ``tyre``, the quality ``report`` and one :class:`StageOutcome` per stage.

    Raises
    ------
    FitError
        For an unknown stage, loss or parameter, bounds with low >= high, or data without ``fz``.
    """
    from scipy.optimize import least_squares

    chosen = (settings or FitSettings()).but(**changes)
    wanted = chosen.stages
    if "fz" not in dataset or len(dataset) == 0:
        raise FitError(f"{dataset.source or 'dataset'}: no samples with a normal load fz")
    all_bounds = dict(BOUNDS)
    all_bounds.update(chosen.bounds)
    kappa_pure = chosen.kappa_pure
    notes: List[str] = []
    with _single_threaded_blas():
        dataset = _evaluable(free_rolling(dataset, kappa_pure))
        offsets = list(overlap_offsets(dataset))
        dataset = remove(dataset, offsets)
        if start is None:
            tyre, start_notes = generic_start(dataset, chosen.size)
            notes += [f"start: {n}" for n in start_notes]
        else:
            tyre = parse_tir(start.to_tir_string(), "start")
            set_ranges(tyre, dataset)
        outcomes: List[StageOutcome] = []
        inner = _Settings(least_squares, chosen, all_bounds, progress)

        def run(st: Stage, refits: bool) -> None:
            outcomes.append(_run_stage(inner, st, tyre, dataset, start is None))
            if outcomes[-1].skipped or not refits:
                return
            for name, domain in REFITS.get(st.name, ()):
                done = next((i for i, o in enumerate(outcomes) if o.stage == name and not o.skipped), None)
                if done is not None:
                    again = _run_stage(
                        replace(inner, fit=inner.fit.but(fixed=inner.fit.fixed + outcomes[done].passed_over)),
                        replace(stage(name), domain=domain),
                        tyre,
                        dataset,
                        False,
                    )
                    outcomes[done] = _refitted(outcomes[done], again, st.name)

        refining = chosen.refine and any(name in REFINED_STAGES for name in wanted)
        for st in STAGES:
            if st.name in wanted and st.name in REFINED_STAGES:
                run(st, not refining)
        if refining:
            outcomes.append(
                _refine(replace(inner, fit=chosen.but(max_samples=chosen.refine_samples)), tyre, dataset, outcomes)
            )
        for st in STAGES:
            if st.name in wanted and st.name not in REFINED_STAGES:
                run(st, True)
        for name in RUN_OFFSETS:
            if any(o.stage == name and not o.skipped for o in outcomes):
                channel = stage(name).channel
                found = run_constants(
                    dataset,
                    dataset[channel] - model_outputs(tyre, dataset, (channel,))[0],
                    channel,
                    f"the constant of the run's {channel}, fitted with the {name} stage",
                )
                offsets += found
                dataset = remove(dataset, found)
        for o in outcomes:
            if o.skipped:
                warnings.warn(f"stage {o.stage} ({o.title}) not fitted: {o.skipped}", DataWarning, stacklevel=2)
        metrics = tuple(
            m
            for st in STAGES
            if st.name in wanted
            for m in stage_metrics(
                st,
                dataset,
                domain_mask(dataset, st.domain, chosen.alpha_pure, kappa_pure),
                lambda d, c: model_outputs(tyre, d, (c,))[0],
            )
        )
        summary, worst = assess(tyre, dataset, kappa_pure)
        peaks = extrapolated_peaks(tyre, dataset)
        for sentence in peaks:
            warnings.warn(sentence[0].upper() + sentence[1:], DataWarning, stacklevel=2)
        report = FitReport(
            metrics=metrics,
            stages=tuple(outcomes),
            notes=tuple(notes) + dataset.notes + tuple(peaks),
            summary=summary,
            worst=worst,
            levels=dataset.levels,
            dropped=dataset.dropped,
            refused=dataset.refused,
            samples_read=dataset.samples_read,
            offsets=tuple(offsets),
        )
        return FitResult(
            tyre=tyre,
            report=report,
            stages=tuple(outcomes),
            data=dataset,
            alpha_pure=chosen.alpha_pure,
            kappa_pure=kappa_pure,
            notes=tuple(notes) + tuple(peaks),
        )


def compare(result: FitResult, tyres: Mapping[str, Tyre]) -> FitResult:
    """The fit with other tyres measured beside it, on the same samples (:attr:`FitReport.compared`).

    A tyre whose F_y error is :data:`MIRRORED_GAIN` times smaller with the signs of :data:`LATERAL_SIGNS`
    reversed was fitted to data in the other lateral signs (docs/fitting.md#lateral-signs): it is measured in
    those, its name in the report says so, and a :class:`~tyrekit.io.errors.DataWarning` gives both figures.

    Parameters
    ----------
    result : FitResult
        The fit.
    tyres : Mapping[str, Tyre]
        Name (e.g. the .tir file's) -> tyre.

    Returns
    -------
    FitResult
        The same fit, its report with the tyres' measures per kind of sweep and channel.
    """
    data = result.data
    reversed_data = data.with_channels({c: -data[c] for c in LATERAL_SIGNS if c in data})
    compared: List[Tuple[str, Tuple[StageMetrics, ...]]] = []
    for name, tyre in tyres.items():
        measures = assess(tyre, data, result.kappa_pure)[0]
        mirrored = assess(tyre, reversed_data, result.kappa_pure)[0]
        as_given, reversed_rms = _channel_rms(measures, "fy"), _channel_rms(mirrored, "fy")
        if reversed_rms * MIRRORED_GAIN < as_given:
            warnings.warn(
                f"{name}: F_y RMS {as_given:.4g} N as given, {reversed_rms:.4g} N with slip angle, F_y and M_z of "
                "the opposite sign: it was fitted to data in the other lateral signs and is compared in those "
                "(docs/fitting.md#lateral-signs)",
                DataWarning,
                stacklevel=2,
            )
            name, measures = f"{name} (lateral signs reversed)", mirrored
        compared.append((name, measures))
    report = replace(result.report, compared=result.report.compared + tuple(compared))
    return replace(result, report=report)


def _channel_rms(measures: Sequence[StageMetrics], channel: str) -> float:
    """The RMS error of ``channel`` over all the groups of ``measures`` that measure it (NaN if none)."""
    groups = [(m.rms, m.samples) for m in measures if m.channel == channel and m.samples]
    total = sum(n for _, n in groups)
    return math.sqrt(sum(r * r * n for r, n in groups) / total) if total else math.nan


def _evaluable(data: Dataset) -> Dataset:
    """The samples the model can be evaluated at: every channel of :data:`MODEL_INPUTS` present is finite (a join
    leaves a channel NaN in the files that lack it); a :class:`tyrekit.io.DataWarning` counts those left out per
    channel."""
    bad = {c: ~np.isfinite(data[c]) for c in MODEL_INPUTS if c in data}
    out = np.zeros(len(data), dtype=bool)
    for channel, mask in bad.items():
        if mask.any():
            warnings.warn(
                f"{data.source}: {int(mask.sum())} samples without a finite {channel} left out of the fit",
                DataWarning,
                stacklevel=3,
            )
            out |= mask
    return data.select(~out) if out.any() else data


def _refitted(first: StageOutcome, again: StageOutcome, after: str) -> StageOutcome:
    """The outcome of a stage fitted again after stage ``after`` (see :data:`tyrekit.fit.stages.REFITS`): the
    first start cost, the last end cost and status, the iterations, evaluations and time of both fits."""
    return replace(
        first,
        iterations=first.iterations + again.iterations,
        nfev=first.nfev + again.nfev,
        cost_end=again.cost_end,
        seconds=first.seconds + again.seconds,
        message=f"{again.message} (refitted after {after})",
    )


@dataclass(frozen=True)
class _Settings:
    """What every stage and the refinement use: the fit's settings, the optimiser, the bounds of every key (the
    user's over :data:`tyrekit.fit.stages.BOUNDS`) and the progress callback."""

    least_squares: Callable[..., object]
    fit: FitSettings
    bounds: Mapping[str, Tuple[float, float]]
    progress: Optional[ProgressCallback]

    def least_squares_fit(self, problem: "_Problem", max_nfev: int, tr_solver: str = "exact") -> Tuple[Array, str]:
        """Minimise ``problem`` from its start (trust-region reflective, in its bounds, the trust-region steps
        by ``tr_solver``: "exact" or "lsmr", docs/fitting.md#trust-region-steps); its parameters are left at the
        values reached. Returns those values and the optimiser's status."""
        try:
            result = self.least_squares(
                problem.residuals,
                problem.start(),
                jac=problem.jacobian,
                bounds=problem.bounds(),
                method="trf",
                tr_solver=tr_solver,
                loss=self.fit.loss,
                f_scale=self.fit.f_scale,
                x_scale="jac",
                max_nfev=max_nfev,
                ftol=FTOL,
                xtol=1e-9,
                gtol=1e-9,
            )
            x, message = result.x, str(result.message)  # type: ignore[attr-defined]
        except _Stalled as stalled:
            x, message = stalled.x, str(stalled)
        problem.set(x)
        return x, message


def _even_subset(data: Dataset, most: int) -> Dataset:
    """``data``, or an even subset of ``most`` of its samples when it has more."""
    return data.select(np.unique(np.linspace(0, len(data) - 1, most).astype(int))) if len(data) > most else data


def _refine(settings: _Settings, tyre: Tyre, dataset: Dataset, outcomes: Sequence[StageOutcome]) -> StageOutcome:
    """Fit every parameter of the stages :data:`REFINED_STAGES` fitted, all together, in place on ``tyre``.

    The stages fit one channel at a time on the samples of their domain (a subset of at most ``max_samples``
    each), so a later stage cannot correct what an earlier one absorbed: M_z keeps the F_y0 curve, whose
    parameters were fitted to F_y alone; F_x0 sees only the sweeps at alpha ~ 0. Here the residuals are those of
    every channel of :data:`REFINE_TARGETS` on every sample (an even subset of at most the refinement's samples), each
    group of (kind of sweep, channel) weighted by 1 / (its RMS error at the start x sqrt(its samples)), so
    that each group counts the same and the cost is the sum of the groups' relative mean squares: the fit cannot
    buy F_x with M_z. Every stage's constraints hold, at the levels of all the data and across the file's load
    and camber range (docs/fitting.md#refinement).
    """
    clock = time.perf_counter()
    title = "all force and moment parameters together"
    fitted = [k for o in outcomes if o.stage in REFINED_STAGES and not o.skipped for k in o.fitted]
    free = list(dict.fromkeys(fitted))
    if not free:
        return StageOutcome(
            "refine",
            title,
            (),
            (),
            len(dataset),
            0,
            0,
            0,
            math.nan,
            math.nan,
            0.0,
            skipped="no force or moment stage was fitted",
        )
    data = _even_subset(dataset, settings.fit.max_samples)
    channels = [c for c in dict.fromkeys(c for _, targets in REFINE_TARGETS for c in targets) if c in data]
    model = dict(zip(channels, model_outputs(tyre, data, channels)))
    groups: List[Tuple[str, Mask, float]] = []
    for kind, mask in sweep_kinds(data):
        for channel in dict(REFINE_TARGETS)[kind]:
            if channel not in data:
                continue
            inside = mask & np.isfinite(data[channel])
            if inside.sum() < MIN_SAMPLES:
                continue
            error = float(np.sqrt(np.mean((model[channel][inside] - data[channel][inside]) ** 2)))
            groups.append((channel, inside, error))
    if not groups:
        return StageOutcome(
            "refine", title, (), (), len(data), 0, 0, 0, math.nan, math.nan, 0.0, skipped="no channel to compare"
        )
    typical = float(np.exp(np.mean([np.log(max(e, 1e-12) / _peak(data[c])) for c, _, e in groups])))
    targets = []
    for channel, inside, error in groups:
        weight = typical * math.sqrt(len(data) / (len(groups) * inside.sum())) / max(error, 1e-12)
        targets.append((channel, np.where(inside, weight, 0.0)))
    levels = levels_of(data, tyre.params["FNOMIN"])
    constraints = tuple(c for name in REFINED_STAGES for c in CONSTRAINTS.get(name, ()))
    progress = settings.progress
    if progress is not None:
        progress(
            Progress(
                "refine",
                "start",
                0,
                0,
                math.nan,
                f"refine {title}: {len(free)} parameters, {len(data)} of {len(dataset)} samples, "
                f"{len(groups)} channel groups",
            )
        )
    problem = _Problem("refine", tyre, data, targets, free, levels, settings.bounds, constraints, progress, 0, 0)
    x, message = settings.least_squares_fit(problem, REFINE_ITERATIONS, tr_solver="lsmr")
    outcome = StageOutcome(
        "refine",
        title,
        tuple(free),
        (),
        len(dataset),
        len(data),
        problem.iterations,
        problem.nfev,
        problem.initial_cost,
        problem.cost(x),
        time.perf_counter() - clock,
        message=message,
    )
    if progress is not None:
        progress(Progress("refine", "done", outcome.iterations, outcome.nfev, outcome.cost_end, outcome.message))
    return outcome


def _peak(values: Array) -> float:
    """The 99th percentile of |values|: the scale of a channel's residuals (at least 1e-9)."""
    finite = values[np.isfinite(values)]
    return max(float(np.percentile(np.abs(finite), 99)), 1e-9) if finite.size else 1.0


def _skip(st: Stage, samples: int, why: str) -> StageOutcome:
    return StageOutcome(st.name, st.title, (), (), samples, 0, 0, 0, math.nan, math.nan, 0.0, skipped=why)


def _run_stage(settings: _Settings, st: Stage, tyre: Tyre, dataset: Dataset, seed: bool) -> StageOutcome:
    """Fit one stage in place on ``tyre``; ``seed``: first set the stage's start values read from the curves."""
    clock = time.perf_counter()
    if st.channel not in dataset:
        return _skip(st, 0, f"no {st.channel} channel in the data")
    mask = domain_mask(dataset, st.domain, settings.fit.alpha_pure, settings.fit.kappa_pure) & np.isfinite(
        dataset[st.channel]
    )
    data = dataset.select(mask)
    if len(data) < MIN_SAMPLES:
        return _skip(
            st,
            len(data),
            f"{len(data)} samples of {DOMAINS[st.domain]} (its domain {st.domain}), fewer than {MIN_SAMPLES}",
        )
    params = tyre.params
    levels = levels_of(data, params["FNOMIN"])
    kept: List[Tuple[str, str]] = []
    free: List[str] = []
    for key in st.parameters:
        missing = levels.missing(key)
        if key in settings.fit.fixed:
            kept.append((key, "fixed by the user"))
        elif missing:
            kept.append((key, "data lack " + ", ".join(missing)))
        else:
            free.append(key)
    if seed:
        seed_data = dataset if st.domain == "combined" else data
        for key, value in seeds_for(st.name, tyre, seed_data, settings.fit.alpha_pure, settings.fit.kappa_pure).items():
            if key in free and math.isfinite(value):
                lo, hi = settings.bounds.get(key, (-math.inf, math.inf))
                params[key] = float(np.clip(value, lo, hi))
    if not free:
        return _skip(st, len(data), "no parameter of the stage is identifiable or free")
    subset = _even_subset(data, settings.fit.max_samples)
    alternatives = [a for a in ALTERNATIVES.get(st.name, ()) if all(k in free for k in a.keys)]
    if settings.progress is not None:
        settings.progress(
            Progress(
                st.name,
                "start",
                0,
                0,
                math.nan,
                f"{st.title}: {len(free)} parameters, {len(subset)} of {len(data)} samples",
            )
        )
    counts = [0, 0]
    passed_over: Tuple[str, ...] = ()
    if len(alternatives) >= 2:
        chosen = _choose(
            settings, st, tyre, _even_subset(subset, ALTERNATIVE_SAMPLES), free, levels, alternatives, counts
        )
        others = {k for a in alternatives for k in a.keys}
        free = [k for k in free if k not in others or k in chosen]
        passed_over = tuple(k for a in alternatives if a.keys != chosen for k in a.keys)
        kept += [(k, f"0: fitting {', '.join(chosen)} instead gave the lower cost") for k in passed_over]
    initial_cost, cost, message = _fit_passes(settings, st, tyre, subset, free, levels, counts)
    outcome = StageOutcome(
        st.name,
        st.title,
        tuple(free),
        tuple(kept),
        len(data),
        len(subset),
        counts[0],
        counts[1],
        initial_cost,
        cost,
        time.perf_counter() - clock,
        message=message,
        passed_over=passed_over,
    )
    if settings.progress is not None:
        settings.progress(Progress(st.name, "done", counts[0], counts[1], outcome.cost_end, outcome.message))
    return outcome


def _choose(
    settings: _Settings,
    st: Stage,
    tyre: Tyre,
    data: Dataset,
    free: List[str],
    levels: Levels,
    alternatives: Sequence[Alternative],
    counts: List[int],
) -> Tuple[str, ...]:
    """Fit each of the stage's alternatives (its keys from the others' values converted, with the stage's keys
    that belong to none) on ``data``, leave ``tyre`` at the values of the one with the lowest cost, and return its
    keys. ``counts`` (iterations, evaluations) is advanced."""
    params = tyre.params
    snapshot = {k: params[k] for k in st.parameters}
    others = {k for a in alternatives for k in a.keys}
    tried = []
    for alternative in alternatives:
        params.update(snapshot)
        params.update({k: v for k, v in alternative.start(params).items() if k in free})
        group = [k for k in free if k not in others or k in alternative.keys]
        cost = _fit_passes(settings, st, tyre, data, group, levels, counts)[1]
        tried.append((cost, alternative.keys, {k: params[k] for k in st.parameters}))
    _, keys, values = min(tried, key=lambda t: t[0])
    params.update(values)
    return keys


def _fit_passes(
    settings: _Settings, st: Stage, tyre: Tyre, data: Dataset, free: List[str], levels: Levels, counts: List[int]
) -> Tuple[float, float, str]:
    """Fit ``free`` in place on ``tyre`` in the stage's passes (:data:`tyrekit.fit.stages.PASSES`; by default the
    parameters that need no load, camber or pressure steps, then all), keeping a pass only if it lowers the cost.
    ``counts`` (iterations, evaluations) is advanced. Returns (start cost, end cost, status)."""
    basic = [k for k in free if k not in NEEDS]
    default: Tuple[Tuple[Tuple[str, ...], Dict[str, float]], ...] = (
        ((tuple(basic), {}),) if 0 < len(basic) < len(free) else ()
    ) + (((), {}),)
    targets = [(st.channel, np.full(len(data), 1.0 / _peak(data[st.channel])))]
    params = tyre.params
    best: Tuple[float, Dict[str, float], str] = (math.inf, {}, "")
    initial_cost = math.nan
    for keys, values in PASSES.get(st.name, default):
        group = [k for k in free if k in keys] if keys else list(free)
        params.update({k: v for k, v in values.items() if k in free})
        problem = _Problem(
            st.name,
            tyre,
            data,
            targets,
            group,
            levels,
            settings.bounds,
            CONSTRAINTS.get(st.name, ()),
            settings.progress,
            counts[0],
            counts[1],
            [data.files()] if st.name in RUN_OFFSETS else None,
        )
        x, message = settings.least_squares_fit(problem, settings.fit.max_iterations)
        initial_cost = problem.initial_cost if math.isnan(initial_cost) else initial_cost
        counts[0], counts[1] = problem.iterations, problem.nfev
        cost = problem.cost(x)
        if cost < best[0]:
            best = (cost, {k: params[k] for k in free}, message)
        else:
            params.update(best[1])
    return initial_cost, best[0], best[2]


def _less_run_constants(residuals: Array, weights: Array, runs: npt.NDArray[np.intp]) -> Array:
    """Weighted residuals (model - measured) x w less the least-squares constant c of each run: with c_g =
    -sum(w^2 (model - measured)) / sum(w^2) over run g, the residual (model - measured + c_g) x w."""
    shift = np.bincount(runs, weights=residuals * weights) / np.bincount(runs, weights=weights * weights)
    out: Array = residuals - weights * shift[runs]
    return out


def _single_threaded_blas() -> ContextManager[object]:
    """One BLAS thread while fitting: the SVD of a tall, thin Jacobian in each trust-region step is several
    times faster single-threaded than with threads contending on a small machine, and a fit gives the same
    parameters to the bit whatever BLAS threads its caller runs (a Dask worker runs one). No-op without
    threadpoolctl."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        return contextlib.nullcontext()
    limits: ContextManager[object] = threadpool_limits(limits=1, user_api="blas")
    return limits


class _Stalled(Exception):
    """Raised by :meth:`_Problem.jacobian` at ``x`` when the cost has stalled (:data:`STALL_DECREASE`)."""

    def __init__(self, x: Array) -> None:
        super().__init__(f"the cost fell by less than {STALL_DECREASE:g} of itself in {STALL_ITERATIONS} iterations")
        self.x = x


class _Changed(Mapping[str, float]):
    """The parameters of a tyre with some of them changed, read-only: what the constraints of a variant read."""

    def __init__(self, params: Mapping[str, float], changes: Dict[str, float]) -> None:
        self.params = params
        self.changes = changes

    def __getitem__(self, name: str) -> float:
        return self.changes[name] if name in self.changes else self.params[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self.params)

    def __len__(self) -> int:
        return len(self.params)


class _Problem:
    """A least-squares problem over the compiled model: weighted residuals of one or more measured channels,
    constraint penalties, and the forward-difference Jacobian.

    ``targets`` are (channel, weight per sample) pairs; the residual of a sample is (model - measured) x weight,
    and a sample of weight 0 or whose measurement is not finite has none. ``runs`` gives, per target, the run of
    each sample or None: a target with runs has its residuals taken less their least-squares constant per run,
    the fit of a zero offset per run projected out (docs/fitting.md#offsets).
    """

    def __init__(
        self,
        name: str,
        tyre: Tyre,
        data: Dataset,
        targets: Sequence[Tuple[str, Array]],
        free: List[str],
        levels: Levels,
        bounds: Mapping[str, Tuple[float, float]],
        constraints: Sequence[Tuple[str, Constraint]],
        progress: Optional[ProgressCallback],
        iterations: int,
        nfev: int,
        runs: Optional[Sequence[Optional[Array]]] = None,
    ) -> None:
        self.name = name
        self.tyre = tyre
        self.params = tyre.params
        self.free = free
        ranged = range_levels(tyre.params)[1]
        self.levels = replace(
            levels, dfz=np.concatenate([levels.dfz, ranged.dfz]), gamma=np.concatenate([levels.gamma, ranged.gamma])
        )
        """The data's load and camber steps, and the file's range that :func:`tyrekit.checks.check` checks: the
        constraints hold at both (docs/fitting.md#refinement)."""
        self.limits = [bounds.get(k, (-math.inf, math.inf)) for k in free]
        self.inputs = _Inputs(data, tyre)
        self.channels = list(dict.fromkeys(channel for channel, _ in targets))
        self.columns = [self.channels.index(channel) for channel, _ in targets]
        self.rows = [np.flatnonzero((w != 0.0) & np.isfinite(data[channel])) for channel, w in targets]
        self.measured = [data[channel][rows] for (channel, _), rows in zip(targets, self.rows)]
        self.weights = [w[rows] for (_, w), rows in zip(targets, self.rows)]
        self.runs = [
            None if r is None else np.unique(r[rows], return_inverse=True)[1]
            for r, rows in zip(runs or [None] * len(self.rows), self.rows)
        ]
        self.constraints = constraints
        self.penalty = PENALTY_WEIGHT * math.sqrt(len(data))
        self.nfev = nfev
        self.iterations = iterations
        self.initial_cost = math.nan
        self.progress = progress
        self._last: Tuple[bytes, Array] = (b"", np.empty(0))
        self._costs: List[float] = []

    def start(self) -> Array:
        """The start values, moved inside the bounds."""
        x0 = np.array([self.params[k] for k in self.free])
        lo, hi = self.bounds()
        inside: Array = np.clip(x0, lo, hi)
        span = np.where(np.isfinite(hi - lo), hi - lo, np.maximum(np.abs(inside), 1.0))
        inside = np.minimum(np.maximum(inside, lo + 1e-6 * span), hi - 1e-6 * span)
        self.initial_cost = self.cost(inside)
        return inside

    def bounds(self) -> Tuple[Array, Array]:
        return np.array([b[0] for b in self.limits]), np.array([b[1] for b in self.limits])

    def set(self, x: Array) -> None:
        for key, value in zip(self.free, x):
            self.params[key] = float(value)

    def residuals(self, x: Array) -> Array:
        key = x.tobytes()
        if key == self._last[0]:
            return self._last[1]
        self.set(x)
        self.nfev += 1
        r = self._of(self.inputs.evaluate(self.tyre, self.channels).T, self.params)
        self._last = (key, r)
        return r

    def _of(self, outputs: Array, params: Mapping[str, float]) -> Array:
        """The residuals of the (k, n) model ``outputs`` of the channels, with the penalties at ``params``."""
        parts = [
            (outputs[c, rows] - m) * w for c, rows, m, w in zip(self.columns, self.rows, self.measured, self.weights)
        ]
        parts = [p if g is None else _less_run_constants(p, w, g) for p, w, g in zip(parts, self.weights, self.runs)]
        r = np.concatenate(parts) if len(parts) > 1 else parts[0]
        r = np.where(np.isfinite(r), r, 10.0)
        if self.constraints:
            g = np.concatenate([np.ravel(c(params, self.levels)) for _, c in self.constraints])
            r = np.concatenate([r, self.penalty * np.minimum(g - PENALTY_MARGIN, 0.0)])
        return r

    def cost(self, x: Array) -> float:
        return float(0.5 * np.sum(self.residuals(x) ** 2))

    def jacobian(self, x: Array) -> Array:
        """The forward-difference Jacobian at ``x``, an accepted iterate of the optimiser, its columns in one call of
        the core (one variant of the tyre per column); raises :class:`_Stalled` instead when the cost at the
        iterates has stalled. The tyre stays at ``x``."""
        r0 = self.residuals(x).copy()
        self._costs.append(float(0.5 * np.sum(r0**2)))
        if (
            len(self._costs) > STALL_ITERATIONS
            and self._costs[-STALL_ITERATIONS - 1] - self._costs[-1] < STALL_DECREASE * self._costs[-1]
        ):
            raise _Stalled(x.copy())
        lo, hi = self.bounds()
        steps = DIFF_STEP * np.maximum(np.abs(x), 0.1)
        steps = np.where(x + steps > hi, -steps, steps)
        variants = np.repeat(x[None, :], x.size, axis=0)
        variants[np.arange(x.size), np.arange(x.size)] += steps
        outputs = self.inputs.variants(self.tyre, self.free, variants, self.channels)
        self.nfev += x.size
        jac = np.empty((r0.size, x.size), order="F")
        for j in range(x.size):
            params = _Changed(self.params, dict(zip(self.free, map(float, variants[j]))))
            jac[:, j] = (self._of(outputs[j], params) - r0) / steps[j]
        self.iterations += 1
        if self.progress is not None:
            self.progress(Progress(self.name, "iteration", self.iterations, self.nfev, self._costs[-1]))
        return jac


def load_files(
    paths: Sequence[PathLike], conditioning: Union[Conditioning, bool, None] = None, slip: str = "SL"
) -> Dataset:
    """Read measurement files and condition them.

    Parameters
    ----------
    paths : sequence of str or os.PathLike
        The files, read by :func:`tyrekit.io.read_many`.
    conditioning : Conditioning or bool, optional
        How they are conditioned (:func:`tyrekit.fit.condition`); None or True: its defaults; False: not
        conditioned.
    slip : str
        The TTC slip ratio read as kappa, "SL" or "SR".

    Returns
    -------
    Dataset
        The samples.
    """
    from tyrekit.fit.condition import condition
    from tyrekit.io.measurements import read_many

    data = read_many(paths, slip=slip)
    if conditioning is False:
        return data
    return condition(data, conditioning if isinstance(conditioning, Conditioning) else None)


def fit_files(
    paths: Sequence[PathLike],
    settings: Optional[FitSettings] = None,
    *,
    start: Optional[PathLike] = None,
    conditioning: Union[Conditioning, bool, None] = None,
    slip: str = "SL",
    **changes: Any,
) -> FitResult:
    """Read, condition and fit measurement files in one call.

    :func:`load_files` with ``conditioning`` and ``slip``, then :func:`fit` from the ``.tir`` ``start``.

    Parameters
    ----------
    paths : sequence of str or os.PathLike
        The measurement files.
    settings : FitSettings, optional
        How to fit; default its defaults.
    start : str or os.PathLike, optional
        A .tir to start from; default the fitter's own start.
    conditioning : Conditioning or bool, optional
        How the files are conditioned (see :func:`load_files`).
    slip : str
        The TTC slip ratio read as kappa, "SL" or "SR".
    **changes : Any
        Fields of ``settings`` changed for this fit.

    Returns
    -------
    FitResult
        The fit.
    """
    data = load_files(paths, conditioning, slip)
    tyre = read_tir(os.fspath(start)) if start is not None else None
    return fit(data, settings, start=tyre, **changes)


def assess(
    tyre: Tyre, dataset: Dataset, kappa_pure: float = 0.02
) -> Tuple[Tuple[StageMetrics, ...], Tuple[WorstBlock, ...]]:
    """The measures of a tyre on every sample per kind of sweep and channel, and its worst blocks.

    As the report of :func:`fit` gives them (:func:`tyrekit.fit.quality.summarise`; kappa of the free-rolling
    side-slip sweeps taken as 0 up to ``kappa_pure``, as the fit does).

    Parameters
    ----------
    tyre : Tyre
        The tyre assessed.
    dataset : Dataset
        Conditioned samples.
    kappa_pure : float
        |kappa| up to which a sample counts as pure side slip [-].

    Returns
    -------
    measures : tuple of StageMetrics
        Per kind of sweep and channel.
    worst : tuple of WorstBlock
        The worst blocks.
    """
    return summarise(free_rolling(dataset, kappa_pure), lambda d, c: model_outputs(tyre, d, (c,))[0])
