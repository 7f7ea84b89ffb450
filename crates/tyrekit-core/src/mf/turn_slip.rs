//! Turn slip and spin: the weighting factors zeta_0 ... zeta_8 of section 4.3.3, (4.75)-(4.106).
//!
//! Without turn slip every zeta is 1 (text below 4.E6a, docs/errata.md#zeta-off). With it, [`spin`] works out
//! the factors that depend on the spin alone before the forces, and [`spin_moment`] the two (zeta_7, zeta_8)
//! that need the side force's mu_y and G_y_kappa.

use super::inputs::Point;
use super::lateral;
use super::model::Model;
use super::zeta::Zeta;
use super::{sgn, sgn_plus, EPS};
use crate::curve;
use std::f64::consts::{FRAC_2_PI, FRAC_PI_2};

/// epsilon_r of (4.98) and (4.104). MF-Tyre leaves it out and so divides 0 by 0 at phi_t = 0 and at zero load
/// (docs/mfeval.md#turn-slip-guards); the guard of Pacejka (2012) keeps those points finite.
pub(crate) const EPS_R: f64 = 1e-6;
/// Floor of the spin moment M_z_phi_inf where MF-Tyre finds it negative (docs/mf-tyre-forms.md#spin-moment).
pub(crate) const MZ_PHI_INF_FLOOR: f64 = 1e-6;

/// The spin factors zeta_0 ... zeta_6 and S_Hy_phi at wheel speed `omega` [rad/s] (zeta_7 = zeta_8 = 1 until
/// [`spin_moment`]).
pub(crate) fn spin(m: &Model, pt: &Point, omega: f64) -> Zeta {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let dfz = pt.dfz;
    let eps_gamma = p.PECP1 * (1.0 + p.PECP2 * dfz); // (4.90)
    let vc = pt.vx.hypot(pt.vx * pt.tan_alpha);
    let vc_prime = if m.forms.book_spin_speed {
        vc + m.forms.eps_v // (4.E6a)
    } else if pt.vx.abs() < p.VXLOW {
        p.VXLOW * sgn_plus(pt.vx) // MF-Tyre below VXLOW (docs/mf-tyre-forms.md#spin-speed)
    } else {
        vc
    };
    // (4.76) in ISO-W: the book's z axis points down, so the spin changes sign (docs/errata.md#eq-4-76).
    let phi = -pt.phit - (1.0 - eps_gamma) * omega * pt.gamma.sin() / vc_prime;
    let r_phi = r0 * phi;

    let b_x_phi = p.PDXP1 * (1.0 + p.PDXP2 * dfz) * curve::cos_atan(p.PDXP3 * pt.kappa); // (4.106)
    let z1 = curve::cos_atan(b_x_phi * r_phi); // (4.105)
                                               // (4.78)
    let b_y_phi = p.PDYP1 * (1.0 + p.PDYP2 * dfz) * curve::cos_atan(p.PDYP3 * pt.tan_alpha);
    // (4.77), p_Dyphi4 (docs/errata.md#eq-4-77)
    let z2 = curve::cos_atan(b_y_phi * (r_phi.abs() + p.PDYP4 * r_phi.abs().sqrt()));
    let z3 = curve::cos_atan(p.PKYP1 * r_phi * r_phi); // (4.79)

    let c_hy_phi = p.PHYP1; // (4.85)
    let d_hy_phi = (p.PHYP2 + p.PHYP3 * dfz) * sgn(pt.vx); // (4.86)
    let mut e_hy_phi = p.PHYP4; // (4.87)
    if m.opts.limits {
        e_hy_phi = e_hy_phi.min(1.0); // (<= 1) of (4.87)
    }
    let kya0 = lateral::cornering_stiffness(m, pt, 0.0, z3); // K_y_alpha0 with zeta_3 (docs/errata.md#eq-4-88)
    let kya0_prime = kya0 + EPS * sgn_plus(kya0); // (4.E39)
    let ky_r_phi0 = lateral::camber_stiffness(m, pt) / (1.0 - eps_gamma); // (4.89)
    let s_hy_phi = if d_hy_phi == 0.0 {
        0.0 // standing still: the shift's amplitude is 0 (MF-Tyre divides by it, docs/mfeval.md#turn-slip-guards)
    } else {
        let b_hy_phi = ky_r_phi0 / (c_hy_phi * d_hy_phi * kya0_prime); // (4.88)
        curve::sine(b_hy_phi, c_hy_phi, d_hy_phi, e_hy_phi, r_phi) * sgn(pt.vx) // (4.80)
    };
    Zeta {
        z0: 0.0, // (4.83)
        z1,
        z2,
        z3,
        z5: curve::cos_atan(p.QDTP1 * r_phi), // (4.91)
        z6: curve::cos_atan(p.QBRP1 * r_phi), // (4.102)
        z7: 1.0,
        z8: 1.0,
        s_hy_phi,
        phi,
        eps_gamma,
    }
}

