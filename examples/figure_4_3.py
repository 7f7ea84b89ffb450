"""Figure 4.3 (Pacejka 2012, section 4.2.1): the similarity method adapts the F_y and M_z curves to a new load.

Table 4.1 reference at F_zo = 3000 N (curve 0), new load F_z = 1500 N (as the text says). F_y: step 1 stretches
by F_z/F_zo in both directions (4.1), (4.2), step 2 adapts the slope with alpha_eq of (4.4). M_z: curve 1 uses
the alpha_eq of (4.4) with the slope kept at C_M_alpha_o (first and third factors of 4.5), curve 2 multiplies
it vertically by C_M_alpha/C_M_alpha_o to the new aligning stiffness (4.5).

Usage: python examples/figure_4_3.py [outdir]
"""

from __future__ import annotations

import numpy as np

from _common import figure, output_dir, save, style
from tyrekit.similarity import Similarity

FZ = 1500.0
"""The new load of Figure 4.3 [N]."""


def main() -> None:
    out = output_dir()
    s = Similarity.table_4_1()
    fz0 = s.fz0
    alpha_deg = np.linspace(0.0, 15.0, 301)
    alpha = np.radians(alpha_deg)
    ratio_f = float(s.c_f_alpha(FZ) / s.c_f_alpha(fz0))
    ratio_m = float(s.c_m_alpha(FZ) / s.c_m_alpha(fz0))
    fy1 = FZ / fz0 * s.fy0(fz0 / FZ * alpha)  # (4.1), (4.2)
    fy2 = s.fy_pure(alpha, fz=FZ)  # (4.1), (4.4)
    mz2 = s.mz_pure(alpha, fz=FZ)  # (4.5)
    mz1 = mz2 / ratio_m  # (4.5) without its second factor
    fig, (ax_f, ax_m) = figure(1, 2, (11, 4.5))
    ax_f.plot(alpha_deg, s.fy0(alpha), label="0: F_yo at F_zo = 3000 N")
    ax_f.plot(alpha_deg, fy1, "--", label="1: x F_z/F_zo both ways (4.1, 4.2)")
    ax_f.plot(alpha_deg, fy2, label="2: slope C_F_alpha(F_z) (4.4)")
    ax_m.plot(alpha_deg, s.mz0(alpha), label="0: M_zo at F_zo")
    ax_m.plot(alpha_deg, mz1, "--", label="1: alpha_eq (4.4), slope C_M_alpha_o")
    ax_m.plot(alpha_deg, mz2, label="2: x C_M_alpha/C_M_alpha_o (4.5)")
    for ax, yl in ((ax_f, "F_y [N]"), (ax_m, "M_z [N m]")):
        ax.set_xlabel("alpha [deg]")
        ax.set_ylabel(yl)
        style(ax, vertical_axis=False)
    fig.suptitle("Figure 4.3: similarity method, F_zo = 3000 N -> F_z = 1500 N (Table 4.1)")
    save(fig, out, "figure_4_3.png")
    i = int(np.argmax(fy2))
    print(
        f"C_F_alpha(3000) = {float(s.c_f_alpha(fz0)):.1f} N/rad, C_F_alpha(1500) = {float(s.c_f_alpha(FZ)):.1f} "
        f"N/rad (ratio {ratio_f:.4f})"
    )
    print(
        f"C_M_alpha(3000) = {float(s.c_m_alpha(fz0)):.2f} N m/rad, C_M_alpha(1500) = "
        f"{float(s.c_m_alpha(FZ)):.2f} N m/rad"
    )
    print(f"peak F_y: {s.fy0(alpha).max():.1f} N at F_zo, {fy2[i]:.1f} N at 1500 N (alpha = {alpha_deg[i]:.2f} deg)")
    crossing = alpha_deg[1:][(mz2[:-1] < 0) & (mz2[1:] >= 0)]
    print(f"M_z at 1500 N: min {mz2.min():.2f} N m, back through zero at alpha = {crossing[0]:.2f} deg")


if __name__ == "__main__":
    main()
