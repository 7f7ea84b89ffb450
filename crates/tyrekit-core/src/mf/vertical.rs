//! Vertical and geometric quantities beyond the seed (NOTES.md section 4): wheel speed and effective rolling
//! radius, deflection and loaded radius from (4.E68), contact patch, carcass stiffnesses, relaxation lengths.

use super::evaluate::Model;
use super::inputs::Point;
use super::sgn;
use crate::params::Params;

/// Tolerance of the effective-rolling-radius iteration [m] (NOTES.md 4.1).
const RE_TOL: f64 = 1e-9;
/// Cap on that iteration; it converges in a handful of steps for any physical Q_V1.
const RE_MAX_ITER: usize = 100;
/// Deflection reported at zero load, so that the secant stiffness is 0 (NOTES.md 5.4) [m].
const RHO_AT_ZERO_LOAD: f64 = 1e-6;

/// q_Fz1 = sqrt((C_z0 R_o / F_zo)^2 - 4 q_Fz2), so that dF_z/drho = C_z0 at F_zo (NOTES.md 4.3).
pub(crate) fn stiffness_coefficient(p: &Params) -> f64 {
    ((p.VERTICAL_STIFFNESS * p.UNLOADED_RADIUS / p.FNOMIN).powi(2) - 4.0 * p.Q_FZ2).sqrt()
}

/// Vertical stiffness at nominal load corrected for pressure, C_z = VERTICAL_STIFFNESS (1 + PFZ1 dp_i) [N/m].
pub(crate) fn pressure_stiffness(m: &Model, pt: &Point) -> f64 {
    m.p.VERTICAL_STIFFNESS * (1.0 + m.p.PFZ1 * pt.dpi)
}

/// Free-spinning radius R_Omega = R_o (q_re0 + q_V1 (Omega R_o / V_o)^2) [m] (Besselink et al. 2010 eq. 1).
pub(crate) fn free_radius(m: &Model, omega: f64) -> f64 {
    let p = &m.p;
    let w = omega * p.UNLOADED_RADIUS / p.LONGVL;
    p.UNLOADED_RADIUS * (p.Q_RE0 + p.Q_V1 * w * w)
}

/// Wheel spin rate and effective rolling radius (omega, R_e) [rad/s, m] (NOTES.md 4.1).
///
/// With `omega` given, R_e is evaluated once; otherwise the rolling speed R_e omega = V_x + kappa |V_x| (from
/// (4.E5) with V_sx = V_x - R_e omega) is iterated on R_e until R_e changes by less than 1e-9 m, converged for this
/// point alone (NOTES.md 7 item 7). MFeval's (1 + kappa) V_x is the same for V_x >= 0 and wrong backwards
/// (NOTES.md 7 item 21).
pub(crate) fn rolling_radius(m: &Model, pt: &Point, cz: f64, omega: Option<f64>) -> (f64, f64) {
    let p = &m.p;
    let fz_n = pt.fz_raw / p.FNOMIN;
    let compression = (p.FNOMIN / cz) * (p.DREFF * (p.BREFF * fz_n).atan() + p.FREFF * fz_n);
    let re_of = |w: f64| free_radius(m, w) - compression;
    if let Some(w) = omega {
        return (w, re_of(w));
    }
    let mut re = 0.965 * p.UNLOADED_RADIUS;
    let mut re_prev = p.UNLOADED_RADIUS;
    let rolling_speed = (1.0 + pt.kappa_in * sgn(pt.vx)) * pt.vx;
    let mut w = rolling_speed / re;
    for _ in 0..RE_MAX_ITER {
        if (re_prev - re).abs() <= RE_TOL {
            break;
        }
        re_prev = re;
        w = rolling_speed / re;
        re = re_of(w);
    }
    (w, re)
}

/// Deflection, loaded radius and secant vertical stiffness (rho_z, R_l, C_z) [m, m, N/m] by inverting (4.E68)
/// for the MF 6.1 load model (NOTES.md 4.3).
///
/// The book variant keeps the camber term
/// q_Fz3 gamma^2 of (4.E68) (NOTES.md 3.10 item 19).
pub(crate) fn deflection(m: &Model, pt: &Point, omega: f64, fx: f64, fy: f64) -> (f64, f64, f64) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let fz0 = p.FNOMIN;
    let qfz1 = if m.forms.fz_camber_term { m.qfz1 + p.Q_FZ3 * pt.gamma * pt.gamma } else { m.qfz1 }; // (4.E68)
    let speed_force = (1.0 + p.Q_V2 * (r0 / p.LONGVL) * omega.abs() - (p.Q_FCX * fx / fz0).powi(2)
        - (p.Q_FCY * fy / fz0).powi(2))
        * (1.0 + p.PFZ1 * pt.dpi)
        * fz0; // (4.E68) without the deflection polynomial
    let target = pt.fz_floor;
    let x = if p.Q_FZ2 == 0.0 {
        target / (speed_force * qfz1)
    } else {
        (-qfz1 + (qfz1 * qfz1 + 4.0 * p.Q_FZ2 * target / speed_force).sqrt()) / (2.0 * p.Q_FZ2)
    };
    let rho = if target == 0.0 { RHO_AT_ZERO_LOAD } else { (x * r0).max(0.0) };
    let rl = (free_radius(m, omega) - rho).max(0.0);
    (rho, rl, target / rho)
}

/// Contact patch length and width (2a, 2b) [m] for MF 6.x (NOTES.md 4.5).
pub(crate) fn contact_patch(m: &Model, pt: &Point, cz: f64) -> (f64, f64) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let bottom = r0 - p.RIM_RADIUS - p.BOTTOM_OFFST;
    let fz = if r0 - pt.fz_raw / cz < p.RIM_RADIUS + p.BOTTOM_OFFST { bottom * cz } else { pt.fz_raw };
    let q = fz / (cz * r0);
    let a = r0 * (p.Q_RA2 * q + p.Q_RA1 * q.sqrt());
    let b = p.WIDTH * (p.Q_RB2 * q + p.Q_RB1 * q.cbrt());
    (2.0 * a, 2.0 * b)
}

/// Longitudinal and lateral carcass stiffness (C_x, C_y) [N/m] (Besselink et al. 2010 eqs. 17-18, NOTES.md 4.6).
pub(crate) fn carcass_stiffness(m: &Model, pt: &Point) -> (f64, f64) {
    let p = &m.p;
    let (dfz, dpi) = (pt.dfz, pt.dpi);
    let cx = p.LONGITUDINAL_STIFFNESS * (1.0 + p.PCFX1 * dfz + p.PCFX2 * dfz * dfz) * (1.0 + p.PCFX3 * dpi);
    let cy = p.LATERAL_STIFFNESS * (1.0 + p.PCFY1 * dfz + p.PCFY2 * dfz * dfz) * (1.0 + p.PCFY3 * dpi);
    (cx, cy)
}
