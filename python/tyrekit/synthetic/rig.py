"""Realistic Calspan TIRF (FSAE Tire Test Consortium) rig runs from a known tyre.

:func:`rig_cornering` and :func:`rig_drive_brake` record what the rig records of one run of ``tyre``: the TTC
channels in SAE axes and metric units, as a :class:`tyrekit.io.TtcRun` that :func:`tyrekit.io.write_ttc_mat`
and :func:`tyrekit.io.write_ttc_dat` write as TTC .mat and .dat files (which :func:`tyrekit.io.read_ttc_mat`
and :func:`tyrekit.io.read_ttc_dat` read). Unlike :func:`tyrekit.synthetic.synthetic_run`, the runs carry the artefacts
of real rig files. Their statistics were measured on a real Calspan cornering + drive/brake pair of a
16x7.5-10 Formula Student tyre:

* 100 Hz, cut into blocks (one per condition) separated by gaps of 2-20 s without samples; a run-up from
  standstill before the first block.
* Cornering: 48 blocks of 12.5 s, each a slip-angle sweep 0 -> +9.7 -> -9.7 -> 0 deg at kappa = 0; loads
  2730, 2200, 1640, 520, 2740, 1080 N within each camber 0, 1.6, 3.2 deg within each pressure 83, 70, 97 kPa
  (the protocol's last camber at 97 kPa is not run). Drive/brake: 139 blocks of 3-7 s, each a slip-ratio
  sweep 0 -> -0.2 -> +0.2 -> 0 at a slip angle of 0, -2.4 or -4.8 deg, loads 2730, 2170, 1640, 515, 2730,
  2170 N within each slip angle, camber and pressure (the run stops after 139 of the protocol's 162 blocks,
  at 97 kPa, 1.6 deg camber, -4.8 deg slip angle). 40 km/h throughout. The order of the drive/brake loads,
  the durations of its blocks (longer at higher loads) and where its run stops are this module's choice.
* The load wanders with the swept force: +-9 % of nominal in drive/brake (with F_x), +-5 % in cornering
  (with F_y); the forces are those at the wandering load, which is recorded.
* Hysteresis: the tyre sees the commanded slip angle (and slip ratio) through a first-order lag of
  relaxation length ``sigma`` (time constant sigma / V), so rising and falling sweeps differ (on the real
  pair by about 37 N RMS of F_y and 2.1 N m of M_z, half the difference; 0.25 m gives about 36 N and 1.5 N m
  on the Formula Student tyre of the tests, measured likewise with the scatter of SA); the recorded SA and SL
  are the commanded ones.
* Tyre surface temperatures of 50-72 degC (a slow warm-up and the heat of the sliding power); the friction
  (LMUX, LMUY) follows the temperature, 0.4 % less per degC above 61 degC. Ambient about 25 degC, road
  about 30 degC, each with a small drift.
* Noise of about 1 % of each channel's peak on FX, FY, MZ, MX, load noise, scatter of SA and IA, pressure and
  speed. Each run's transducers carry zero offsets of their own (:data:`CORNERING_OFFSETS`,
  :data:`DRIVE_BRAKE_OFFSETS`): on the real pair a regression of MX on (1, FY, FZ, IA FZ) gives intercepts of
  about -12 and -66 N m.
* SL is the Magic Formula kappa (from the effective rolling radius), SR = Omega R_L / V - 1 (from the loaded
  radius, so SR - SL is about -0.01 where F_x = 0), N the wheel spin Omega = V (1 + kappa) / R_e, RE = V /
  Omega. On the cornering run the wheel speed is blanked: N is about 0 (a noisy, quantised dead channel),
  SR = -1, RE is garbage (|RE| of kilometres, either sign), and SL is exactly -0 on every sample (the wheel rolls
  freely, and the rig writes its slip ratio as such); RL stays valid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, NamedTuple, Optional, Tuple

import numpy as np
import numpy.typing as npt

from tyrekit.io.dataset import Array
from tyrekit.io.tir import parse_tir
from tyrekit.io.ttc import TTC_UNITS, TtcRun
from tyrekit.io.units import INCH
from tyrekit.tyre import Tyre

RATE = 100.0
"""Sampling rate [Hz]."""
SPEED = 40.0
"""Road speed [km/h]."""
PRESSURES = (83.0, 70.0, 97.0)
"""Inflation pressures [kPa], the outermost loop of both runs."""
CAMBERS = (0.0, 1.6, 3.2)
"""Inclination angles (SAE IA) [deg], the loop inside the pressure."""
CORNERING_LOADS = (2730.0, 2200.0, 1640.0, 520.0, 2740.0, 1080.0)
"""Nominal loads [N] of the cornering run in their order within each camber."""
CORNERING_DURATION = 12.5
"""Duration of a cornering block (one slip-angle sweep) [s]."""
CORNERING_SLIP = 9.7
"""Amplitude of the slip-angle sweeps (SAE SA) [deg]."""
CORNERING_BLOCKS = 48
"""Blocks of the cornering run: the protocol's first 48 of 54."""
DRIVE_BRAKE_LOADS = (2730.0, 2170.0, 1640.0, 515.0, 2730.0, 2170.0)
"""Nominal loads [N] of the drive/brake run in their order within each slip angle."""
DRIVE_BRAKE_DURATIONS = (6.5, 5.5, 4.5, 3.5, 6.5, 5.5)
"""Duration of a drive/brake block at each of :data:`DRIVE_BRAKE_LOADS` [s], before the jitter."""
DRIVE_BRAKE_JITTER = 0.5
"""Half-width of the uniform random change of each drive/brake block's duration [s]."""
DRIVE_BRAKE_SLIP_ANGLES = (0.0, -2.4, -4.8)
"""Slip angles (SAE SA) of the drive/brake run [deg], the loop inside the camber."""
DRIVE_BRAKE_SLIP = 0.2
"""Amplitude of the slip-ratio sweeps [-]."""
DRIVE_BRAKE_BLOCKS = 139
"""Blocks of the drive/brake run: the protocol's first 139 of 162."""
GAP = (2.0, 20.0)
"""Range of the uniform random time between two blocks [s]."""
RUN_UP = 3.0
"""Duration of the run-up from standstill before the first block [s]."""
SIGMA_ALPHA = 0.25
"""Relaxation length of the slip angle [m]."""
SIGMA_KAPPA = 0.08
"""Relaxation length of the slip ratio [m]."""
LOAD_SWING_CORNERING = 0.045
"""Amplitude of the load's wander with F_y in cornering, a fraction of the nominal load [-]: the load is
nominal x (1 - amplitude x F_y / the block's peak |F_y|) (ISO-W F_y), plus noise."""
LOAD_SWING_DRIVE_BRAKE = 0.085
"""Amplitude of the load's wander with F_x in drive/brake, likewise: braking (F_x < 0) raises the load [-]."""
LOAD_ITERATIONS = 2
"""Evaluations of the forces at the wandering load after the first one at the nominal load."""
NOISE = 0.01
"""Standard deviation of the noise of FX, FY, MZ, MX as a fraction of each channel's peak over the run [-]."""
MIN_PEAK = {"FX": 1000.0, "FY": 1000.0, "MX": 50.0, "MZ": 50.0}
"""The least peak [N, N m] the noise of each channel is scaled to (F_x of a cornering run has none)."""
LOAD_NOISE = 0.004
"""Standard deviation of the load's noise as a fraction of the nominal load [-]."""
CORNERING_OFFSETS = {"MX": -10.0, "MZ": -0.8}
"""Zero offsets of the cornering run's recorded moments [N m]."""
DRIVE_BRAKE_OFFSETS = {"MX": -70.0, "MZ": -0.8}
"""Zero offsets of the drive/brake run's recorded moments [N m]: its M_x zero 60 N m from the cornering run's, so
that the regression of the real pair (module docstring) finds intercepts about 50 N m apart, as it does there."""
SCATTER = {"SA": 0.05, "IA": 0.08, "P": 0.3, "RL": 0.02, "SL": 5e-4, "TST": 0.2, "RST": 0.1, "AMBTMP": 0.05}
"""Standard deviations of the scatter of recorded channels, in their TTC units (TST: each tyre temperature)."""
SPEED_NOISE = 1e-3
"""Standard deviation of the recorded speed as a fraction of the speed [-]."""
BLANK_SPIN = (0.15, 0.066)
"""Blanked wheel speed: standard deviation and quantum of the dead N channel [rpm]; N is never 0."""
TYRE_TEMPERATURE = (52.0, 8.0, 10.0)
"""Tyre surface temperature [degC]: cold, the rise of the warm-up, the rise from the sliding power at its most."""
WARM_UP_TIME = 300.0
"""Time constant of the tyre's warm-up [s]."""
HEAT_TIME = 20.0
"""Time constant of the tyre's heating by the sliding power and of its cooling between blocks [s]."""
CAMBER_SPREAD = 0.5
"""How much warmer the inner shoulder and cooler the outer one is than the centre per degree of IA [degC/deg]."""
FRICTION_TEMPERATURE = (61.0, 0.004)
"""Friction against temperature: the reference [degC] and the loss of LMUX, LMUY per degC above it [1/degC]."""
FRICTION_STEP = 0.001
"""Resolution of the friction factor (the tyre is evaluated once per distinct factor) [-]."""
ROAD_TEMPERATURE = (30.0, 1.0)
"""Road surface temperature RST: mean and amplitude of its slow drift (one period over the run) [degC]."""
AMBIENT_TEMPERATURE = (25.0, 0.5)
"""Ambient temperature AMBTMP: start and its rise over the run [degC]."""


