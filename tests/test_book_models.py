"""tyrekit.curve, tyrekit.similarity, tyrekit.overturning and ``tyrekit curve`` against what Pacejka (2012) states
(sections 4.2, 4.3.1, 4.3.5; Tables 4.1 and 4.3; Exercise 4.2's data)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import tyrekit
from tyrekit import curve, overturning
from tyrekit.cli import main
from tyrekit.similarity import Similarity, Table41

EXAMPLE_TIR = "examples/MagicFormula61_Parameters.tir"


def slope_at(f, x0=0.0, h=1e-7):
    return (f(x0 + h) - f(x0 - h)) / (2 * h)


# ------------------------------------------------------------------------------------------------- curve


@pytest.mark.parametrize("bcde", [(10.0, 1.3, 4000.0, -0.5), (25.3, 1.44, 4400.0, -0.22), (7.9, 1.9, 1.0, 0.6)])
def test_sine_round_trip_coefficients_features_coefficients(bcde):
    # issue 4: B, C, D, E -> peak, asymptote, peak position, slope -> the same B, C, D, E
    f = curve.sine_features(*bcde)
    assert np.allclose(curve.sine_coefficients(*f), bcde, rtol=1e-9, atol=1e-9)


def test_sine_features_mean_what_figure_4_9_says():
    b, c, d, e = 10.0, 1.3, 4000.0, -0.5
    f = curve.sine_features(b, c, d, e)
    # "the product BCD corresponds to the slope at the origin"
    assert slope_at(lambda x: curve.sine(x, b, c, d, e)) == pytest.approx(b * c * d, rel=1e-7)
    assert f.slope == pytest.approx(b * c * d)
    # "coefficient D represents the peak value (for C >= 1)", reached at x_m
    x = np.linspace(0.0, 2.0, 200001)
    y = curve.sine(x, b, c, d, e)
    assert y.max() == pytest.approx(d, rel=1e-9)
    assert x[np.argmax(y)] == pytest.approx(f.peak_position, abs=2e-5)
    # the horizontal asymptote y_a, from (4.52): y_a = D sin(pi C/2)
    assert f.asymptote == pytest.approx(d * np.sin(np.pi * c / 2))
    assert curve.sine(1e9, b, c, d, e) == pytest.approx(f.asymptote, rel=1e-6)


def test_shifts_and_split_curvature():
    # (4.50), (4.51): the centre of the curve moves to X = -S_H, Y = S_V; (4.54) E = E_o + dE sgn(x)
    assert curve.sine(-0.02, 9.0, 1.4, 3.0, 0.1, sh=0.02, sv=-0.3) == pytest.approx(-0.3)
    right = curve.sine(0.3, 9.0, 1.4, 3.0, 0.1, delta_e=0.5)
    assert right == pytest.approx(curve.sine(0.3, 9.0, 1.4, 3.0, 0.6))
    left = curve.sine(-0.3, 9.0, 1.4, 3.0, 0.1, delta_e=0.5)
    assert left == pytest.approx(curve.sine(-0.3, 9.0, 1.4, 3.0, -0.4))


def test_arrays_in_arrays_out():
    x = np.linspace(-0.5, 0.5, 11)
    assert curve.sine(x, 10.0, 1.3, 1.0, 0.0).shape == (11,)
    assert curve.sine(x[:, None] * np.ones(3), 10.0, 1.3, 1.0, 0.0).shape == (11, 3)
    assert curve.sine(0.1, 10.0, 1.3, 1.0, 0.0).shape == ()
    # odd in x for a curve through the origin (Figure 4.9: anti-symmetric)
    assert np.allclose(curve.sine(-x, 10.0, 1.3, 1.0, -1.0), -curve.sine(x, 10.0, 1.3, 1.0, -1.0))


def test_cosine_form_figure_4_14():
    b, c, d, e = 8.0, 1.2, 0.04, -1.0
    f = curve.cosine_features(b, c, d, e)
    assert curve.cosine(0.0, b, c, d, e) == pytest.approx(d)  # D is the peak, at x = 0
    assert f.asymptote == pytest.approx(d * np.cos(np.pi * c / 2))  # (4.62)
    assert curve.cosine(f.zero_crossing, b, c, d, e) == pytest.approx(0.0, abs=1e-12)  # x_o of (4.63)
    assert np.allclose(curve.cosine_coefficients(*f), (b, c, d, e), rtol=1e-9)


def test_sharpness_psatan_weighting():
    # (4.55) keeps the slope BCD at the origin (arctan^7 is of seventh order)
    assert slope_at(lambda x: curve.sine_sharp(x, 8.0, 1.5, 2.0, 0.2, 0.5), h=1e-6) == pytest.approx(24.0, rel=1e-8)
    # psatan "almost identical" to arctan; odd, tends to pi/2
    x = np.linspace(-50, 50, 10001)
    assert np.max(np.abs(curve.psatan(x) - np.arctan(x))) < 0.015
    assert curve.psatan(1e12) == pytest.approx(np.pi / 2)
    # (4.66): G = 1 at zero slip; with C = 1 it approaches zero as the slip goes to +-infinity
    assert curve.weighting(0.0, 7.0, 1.0, 0.0, 0.02) == pytest.approx(1.0)
    assert curve.weighting(1e9, 7.0, 1.0) < 1e-6
    # "the slight increase that the side force experiences at moderate braking" thanks to S_Hy_kappa > 0
    assert curve.weighting(-0.02, 7.0, 1.0, 0.0, 0.02) > 1.0


def test_cornering_stiffness_and_lock_forces():
    # below (4.56): "For zero camber, the cornering stiffness attains its maximum p_1 at F_z = p_2"
    fz = np.linspace(1000, 16000, 1501)
    k = curve.cornering_stiffness(fz, 110e3, 8000.0)
    assert k.max() == pytest.approx(110e3) and fz[np.argmax(k)] == pytest.approx(8000.0)
    assert curve.cornering_stiffness(8000.0, 110e3, 8000.0, 5.0, 0.1) < 110e3  # decreases with |gamma|
    # Exercise 4.2: C_F_alpha(4000) with p_1 = 110 kN/rad, p_2 = 8000 N: 110e3 sin(2 arctan 0.5) = 88 kN/rad
    assert curve.cornering_stiffness(4000.0, 110e3, 8000.0) == pytest.approx(88e3)
    # (4.70)-(4.72): colinear with the slip velocity, |F| = |F_xo(-1)|
    alpha = np.array([0.05, 0.3, 1.2])
    fx, fy = curve.lock_forces(-3500.0, alpha)
    assert np.allclose(fx / fy, -1.0 / np.tan(alpha)) and np.allclose(np.hypot(fx, fy), 3500.0)


def test_features_the_formulas_cannot_use_raise_value_error():
    with pytest.raises(ValueError, match="y_a/D"):
        curve.sine_coefficients(1.0, 1.2, 0.1, 10.0)
    with pytest.raises(ValueError, match="branch"):
        curve.sine_coefficients(1.0, 0.5, 0.1, 10.0, branch="up")
    with pytest.raises(ValueError):
        curve.sine_features(10.0, 0.9, 1.0, 0.0)  # C < 1 has no peak


def test_exercise_4_2_part_1_coefficients_meet_the_given_data():
    # Figures 4.36/4.37 data: peaks, asymptotes, peak positions and slopes given in the exercise
    x = Similarity.exercise_4_2()
    cases = [(x.fx, 4400.0, 3400.0, 0.07, 40 * 4000.0), (x.fy, 4000.0, 3400.0, 0.15, 88e3)]
    for k, peak, asymptote, position, slope in cases:
        assert k.d == pytest.approx(peak)
        assert k.c == pytest.approx(1 + (1 - 2 / np.pi * np.arcsin(asymptote / peak)))  # (4.52)
        assert k.b * k.c * k.d == pytest.approx(slope)
        grid = np.linspace(0.0, 0.5, 500001)
        assert grid[np.argmax(curve.sine(grid, *k))] == pytest.approx(position, abs=1e-5)
    # -M_z: peak 100 N m at tan alpha = 0.07, asymptote -20 N m, slope -t C_F_alpha with t = 0.5e-5 F_z
    mz = x.mz
    grid = np.linspace(0.0, 0.5, 500001)
    y = curve.sine(grid, *mz)
    assert y.min() == pytest.approx(-100.0, rel=1e-9) and grid[np.argmin(y)] == pytest.approx(0.07, abs=1e-5)
    assert curve.sine(1e9, *mz) == pytest.approx(20.0, rel=1e-6)
    assert mz.b * mz.c * mz.d == pytest.approx(-0.5e-5 * 4000 * 88e3)


# -------------------------------------------------------------------------------------------- similarity


def test_table_4_1_reference():
    s = Similarity.table_4_1()
    assert s.kind == "curves"  # the Magic Formula curves of section 4.2, not an MF tyre
    t = Table41()
    assert (t.fz0, t.a0, t.b, t.r_e, t.cy, t.ey, t.cz, t.ez, t.cx, t.ex, t.mu_y0, t.mu_x0) == (
        3000.0,
        0.08,
        0.07,
        0.30,
        1.3,
        -1.0,
        2.3,
        -2.0,
        1.5,
        -1.0,
        1.0,
        1.26,
    )
    assert t.c == (8.0, 1.33, 0.25, 0.5, 1.0, 0.3, 100.0, 15.0, 0.3, 0.0, 4.0)
    c1, c2, c3, c4, _, _, _, c8 = t.c[:8]
    assert s.fz0 == 3000.0 and s.mu_x0 == 1.26 and s.mu_y0 == 1.0
    assert s.c_f_alpha(3000.0) == pytest.approx(c1 * c2 * 3000 * np.sin(2 * np.arctan(1 / c2)))  # (4.9)
    assert s.peak_factors == pytest.approx((1.26 * 3000, 3000.0, c3 * 0.08 * 3000))  # (4.8), (4.12)
    assert s.c_f_kappa(3000.0) == pytest.approx(c8 * 3000)  # (4.20b)
    assert s.trail([3000.0, 12000.0]) == pytest.approx([c4 * 0.08, c4 * 0.16])  # (4.13), (4.14)
    # (4.7), (4.11): the reference curves have these stiffnesses as slopes
    assert slope_at(s.fy0) == pytest.approx(s.c_f_alpha(3000.0), rel=1e-7)
    assert slope_at(s.fx0) == pytest.approx(s.c_f_kappa(3000.0), rel=1e-7)
    assert -slope_at(s.mz0) == pytest.approx(s.c_m_alpha(3000.0), rel=1e-7)


def test_new_load_keeps_the_slope_and_scales_the_peak():
    # (4.3): the slope at the origin is the cornering stiffness at the new load; (4.1): peak mu F_z
    # (Figure 4.3: F_zo = 3000 N, new load 1500 N)
    s = Similarity.table_4_1()
    for fz in (1500.0, 6000.0):
        assert slope_at(lambda a, fz=fz: s.fy_pure(a, fz=fz)) == pytest.approx(s.c_f_alpha(fz), rel=1e-6)
        assert -slope_at(lambda a, fz=fz: s.mz_pure(a, fz=fz)) == pytest.approx(s.c_m_alpha(fz), rel=1e-6)
        assert slope_at(lambda k, fz=fz: s.fx_pure(k, fz=fz)) == pytest.approx(s.c_f_kappa(fz), rel=1e-6)
        alpha = np.linspace(0.0, 0.6, 60001)
        assert s.fy_pure(alpha, fz=fz).max() == pytest.approx(fz, rel=1e-6)
    # (4.15): friction stretches radially, peak mu_y F_z
    assert s.fy_pure(np.linspace(0, 0.6, 60001), fz=3000.0, mu_y=0.6).max() == pytest.approx(1800.0, rel=1e-6)


def test_camber_shift_and_residual_torque():
    s = Similarity.table_4_1()
    gamma = 0.01
    shy = s.c_f_gamma(3000.0) / s.c_f_alpha(3000.0) * gamma  # (4.17)
    assert s.fy_pure(-shy, gamma=gamma) == pytest.approx(0.0, abs=1e-9)
    # at alpha = 0 "the moment should become equal to C_M_gamma gamma" (small camber, text above 4.19)
    assert s.mz_pure(0.0, gamma=gamma) == pytest.approx(s.c_m_gamma(3000.0) * gamma, rel=2e-3)


def test_combined_slip_limits_the_book_states():
    # "(1) in pure slip situations": combined slip at kappa = 0 or alpha = 0 returns the pure-slip curves
    s = Similarity.table_4_1(slip="practical", lateral_argument="tangent")
    alpha = np.radians(np.linspace(-15, 15, 31))
    kappa = np.linspace(-0.5, 0.5, 31)
    assert np.allclose(s.combined(0.0, alpha).fy, s.fy_pure(alpha))
    assert np.allclose(s.combined(kappa, 0.0).fx, s.fx_pure(kappa))
    # "(3) in the case of a locked wheel": force opposite to the slip velocity, F_x/F_y = -1/tan alpha (4.70),
    # because Table 4.1 has mu_yo sin(pi C_y/2) = mu_xo sin(pi C_x/2)
    t = Table41()
    assert t.mu_y0 * np.sin(np.pi * t.cy / 2) == pytest.approx(t.mu_x0 * np.sin(np.pi * t.cx / 2), rel=1e-3)
    locked = Similarity.table_4_1(abscissa="direct", lock_eps=1e-6)
    a = np.radians([5.0, 20.0, 45.0])
    f = locked.combined(-1.0, a)
    assert f.fx / f.fy == pytest.approx(-1.0 / np.tan(a), rel=2e-3)


def test_fx_input_limits_the_book_states():
    s = Similarity.table_4_1()
    mu, fz = 1.0, 3000.0
    # below (4.44): cornering stiffness mu F_z at wheel lock, vanishing at F_x -> mu F_z, C_F_alpha(F_z) at 0
    cfa = s.fx_input_cornering_stiffness([-mu * fz, 0.0, mu * fz], fz=fz, mu=mu)
    assert cfa == pytest.approx([mu * fz, float(s.c_f_alpha(fz)), 0.0])
    # (4.41), (4.45): no side force left at |F_x| = mu F_z; F_x = 0 is pure side slip
    alpha = np.radians([2.0, 6.0])
    assert s.fx_input(mu * fz, alpha).fy == pytest.approx([0.0, 0.0])
    assert s.fx_input(0.0, alpha).fy == pytest.approx(s.fy_pure(alpha))
    # the maximum side force is lowered by phi_x = sqrt(mu^2 F_z^2 - F_x^2)/(mu F_z) (4.41)
    big = np.radians(np.linspace(0, 40, 4001))
    assert s.fx_input(1800.0, big).fy.max() == pytest.approx(np.sqrt(3000.0**2 - 1800.0**2), rel=1e-5)
    assert np.isnan(s.fx_input(3500.0, 0.05).fy)


def test_mf_tyre_reference():
    tyre = tyrekit.read_tir(EXAMPLE_TIR)
    s = Similarity.from_tyre(tyre)
    fz0 = tyre.params["FNOMIN"]
    assert s.kind == "mf" and s.fz0 == fz0 and s.stiffness_factors is None
    alpha = np.radians(np.linspace(-10, 10, 21))
    kappa = np.linspace(-0.2, 0.2, 21)
    out = tyre.steady_state(fz0, alpha=alpha, limits=False)
    assert np.allclose(s.fy_pure(alpha), out.fy) and np.allclose(s.mz_pure(alpha), out.mz)
    assert np.allclose(s.fx_pure(kappa), tyre.steady_state(fz0, kappa=kappa, limits=False).fx)
    # (4.4): the slope at the origin follows the MF cornering stiffness to the new load (the MF curve has
    # offsets, so its slope at alpha = 0 is only near K_y_alpha; the ratio is what (4.4) fixes)
    kya = tyre.steady_state([3000.0, fz0], limits=False).kya
    ratio = slope_at(lambda a: s.fy_pure(a, fz=3000.0), h=1e-6) / slope_at(s.fy_pure, h=1e-6)
    assert ratio == pytest.approx(kya[0] / kya[1], rel=1e-6)


def test_options_and_shapes():
    with pytest.raises(ValueError, match="lateral_argument"):
        Similarity.table_4_1(lateral_argument="tan")
    with pytest.raises(ValueError, match="slip"):
        Similarity.table_4_1(slip="exact")
    with pytest.raises(ValueError, match="F_zo"):
        Similarity.table_4_1(Table41(fz0=-1.0))
    s = Similarity.table_4_1()
    f = s.combined(np.linspace(-1, 1, 5)[:, None], np.radians([2.0, 8.0]))
    assert f.fx.shape == f.fy.shape == f.mz.shape == (5, 2)
    assert s.fy_pure(0.05, fz=0.0) == 0.0  # lift-off


# ------------------------------------------------------------------------------------------- overturning


def test_side_slip_couple_table_4_3_and_figure_4_26_tendencies():
    t = overturning.Table43()
    assert (t.fz0, t.r0, t.q) == (4400.0, 0.3, (0.042, 0.56, 0.955, 2.35, 1.25, 0.46))
    side = overturning.Table43SideForce()
    assert (side.mu_y, side.cy, side.ey, side.pky1, side.pky2, side.pky4) == (1.0, 1.4, -1.0, 20.0, 1.5, 2.0)
    # (4.123): y_1 = R_o q_x1 F_y/F_zo
    c = overturning.side_slip_couple(3000.0, 1500.0)
    assert c.y1 == pytest.approx(0.3 * 0.042 * 1500.0 / 4400.0)
    assert c.mx == pytest.approx(-3000.0 * (c.y1 + c.y2))
    assert overturning.side_slip_couple(3000.0, 0.0).mx == 0.0
    # section 4.3.5: "a positive overturning couple arises especially at low vertical loads as a response to
    # positive side slip", and at higher loads it may turn negative
    alpha = np.radians(np.linspace(0.5, 12, 24))
    low = overturning.side_slip_couple(2000.0, overturning.table_4_3_side_force(2000.0, alpha)).mx
    high = overturning.side_slip_couple(8000.0, overturning.table_4_3_side_force(8000.0, alpha)).mx
    assert np.all(low > 0) and high[-1] < 0


def test_contact_centres_give_one_moment_about_the_wheel_centre():
    gamma = np.radians([10.0, 30.0, 50.0])
    args = dict(r_o=0.3, r_c=0.08, rho_z=0.015, fz=1500.0, fy=900.0)
    std, prac, real = (overturning.circular_contact(d, gamma, **args) for d in ("standard", "practical", "realistic"))
    assert std.mx == pytest.approx(-1500.0 * (0.08 - 0.015) * np.tan(gamma))  # (4.126)
    assert real.mx == pytest.approx(0.0) and real.y_c == pytest.approx(0.065 * np.sin(gamma))  # (4.131), (4.132)
    assert prac.loaded_radius == pytest.approx(0.3 - 0.015)  # (4.127)
    # "the moment about the longitudinal axis through the wheel center remains, of course, the same"
    assert std.mx_wheel_centre == pytest.approx(real.mx_wheel_centre)
    assert prac.mx_wheel_centre == pytest.approx(real.mx_wheel_centre, rel=0.05)
    with pytest.raises(ValueError, match="definition"):
        overturning.circular_contact("ideal", gamma, **args)


def test_axle_conversions_at_zero_camber_are_identities():
    assert overturning.aligning_torque_from_axle(12.0, 3.0, 400.0, 0.3, 0.0) == pytest.approx(12.0)
    assert overturning.aligning_torque_from_axle_and_my(3.0, 12.0, 0.0) == pytest.approx(12.0)
    assert overturning.free_rolling_fx(12.0, -6.0, 0.3, 0.0) == pytest.approx(20.0)  # -M_y/r at gamma = 0


# --------------------------------------------------------------------------------------------------- CLI


def test_cli_curve_round_trip(capsys):
    assert main(["curve", "--b", "10", "--c", "1.3", "--d", "4000", "--e", "-0.5"]) == 0
    rows = dict(line.split() for line in capsys.readouterr().out.splitlines())
    assert float(rows["slope"]) == pytest.approx(10 * 1.3 * 4000)
    assert float(rows["peak"]) == 4000.0
    assert float(rows["asymptote"]) == pytest.approx(4000 * np.sin(0.65 * np.pi), rel=1e-9)
    argv = [
        "curve",
        "--peak",
        rows["peak"],
        "--asymptote",
        rows["asymptote"],
        "--peak-position",
        rows["peak_position"],
        "--slope",
        rows["slope"],
    ]
    assert main(argv) == 0
    back = dict(line.split() for line in capsys.readouterr().out.splitlines())
    assert [float(back[k]) for k in "BCDE"] == pytest.approx([10.0, 1.3, 4000.0, -0.5], rel=1e-8)


@pytest.mark.parametrize(
    "argv",
    [
        ["curve", "--b", "10", "--c", "1.3"],
        ["curve", "--b", "10", "--c", "1.3", "--d", "1", "--e", "0", "--peak", "1"],
        ["curve", "--peak", "1", "--asymptote", "1.2", "--peak-position", "0.1", "--slope", "3"],
        ["curve", "--b", "10", "--c", "0.9", "--d", "1", "--e", "0"],
    ],
)
def test_cli_curve_errors_are_one_line_exit_2(argv):
    proc = subprocess.run([sys.executable, "-m", "tyrekit", *argv], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stdout == "" and proc.stderr.count("\n") == 1 and proc.stderr.startswith("tyrekit: error: ")
