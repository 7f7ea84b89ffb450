"""Figure 4.7 (Pacejka 2012, section 4.2.2): (a) cornering force and (b) aligning torque vs longitudinal force at
a new load and camber angle, computed with the similarity method (4.27)-(4.40), slip angle as parameter.

Table 4.1 reference (c_9 = 0.3, c_10 = 0, c_11 = 4), theoretical slip (4.27a,b) with F_xo read through (4.30a).
Pacejka (2012) does not give the load and camber of the figure; F_z = 4000 N and gamma = 2 deg are assumed. Each
curve sweeps kappa from -1 (lock) to +1 at constant alpha.

Usage: python examples/figure_4_7.py [outdir]
"""

from __future__ import annotations

import numpy as np

from _common import figure, output_dir, save, style
from tyrekit.similarity import Similarity

FZ = 4000.0
"""Load assumed for the figure [N]."""
GAMMA_DEG = 2.0
"""Camber angle assumed for the figure [deg]."""
ALPHAS_DEG = (1.0, 2.0, 4.0, 8.0, 12.0)
"""Slip angles of the curves [deg]."""


def main() -> None:
    out = output_dir()
    s = Similarity.table_4_1()
    kappa = np.linspace(-1.0, 1.0, 2001)
    gamma = np.radians(GAMMA_DEG)
    fig, (ax_f, ax_m) = figure(1, 2, (12, 5))
    for a in ALPHAS_DEG:
        f = s.combined(kappa, np.radians(a), fz=FZ, gamma=gamma)
        ax_f.plot(f.fx, f.fy, label=f"alpha = {a:g} deg")
        ax_m.plot(f.fx, f.mz, label=f"alpha = {a:g} deg")
        i0 = int(np.argmin(np.abs(kappa)))
        slope = (f.fy[i0 + 1] - f.fy[i0 - 1]) / (f.fx[i0 + 1] - f.fx[i0 - 1])
        print(
            f"alpha = {a:4.1f} deg: F_y(kappa = 0) = {f.fy[i0]:7.1f} N, M_z = {f.mz[i0]:7.2f} N m, "
            f"dF_y/dF_x at F_x = 0: {slope:+.4f}; at lock F_x = {f.fx[0]:.0f} N, F_y = {f.fy[0]:.0f} N"
        )
    for ax, yl in ((ax_f, "F_y [N]"), (ax_m, "M_z [N m]")):
        ax.set_xlabel("F_x [N]")
        ax.set_ylabel(yl)
        style(ax)
    fig.suptitle(
        f"Figure 4.7: similarity method at F_z = {FZ:g} N, gamma = {GAMMA_DEG:g} deg (Table 4.1, (4.27)-(4.40))"
    )
    save(fig, out, "figure_4_7.png")


if __name__ == "__main__":
    main()