class Condition(NamedTuple):
    """One block's nominal condition."""

    p: float
    """Inflation pressure [kPa]."""
    ia: float
    """Inclination angle (SAE IA) [deg]."""
    sa: float
    """Slip angle (SAE SA) of a slip-ratio sweep [deg]; 0 for a slip-angle sweep."""
    fz: float
    """Normal load [N]."""
    duration: float
    """Duration of the block's sweep [s]."""


@dataclass(frozen=True)
class Protocol:
    """What one run sweeps at which conditions."""

    testid: str
    """The TTC test name."""
    conditions: Tuple[Condition, ...]
    """The blocks in their order."""
    sweep: str
    """The swept slip: "alpha" (SA 0 -> +amplitude -> -amplitude -> 0) or "kappa" (SL 0 -> -amplitude -> ...)."""
    amplitude: float
    """Amplitude of the sweep: SA [deg] or SL [-]."""
    jitter: float
    """Half-width of the uniform random change of each block's duration [s]."""
    load_swing: float
    """Amplitude of the load's wander with the swept force, a fraction of the nominal load [-]."""
    spin: bool
    """Whether the wheel speed is recorded (False: N, SR and RE blanked, SL written as -0)."""
    offsets: Dict[str, float]
    """Zero offsets of the run's recorded channels, in their TTC units (SAE axes)."""


