"""Exercise 4.2 (Pacejka 2012, end of section 4.3): force and moment characteristics at pure and combined slip
using the Magic Formula and the similarity method with kappa as input.

Part 1: B, C, D, E of F_xo(kappa), F_yo(tan alpha), M_zo(tan alpha) at F_zo = 4000 N from the data of Figures
4.36 and 4.37 by (4.52), (4.53), (4.56) (tyrekit.curve.sine_coefficients), drawn.
Part 2: pure slip F_x(kappa), F_y(alpha), M_z(alpha) at F_z = 2000, 4000, 6000 N, mu = mu_o, gamma = 0,
similarity (4.21)-(4.26).
Part 3: combined slip F_y(F_x), M_z(F_x) at F_z = 6000 N, alpha = 2 and 8 deg, kappa from -1 to +1, (4.27)-(4.40)
with c_9 a_o = 2e-5 F_zo and c_10 = 0 (part 3's text is cut off in the transcription of Pacejka (2012) used here
after "Use Eqns (4.27-"; the model of crates/tyrekit-core/src/similarity/exercises.rs, theoretical slip with
(4.30a), is used).

Usage: python examples/exercise_4_2.py [outdir]
"""

from __future__ import annotations

import numpy as np

from _common import figure, output_dir, save
from tyrekit import curve
from tyrekit.similarity import Similarity

DEG = np.pi / 180.0


def main() -> None:
    out = output_dir()
    x = Similarity.exercise_4_2()
    s = x.model
    for name, k, slip in (
        ("F_xo(kappa)", x.fx, "kappa"),
        ("F_yo(tan alpha)", x.fy, "tan alpha"),
        ("M_zo(tan alpha)", x.mz, "tan alpha"),
    ):
        features = curve.sine_features(abs(k.b), k.c, k.d, k.e)
        print(
            f"part 1 {name:16s}: B = {k.b:9.4f}, C = {k.c:.4f}, D = {k.d:7.1f}, E = {k.e:8.4f}  "
            f"(peak {features.peak:g} at {slip} = {features.peak_position:.4f}, asymptote "
            f"{features.asymptote:.1f}, |BCD| = {features.slope:.0f})"
        )

    kappa = np.linspace(-1.0, 1.0, 801)
    tan_a = np.linspace(-1.0, 1.0, 801)
    fig, ax = figure(1, 3, (15, 4.5))
    ax[0].plot(kappa, curve.sine(kappa, *x.fx))
    ax[1].plot(tan_a, curve.sine(tan_a, *x.fy))
    ax[2].plot(tan_a, curve.sine(tan_a, *x.mz))
    labels = (("kappa [-]", "F_xo [N]"), ("tan alpha [-]", "F_yo [N]"), ("tan alpha [-]", "M_zo [N m]"))
    for axis, (xl, yl) in zip(ax, labels):
        axis.set_xlabel(xl)
        axis.set_ylabel(yl)
        axis.grid(True, alpha=0.3)
        axis.axhline(0.0, color="k", lw=0.6)
    fig.suptitle("Exercise 4.2 part 1: reference curves at F_zo = 4000 N from their features (4.52), (4.53)")
    save(fig, out, "exercise_4_2_part1.png")

    alpha_deg = np.linspace(-20.0, 20.0, 801)
    alpha = alpha_deg * DEG
    fig, ax = figure(1, 3, (15, 4.5))
    for fz in x.loads:
        fx = s.fx_pure(kappa, fz=fz)
        fy = s.fy_pure(alpha, fz=fz)
        mz = s.mz_pure(alpha, fz=fz)
        ax[0].plot(kappa, fx, label=f"F_z = {fz:g} N")
        ax[1].plot(alpha_deg, fy, label=f"F_z = {fz:g} N")
        ax[2].plot(alpha_deg, mz, label=f"F_z = {fz:g} N")
        print(
            f"part 2 F_z = {fz:g} N: max F_x = {fx.max():.0f} N, max F_y = {fy.max():.0f} N, "
            f"min M_z = {mz.min():.1f} N m; C_F_kappa = {float(s.c_f_kappa(fz)):.0f} N, "
            f"C_F_alpha = {float(s.c_f_alpha(fz)):.0f} N/rad, t = {float(s.trail(fz)):.4f} m"
        )
    for axis, xl, yl in zip(ax, ("kappa [-]", "alpha [deg]", "alpha [deg]"), ("F_x [N]", "F_y [N]", "M_z [N m]")):
        axis.set_xlabel(xl)
        axis.set_ylabel(yl)
        axis.grid(True, alpha=0.3)
        axis.axhline(0.0, color="k", lw=0.6)
        axis.legend(fontsize=8)
    fig.suptitle("Exercise 4.2 part 2: pure slip at 2000, 4000, 6000 N by the similarity method (4.21)-(4.26)")
    save(fig, out, "exercise_4_2_part2.png")

    fig, (ax_f, ax_m) = figure(1, 2, (12, 5))
    for a in x.combined_alphas:
        f = s.combined(kappa, a, fz=x.combined_load)
        ax_f.plot(f.fx, f.fy, label=f"alpha = {a / DEG:g} deg")
        ax_m.plot(f.fx, f.mz, label=f"alpha = {a / DEG:g} deg")
        i0 = int(np.argmin(np.abs(kappa)))
        print(
            f"part 3 F_z = 6000 N, alpha = {a / DEG:g} deg: at kappa = 0 F_y = {f.fy[i0]:.0f} N, M_z = "
            f"{f.mz[i0]:.1f} N m; at kappa = -1 F_x = {f.fx[0]:.0f} N, F_y = {f.fy[0]:.0f} N; at kappa = 1 "
            f"F_x = {f.fx[-1]:.0f} N, F_y = {f.fy[-1]:.0f} N"
        )
    for axis, yl in ((ax_f, "F_y [N]"), (ax_m, "M_z [N m]")):
        axis.set_xlabel("F_x [N]")
        axis.set_ylabel(yl)
        axis.grid(True, alpha=0.3)
        axis.axhline(0.0, color="k", lw=0.6)
        axis.axvline(0.0, color="k", lw=0.6)
        axis.legend(fontsize=8)
    fig.suptitle("Exercise 4.2 part 3: combined slip at F_z = 6000 N, kappa -1..1 (4.27)-(4.40)")
    save(fig, out, "exercise_4_2_part3.png")


if __name__ == "__main__":
    main()