/// Set zeta_7 (4.104) and zeta_8 (4.92) from the spin moment, with mu_y of F_y0 (4.E23) and G_y_kappa (4.E59).
pub(crate) fn spin_moment(m: &Model, pt: &Point, z: &mut Zeta, muy: f64, g_y_kappa: f64) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let fz = pt.fz_floor;
    let forms = &m.forms;
    let mut mz_phi_inf = p.QCRP1 * r0 * fz * (fz / pt.fz0_adapted).sqrt() * p.LMP; // (4.95)
    if forms.book_spin_moment {
        mz_phi_inf *= muy;
    } else {
        // MF-Tyre: |mu_y|, and a floor for a negative result (docs/mf-tyre-forms.md#spin-moment)
        mz_phi_inf *= muy.abs();
        if mz_phi_inf < 0.0 {
            mz_phi_inf = MZ_PHI_INF_FLOOR;
        }
    }
    let c_dr_phi = p.QDRP1; // (4.96)
    let d_dr_phi = mz_phi_inf / (FRAC_PI_2 * c_dr_phi).sin(); // (4.94)
    let kz_gamma_r0 = fz
        * r0
        * (p.QDZ8 + p.QDZ9 * pt.dfz + (p.QDZ10 + p.QDZ11 * pt.dfz) * pt.gamma.abs())
        * p.LKZC; // (4.99) as printed: MFeval's form of it is a defect that makes M_z infinite at F_z = F_zo
                  // (docs/mfeval.md#kzgr0)
    let denominator = c_dr_phi * d_dr_phi * (1.0 - z.eps_gamma);
    let b_dr_phi = kz_gamma_r0 / (denominator + EPS_R * sgn_plus(denominator)); // (4.98)
    let d_r_phi = if forms.book_spin_moment {
        let mut e_dr_phi = p.QDRP2; // (4.97)
        if m.opts.limits {
            e_dr_phi = e_dr_phi.min(1.0);
        }
        curve::sine(b_dr_phi, c_dr_phi, d_dr_phi, e_dr_phi, r0 * z.phi) // (4.93)
    } else {
        // MF-Tyre: turn slip, no E (docs/mf-tyre-forms.md#spin-moment)
        curve::sine(b_dr_phi, c_dr_phi, d_dr_phi, 0.0, r0 * pt.phit)
    };
    // (4.103)
    let mz_phi_90 = mz_phi_inf * FRAC_2_PI * (p.QCRP2 * r0 * pt.phit.abs()).atan() * g_y_kappa;
    // (4.104); Pacejka (2012) asks the argument to stay below 1: held there (MF-Tyre goes complex,
    // docs/mfeval.md#turn-slip-guards).
    let ratio = (mz_phi_90 / (d_r_phi.abs() + EPS_R)).clamp(-1.0, 1.0);
    z.z7 = FRAC_2_PI * ratio.acos();
    z.z8 = 1.0 + d_r_phi; // (4.92)
}