CORNERING = Protocol(
    "Cornering",
    tuple(Condition(p, ia, 0.0, fz, CORNERING_DURATION) for p in PRESSURES for ia in CAMBERS for fz in CORNERING_LOADS)[
        :CORNERING_BLOCKS
    ],
    "alpha",
    CORNERING_SLIP,
    0.0,
    LOAD_SWING_CORNERING,
    False,
    CORNERING_OFFSETS,
)
"""The cornering run."""
DRIVE_BRAKE = Protocol(
    "Drive/Brake/Combined",
    tuple(
        Condition(p, ia, sa, fz, duration)
        for p in PRESSURES
        for ia in CAMBERS
        for sa in DRIVE_BRAKE_SLIP_ANGLES
        for fz, duration in zip(DRIVE_BRAKE_LOADS, DRIVE_BRAKE_DURATIONS)
    )[:DRIVE_BRAKE_BLOCKS],
    "kappa",
    DRIVE_BRAKE_SLIP,
    DRIVE_BRAKE_JITTER,
    LOAD_SWING_DRIVE_BRAKE,
    True,
    DRIVE_BRAKE_OFFSETS,
)
"""The drive/brake run."""


FS_CHANGES = {
    "UNLOADED_RADIUS": 0.2032,
    "RIM_WIDTH": 0.1778,
    "FNOMIN": 1100.0,
    "VERTICAL_STIFFNESS": 150e3,
    "PKX2": -10.0,
    "PKY1": -60.0,
    "QSX3": 0.02,
    "DREFF": -0.15,
    "BREFF": 100.0,
    "FREFF": 1.0,
}
"""What :func:`fs_tyre` changes in MFeval's FSAE default set."""


