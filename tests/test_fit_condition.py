"""Conditioning: nominal levels, labels, transients, warm-up, downsampling, binning."""

from __future__ import annotations

import numpy as np
import pytest

from tyrekit import fit


def stepped_run() -> fit.Dataset:
    """20 s at each of three loads x two cambers, 100 Hz, with 1 s ramps between the steps and load noise."""
    rng = np.random.default_rng(0)
    fz_levels, gamma_levels = (1000.0, 2000.0, 3000.0), np.radians([0.0, 3.0])
    fz, gamma = [], []
    previous = None
    for g in gamma_levels:
        for f in fz_levels:
            if previous is not None:
                fz.append(np.linspace(previous[0], f, 100))
                gamma.append(np.linspace(previous[1], g, 100))
            fz.append(np.full(2000, f) + 15.0 * rng.standard_normal(2000))
            gamma.append(np.full(2000, g))
            previous = (f, g)
    fz_all, gamma_all = np.concatenate(fz), np.concatenate(gamma)
    n = len(fz_all)
    t = np.arange(n) * 0.01
    return fit.Dataset(
        {
            "t": t,
            "fz": fz_all,
            "gamma": gamma_all,
            "vx": np.full(n, 11.0),
            "alpha": 0.2 * np.sin(t),
            "p": np.full(n, 83e3),
        },
        "stepped",
    )


def test_find_levels_ignores_transitions() -> None:
    data = stepped_run()
    np.testing.assert_allclose(fit.find_levels(data["fz"], 100.0), [1000.0, 2000.0, 3000.0], atol=5.0)
    np.testing.assert_allclose(fit.find_levels(data["gamma"], np.radians(0.4)), np.radians([0.0, 3.0]))


def test_condition_labels_and_drops_transients() -> None:
    data = stepped_run()
    out = fit.condition(data, settle_time=0.5)
    np.testing.assert_allclose(np.unique(out["fz_nom"]), [1000.0, 2000.0, 3000.0], atol=5.0)
    assert np.max(np.abs(out["fz"] - out["fz_nom"])) <= 0.08 * np.percentile(data["fz"], 99)
    assert len(np.unique(out["block"])) == 6
    # no sample within 0.5 s after a step, and every later step keeps about 19.5 s of its 20 s; the recording
    # starts at the first condition, settled
    first, *later = np.unique(out["block"])
    assert out["t"][out["block"] == first].min() == 0.0
    for b in later:
        t = out["t"][out["block"] == b]
        assert 19.0 < t.max() - t.min() + 0.01 <= 20.0
    assert len(out) < len(data) - 5 * 100
    assert any("within 0.5 s" in n for n in out.notes)


def test_warmup_and_downsampling() -> None:
    data = stepped_run()
    full = fit.condition(data)
    warm = fit.condition(data, warmup_blocks=1)
    assert len(warm) == pytest.approx(len(full) * 5 / 6, rel=0.01)
    timed = fit.condition(data, warmup_time=30.0)
    assert timed["t"].min() >= 30.0
    assert len(fit.condition(data, downsample=4)) == pytest.approx(len(full) / 4, abs=1)


def test_bin_average_halves_noise() -> None:
    out = fit.condition(stepped_run())
    binned = fit.bin_average(out, "alpha", np.radians(0.5))
    assert len(binned) < len(out) / 10
    assert np.std(binned["fz"] - binned["fz_nom"]) < 0.5 * np.std(out["fz"] - out["fz_nom"])


def test_condition_refuses_bad_settings() -> None:
    with pytest.raises(fit.FitError, match="downsample must be at least 1, got 0"):
        fit.condition(stepped_run(), downsample=0)
    with pytest.raises(fit.FitError, match="drift must be one of none, reference"):
        fit.condition(stepped_run(), drift="sideways")
    with pytest.raises(TypeError, match="settle"):
        fit.condition(stepped_run(), settle=1.0)  # the field is settle_time: a misspelt option is not ignored
