//! Rolling resistance moment M_y (4.E70).

use super::inputs::Point;
use super::model::Model;
use std::f64::consts::FRAC_PI_2;

/// M_y (4.E70) [N m] from the combined longitudinal force `fx` [N]; negative for forward rolling in ISO-W.
///
/// Both variants use the leading factor F_zo R_o and the ISO-W minus sign (docs/errata.md#eq-4e70). MF-Tyre also
/// takes the raw (unclipped) load with a quadratic taper below FZMIN, flips the sign for backward running and
/// follows the wheel's rolling speed near wheel lock and at low speed (docs/mf-tyre-forms.md#my).
pub(crate) fn my(m: &Model, pt: &Point, fx: f64) -> f64 {
    let p = &m.p;
    let fz0 = p.FNOMIN;
    let v = pt.vx / p.LONGVL;
    let book = m.forms.book_my;
    let fz = if book {
        pt.fz
    } else if pt.fz_raw >= p.FZMIN {
        pt.fz_raw
    } else {
        pt.fz_raw * pt.fz_raw / p.FZMIN
    };
    let speed_terms = p.QSY1 + p.QSY2 * fx / fz0 + p.QSY3 * v.abs() + p.QSY4 * v.powi(4);
    let mut my = if m.forms.my_52 {
        -p.UNLOADED_RADIUS * fz * p.LMY * speed_terms // MF 5.2 (docs/outputs.md#mf52)
    } else {
        -p.UNLOADED_RADIUS
            * fz0
            * p.LMY
            * (speed_terms + (p.QSY5 + p.QSY6 * fz / fz0) * pt.gamma * pt.gamma)
            * (fz / fz0).powf(p.QSY7)
            * (pt.p / p.NOMPRES).powf(p.QSY8) // (4.E70)
    };
    if book {
        return my;
    }
    if pt.vx < 0.0 {
        my = -my;
    }
    let speed = pt.vx.abs();
    if speed == 0.0 {
        return 0.0;
    }
    let high = p.VXLOW / speed - 1.0;
    let low = -1.0 - p.VXLOW - high; // as MF-Tyre (docs/mf-tyre-forms.md#my)
    if pt.kappa_in >= low && pt.kappa_in <= high {
        my *= (FRAC_PI_2 * (1.0 + pt.kappa_in) * speed / p.VXLOW).sin();
    } else if pt.kappa_in < low {
        my = -my;
    }
    my
}
