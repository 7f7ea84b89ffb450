"""Figure 4.19 (Pacejka 2012, section 4.3.3): Magic Formula steady-state response to turn slip, with the
hypothetical parameters of Table 4.2.

Table 4.2's operating data: F_z = F_zo = 3000 N, R_o = 0.3 m, R_e = R_o, a = 0.1 m (half the contact length),
so a*phi_t = 0.1 m * phi_t. Not given by Pacejka (2012), assumed here: inflation pressure = NOMPRES (so every pressure
term vanishes), forward speed V_x = LONGVL = 16.7 m/s (the spin (4.76) does not depend on it at zero camber),
wheel speed omega = V_x (1 + kappa)/R_o (R_e = R_o). Table 4.2 errata of docs/errata.md#table-4-2 applied:
q_Dtphi1 = 10 (QDTP1), q_Crphi1 = 0.2, q_Crphi2 = 0.1, p_Dxphi2 = p_Dxphi3 = 0, p_Dyphi3 = p_Dyphi4 = 0. Parameters
not in the table keep tyrekit's defaults, which are 0 for every one that would act here (REX1, REX2, REY1, REY2:
the weighting functions without E, as in (4.64)).

Signs: the engine works in ISO-W, but Table 4.2 is written in the book's signs (p_Ky1 = +10), so F_y > 0 and
M_z < 0 for alpha > 0 as in the book's figures. phi_t is the engine's turn-slip input [1/m].

Main figure: variant "book" (the printed equations of Pacejka (2012), which the figure was computed with: spin phi of
(4.76), E_Drphi = q_Drphi2 = -1.5 of (4.97), the correct K_zgammar0 of (4.99)). A second PNG draws the same with
variant "mf-tyre" (TNO's MF-Tyre forms), because the two differ visibly: at alpha = 90 deg the book's M_z is 0
(the cos'alpha factor of (4.E75) and (4.E73) vanishes there), so only mf-tyre shows the spin moment M_z_phi90 of
(4.103) growing with a*phi_t; and the spin moment has opposite signs in the two (book: D_rphi of the spin phi,
mf-tyre: of phi_t with phi = -phi_t, docs/mf-tyre-forms.md#spin-moment, docs/errata.md#eq-4-76).

Usage: python examples/figure_4_19.py [outdir]
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import numpy.typing as npt

import tyrekit
from _common import figure, output_dir, save

FZ = 3000.0
"""Wheel load and nominal load of Table 4.2 [N]."""
R0 = 0.3
"""Unloaded radius R_o of Table 4.2 [m]."""
A = 0.1
"""Half the contact length a of Table 4.2 [m]."""

# fmt: off
TABLE_4_2 = {
    "FNOMIN": FZ, "UNLOADED_RADIUS": R0,
    "PCX1": 1.65, "PDX1": 1.0, "PDX2": 0.0, "PEX1": -0.5, "PEX2": 0.0, "PEX3": 0.0, "PEX4": 0.0,
    "PKX1": 12.0, "PKX2": 10.0, "PKX3": -0.6, "PHX1": 0.0, "PHX2": 0.0, "PVX1": 0.0, "PVX2": 0.0,
    "PCY1": 1.3, "PDY1": 1.0, "PDY2": 0.0, "PDY3": 0.0,
    "PEY1": -1.0, "PEY2": 0.0, "PEY3": 0.0, "PEY4": 0.0,
    "PKY1": 10.0, "PKY2": 1.5, "PKY3": 0.0, "PKY4": 2.0, "PKY5": 0.0, "PKY6": 2.5, "PKY7": 0.0,
    "PHY1": 0.0, "PHY2": 0.0, "PVY1": 0.0, "PVY2": 0.0, "PVY3": 0.15, "PVY4": 0.0,
    "QBZ1": 6.0, "QBZ2": -4.0, "QBZ3": 0.6, "QBZ4": 0.0, "QBZ5": 0.0, "QBZ9": 0.0, "QBZ10": 0.7,
    "QCZ1": 1.05, "QDZ1": 0.12, "QDZ2": -0.03, "QDZ3": 0.0, "QDZ4": -1.0, "QDZ6": 0.0, "QDZ7": 0.0,
    "QDZ8": 0.6, "QDZ9": 0.2, "QDZ10": 0.0, "QDZ11": 0.0, "QEZ1": -10.0, "QEZ2": 0.0, "QEZ3": 0.0,
    "QEZ4": 0.0, "QEZ5": 0.0, "QHZ1": 0.0, "QHZ2": 0.0, "QHZ3": 0.0, "QHZ4": 0.0,
    "RBX1": 5.0, "RBX2": 8.0, "RBX3": 0.0, "RCX1": 1.0, "RHX1": 0.0,
    "RBY1": 7.0, "RBY2": 2.5, "RBY3": 0.0, "RBY4": 0.0, "RCY1": 1.0, "RHY1": 0.02,
    "RVY1": 0.0, "RVY2": 0.0, "RVY3": -0.2, "RVY4": 14.0, "RVY5": 1.9, "RVY6": 10.0,
    "SSZ1": 0.0, "SSZ2": -0.1, "SSZ3": -1.0, "SSZ4": 0.0,
    "PDXP1": 0.4, "PDXP2": 0.0, "PDXP3": 0.0, "PKYP1": 1.0, "PDYP1": 0.4, "PDYP2": 0.0, "PDYP3": 0.0,
    "PDYP4": 0.0, "PHYP1": 1.0, "PHYP2": 0.15, "PHYP3": 0.0, "PHYP4": -4.0, "PECP1": 0.0, "PECP2": 0.0,
    "QDTP1": 10.0, "QCRP1": 0.2, "QCRP2": 0.1, "QBRP1": 0.1, "QDRP1": 1.0, "QDRP2": -1.5,
}
# fmt: on
"""Table 4.2 by .tir key, with the errata of docs/errata.md#table-4-2."""

