//! The vertical load model (4.E68) of MF 6.1: the stiffness constants, and the deflection, loaded radius and
//! vertical stiffness at a load (docs/outputs.md#vertical-61).

use super::inputs::Point;
use super::model::Model;
use super::rolling_radius::free_radius;

/// Deflection reported at zero load, so that the secant stiffness is 0 (docs/inputs-and-limits.md#zero-load) [m].
pub(super) const RHO_AT_ZERO_LOAD: f64 = 1e-6;

/// Vertical stiffness at nominal load corrected for pressure, C_z = VERTICAL_STIFFNESS (1 + PFZ1 dp_i) [N/m].
pub(crate) fn pressure_stiffness(m: &Model, pt: &Point) -> f64 {
    m.p.VERTICAL_STIFFNESS * (1.0 + m.p.PFZ1 * pt.dpi)
}

/// Deflection, loaded radius and secant vertical stiffness (rho_z, R_l, C_z) [m, m, N/m] by inverting (4.E68)
/// for the MF 6.1 load model (docs/outputs.md#vertical-61).
///
/// The book variant keeps the camber term q_Fz3 gamma^2 of (4.E68) (docs/mf-tyre-forms.md#fz-camber).
pub(crate) fn deflection(m: &Model, pt: &Point, omega: f64, fx: f64, fy: f64) -> (f64, f64, f64) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let fz0 = p.FNOMIN;
    let qfz1 = if m.forms.fz_camber_term {
        m.qfz1 + p.Q_FZ3 * pt.gamma * pt.gamma
    } else {
        m.qfz1
    }; // (4.E68)
    let speed_force = (1.0 + p.Q_V2 * (r0 / p.LONGVL) * omega.abs()
        - (p.Q_FCX * fx / fz0).powi(2)
        - (p.Q_FCY * fy / fz0).powi(2))
        * (1.0 + p.PFZ1 * pt.dpi)
        * fz0; // (4.E68) without the deflection polynomial
    let target = pt.fz_floor;
    let x = if p.Q_FZ2 == 0.0 {
        target / (speed_force * qfz1)
    } else {
        (-qfz1 + (qfz1 * qfz1 + 4.0 * p.Q_FZ2 * target / speed_force).sqrt()) / (2.0 * p.Q_FZ2)
    };
    let rho = if target == 0.0 {
        RHO_AT_ZERO_LOAD
    } else {
        (x * r0).max(0.0)
    };
    let rl = (free_radius(m, omega) - rho).max(0.0);
    (rho, rl, target / rho)
}
