"""Run every example script into a temporary directory; check its PNGs and the numbers it prints against what
Pacejka (2012), chapter 4, states where it states any."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path
from typing import List

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def run(name: str, out: Path) -> str:
    proc = subprocess.run([sys.executable, str(EXAMPLES / name), str(out)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def numbers(pattern: str, text: str) -> List[float]:
    match = re.search(pattern, text)
    assert match, f"{pattern!r} not in output:\n{text}"
    return [float(g) for g in match.groups()]


def pngs_exist(out: Path, *names: str) -> None:
    for name in names:
        path = out / name
        assert path.is_file() and path.stat().st_size > 10_000, name
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_figure_4_3(tmp_path):
    text = run("figure_4_3.py", tmp_path)
    pngs_exist(tmp_path, "figure_4_3.png")
    # F_zo = 3000 N -> F_z = 1500 N; the peak scales with the load, mu F_z (4.1)
    assert numbers(r"peak F_y: ([\d.]+) N at F_zo, ([\d.]+) N at 1500 N", text) == pytest.approx([3000, 1500], rel=1e-4)


def test_figure_4_4(tmp_path):
    text = run("figure_4_4.py", tmp_path)
    pngs_exist(tmp_path, "figure_4_4.png")
    # (4.9) = (4.56) with p_1 = c_1 c_2 F_zo = 31920 N/rad, reached at F_z = p_2 = c_2 F_zo = 3990 N
    peak, at = numbers(r"maximum c_1 c_2 F_zo = (\d+) N/rad at F_z = (\d+) N", text)
    assert peak == pytest.approx(8 * 1.33 * 3000, rel=1e-4) and at == pytest.approx(3990, abs=10)
    assert numbers(r"t = c_4 a_o = ([\d.]+) m", text) == [0.04]


def test_figure_4_5(tmp_path):
    text = run("figure_4_5.py", tmp_path)
    pngs_exist(tmp_path, "figure_4_5.png")
    # small camber: F_y(0) ~ C_F_gamma gamma; M_z(0) "should become equal to C_M_gamma gamma" (above 4.19)
    fy0, cfg = numbers(r"F_y\(alpha = 0\) = ([\d.]+) N \(C_F_gamma gamma = ([\d.]+) N\)", text)
    mz0, cmg = numbers(r"M_z\(alpha = 0\) = ([\d.]+) N m \(C_M_gamma gamma = ([\d.]+) N m\)", text)
    assert fy0 == pytest.approx(cfg, rel=0.01) and mz0 == pytest.approx(cmg, rel=0.01)
    # the peak side force is unchanged by the horizontal shift; F_x peaks at mu_xo F_zo = 1.26 * 3000 N
    assert numbers(r"peak F_y = ([\d.]+) N", text) == pytest.approx([3000.0], rel=1e-4)
    assert numbers(r"peak F_x = ([\d.]+) N", text) == pytest.approx([3780.0], rel=1e-4)


def test_figure_4_7(tmp_path):
    text = run("figure_4_7.py", tmp_path)
    pngs_exist(tmp_path, "figure_4_7.png")
    # "the curves of F_y vs F_x show the slight slope near F_x = 0" (theoretical slip quantities)
    slopes = [float(s) for s in re.findall(r"dF_y/dF_x at F_x = 0: ([+-][\d.]+)", text)]
    assert len(slopes) == 5 and all(-0.2 < s < -0.005 for s in slopes)


def test_figure_4_26(tmp_path):
    text = run("figure_4_26.py", tmp_path)
    pngs_exist(tmp_path, "figure_4_26.png")
    rows = {
        int(fz): (hi, lo)
        for fz, hi, lo in re.findall(r"F_z = +(\d+) N: M_x max +([-\d.]+) N m, min +([-\d.]+) N m", text)
    }
    # positive couple at low loads for positive side slip; negative at high load (section 4.3.5)
    assert float(rows[1100][1]) > 0 and float(rows[2200][1]) > 0
    assert float(rows[8800][0]) < 0
    assert "F_z =   6600 N" in text and "sign change at alpha" in text


def test_exercise_4_1(tmp_path):
    text = run("exercise_4_1.py", tmp_path)
    pngs_exist(tmp_path, "exercise_4_1.png")
    assert "Figure 4.35" in text and "stand-ins" in text
    # nominal data of the exercise: C_F_alpha_o = 400 N/deg, D_yo = mu_o F_zo = 0.8 * 3000 N
    assert numbers(r"C_F_alpha_o = ([\d.]+) N/deg", text) == pytest.approx([400.0])
    assert numbers(r"D_yo = mu_o F_zo = ([\d.]+) N", text) == pytest.approx([2400.0])
    # (4.41) with F_z = 4000 N, mu = 0.9, F_x = 2000 N
    assert numbers(r"phi_x = ([\d.]+)", text) == pytest.approx([(3600**2 - 2000**2) ** 0.5 / 3600], abs=1e-4)
    # part 2: no side force left at |F_x| = mu F_z (4.45)
    assert [float(v) for v in re.findall(r"F_y\(\|F_x\| = mu F_z\) = ([-\d.]+) N", text)] == [0.0] * 4


def test_exercise_4_2(tmp_path):
    text = run("exercise_4_2.py", tmp_path)
    pngs_exist(tmp_path, "exercise_4_2_part1.png", "exercise_4_2_part2.png", "exercise_4_2_part3.png")
    # part 1: the curves meet the data of Figures 4.36, 4.37: peak, its position, asymptote, slope
    # (C_F_kappa = 40 F_z, C_F_alpha = p_1 sin(2 arctan(F_z/p_2)) = 88 kN/rad, C_M_alpha = 0.5e-5 F_z C_F_alpha)
    expected = {"F_xo": (4400, 0.07, 3400, 160000), "F_yo": (4000, 0.15, 3400, 88000), "M_zo": (100, 0.07, -20, 1760)}
    for name, values in expected.items():
        got = numbers(name + r"\(.*?peak ([\d.]+) at [a-z ]+ = ([\d.]+), asymptote ([-\d.]+), \|BCD\| = (\d+)", text)
        assert got == pytest.approx(values, rel=1e-3)
    # part 2: peaks mu F_z at each load (4.21), (4.23); slip stiffness 40 F_z
    for fz, fx, fy in re.findall(r"F_z = (\d+) N: max F_x = (\d+) N, max F_y = (\d+) N", text):
        assert float(fx) == pytest.approx(1.1 * float(fz), rel=1e-3)
        assert float(fy) == pytest.approx(float(fz), rel=1e-3)
    assert "part 3 F_z = 6000 N, alpha = 2 deg" in text and "part 3 F_z = 6000 N, alpha = 8 deg" in text


def test_figure_4_19(tmp_path):
    text = run("figure_4_19.py", tmp_path)
    pngs_exist(tmp_path, "figure_4_19.png", "figure_4_19_mf_tyre.png")
    # (4.95) with Table 4.2: q_Crphi1 mu_y R_o F_z = 0.2 * 1 * 0.3 * 3000 N m
    assert numbers(r"M_z_phi_inf \(4.95\) = ([\d.]+) N m", text) == pytest.approx([180.0])
    for variant in ("book", "mf-tyre"):
        # R -> 0: zeta_2 -> 0 removes the side force; the spin torque tends to M_z_phi_inf (4.93)-(4.95)
        fy, mz = numbers(
            re.escape(f"[{variant}] a phi_t = 1e4 (R -> 0): ") + r"F_y = ([-\d.]+) N, M_z = ([-\d.]+)", text
        )
        assert fy == pytest.approx(0.0, abs=1.0) and abs(mz) == pytest.approx(180.0, rel=0.01)
        # zeta_1 (4.105): the peak longitudinal force diminishes with increasing spin
        peaks = numbers(
            re.escape(f"[{variant}] peak |F_x| at a phi_t = (0.0, 0.1, 0.2, 0.4, 1.0): ")
            + r"(\d+), (\d+), (\d+), (\d+), (\d+) N",
            text,
        )
        assert peaks[0] == pytest.approx(3000.0, rel=1e-3) and all(a > b for a, b in zip(peaks, peaks[1:]))
    # alpha = 90 deg, no spin: F_y at the asymptote mu F_z sin(pi C_y/2) of the sine form, C_y = 1.3
    fy90 = numbers(r"\[book\] alpha = 90 deg: F_y = ([\d.]+) N", text)[0]
    assert fy90 == pytest.approx(3000 * 0.8910065, rel=1e-3)
    # (4.103): at alpha = 90 deg the spin moment reaches M_z_phi_inf at R = 0 (mf-tyre; the book's cos'alpha
    # factor of (4.E75) makes M_z vanish at 90 deg)
    assert numbers(r"\[mf-tyre\] a phi_t = 1e4 .*?M_z = ([-\d.]+) N m at alpha = 90 deg", text) == pytest.approx(
        [180.0], rel=0.01
    )
