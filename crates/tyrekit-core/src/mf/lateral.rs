//! Lateral force: pure side slip (4.E19)-(4.E30) and combined slip (4.E58)-(4.E67).

use super::inputs::Point;
use super::model::Model;
use super::variant::SlipAngleInput;
use super::zeta::Zeta;
use super::{sgn_plus, EPS};
use crate::curve;

/// Pure side-slip results at one gamma*.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PureLateral {
    /// F_y0 (4.E19) [N].
    pub fy0: f64,
    /// mu_y (4.E23) [-], 0 at zero load.
    pub muy: f64,
    /// K_y_alpha (4.E25) [N/rad].
    pub kya: f64,
    /// B_y (4.E26), C_y (4.E21).
    pub by: f64,
    pub cy: f64,
    /// S_Hy (4.E27) [-], S_Vy (4.E29) [N].
    pub shy: f64,
    pub svy: f64,
}

impl PureLateral {
    /// Not worked out: the outputs asked for do not need it (docs/outputs.md#selection).
    pub const NAN: PureLateral = PureLateral {
        fy0: f64::NAN,
        muy: f64::NAN,
        kya: f64::NAN,
        by: f64::NAN,
        cy: f64::NAN,
        shy: f64::NAN,
        svy: f64::NAN,
    };
}

/// Cornering stiffness K_y_alpha (4.E25) [N/rad] at camber `gamma_s`, with the turn-slip reduction `zeta3` (4.79).
pub(crate) fn cornering_stiffness(m: &Model, pt: &Point, gamma_s: f64, zeta3: f64) -> f64 {
    let p = &m.p;
    let (fz0a, dpi) = (pt.fz0_adapted, pt.dpi);
    p.PKY1
        * fz0a
        * (1.0 + p.PPY1 * dpi)
        * (1.0 - p.PKY3 * gamma_s.abs())
        * (p.PKY4
            * ((pt.fz / fz0a) / ((p.PKY2 + p.PKY5 * gamma_s * gamma_s) * (1.0 + p.PPY2 * dpi)))
                .atan())
        .sin()
        * zeta3
        * p.LKY // (4.E25)
}

/// Camber stiffness K_y_gamma0 (4.E30) [N/rad].
pub(crate) fn camber_stiffness(m: &Model, pt: &Point) -> f64 {
    let p = &m.p;
    if m.forms.shift_52 {
        // MF 5.2 has no p_Ky6, p_Ky7: the camber stiffness follows from p_Hy3 and p_Vy3, p_Vy4 with a pressure-free
        // K_y_alpha0 scaled by lambda_Kygamma, as MFeval evaluates it (docs/outputs.md#mf52).
        let kya0 = p.PKY1
            * pt.fz0_adapted
            * (p.PKY4 * (pt.fz / (p.PKY2 * pt.fz0_adapted)).atan()).sin()
            * p.LKYC;
        return (p.PHY3 * kya0 + pt.fz * (p.PVY3 + p.PVY4 * pt.dfz)) * p.LKYC;
    }
    pt.fz * (p.PKY6 + p.PKY7 * pt.dfz) * (1.0 + p.PPY5 * pt.dpi) * p.LKYC // (4.E30)
}

