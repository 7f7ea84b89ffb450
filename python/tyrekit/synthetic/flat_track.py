"""Synthetic test runs from a known tyre: the protocol of a flat-track rig, with noise and a slow drift.

For testing the fitter (recovery of known curves) and for benchmarks. A run steps through every pressure,
camber and load, and at each condition holds zero slip for ``ramp_time`` seconds, then sweeps one slip
triangularly 0 -> +max -> -max -> 0; the condition changes take a ramp of ``ramp_time`` seconds (transients
for the conditioning to drop). Optionally the first condition is swept again after every few sweeps and at
the end: the repeated reference sweeps that measure drift.
"""

from __future__ import annotations

import math
from typing import Dict, List, Sequence

import numpy as np

from tyrekit.io.dataset import Array, Dataset
from tyrekit.tyre import Tyre

CHANNELS_MEASURED = ("fx", "fy", "mz", "mx", "my")


def synthetic_run(
    tyre: Tyre,
    *,
    sweep: str,
    loads: Sequence[float],
    cambers: Sequence[float] = (0.0,),
    pressures: Sequence[float] = (),
    slip_angles: Sequence[float] = (0.0,),
    max_slip: float = 0.0,
    speed: float = 11.1,
    rate: float = 50.0,
    sweep_time: float = 8.0,
    ramp_time: float = 1.0,
    noise: float = 0.01,
    drift: float = 0.005,
    reference_every: int = 0,
    seed: int = 0,
) -> Dataset:
    """A synthetic run of a tyre evaluated with its MF-Tyre equations, limits off.

    The inputs, the loaded and effective radii (exact), and the five forces and moments with noise and drift.

    Parameters
    ----------
    tyre : Tyre
        The tyre that makes the data.
    sweep : str
        "alpha" (cornering: slip-angle sweeps at kappa = 0) or "kappa" (drive/brake: slip-ratio sweeps at each of
        ``slip_angles``).
    loads : sequence of float
        Normal loads [N].
    cambers : sequence of float
        Inclination angles [rad].
    pressures : sequence of float
        Inflation pressures [Pa]; default the tyre's INFLPRES.
    slip_angles : sequence of float
        Slip angles of the kappa sweeps [rad].
    max_slip : float
        Sweep amplitude; default 12 deg for alpha, 0.25 for kappa.
    speed : float
        Forward speed [m/s].
    rate : float
        Samples per second [Hz].
    sweep_time : float
        Duration of one sweep [s].
    ramp_time : float
        Duration of each change of condition and of the hold at zero slip before each sweep [s].
    noise : float
        Standard deviation of the measurement noise of each force and moment, as a fraction of its peak over the
        run [-]; the load channel has the same relative noise on the model input.
    drift : float
        Amplitude of a slow sinusoidal offset (one period over the run) of each force and moment, as a fraction of
        its peak [-].
    reference_every : int
        Sweep the first condition again after every this many sweeps and at the end of the run (0: never), as rigs
        do to measure drift (see :func:`tyrekit.fit.compensate_drift`).
    seed : int
        Random seed.

    Returns
    -------
    Dataset
        The run, ISO-W axes, SI units.
    """
    rng = np.random.default_rng(seed)
    amplitude = max_slip or (math.radians(12.0) if sweep == "alpha" else 0.25)
    pressures = tuple(pressures) or (tyre.params["INFLPRES"],)
    n_sweep = int(sweep_time * rate)
    n_ramp = int(ramp_time * rate)
    phase = np.linspace(0.0, 4.0, n_sweep, endpoint=False)
    triangle = np.where(phase < 1, phase, np.where(phase < 3, 2 - phase, phase - 4)) * amplitude
    targets = [
        np.array([fz, gamma, p, other])
        for p in pressures
        for gamma in cambers
        for other in (slip_angles if sweep == "kappa" else (0.0,))
        for fz in loads
    ]
    if reference_every > 0:
        reference = targets[0]
        targets = [
            t
            for i, target in enumerate(targets)
            for t in ([reference, target] if i and i % reference_every == 0 else [target])
        ] + [reference]
    parts: Dict[str, List[Array]] = {k: [] for k in ("fz", "gamma", "p", "alpha", "kappa")}
    previous = None
    for target in targets:
        if previous is not None and n_ramp:
            ramp = np.linspace(0.0, 1.0, n_ramp)[:, None] * (target - previous) + previous
            _append(parts, ramp, np.zeros(n_ramp), sweep)
        steady = np.tile(target, (n_ramp + n_sweep, 1))
        _append(parts, steady, np.concatenate([np.zeros(n_ramp), triangle]), sweep)
        previous = target
    inputs = {k: np.concatenate(v) for k, v in parts.items()}
    n = len(inputs["fz"])
    fz_true = inputs["fz"] * (1.0 + noise * rng.standard_normal(n))
    out = tyre.steady_state(
        fz_true,
        kappa=inputs["kappa"],
        alpha=inputs["alpha"],
        gamma=inputs["gamma"],
        vx=speed,
        p=inputs["p"],
        limits=False,
    )
    t = np.arange(n) / rate
    slow = np.sin(2.0 * math.pi * t / t[-1])
    channels = {
        "t": t,
        "vx": np.full(n, speed),
        "fz": fz_true,
        "kappa": inputs["kappa"],
        "alpha": inputs["alpha"],
        "gamma": inputs["gamma"],
        "p": inputs["p"],
        "rl": np.asarray(out.rl),
        "re": np.asarray(out.re),
    }
    for name in CHANNELS_MEASURED:
        clean = np.asarray(getattr(out, name))
        peak = float(np.max(np.abs(clean))) or 1.0
        channels[name] = clean + peak * (noise * rng.standard_normal(n) + drift * slow)
    return Dataset(
        channels,
        f"synthetic {sweep} run",
        (f"synthetic: {n} samples, noise {noise:.3g} and drift {drift:.3g} of each peak",),
    )


def _append(parts: Dict[str, List[Array]], condition: Array, slip: Array, sweep: str) -> None:
    parts["fz"].append(condition[:, 0])
    parts["gamma"].append(condition[:, 1])
    parts["p"].append(condition[:, 2])
    if sweep == "alpha":
        parts["alpha"].append(slip)
        parts["kappa"].append(np.zeros_like(slip))
    else:
        parts["alpha"].append(condition[:, 3])
        parts["kappa"].append(slip)
