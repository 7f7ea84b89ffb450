//! Wheel spin rate, free-spinning radius and effective rolling radius (docs/outputs.md#rolling-radius).

use super::inputs::Point;
use super::model::Model;
use super::sgn;

/// Tolerance of the effective-rolling-radius iteration [m] (docs/outputs.md#rolling-radius).
pub(super) const RE_TOL: f64 = 1e-9;
/// Cap on that iteration; it converges in a handful of steps for any physical Q_V1.
pub(super) const RE_MAX_ITER: usize = 100;
/// Free-spinning radius R_Omega = R_o (q_re0 + q_V1 (Omega R_o / V_o)^2) [m] (Besselink et al. 2010 eq. 1).
pub(crate) fn free_radius(m: &Model, omega: f64) -> f64 {
    let p = &m.p;
    let w = omega * p.UNLOADED_RADIUS / p.LONGVL;
    p.UNLOADED_RADIUS * (p.Q_RE0 + p.Q_V1 * w * w)
}

/// Wheel spin rate and effective rolling radius (omega, R_e) [rad/s, m] (docs/outputs.md#rolling-radius).
///
/// With `omega` given, R_e is evaluated once; otherwise the rolling speed R_e omega = V_x + kappa |V_x| (from
/// (4.E5) with V_sx = V_x - R_e omega) is iterated on R_e until R_e changes by less than 1e-9 m, converged for this
/// point alone (docs/mfeval.md#omega-per-point). MFeval's (1 + kappa) V_x is the same for V_x >= 0 and wrong
/// backwards (docs/mfeval.md#omega-backwards).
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
