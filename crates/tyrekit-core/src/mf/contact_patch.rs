//! Contact patch length and width (docs/outputs.md#contact-patch).

use super::inputs::Point;
use super::model::Model;
use crate::params::Params;

/// Contact patch length and width (2a, 2b) [m] (docs/outputs.md#contact-patch).
pub(crate) fn contact_patch(m: &Model, pt: &Point, cz: f64) -> (f64, f64) {
    let p = &m.p;
    let r0 = p.UNLOADED_RADIUS;
    let bottom = r0 - p.RIM_RADIUS - p.BOTTOM_OFFST;
    let fz = if r0 - pt.fz_raw / cz < p.RIM_RADIUS + p.BOTTOM_OFFST {
        bottom * cz
    } else {
        pt.fz_raw
    };
    if m.forms.geometry_52 {
        let (q_a1, q_a2) = length_coefficients_52(p);
        let load = fz / p.FNOMIN;
        return (2.0 * r0 * (q_a2 * load + q_a1 * load.sqrt()), p.WIDTH);
    }
    let q = fz / (cz * r0);
    let a = r0 * (p.Q_RA2 * q + p.Q_RA1 * q.sqrt());
    let b = p.WIDTH * (p.Q_RB2 * q + p.Q_RB1 * q.cbrt());
    (2.0 * a, 2.0 * b)
}

/// MF 5.2's contact length coefficients (Q_A1, Q_A2) of `p`; for a file without them, MF-Tyre's empirical fit
/// (docs/outputs.md#contact-patch).
pub(crate) fn length_coefficients_52(p: &Params) -> (f64, f64) {
    if p.Q_A1 == 0.0 && p.Q_A2 == 0.0 {
        let y = (p.UNLOADED_RADIUS * p.VERTICAL_STIFFNESS / p.FNOMIN).log10();
        let q_a1 = -0.0388 * y.powi(3) + 0.2509 * y * y - 0.6283 * y + 0.6279;
        (q_a1, 1.693 * q_a1 * q_a1)
    } else {
        (p.Q_A1, p.Q_A2)
    }
}