def fs_tyre() -> Tyre:
    """The Formula Student tyre of the rig-like data: MFeval's FSAE defaults resized to a 16x7.5-10 on a 7 in rim,
    with a slip stiffness that stays positive up to 3 kN, a stiffer cornering, some M_x, and radii with
    R_e - R_L about 1 % of R_L.

    Returns
    -------
    Tyre
        A new tyre each call.
    """
    from tyrekit.examples import FSAE_TIR, bundled_tyre

    tyre = bundled_tyre(FSAE_TIR)
    tyre.params.update(FS_CHANGES)
    return tyre


def rig_cornering(
    tyre: Tyre,
    *,
    seed: int = 0,
    scale: float = 1.0,
    sigma_alpha: float = SIGMA_ALPHA,
    noise: float = NOISE,
    tireid: Optional[str] = None,
) -> TtcRun:
    """The cornering run of ``tyre`` as the rig records it (see the module docstring): 48 slip-angle sweeps.

    Parameters
    ----------
    tyre : Tyre
        The tyre that makes the data (not changed; its friction is varied on a copy).
    seed : int
        Random seed; the run is deterministic for a given seed.
    scale : float
        Fraction (0, 1] of every block's duration (and of the run-up) [-]; 1 is the full-size run of about
        60 000 samples.
    sigma_alpha : float
        Relaxation length of the slip angle [m].
    noise : float
        Standard deviation of the noise of FX, FY, MZ, MX as a fraction of each channel's peak [-].
    tireid : str, optional
        The tyre's name; default "Synthetic DxW-R, B in rim" from the tyre's dimensions [in].

    Returns
    -------
    TtcRun
        The channels of :data:`tyrekit.io.TTC_UNITS`, testid "Cornering".
    """
    return _record(tyre, CORNERING, seed, scale, sigma_alpha, SIGMA_KAPPA, noise, tireid)


def rig_drive_brake(
    tyre: Tyre,
    *,
    seed: int = 0,
    scale: float = 1.0,
    sigma_alpha: float = SIGMA_ALPHA,
    sigma_kappa: float = SIGMA_KAPPA,
    noise: float = NOISE,
    tireid: Optional[str] = None,
) -> TtcRun:
    """The drive/brake run of ``tyre`` as the rig records it (see the module docstring): 139 slip-ratio sweeps.

    Parameters
    ----------
    tyre : Tyre
        The tyre that makes the data (not changed; its friction is varied on a copy).
    seed : int
        Random seed; the run is deterministic for a given seed.
    scale : float
        Fraction (0, 1] of every block's duration (and of the run-up) [-]; 1 is the full-size run of about
        75 000 samples.
    sigma_alpha, sigma_kappa : float
        Relaxation lengths of the slip angle and of the slip ratio [m].
    noise : float
        Standard deviation of the noise of FX, FY, MZ, MX as a fraction of each channel's peak [-].
    tireid : str, optional
        The tyre's name; default "Synthetic DxW-R, B in rim" from the tyre's dimensions [in].

    Returns
    -------
    TtcRun
        The channels of :data:`tyrekit.io.TTC_UNITS`, testid "Drive/Brake/Combined".
    """
    return _record(tyre, DRIVE_BRAKE, seed, scale, sigma_alpha, sigma_kappa, noise, tireid)