A_PHI = (0.0, 0.1, 0.2, 0.4, 1.0)
"""The values of a*phi_t = -a/R drawn as parameter [-]."""


def table_4_2_tyre() -> tyrekit.Tyre:
    """tyrekit's default tyre with every Table 4.2 parameter set."""
    tyre = tyrekit.Tyre.defaults()
    for key, value in TABLE_4_2.items():
        tyre.params[key] = value
    return tyre


def evaluate(
    tyre: tyrekit.Tyre,
    variant: str,
    *,
    kappa: npt.ArrayLike = 0.0,
    alpha: npt.ArrayLike = 0.0,
    a_phi: npt.ArrayLike = 0.0,
) -> tyrekit.SteadyState:
    """Steady state at F_z = 3000 N with turn slip phi_t = a_phi/a, R_e = R_o."""
    vx = tyre.params["LONGVL"]
    kappa, alpha, a_phi = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (kappa, alpha, a_phi)))
    return tyre.steady_state(
        FZ,
        kappa=kappa,
        alpha=alpha,
        phit=a_phi / A,
        vx=vx,
        omega=vx * (1 + kappa) / R0,
        turn_slip=True,
        limits=False,
        variant=variant,
    )


def draw(tyre: tyrekit.Tyre, variant: str, out: Path, name: str) -> None:
    """The five diagrams of Figure 4.19 for one variant, and their key numbers."""
    alpha_deg = np.linspace(-15.0, 15.0, 301)
    kappa = np.linspace(-0.5, 0.5, 401)
    a_phi_axis = np.linspace(-1.5, 1.5, 301)
    fig, ax = figure(2, 3, (15, 8.5))
    for a_phi in A_PHI:
        side = evaluate(tyre, variant, alpha=np.radians(alpha_deg), a_phi=a_phi)
        ax[0].plot(alpha_deg, side.fy, label=f"a phi_t = {a_phi:g}")
        ax[1].plot(alpha_deg, side.mz, label=f"a phi_t = {a_phi:g}")
        ax[2].plot(kappa, evaluate(tyre, variant, kappa=kappa, a_phi=a_phi).fx, label=f"a phi_t = {a_phi:g}")
    zero = evaluate(tyre, variant, alpha=0.0, a_phi=a_phi_axis)
    ninety = evaluate(tyre, variant, alpha=np.pi / 2, a_phi=a_phi_axis)
    ax[3].plot(a_phi_axis, zero.fy, label="alpha = 0")
    ax[3].plot(a_phi_axis, ninety.fy, label="alpha = 90 deg")
    ax[4].plot(a_phi_axis, zero.mz, label="alpha = 0")
    ax[4].plot(a_phi_axis, ninety.mz, label="alpha = 90 deg")
    titles = [
        ("alpha [deg]", "F_y [N]"),
        ("alpha [deg]", "M_z [N m]"),
        ("kappa [-]", "F_x [N]"),
        ("a phi_t [-]", "F_y [N]"),
        ("a phi_t [-]", "M_z [N m]"),
    ]
    for axis, (xl, yl) in zip(ax, titles):
        axis.set_xlabel(xl)
        axis.set_ylabel(yl)
        axis.grid(True, alpha=0.3)
        axis.axhline(0.0, color="k", lw=0.6)
        axis.legend(fontsize=8)
    ax[5].axis("off")
    ax[5].text(
        0.0,
        0.95,
        f"Figure 4.19, variant {variant!r}\nTable 4.2: F_z = F_zo = 3000 N, R_o = R_e = 0.3 m,\n"
        "a = 0.1 m, p = NOMPRES, V_x = 16.7 m/s\nsigns of Table 4.2 (F_y > 0 for alpha > 0)",
        va="top",
        fontsize=10,
    )
    fig.suptitle(f"Magic Formula response to turn slip (Figure 4.19), variant {variant}")
    save(fig, out, name)

    i0 = int(np.argmin(np.abs(a_phi_axis)))
    i1 = int(np.argmin(np.abs(a_phi_axis - 1.0)))
    big = evaluate(tyre, variant, alpha=[0.0, np.pi / 2], a_phi=1e4)
    print(
        f"[{variant}] alpha = 0: F_y = {zero.fy[i0]:.1f} N, M_z = {zero.mz[i0]:.2f} N m at a phi_t = 0; "
        f"F_y = {zero.fy[i1]:.1f} N, M_z = {zero.mz[i1]:.2f} N m at a phi_t = 1"
    )
    print(
        f"[{variant}] alpha = 90 deg: F_y = {ninety.fy[i0]:.1f} N, M_z = {ninety.mz[i0]:.2f} N m at a phi_t = 0;"
        f" F_y = {ninety.fy[i1]:.1f} N, M_z = {ninety.mz[i1]:.2f} N m at a phi_t = 1"
    )
    print(
        f"[{variant}] a phi_t = 1e4 (R -> 0): F_y = {big.fy[0]:.1f} N, M_z = {big.mz[0]:.2f} N m at alpha = 0;"
        f" M_z = {big.mz[1]:.2f} N m at alpha = 90 deg"
    )
    peak_fx = [float(np.max(np.abs(evaluate(tyre, variant, kappa=kappa, a_phi=a).fx))) for a in A_PHI]
    print(f"[{variant}] peak |F_x| at a phi_t = {A_PHI}: " + ", ".join(f"{v:.0f}" for v in peak_fx) + " N")


def main() -> None:
    out = output_dir()
    tyre = table_4_2_tyre()
    mz_inf = TABLE_4_2["QCRP1"] * 1.0 * R0 * FZ  # (4.95) with mu_y = 1, F_z = F'_zo, lambda = 1
    print(f"Table 4.2 tyre: F_z = F_zo = {FZ:g} N, R_o = {R0:g} m, a = {A:g} m; M_z_phi_inf (4.95) = {mz_inf:g} N m")
    draw(tyre, "book", out, "figure_4_19.png")
    draw(tyre, "mf-tyre", out, "figure_4_19_mf_tyre.png")


if __name__ == "__main__":
    main()
