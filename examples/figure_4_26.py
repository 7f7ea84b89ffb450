"""Figure 4.26 (Pacejka 2012, section 4.3.5): overturning couple due to side slip, M_x = -F_z(y_1 + y_2)
(4.122)-(4.124), with the parameters of Table 4.3 and its side force (4.E19)-(4.E26), at several loads.

Pacejka (2012) does not list the loads of the figure; F_z = 0.25, 0.5, 1, 1.5, 2 F_zo (F_zo = 4.4 kN) are drawn.

Usage: python examples/figure_4_26.py [outdir]
"""

from __future__ import annotations

import numpy as np

from _common import figure, output_dir, save, style
from tyrekit import overturning

LOAD_FACTORS = (0.25, 0.5, 1.0, 1.5, 2.0)
"""Loads drawn, as multiples of F_zo [-]."""


def main() -> None:
    out = output_dir()
    table = overturning.Table43()
    alpha_deg = np.linspace(-15.0, 15.0, 601)
    alpha = np.radians(alpha_deg)
    fig, (ax_f, ax_m) = figure(1, 2, (12, 4.8))
    for k in LOAD_FACTORS:
        fz = k * table.fz0
        fy = overturning.table_4_3_side_force(fz, alpha)
        mx = overturning.side_slip_couple(fz, fy, table).mx
        ax_f.plot(alpha_deg, fy, label=f"F_z = {fz / 1000:g} kN")
        ax_m.plot(alpha_deg, mx, label=f"F_z = {fz / 1000:g} kN")
        pos = alpha_deg > 0
        change = alpha_deg[pos][1:][np.diff(np.sign(mx[pos])) != 0]
        where = f"sign change at alpha = {change[0]:.2f} deg" if change.size else "no sign change for alpha > 0"
        print(
            f"F_z = {fz:6.0f} N: M_x max {mx[pos].max():7.2f} N m, min {mx[pos].min():7.2f} N m for "
            f"0 < alpha <= 15 deg; {where}"
        )
    for ax, yl in ((ax_f, "F_y [N]"), (ax_m, "M_x [N m]")):
        ax.set_xlabel("alpha [deg]")
        ax.set_ylabel(yl)
        style(ax)
    fig.suptitle("Figure 4.26: overturning couple (4.122)-(4.124), Table 4.3 (F_zo = 4.4 kN, R_o = 0.3 m)")
    save(fig, out, "figure_4_26.png")


if __name__ == "__main__":
    main()
