"""Synthetic runs written as Calspan TTC run files: the full channel layout, SAE axes, metric or US units.

The inverse of the reader's conversions (``python/tyrekit/fit/data.py``), written out independently from the
TTC conventions: FY, FZ, MZ and SA change sign from ISO-W, FX, MX, IA and SR keep theirs.
"""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Tuple

import numpy as np

from tyrekit import fit

LB = 4.4482216152605
PSI = 6894.757293168361
MPH = 0.44704
FT_LB = LB * 0.3048
INCH = 0.0254

UNITS = {
    "si": "s kph rpm deg deg cm cm kPa N N N N-m N-m none none degC degC degC degC degC none none",
    "uscs": "s mph rpm deg deg in in psi lb lb lb ft-lb ft-lb none none degF degF degF degF degF none none",
}
"""The units line of each TTC release, channel by channel (the order of :func:`ttc_columns`)."""


def ttc_columns(data: fit.Dataset, units: str) -> Tuple[Dict[str, np.ndarray], List[str]]:
    """The TTC channels of ``data`` (ISO-W, SI) in SAE axes and ``units`` ("si" or "uscs"), and the units."""
    force, moment, length, speed, pressure = ((LB, FT_LB, INCH, MPH, PSI) if units == "uscs"
                                               else (1.0, 1.0, 0.01, 1 / 3.6, 1e3))
    deg = 180 / np.pi
    n = len(data)
    temperature = (lambda c: c * 9 / 5 + 32) if units == "uscs" else (lambda c: c)
    load = np.maximum(data["fz"], 1.0)
    columns = {
        "ET": data["t"], "V": data["vx"] / speed, "N": data["vx"] / data["re"] * 30 / np.pi,
        "SA": -data["alpha"] * deg, "IA": data["gamma"] * deg, "RL": data["rl"] / length, "RE": data["re"] / length,
        "P": data["p"] / pressure, "FX": data["fx"] / force, "FY": -data["fy"] / force, "FZ": -data["fz"] / force,
        "MX": data["mx"] / moment, "MZ": -data["mz"] / moment, "NFX": data["fx"] / load, "NFY": -data["fy"] / load,
        "RST": temperature(np.full(n, 30.0)), "TSTI": temperature(np.full(n, 55.0)),
        "TSTC": temperature(np.full(n, 60.0)), "TSTO": temperature(np.full(n, 55.0)),
        "AMBTMP": temperature(np.full(n, 25.0)), "SR": data["kappa"], "SL": data["kappa"],
    }
    return columns, UNITS[units].split()


def write_ttc_dat(data: fit.Dataset, path: Path, units: str = "si", title: str = "synthetic run") -> None:
    """A TTC ASCII run file: a title line, channel names, units, tab-separated rows."""
    columns, unit_names = ttc_columns(data, units)
    with open(path, "w") as f:
        f.write(f"Run Input: {path.name}\t{title}\n" + "\t".join(columns) + "\n" + "\t".join(unit_names) + "\n")
        np.savetxt(f, np.column_stack(list(columns.values())), fmt="%.7g", delimiter="\t")


def write_ttc_mat(data: fit.Dataset, path: Path, units: str = "si") -> None:
    """A TTC MATLAB run file: one column vector per channel, the ``channel`` struct of names and units,
    ``tireid`` and ``testid``."""
    from scipy.io import savemat

    columns, unit_names = ttc_columns(data, units)
    table = {k: v[:, None] for k, v in columns.items()}
    channel = np.zeros((1,), dtype=[("name", object), ("units", object)])
    channel[0]["name"] = np.array(list(columns), dtype=object)
    channel[0]["units"] = np.array(unit_names, dtype=object)
    savemat(path, {**table, "channel": channel, "tireid": "synthetic", "testid": "Drive/Brake/Combined"})