def size_tireid(tyre: Tyre) -> str:
    """A TTC tireid naming the size of a tyre in inches, "Synthetic DxW-R, B in rim".

    Parameters
    ----------
    tyre : Tyre
        The tyre; its UNLOADED_RADIUS, WIDTH, RIM_RADIUS and RIM_WIDTH give the size.

    Returns
    -------
    str
        The tireid.
    """
    params = tyre.params
    inches = [
        f"{round(params[k] * f / INCH, 1):g}"
        for k, f in (("UNLOADED_RADIUS", 2.0), ("WIDTH", 1.0), ("RIM_RADIUS", 2.0), ("RIM_WIDTH", 1.0))
    ]
    return f"Synthetic {inches[0]}x{inches[1]}-{inches[2]}, {inches[3]} in rim"


class _Schedule(NamedTuple):
    """The commanded inputs of a run, one value per sample, and its blocks."""

    t: Array
    """Elapsed time ET [s]."""
    block: npt.NDArray[np.intp]
    """Block index of each sample (the run-up belongs to the first block)."""
    starts: npt.NDArray[np.intp]
    """Index of the first sample of each block, and the number of samples at the end."""
    gaps: Array
    """Time without samples before each block [s] (0 before the first)."""
    vx: Array
    """Road speed [m/s]."""
    sa: Array
    """Commanded slip angle, SAE SA [deg]."""
    sl: Array
    """Commanded slip ratio [-]."""
    p: Array
    """Nominal inflation pressure [kPa]."""
    ia: Array
    """Nominal inclination angle, SAE IA [deg]."""
    fz: Array
    """Nominal normal load [N]."""


def _record(
    tyre: Tyre,
    protocol: Protocol,
    seed: int,
    scale: float,
    sigma_alpha: float,
    sigma_kappa: float,
    noise: float,
    tireid: Optional[str],
) -> TtcRun:
    """The TTC channels of ``tyre`` run through ``protocol``."""
    if not 0.0 < scale <= 1.0:
        raise ValueError(f"scale must lie in (0, 1], got {scale}")
    rng = np.random.default_rng(seed)
    schedule = _schedule(protocol, scale, rng)
    n = len(schedule.t)
    speed = SPEED / 3.6
    alpha = -np.radians(_lag(schedule.sa, schedule.starts, sigma_alpha / speed))
    kappa = _lag(schedule.sl, schedule.starts, sigma_kappa / speed)
    p, gamma = schedule.p * 1e3, np.radians(schedule.ia)
    load_noise = LOAD_NOISE * rng.standard_normal(n)
    model = parse_tir(tyre.to_tir_string(), "rig copy")
    friction = (tyre.params["LMUX"], tyre.params["LMUY"])

    def forces(fz: Array, factor: Array) -> Dict[str, Array]:
        return _steady_state(model, friction, factor, fz, kappa, alpha, gamma, schedule.vx, p)

    out = forces(schedule.fz, np.ones(n))
    sliding = schedule.vx * (np.abs(out["fx"] * kappa) + np.abs(out["fy"] * np.tan(alpha)))
    surface = _surface_temperature(schedule, sliding)
    reference, loss = FRICTION_TEMPERATURE
    factor = 1.0 - loss * (surface - reference)
    swept = "fy" if protocol.sweep == "alpha" else "fx"
    for _ in range(LOAD_ITERATIONS):
        peak = np.full(len(protocol.conditions), 1.0)
        np.maximum.at(peak, schedule.block, np.abs(out[swept]))
        fz = schedule.fz * (1.0 - protocol.load_swing * out[swept] / peak[schedule.block] + load_noise)
        out = forces(fz, factor)
    columns = _channels(schedule, fz, out, surface, protocol, noise, rng)
    return TtcRun(columns, dict(TTC_UNITS), tireid or size_tireid(tyre), protocol.testid)