/// F_y0 (4.E19)-(4.E30) at the actual camber, or with gamma* = 0 (`flat`) for F'_y of (4.E74).
pub(crate) fn pure(m: &Model, pt: &Point, flat: bool, z: &Zeta) -> PureLateral {
    let p = &m.p;
    let (fz, dfz, dpi) = (pt.fz, pt.dfz, pt.dpi);
    let (gamma_s, gamma_shift) = if flat {
        (0.0, 0.0)
    } else {
        (pt.gamma_s, pt.gamma_shift)
    };
    let g2 = gamma_s * gamma_s;
    let kya = cornering_stiffness(m, pt, gamma_s, z.z3);
    let svyg = fz * (p.PVY3 + p.PVY4 * dfz) * gamma_shift * p.LKYC * pt.lmuy_prime * z.z2; // (4.E28), (4.119)
    let kya_prime = kya + EPS * sgn_plus(kya); // (4.E39)
    let zeta4 = 1.0 + z.s_hy_phi - (1.0 - z.z0) * svyg / kya_prime; // (4.84); 1 without turn slip (zeta_0 = 1)
    let camber_shift = if m.forms.shift_52 {
        p.PHY3 * gamma_shift * p.LKYC // MF 5.2 (docs/outputs.md#mf52)
    } else {
        // (4.E27), zeta_0 on the fraction (docs/errata.md#eq-4e27)
        z.z0 * (camber_stiffness(m, pt) * gamma_shift - svyg) / kya_prime
    };
    // Effective ply-steer and conicity: the vertical shift moved back along the tangent at F_y = 0 (4.120), (4.121).
    let dsvy = m.ply.map_or(0.0, |e| {
        fz * ((e.pvy1 + e.pvy2 * dfz) - (p.PVY3 + p.PVY4 * dfz) * e.eq.gamma_con)
    });
    // (4.E27), (4.81), (4.121); low-speed factor (docs/inputs-and-limits.md#low-speed)
    let shy =
        ((p.PHY1 + p.PHY2 * dfz) * p.LHY + camber_shift + zeta4 - 1.0 - dsvy / kya_prime) * pt.ws;
    let svy = (fz * (p.PVY1 + p.PVY2 * dfz) * p.LVY * pt.lmuy_prime * z.z2 + svyg + dsvy) * pt.ws; // (4.E29), (4.120)
    let alpha_y = pt.alpha_s + shy; // (4.E20)
    let cy = p.PCY1 * p.LCY; // (4.E21)
    let muy = (p.PDY1 + p.PDY2 * dfz)
        * (1.0 + p.PPY3 * dpi + p.PPY4 * dpi * dpi)
        * (1.0 - p.PDY3 * g2)
        * pt.lmuy_star; // (4.E23)
    let dy = muy * fz * z.z2; // (4.E22)
    let mut ey = (p.PEY1 + p.PEY2 * dfz)
        * (1.0 + p.PEY5 * g2 - (p.PEY3 + p.PEY4 * gamma_s) * sgn_plus(alpha_y))
        * p.LEY; // (4.E24)
    if m.opts.limits {
        ey = ey.min(1.0); // (<= 1) of (4.E24)
    }
    let by = kya / (cy * dy + EPS * sgn_plus(dy)); // (4.E26)
    let mut fy0 = curve::sine(by, cy, dy, ey, alpha_y) + svy; // (4.E19)
    if pt.vx < 0.0 && m.opts.slip_angle == SlipAngleInput::Tangent && !m.forms.book_reverse {
        fy0 = -fy0; // MF-Tyre with alpha* = tan(alpha) sgn(V_x), backward running (docs/mf-tyre-forms.md#reverse)
    }
    let muy = if fz == 0.0 { 0.0 } else { muy }; // docs/inputs-and-limits.md#zero-load
    PureLateral {
        fy0,
        muy,
        kya,
        by,
        cy,
        shy,
        svy,
    }
}

/// Weighting G_y_kappa of the side force under longitudinal slip at camber `gamma_s`, (4.E59)-(4.E65).
pub(crate) fn g_y_kappa(m: &Model, pt: &Point, gamma_s: f64) -> f64 {
    let p = &m.p;
    let c = p.RCY1; // (4.E63)
    let mut e = p.REY1 + p.REY2 * pt.dfz; // (4.E64)
    if m.opts.limits {
        e = e.min(1.0); // (<= 1) of (4.E64)
    }
    let shyk = p.RHY1 + p.RHY2 * pt.dfz; // (4.E65)
    let b = (p.RBY1 + p.RBY4 * gamma_s * gamma_s)
        * curve::cos_atan(p.RBY2 * (pt.alpha_s - p.RBY3))
        * p.LYKA; // (4.E62)
    curve::weighting(b, c, e, shyk, pt.kappa) // (4.E59)-(4.E61)
}

/// The kappa-induced side force S_Vy_kappa (4.E66), (4.E67) [N], with `muy` of F_y0 (4.E23).
pub(crate) fn s_vy_kappa(m: &Model, pt: &Point, muy: f64, z: &Zeta) -> f64 {
    let p = &m.p;
    let dvyk = muy
        * pt.fz
        * (p.RVY1 + p.RVY2 * pt.dfz + p.RVY3 * pt.gamma_s)
        * curve::cos_atan(p.RVY4 * pt.alpha_s)
        * z.z2; // (4.E67)
                // (4.E66), RVY6 times kappa (docs/errata.md#eq-4e66)
    dvyk * (p.RVY5 * (p.RVY6 * pt.kappa).atan()).sin() * p.LVYKA * pt.ws
}
