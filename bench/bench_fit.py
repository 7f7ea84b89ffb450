"""Wall time of a full staged fit of about 100k synthetic samples (not a test).

Run: python bench/bench_fit.py [--tir FILE] [--rate HZ] [--max-samples N]

Generates a cornering run (slip-angle sweeps at 3 loads x 3 cambers x 3 pressures) and a drive/brake run
(slip-ratio sweeps at 3 loads x 2 cambers x 3 pressures x 3 slip angles) from the tyre, with noise of 1 % of
each peak and a slow drift; conditions the joined data and fits every stage from generic start values.
Prints the sample counts, the wall time and cost of each stage, the total, and the report table.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import tyrekit
from tyrekit import fit
from tyrekit.fit.fitter import fit as run_fit
from tyrekit.fit.synthetic import synthetic_run

DEFAULT_TIR = Path(__file__).resolve().parent.parent / "examples" / "MagicFormula61_Parameters.tir"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tir", default=str(DEFAULT_TIR), help="tyre the data are generated from")
    parser.add_argument("--rate", type=float, default=125.0, help="samples per second of the runs (default 125)")
    parser.add_argument("--max-samples", type=int, default=15000, help="samples per stage fit (default 15000)")
    args = parser.parse_args()
    truth = tyrekit.read_tir(args.tir)
    fz0, p0 = truth.params["FNOMIN"], truth.params["NOMPRES"]
    loads, pressures = (0.5 * fz0, fz0, 1.5 * fz0), (0.85 * p0, p0, 1.15 * p0)
    clock = time.perf_counter()
    cornering = synthetic_run(truth, sweep="alpha", loads=loads, cambers=np.radians([0.0, 2.0, 4.0]),
                              pressures=pressures, rate=args.rate, seed=1)
    drive_brake = synthetic_run(truth, sweep="kappa", loads=loads, cambers=np.radians([0.0, 2.0]),
                                pressures=pressures, slip_angles=np.radians([0.0, 3.0, 6.0]),
                                rate=args.rate, seed=2)
    data = fit.condition(fit.Dataset.concat([cornering, drive_brake]))
    print(f"data: {len(cornering) + len(drive_brake)} samples generated, {len(data)} after conditioning "
          f"({time.perf_counter() - clock:.2f} s)")
    clock = time.perf_counter()
    result = run_fit(data, max_samples=args.max_samples)
    total = time.perf_counter() - clock
    print(f"{'stage':6} {'samples':>8} {'used':>6} {'params':>6} {'iter':>5} {'evals':>6} {'seconds':>8}")
    for s in result.stages:
        print(f"{s.stage:6} {s.samples:8d} {s.used:6d} {len(s.fitted):6d} {s.iterations:5d} {s.nfev:6d} "
              f"{s.seconds:8.2f}")
    print(f"total fit wall time {total:.2f} s (report included)")
    print(result.report.to_text().split("\nfx0:")[0])


if __name__ == "__main__":
    main()