def _schedule(protocol: Protocol, scale: float, rng: np.random.Generator) -> _Schedule:
    """Times, speed and commanded slips of ``protocol``'s blocks shortened by ``scale``, the run-up first."""
    durations = np.array([c.duration for c in protocol.conditions])
    durations = durations + protocol.jitter * rng.uniform(-1.0, 1.0, len(durations))
    sizes = np.maximum(np.round(durations * scale * RATE).astype(int), 8)
    run_up = max(int(round(RUN_UP * scale * RATE)), 1)
    sweep = np.concatenate([np.zeros(run_up)] + [_triangle(k) for k in sizes])
    sizes[0] += run_up
    starts = np.concatenate([[0], np.cumsum(sizes)]).astype(np.intp)
    block = np.repeat(np.arange(len(sizes), dtype=np.intp), sizes)
    gaps = np.concatenate([[0.0], rng.uniform(*GAP, len(sizes) - 1)])
    first_times = np.cumsum(gaps + np.concatenate([[0], sizes[:-1]]) / RATE)
    t = first_times[block] + (np.arange(starts[-1]) - starts[block]) / RATE
    vx = np.full(len(t), SPEED / 3.6)
    vx[:run_up] *= np.arange(1, run_up + 1) / run_up
    p, ia, condition_sa, fz = np.array([c[:4] for c in protocol.conditions])[block].T
    if protocol.sweep == "alpha":
        sa, sl = condition_sa + protocol.amplitude * sweep, np.zeros(len(t))
    else:
        sa, sl = condition_sa, -protocol.amplitude * sweep
    return _Schedule(t, block, starts, gaps, vx, sa, sl, p, ia, fz)


def _triangle(n: int) -> Array:
    """``n`` samples of the sweep 0 -> +1 -> -1 -> 0 at a constant rate."""
    phase = np.linspace(0.0, 4.0, n)
    return np.where(phase < 1.0, phase, np.where(phase < 3.0, 2.0 - phase, phase - 4.0))


def _lag(command: Array, starts: npt.NDArray[np.intp], time_constant: float) -> Array:
    """``command`` through a first-order lag of ``time_constant`` [s], settled on it at each block's start."""
    decay = np.full(len(command), math.exp(-1.0 / (RATE * time_constant)) if time_constant > 0.0 else 0.0)
    gain = (1.0 - decay) * command
    decay[starts[:-1]], gain[starts[:-1]] = 0.0, command[starts[:-1]]
    return _recurrence(decay, gain)


def _surface_temperature(schedule: _Schedule, sliding: Array) -> Array:
    """Tyre surface temperature at the centre [degC]: the warm-up over ET and the sliding power ``sliding`` [W]
    through a first-order lag of :data:`HEAT_TIME` that also cools the tyre in the gaps, scaled to its maximum."""
    decay = math.exp(-1.0 / (RATE * HEAT_TIME))
    cooling = np.full(len(sliding), decay)
    cooling[schedule.starts[:-1]] *= np.exp(-schedule.gaps / HEAT_TIME)
    heat = _recurrence(cooling, (1.0 - decay) * sliding)
    cold, warm_up, heating = TYRE_TEMPERATURE
    return (
        cold + warm_up * (1.0 - np.exp(-schedule.t / WARM_UP_TIME)) + heating * heat / max(float(np.max(heat)), 1e-12)
    )


def _recurrence(a: Array, u: Array) -> Array:
    """y with y[n] = a[n] y[n-1] + u[n] and y[-1] = 0, by a parallel prefix scan (log2 n vector steps)."""
    a, y = a.copy(), u.copy()
    step = 1
    while step < len(y):
        y[step:] += a[step:] * y[:-step]
        a[step:] *= a[:-step]
        step *= 2
    return np.asarray(y, dtype=np.float64)


