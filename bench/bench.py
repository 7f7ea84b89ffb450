"""Throughput of tyrekit's steady-state evaluation, with a pure-numpy baseline measured in the same run.

Run: python bench/bench.py [--points N] [--tir FILE]

Prints the cost per point of a batch of combined-slip points through the compiled core's batch kernel (docs/simd.md;
this file's MF 6.1 options are covered), on one thread (so per core): all 29 outputs, and the forces and moments
alone (``outputs=tyrekit.FORCES``: F_x, F_y, M_z, M_x, M_y, docs/outputs.md#selection); the same on every core with
its scaling over one thread; the cost of one single-point ``steady_state`` call from Python; and, as a yardstick,
the same batch through a straightforward numpy implementation of the pure-slip F_x0 and F_y0 formulas (4.E9)-(4.E30)
alone: far less work than the full model (no combined slip, no moments, no rolling radius), so a lower bound on the
work per point. Each batch figure is also given as its speed relative to that baseline (> 1: faster), beside issue
10's targets; and, for comparison and not a target, all outputs written again and again into one ``out=`` array,
which spares the fresh 232 MB of each call (docs/simd.md#out).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path
from typing import Callable, Dict, Mapping, Optional, Sequence

import numpy as np
import numpy.typing as npt

import tyrekit

Array = npt.NDArray[np.float64]
EPS = 1e-6
"""Sign-aware epsilon in the B denominators, as in MFeval."""
DEFAULT_TIR = Path(__file__).resolve().parent.parent / "examples" / "MagicFormula61_Parameters.tir"
TARGET_FULL = 1.0
"""Issue 10: all 29 outputs at least as fast as the baseline, per core."""
TARGET_FORCES = 2.5
"""Issue 10: the forces and moments alone at least 2.5 times as fast as the baseline, per core."""
TARGET_SCALING = 1.8
"""Issue 10: two threads at least 1.8 times as fast as one."""
TARGET_SINGLE_US = 1.5
"""Issue 10: one single-point call from Python in at most 1.5 us."""


def pure_slip_fx0_fy0(
    p: Mapping[str, float], fz: Array, kappa: Array, alpha: Array, gamma: Array, pressure: float
) -> Dict[str, Array]:
    """Baseline: pure-slip F_x0 (4.E9-4.E18) and F_y0 (4.E19-4.E30), MF-Tyre forms, no limits [N]."""
    fz0 = p["FNOMIN"] * p["LFZO"]  # (4.E1)
    dfz = (fz - fz0) / fz0  # (4.E2a)
    dpi = (pressure - p["NOMPRES"]) / p["NOMPRES"]  # (4.E2b)

    shx = (p["PHX1"] + p["PHX2"] * dfz) * p["LHX"]  # (4.E17)
    kx = kappa + shx  # (4.E10)
    cx = p["PCX1"] * p["LCX"]  # (4.E11)
    mux = (
        (p["PDX1"] + p["PDX2"] * dfz)
        * (1 + p["PPX3"] * dpi + p["PPX4"] * dpi**2)
        * (1 - p["PDX3"] * gamma**2)
        * p["LMUX"]
    )  # (4.E13)
    dx = mux * fz  # (4.E12)
    ex = (p["PEX1"] + p["PEX2"] * dfz + p["PEX3"] * dfz**2) * (1 - p["PEX4"] * np.sign(kx)) * p["LEX"]  # (4.E14)
    kxk = (
        fz
        * (p["PKX1"] + p["PKX2"] * dfz)
        * np.exp(p["PKX3"] * dfz)
        * (1 + p["PPX1"] * dpi + p["PPX2"] * dpi**2)
        * p["LKX"]
    )  # (4.E15)
    bx = kxk / (cx * dx + EPS * np.where(dx >= 0, 1.0, -1.0))  # (4.E16)
    svx = fz * (p["PVX1"] + p["PVX2"] * dfz) * p["LVX"] * p["LMUX"]  # (4.E18)
    fx0 = dx * np.sin(cx * np.arctan(bx * kx - ex * (bx * kx - np.arctan(bx * kx)))) + svx  # (4.E9)

    kya = (
        p["PKY1"]
        * fz0
        * (1 + p["PPY1"] * dpi)
        * (1 - p["PKY3"] * np.abs(gamma))
        * np.sin(p["PKY4"] * np.arctan(fz / ((p["PKY2"] + p["PKY5"] * gamma**2) * (1 + p["PPY2"] * dpi) * fz0)))
        * p["LKY"]
    )  # (4.E25)
    svyg = fz * (p["PVY3"] + p["PVY4"] * dfz) * gamma * p["LKYC"] * p["LMUY"]  # (4.E28)
    kyg0 = fz * (p["PKY6"] + p["PKY7"] * dfz) * (1 + p["PPY5"] * dpi) * p["LKYC"]  # (4.E30)
    shy = (p["PHY1"] + p["PHY2"] * dfz) * p["LHY"] + (kyg0 * gamma - svyg) / (
        kya + EPS * np.where(kya >= 0, 1.0, -1.0)
    )  # (4.E27)
    ay = alpha + shy  # (4.E20)
    cy = p["PCY1"] * p["LCY"]  # (4.E21)
    muy = (
        (p["PDY1"] + p["PDY2"] * dfz)
        * (1 + p["PPY3"] * dpi + p["PPY4"] * dpi**2)
        * (1 - p["PDY3"] * gamma**2)
        * p["LMUY"]
    )  # (4.E23)
    dy = muy * fz  # (4.E22)
    ey = (
        (p["PEY1"] + p["PEY2"] * dfz)
        * (1 + p["PEY5"] * gamma**2 - (p["PEY3"] + p["PEY4"] * gamma) * np.sign(ay))
        * p["LEY"]
    )  # (4.E24)
    by = kya / (cy * dy + EPS * np.where(dy >= 0, 1.0, -1.0))  # (4.E26)
    svy = fz * (p["PVY1"] + p["PVY2"] * dfz) * p["LVY"] * p["LMUY"] + svyg  # (4.E29)
    fy0 = dy * np.sin(cy * np.arctan(by * ay - ey * (by * ay - np.arctan(by * ay)))) + svy  # (4.E19)
    return {"fx0": fx0, "fy0": fy0}


def best_seconds(run: Callable[[], object], repeat: int) -> float:
    """Shortest wall time of ``repeat`` runs [s]."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times)


