"""Figure 4.4 (Pacejka 2012, section 4.2.1): cornering and aligning stiffness against wheel load, Table 4.1.

C_F_alpha = c_1 c_2 F_zo sin{2 arctan(F_z/(c_2 F_zo))} (4.9), C_M_alpha = c_4 a C_F_alpha with a = a_o
sqrt(F_z/F_zo) (4.13), (4.14).

Usage: python examples/figure_4_4.py [outdir]
"""

from __future__ import annotations

import numpy as np

from _common import figure, output_dir, save
from tyrekit.similarity import Similarity, Table41


def main() -> None:
    out = output_dir()
    s = Similarity.table_4_1()
    t = Table41()
    fz = np.linspace(0.0, 10000.0, 1001)
    cfa = s.c_f_alpha(fz)
    cma = s.c_m_alpha(fz)
    fig, (ax_f, ax_m) = figure(1, 2, (11, 4.5))
    ax_f.plot(fz, cfa * np.pi / 180.0)
    ax_f.set_ylabel("C_F_alpha [N/deg]")
    ax_m.plot(fz, cma * np.pi / 180.0)
    ax_m.set_ylabel("C_M_alpha [N m/deg]")
    for ax in (ax_f, ax_m):
        ax.set_xlabel("F_z [N]")
        ax.grid(True, alpha=0.3)
        ax.axvline(t.fz0, color="k", lw=0.6, ls=":")
    fig.suptitle("Figure 4.4: cornering and aligning stiffness vs wheel load (Table 4.1, (4.9), (4.13), (4.14))")
    save(fig, out, "figure_4_4.png")
    i, j = int(np.argmax(cfa)), int(np.argmax(cma))
    print(
        f"C_F_alpha(F_zo = 3000 N) = {float(s.c_f_alpha(t.fz0)):.1f} N/rad; maximum c_1 c_2 F_zo = "
        f"{cfa[i]:.0f} N/rad at F_z = {fz[i]:.0f} N (c_2 F_zo = {t.c[1] * t.fz0:.0f} N)"
    )
    print(
        f"C_M_alpha(F_zo) = {float(s.c_m_alpha(t.fz0)):.1f} N m/rad (t = c_4 a_o = {float(s.trail(t.fz0)):.3f} m);"
        f" maximum {cma[j]:.0f} N m/rad at F_z = {fz[j]:.0f} N"
    )


if __name__ == "__main__":
    main()