def _steady_state(
    model: Tyre,
    friction: Tuple[float, float],
    factor: Array,
    fz: Array,
    kappa: Array,
    alpha: Array,
    gamma: Array,
    vx: Array,
    p: Array,
) -> Dict[str, Array]:
    """Steady-state fx, fy, mz, mx, rl, re of ``model`` with LMUX and LMUY set to ``friction`` times ``factor``
    (per sample, rounded to :data:`FRICTION_STEP`); limits off."""
    steps = np.round(factor / FRICTION_STEP).astype(int)
    out = {k: np.empty(len(fz)) for k in ("fx", "fy", "mz", "mx", "rl", "re")}
    for step in np.unique(steps):
        at = steps == step
        model.params["LMUX"], model.params["LMUY"] = (f * step * FRICTION_STEP for f in friction)
        result = model.steady_state(
            fz[at], kappa=kappa[at], alpha=alpha[at], gamma=gamma[at], vx=vx[at], p=p[at], limits=False
        )
        for k, values in out.items():
            values[at] = getattr(result, k)
    return out


def _channels(
    schedule: _Schedule,
    fz: Array,
    out: Dict[str, Array],
    surface: Array,
    protocol: Protocol,
    noise: float,
    rng: np.random.Generator,
) -> Dict[str, Array]:
    """The recorded TTC channels (SAE axes, metric units) of the true inputs and outputs, with the rig's noise."""
    n = len(fz)

    def scatter(key: str) -> Array:
        return SCATTER[key] * rng.standard_normal(n)

    def noisy(key: str, clean: Array) -> Array:
        peak = max(float(np.max(np.abs(clean))), MIN_PEAK[key])
        return clean + noise * peak * rng.standard_normal(n) + protocol.offsets.get(key, 0.0)

    v = schedule.vx * (1.0 + SPEED_NOISE * rng.standard_normal(n))
    rl = out["rl"] * 100.0 + scatter("RL")
    sl = schedule.sl + scatter("SL")
    if protocol.spin:
        omega = schedule.vx * (1.0 + sl) / out["re"]
        sr = omega * rl / 100.0 / v - 1.0
    else:
        deviation, quantum = BLANK_SPIN
        omega = (np.floor(deviation * rng.standard_normal(n) / quantum) + 0.5) * quantum * math.pi / 30.0
        sr = np.full(n, -1.0)
        sl = np.full(n, -0.0)
    fx, fy, mx, mz = noisy("FX", out["fx"]), noisy("FY", -out["fy"]), noisy("MX", out["mx"]), noisy("MZ", -out["mz"])
    sides = {"TSTI": 1.0, "TSTC": 0.0, "TSTO": -1.0}
    tst = {k: surface + side * CAMBER_SPREAD * schedule.ia + scatter("TST") for k, side in sides.items()}
    fraction = schedule.t / schedule.t[-1]
    road, drift = ROAD_TEMPERATURE
    ambient, rise = AMBIENT_TEMPERATURE
    columns = {
        "ET": schedule.t,
        "V": v * 3.6,
        "N": omega * 30.0 / math.pi,
        "SA": schedule.sa + scatter("SA"),
        "IA": schedule.ia + scatter("IA"),
        "RL": rl,
        "RE": v / omega * 100.0,
        "P": schedule.p + scatter("P"),
        "FX": fx,
        "FY": fy,
        "FZ": -fz,
        "MX": mx,
        "MZ": mz,
        "NFX": fx / fz,
        "NFY": fy / fz,
        "RST": road + drift * np.sin(2.0 * math.pi * fraction) + scatter("RST"),
        **tst,
        "AMBTMP": ambient + rise * fraction + scatter("AMBTMP"),
        "SR": sr,
        "SL": sl,
    }
    return {k: columns[k] for k in TTC_UNITS}