def single_call_microseconds(tyre: tyrekit.Tyre, calls: int) -> float:
    """Median cost of one scalar ``steady_state`` call from Python [us]."""
    per_call = []
    for _ in range(calls):
        start = time.perf_counter_ns()
        tyre.steady_state(5000.0, kappa=0.05, alpha=0.03, gamma=0.01)
        per_call.append(time.perf_counter_ns() - start)
    return statistics.median(per_call) / 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1_000_000, help="batch size (default 10^6)")
    parser.add_argument("--tir", type=Path, default=DEFAULT_TIR, help="property file (default the MF 6.1 example)")
    parser.add_argument("--repeat", type=int, default=3, help="batch runs; the best is reported")
    args = parser.parse_args()

    tyre = tyrekit.read_tir(args.tir)
    params = dict(tyre.params.items())
    rng = np.random.default_rng(20240611)
    n = args.points
    fz = rng.uniform(0.3, 1.5, n) * params["FNOMIN"]
    kappa = rng.uniform(-0.3, 0.3, n)
    alpha = rng.uniform(-0.25, 0.25, n)
    gamma = rng.uniform(-0.05, 0.05, n)
    pressure = params["INFLPRES"]

    tyre.steady_state(fz[:1000], kappa[:1000], alpha[:1000], gamma[:1000])
    cores = os.cpu_count() or 1

    def batch(outputs: Optional[Sequence[str]], threads: int, out: Optional[Array] = None) -> float:
        run = lambda: tyre.steady_state(fz, kappa, alpha, gamma, outputs=outputs, threads=threads, out=out)  # noqa: E731
        return float(best_seconds(run, args.repeat) * 1e9 / n)

    baseline = best_seconds(lambda: pure_slip_fx0_fy0(params, fz, kappa, alpha, gamma, pressure), args.repeat) * 1e9 / n
    full, forces = batch(None, 1), batch(tyrekit.FORCES, 1)
    reused = batch(None, 1, np.empty((len(tyrekit.OUTPUT_NAMES), n)))
    full_all, forces_all = batch(None, cores), batch(tyrekit.FORCES, cores)
    single = single_call_microseconds(tyre, 20_000)

    print(
        f"property file: {args.tir.name}; {n} combined-slip points: kappa in [-0.3, 0.3], alpha in "
        "[-0.25, 0.25] rad, Fz in [0.3, 1.5] FNOMIN, gamma in [-0.05, 0.05] rad; best of "
        f"{args.repeat} runs; x baseline = the baseline's ns/point over ours (> 1: faster)"
    )

    def line(what: str, ns: float, target: str) -> None:
        print(f"  {what:58} {1e9 / ns:12,.0f} points/s  ({ns:7.1f} ns/point, {baseline / ns:5.2f} x baseline{target})")

    line("batch kernel, all 29 outputs, one thread", full, f"; target >= {TARGET_FULL:g} x")
    line("batch kernel, all 29 outputs, one thread, one out= array", reused, "; not a target: no fresh memory")
    line("batch kernel, forces only (fx fy mz mx my), one thread", forces, f"; target >= {TARGET_FORCES:g} x")
    for what, ns, one in (("all 29 outputs", full_all, full), ("forces only", forces_all, forces)):
        line(
            f"batch kernel, {what}, {cores} threads (in all)",
            ns,
            f"; {one / ns:.2f} x one thread, target >= {TARGET_SCALING:g} x on 2",
        )
    line("baseline: numpy pure-slip Fx0+Fy0, a lower bound on work", baseline, "")
    print(
        f"  one single-point steady_state call from Python: {single:.2f} us/call (median of 20000; target <= "
        f"{TARGET_SINGLE_US:g} us)"
    )


if __name__ == "__main__":
    main()
