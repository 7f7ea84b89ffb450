//! The sign functions of Pacejka (2012) that the Magic Formula and the curve toolkit share.

/// sgn x in {-1, 0, +1}.
#[inline]
pub(crate) fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// sgn+ x: +1 for x >= 0, else -1; the sign given to epsilon beside a quantity that may be 0
/// (docs/inputs-and-limits.md#epsilon).
#[inline]
pub(crate) fn sgn_plus(x: f64) -> f64 {
    if x >= 0.0 {
        1.0
    } else {
        -1.0
    }
}
