//! Carcass stiffnesses and relaxation lengths (docs/outputs.md#carcass, docs/outputs.md#relaxation).

use super::inputs::Point;
use super::model::Model;

/// Longitudinal and lateral carcass stiffness (C_x, C_y) [N/m] (Besselink et al. 2010 eqs. 17-18,
/// docs/outputs.md#carcass).
pub(crate) fn stiffness(m: &Model, pt: &Point) -> (f64, f64) {
    let p = &m.p;
    let (dfz, dpi) = (pt.dfz, pt.dpi);
    let cx = p.LONGITUDINAL_STIFFNESS
        * (1.0 + p.PCFX1 * dfz + p.PCFX2 * dfz * dfz)
        * (1.0 + p.PCFX3 * dpi);
    let cy =
        p.LATERAL_STIFFNESS * (1.0 + p.PCFY1 * dfz + p.PCFY2 * dfz * dfz) * (1.0 + p.PCFY3 * dpi);
    (cx, cy)
}

/// Longitudinal and lateral relaxation lengths (sigma_x, sigma_y) [m] (docs/outputs.md#relaxation): from the
/// slip and carcass stiffnesses for MF 6.x (Besselink et al. 2010 eq. 19), from PTX1..3, PTY1..2 for MF 5.2.
pub(crate) fn relaxation_lengths(
    m: &Model,
    pt: &Point,
    kxk: f64,
    kya: f64,
    cx: f64,
    cy: f64,
) -> (f64, f64) {
    let p = &m.p;
    if m.forms.geometry_52 {
        let r0 = p.UNLOADED_RADIUS;
        let load = pt.fz / p.FNOMIN;
        let sigma_x = (p.PTX1 + p.PTX2 * pt.dfz) * (-p.PTX3 * pt.dfz).exp() * p.LSGKP * r0 * load;
        let sigma_y = p.PTY1
            * (2.0 * (pt.fz / (p.PTY2 * pt.fz0_adapted)).atan()).sin()
            * (1.0 - p.PKY3 * pt.gamma.abs())
            * r0
            * p.LFZO
            * p.LSGAL;
        return (sigma_x, sigma_y);
    }
    ((kxk / cx).abs(), (kya / cy).abs())
}
