"""Wall time of a full staged fit of about 100k synthetic samples, or of a rig-like Calspan pair (not a test).

Run: python bench/bench_fit.py [--tir FILE] [--rate HZ] [--max-samples N]
     python bench/bench_fit.py --rig [--tir FILE]
     python bench/bench_fit.py --files cornering.mat drivebrake.mat [--compare published.tir]

Default: generates a cornering run (slip-angle sweeps at 3 loads x 3 cambers x 3 pressures) and a drive/brake
run (slip-ratio sweeps at 3 loads x 2 cambers x 3 pressures x 3 slip angles) from the tyre, with noise of 1 % of
each peak and a slow drift; conditions the joined data and fits every stage from generic start values.
``--rig``: writes the full-size rig-like cornering and drive/brake pair of :mod:`tyrekit.synthetic.rig` (about 135k
samples, TTC .mat files) from the tyre (default: a 16x7.5-10 Formula Student tyre) and times what
``tyrekit fit`` does with them: reading, conditioning and the whole fit (the issue's budget: 120 s).
``--files``: times ``tyrekit fit`` on measurement files you have (a real Calspan pair: the de-identified
cornering and drive/brake runs of the repository teasit/magic-formula-tyre-library, doc/examples/ttc, which
the TTC licence keeps out of this repository); the budget for that pair is 60 s (docs/fitting.md#real-pair).
``--compare`` measures a .tir beside the fit on the same samples.
Prints the sample counts, the wall time and cost of each stage, the total, and the report table.
"""

from __future__ import annotations

import argparse
import tempfile
import time
import warnings
from pathlib import Path
from typing import List, Optional

import numpy as np

import tyrekit
from tyrekit import fit
from tyrekit.fit.fitter import fit as run_fit
from tyrekit.fit.quality import summarise
from tyrekit.fit.settings import MAX_SAMPLES
from tyrekit.synthetic import fs_tyre, rig_cornering, rig_drive_brake, synthetic_run

DEFAULT_TIR = Path(__file__).resolve().parent.parent / "examples" / "MagicFormula61_Parameters.tir"


def rig(tir: Optional[str]) -> None:
    """Time reading, conditioning and fitting the full-size rig-like pair, as ``tyrekit fit`` does."""
    truth = tyrekit.read_tir(tir) if tir else fs_tyre()
    with tempfile.TemporaryDirectory() as folder:
        files = [Path(folder) / "cornering.mat", Path(folder) / "drive_brake.mat"]
        fit.write_ttc_mat(rig_cornering(truth, seed=1), files[0])
        fit.write_ttc_mat(rig_drive_brake(truth, seed=2), files[1])
        clock, cpu = time.perf_counter(), time.process_time()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", fit.DataWarning)
            result = fit.fit_files(files)
        total, cpu = time.perf_counter() - clock, time.process_time() - cpu
    report(result, total, f"read, condition and fit; {cpu:.2f} s of CPU")
    print("the generating tyre's RMS on the same samples (the noise and what no steady-state model follows):")
    truth_rms, _ = summarise(
        result.data,
        lambda part, channel: getattr(
            truth.steady_state(
                part["fz"],
                kappa=part["kappa"],
                alpha=part["alpha"],
                gamma=part["gamma"],
                vx=part["vx"],
                p=part["p"],
                limits=False,
            ),
            channel,
        ),
    )
    for mine, theirs in zip(result.report.summary, truth_rms):
        print(
            f"  {mine.stage:10} {mine.channel:3} fitted {mine.rms:9.4g}  generating {theirs.rms:9.4g}  "
            f"ratio {mine.rms / theirs.rms:6.3f}"
        )


def files(paths: List[str], compare: List[str]) -> None:
    """Time reading, conditioning and fitting ``paths`` as ``tyrekit fit`` does, then measure ``compare``."""
    clock, cpu = time.perf_counter(), time.process_time()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", fit.DataWarning)
        result = fit.fit_files(paths)
    total, cpu = time.perf_counter() - clock, time.process_time() - cpu
    result = fit.compare(result, {Path(p).name: tyrekit.read_tir(p) for p in compare})
    report(result, total, f"read, condition and fit; {cpu:.2f} s of CPU")


def report(result: fit.FitResult, total: float, what: str) -> None:
    """Print the stage table, the total and the report's summary."""
    print(f"{'stage':7} {'samples':>8} {'used':>6} {'params':>6} {'iter':>5} {'evals':>6} {'seconds':>8}")
    for s in result.stages:
        print(
            f"{s.stage:7} {s.samples:8d} {s.used:6d} {len(s.fitted):6d} {s.iterations:5d} {s.nfev:6d} {s.seconds:8.2f}"
        )
    print(f"total wall time {total:.2f} s ({what}, report included)")
    print(result.report.to_text().split("\nfx0:")[0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tir", default=None, help="tyre the data are generated from")
    parser.add_argument("--rate", type=float, default=125.0, help="samples per second of the runs (default 125)")
    parser.add_argument(
        "--max-samples", type=int, default=MAX_SAMPLES, help=f"samples per stage fit (default {MAX_SAMPLES})"
    )
    parser.add_argument("--rig", action="store_true", help="the rig-like Calspan pair instead")
    parser.add_argument("--files", nargs="+", metavar="FILE", help="measurement files to fit instead")
    parser.add_argument("--compare", nargs="*", default=[], metavar="TIR", help="with --files: .tir to measure too")
    args = parser.parse_args()
    if args.files:
        files(args.files, args.compare)
        return
    if args.rig:
        rig(args.tir)
        return
    truth = tyrekit.read_tir(args.tir or DEFAULT_TIR)
    fz0, p0 = truth.params["FNOMIN"], truth.params["NOMPRES"]
    loads, pressures = (0.5 * fz0, fz0, 1.5 * fz0), (0.85 * p0, p0, 1.15 * p0)
    clock = time.perf_counter()
    cornering = synthetic_run(
        truth,
        sweep="alpha",
        loads=loads,
        cambers=np.radians([0.0, 2.0, 4.0]).tolist(),
        pressures=pressures,
        rate=args.rate,
        seed=1,
    )
    drive_brake = synthetic_run(
        truth,
        sweep="kappa",
        loads=loads,
        cambers=np.radians([0.0, 2.0]).tolist(),
        pressures=pressures,
        slip_angles=np.radians([0.0, 3.0, 6.0]).tolist(),
        rate=args.rate,
        seed=2,
    )
    data = fit.condition(fit.Dataset.concat([cornering, drive_brake]))
    print(
        f"data: {len(cornering) + len(drive_brake)} samples generated, {len(data)} after conditioning "
        f"({time.perf_counter() - clock:.2f} s)"
    )
    clock = time.perf_counter()
    result = run_fit(data, max_samples=args.max_samples)
    report(result, time.perf_counter() - clock, "fit")


if __name__ == "__main__":
    main()
