//! Overturning couple M_x (4.E69).

use super::inputs::Point;
use super::model::Model;

/// M_x (4.E69) [N m] from the combined side force `fy` [N].
///
/// MF-Tyre adds q_sx12 gamma|gamma| and R_o F_y (q_sx13 + q_sx14 |gamma|), and tapers the load below FZMIN
/// (docs/mf-tyre-forms.md#mx); the book form is (4.E69) as printed with the square inside the arctan
/// (docs/errata.md#eq-4e69). F_zo is the unscaled nominal load.
pub(crate) fn mx(m: &Model, pt: &Point, fy: f64) -> f64 {
    let p = &m.p;
    let book = m.forms.book_mx;
    let fz = if book || pt.fz >= p.FZMIN {
        pt.fz
    } else {
        pt.fz * (pt.fz / p.FZMIN).powi(2)
    };
    let g = pt.gamma;
    let fz_n = fz / p.FNOMIN;
    let fy_n = fy / p.FNOMIN;
    let mut bracket = p.QSX1 * p.LVMX - p.QSX2 * g * (1.0 + p.PPMX1 * pt.dpi)
        + p.QSX3 * fy_n
        + p.QSX4
            * (p.QSX5 * (p.QSX6 * fz_n).powi(2).atan()).cos()
            * (p.QSX7 * g + p.QSX8 * (p.QSX9 * fy_n).atan()).sin()
        + p.QSX10 * (p.QSX11 * fz_n).atan() * g; // (4.E69)
    if book {
        return p.UNLOADED_RADIUS * fz * bracket * p.LMX; // (4.E69)
    }
    bracket -= p.QSX12 * g * g.abs();
    p.UNLOADED_RADIUS * fz * p.LMX * bracket
        + p.UNLOADED_RADIUS * fy * p.LMX * (p.QSX13 + p.QSX14 * g.abs())
}
