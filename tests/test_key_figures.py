"""The key figures' peaks (tyrekit.key_figures) and what a fit says of a peak beyond its data
(tyrekit.fit.quality.extrapolated_peaks)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import tyrekit
from conftest import run
from tyrekit import fit
from tyrekit.fit.quality import extrapolated_peaks
from tyrekit.key_figures import KAPPA_RANGE, NO_PEAK


def without_a_longitudinal_peak(tyre: tyrekit.Tyre) -> tyrekit.Tyre:
    """``tyre`` with E_x = 1 and C_x = 1.4 at every load: the sine form (4.49) is then D sin(C arctan(arctan Bx)),
    whose argument stays below 1.4 arctan(pi/2) < pi/2, so F_x0 rises all the way and has no peak."""
    tyre.params.update({"PEX1": 1.0, "PEX2": 0.0, "PEX3": 0.0, "PEX4": 0.0, "PCX1": 1.4, "PHX1": 0.0, "PVX1": 0.0})
    return tyre


def test_a_peak_inside_the_search_is_a_peak(mf61: tyrekit.Tyre) -> None:
    k = tyrekit.key_figures(mf61)
    assert k.mux_peak_inside and k.muy_peak_inside
    assert KAPPA_RANGE[0] < k.kappa_at_mux_peak < KAPPA_RANGE[1]


def test_a_curve_without_a_peak_has_its_largest_value_at_an_end_of_the_search(mf61: tyrekit.Tyre) -> None:
    k = tyrekit.key_figures(without_a_longitudinal_peak(mf61))
    assert not k.mux_peak_inside and k.muy_peak_inside
    assert abs(k.kappa_at_mux_peak) == 1.0


def dataset(kappa_max: float, alpha_max_deg: float, fz: float) -> fit.Dataset:
    """Samples whose slips span +-``kappa_max`` and +-``alpha_max_deg``."""
    n = 101
    return fit.Dataset(
        {
            "fz": np.full(2 * n, fz),
            "kappa": np.concatenate([np.linspace(-kappa_max, kappa_max, n), np.zeros(n)]),
            "alpha": np.concatenate([np.zeros(n), np.radians(np.linspace(-alpha_max_deg, alpha_max_deg, n))]),
            "fx": np.zeros(2 * n),
            "fy": np.zeros(2 * n),
        },
        "test",
    )


def test_a_peak_beyond_the_measured_slips_is_called_extrapolated(mf61: tyrekit.Tyre) -> None:
    k = tyrekit.key_figures(mf61)
    fz = mf61.params["FNOMIN"]
    wide = dataset(1.2 * abs(k.kappa_at_mux_peak), 1.2 * abs(math.degrees(k.alpha_at_muy_peak)), fz)
    assert extrapolated_peaks(mf61, wide) == []
    short = dataset(0.5 * abs(k.kappa_at_mux_peak), 0.5 * abs(math.degrees(k.alpha_at_muy_peak)), fz)
    fx_note, fy_note = extrapolated_peaks(mf61, short)
    assert fx_note.startswith("the fitted peak |F_x|/F_z") and "the edge of the measured kappa" in fx_note
    assert fy_note.startswith("the fitted peak |F_y|/F_z") and "the edge of the measured alpha" in fy_note


def test_a_curve_still_rising_at_the_end_of_its_search_has_its_peak_beyond_the_data(mf61: tyrekit.Tyre) -> None:
    flat = without_a_longitudinal_peak(mf61)
    [note] = extrapolated_peaks(flat, dataset(0.2, 30.0, flat.params["FNOMIN"]))
    assert note.startswith("the fitted |F_x|/F_z still rises at the end of its search") and NO_PEAK in note


def test_the_search_stays_within_the_files_slip_ranges(mf61: tyrekit.Tyre) -> None:
    # Beyond KPUMIN .. KPUMAX the limit checks clip kappa: a flat stretch there is no peak (docs/inputs-and-limits.md).
    k = tyrekit.key_figures(mf61)
    p = mf61.params
    assert k.kappa_searched == (max(KAPPA_RANGE[0], p["KPUMIN"]), min(KAPPA_RANGE[1], p["KPUMAX"]))
    mf61.params.update(
        {
            "KPUMIN": 0.5 * k.kappa_at_mux_peak if k.kappa_at_mux_peak < 0 else -1.0,
            "KPUMAX": 0.5 * k.kappa_at_mux_peak if k.kappa_at_mux_peak > 0 else 1.0,
        }
    )
    clipped = tyrekit.key_figures(mf61)
    assert not clipped.mux_peak_inside
    assert clipped.kappa_at_mux_peak == pytest.approx(0.5 * k.kappa_at_mux_peak)


def test_the_datasheet_says_where_a_curve_has_no_peak(mf61: tyrekit.Tyre) -> None:
    pytest.importorskip("matplotlib")
    from tyrekit.views.plot import key_figure_rows

    flat = without_a_longitudinal_peak(mf61)
    labels = [label for label, _, _ in key_figure_rows(tyrekit.key_figures(flat), flat)]
    assert r"largest $|F_x|/F_z$ ($\alpha$ = 0)" in labels and r"  at $\kappa$, no peak" in labels
    assert r"peak $|F_y|/F_z$ ($\kappa$ = 0)" in labels and r"  at $\alpha$" in labels


def test_info_says_where_a_curve_has_no_peak(mf61: tyrekit.Tyre, tmp_path: Path) -> None:
    path = tmp_path / "flat.tir"
    without_a_longitudinal_peak(mf61).write_tir(path)
    out = run("info", str(path))
    assert out.returncode == 0, out.stderr
    [mux_line] = [line for line in out.stdout.splitlines() if "peak mu_x" in line]
    [muy_line] = [line for line in out.stdout.splitlines() if "peak mu_y" in line]
    assert NO_PEAK in mux_line and NO_PEAK not in muy_line
