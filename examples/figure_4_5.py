"""Figure 4.5 (Pacejka 2012, section 4.2.1): a camber angle in the F_y and M_z vs alpha characteristics by the
similarity method, and F_x vs kappa (not affected by camber). F_z = F_zo = 3000 N, mu_y = mu_yo = 1,
mu_x = mu_xo = 1.26 (Table 4.1).

Pacejka (2012) does not give the camber angle of the figure ("a (small) camber angle"); gamma = 5 deg is assumed.
Curve 0: the reference; curve 1: moved to the left over S_Hy = (C_F_gamma/C_F_alpha) gamma (4.17); curve 2
(M_z only): plus the residual torque (4.26), the vertical shift (4.19) decaying as 1/(1 + c_7 alpha^2).

Usage: python examples/figure_4_5.py [outdir]
"""

from __future__ import annotations

import numpy as np

from _common import figure, output_dir, save, style
from tyrekit.similarity import Similarity

GAMMA_DEG = 5.0
"""Camber angle assumed for the figure [deg]."""


def main() -> None:
    out = output_dir()
    s = Similarity.table_4_1()
    gamma = np.radians(GAMMA_DEG)
    fz0 = s.fz0
    shy = float(s.c_f_gamma(fz0) / s.c_f_alpha(fz0)) * gamma  # (4.17)
    alpha_deg = np.linspace(-15.0, 15.0, 601)
    alpha = np.radians(alpha_deg)
    kappa = np.linspace(-0.5, 0.5, 401)
    fig, (ax_f, ax_m, ax_x) = figure(1, 3, (15, 4.5))
    ax_f.plot(alpha_deg, s.fy0(alpha), label="0: gamma = 0")
    ax_f.plot(alpha_deg, s.fy_pure(alpha, gamma=gamma), label=f"1: gamma = {GAMMA_DEG:g} deg (4.17), (4.24)")
    ax_m.plot(alpha_deg, s.mz0(alpha), label="0: gamma = 0")
    ax_m.plot(alpha_deg, s.mz_pure(alpha + shy), "--", label="1: shifted by S_Hy (4.17)")
    ax_m.plot(alpha_deg, s.mz_pure(alpha, gamma=gamma), label="2: + residual torque (4.26)")
    ax_x.plot(kappa, s.fx_pure(kappa), label="F_x (mu_xo = 1.26), any gamma")
    for ax, xl, yl in (
        (ax_f, "alpha [deg]", "F_y [N]"),
        (ax_m, "alpha [deg]", "M_z [N m]"),
        (ax_x, "kappa [-]", "F_x [N]"),
    ):
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        style(ax)
    fig.suptitle(
        f"Figure 4.5: camber gamma = {GAMMA_DEG:g} deg by the similarity method "
        "(F_z = F_zo = 3000 N, mu_y = 1, mu_x = 1.26)"
    )
    save(fig, out, "figure_4_5.png")
    mz_at_0 = float(s.mz_pure(0.0, gamma=gamma))
    print(
        f"gamma = {GAMMA_DEG:g} deg: S_Hy = {np.degrees(shy):.3f} deg; F_y(alpha = 0) = "
        f"{float(s.fy_pure(0.0, gamma=gamma)):.1f} N (C_F_gamma gamma = {float(s.c_f_gamma(fz0)) * gamma:.1f} N)"
    )
    print(f"M_z(alpha = 0) = {mz_at_0:.2f} N m (C_M_gamma gamma = {float(s.c_m_gamma(fz0)) * gamma:.2f} N m)")
    print(
        f"peak F_y = {s.fy_pure(alpha, gamma=gamma).max():.1f} N (unchanged by the shift); "
        f"peak F_x = {s.fx_pure(kappa).max():.1f} N = mu_xo F_zo"
    )


if __name__ == "__main__":
    main()
