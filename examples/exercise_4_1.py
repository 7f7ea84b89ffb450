"""Exercise 4.1 (Pacejka 2012, end of section 4.3): off-nominal side force characteristics and combined slip with
F_x as input quantity, by the similarity method (4.6)-(4.9), (4.41)-(4.46), n = 4 in (4.42a).

Nominal condition: F_zo = 3000 N, mu_o = 0.8, C_F_alpha_o = 400 N/deg, C_F_gamma_o = 50 N/deg.
Part 1: F_y(alpha) at F_z = 4000 N, mu = 0.9, gamma = 4 deg, F_x = 2000 N.
Part 2: F_y(F_x) at alpha = 2, 4, 6, 8 deg with mu = mu_o, F_z = F_zo, gamma = 0.

Figure 4.35, which holds the remaining data, is missing from the transcription of Pacejka (2012) used here: the
stand-ins are printed (and are those of crates/tyrekit-core/src/similarity/exercises.rs).

Usage: python examples/exercise_4_1.py [outdir]
"""

from __future__ import annotations

import numpy as np

from _common import figure, output_dir, save, style
from tyrekit.similarity import EXERCISE_4_1_STAND_INS, Similarity

DEG = np.pi / 180.0


def main() -> None:
    out = output_dir()
    x = Similarity.exercise_4_1()
    s = x.model
    stiffness, peak = s.stiffness_factors, s.peak_factors
    assert stiffness is not None and peak is not None, "exercise 4.1 has the curves of section 4.2 as its reference"
    (_, b_y0, _), (_, d_y0, _) = stiffness, peak
    print("NOTE: " + EXERCISE_4_1_STAND_INS + ".")
    print(f"reference F_yo (4.6)-(4.8): B_yo = {b_y0:.4f} 1/rad, C_y = 1.3, D_yo = mu_o F_zo = {d_y0:.1f} N, E_y = -1")
    print(
        f"C_F_alpha_o = {float(s.c_f_alpha(s.fz0)) * DEG:.2f} N/deg, C_F_alpha(4000 N) = "
        f"{float(s.c_f_alpha(4000.0)) * DEG:.2f} N/deg (4.9); C_F_gamma(4000 N) = "
        f"{float(s.c_f_gamma(4000.0)) * DEG:.2f} N/deg"
    )

    alpha_deg = np.linspace(-15.0, 15.0, 601)
    alpha = alpha_deg * DEG
    part1 = s.fx_input(x.part1_fx, alpha, fz=x.part1_fz, mu=x.part1_mu, gamma=x.part1_gamma).fy
    no_fx = s.fx_input(0.0, alpha, fz=x.part1_fz, mu=x.part1_mu, gamma=x.part1_gamma).fy
    nominal = s.fy0(alpha)
    phi_x = np.sqrt((x.part1_mu * x.part1_fz) ** 2 - x.part1_fx**2) / (x.part1_mu * x.part1_fz)  # (4.41)
    cfa = float(s.fx_input_cornering_stiffness(x.part1_fx, fz=x.part1_fz, mu=x.part1_mu))
    i0 = int(np.argmin(np.abs(alpha_deg)))
    print(
        f"part 1 (F_z = 4000 N, mu = 0.9, gamma = 4 deg, F_x = 2000 N): phi_x = {phi_x:.4f} (4.41), "
        f"C_F_alpha(mu, F_z, F_x) = {cfa * DEG:.2f} N/deg (4.42)"
    )
    i4 = int(np.argmin(np.abs(alpha_deg - 4.0)))
    print(
        f"  F_y(0) = {part1[i0]:.1f} N, F_y(4 deg) = {part1[i4]:.1f} N, max F_y = {part1.max():.1f} N "
        f"(phi_x mu F_z = {phi_x * x.part1_mu * x.part1_fz:.1f} N)"
    )

    fig, (ax1, ax2) = figure(1, 2, (12, 5))
    ax1.plot(alpha_deg, nominal, label="nominal: F_zo = 3000 N, mu_o = 0.8")
    ax1.plot(alpha_deg, no_fx, "--", label="F_z = 4000 N, mu = 0.9, gamma = 4 deg, F_x = 0")
    ax1.plot(alpha_deg, part1, label="part 1: ... and F_x = 2000 N")
    ax1.set_xlabel("alpha [deg]")
    ax1.set_ylabel("F_y [N]")
    mu_fz = x.part2_mu * x.part2_fz
    fx = np.linspace(-mu_fz, mu_fz, 801)
    for a in x.part2_alphas:
        fy = s.fx_input(fx, a, fz=x.part2_fz, mu=x.part2_mu, gamma=x.part2_gamma).fy
        ax2.plot(fx, fy, label=f"alpha = {a / DEG:g} deg")
        print(
            f"part 2 alpha = {a / DEG:g} deg: F_y(F_x = 0) = {fy[400]:.1f} N, F_y(F_x = -1200 N) = "
            f"{float(np.interp(-1200.0, fx, fy)):.1f} N, F_y(F_x = +1200 N) = "
            f"{float(np.interp(1200.0, fx, fy)):.1f} N, F_y(|F_x| = mu F_z) = {fy[0]:.1f} N"
        )
    ax2.set_xlabel("F_x [N]")
    ax2.set_ylabel("F_y [N]")
    for ax in (ax1, ax2):
        style(ax)
    fig.suptitle("Exercise 4.1: similarity method with F_x as input (Figure 4.35 data: stand-ins, see output)")
    save(fig, out, "exercise_4_1.png")


if __name__ == "__main__":
    main()
