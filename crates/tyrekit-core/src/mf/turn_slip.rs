//! Turn slip and spin: the weighting factors zeta_0 ... zeta_8 of section 4.3.3 (4.75)-(4.106).
//!
//! Without turn slip every zeta is 1 (text below 4.E6a, NOTES.md 1.1). The turn-slip extension itself
//! is not implemented yet: `Model::new` refuses `Options::turn_slip`.

/// The factors zeta_0 ... zeta_8 that section 4.3.3 substitutes into (4.E9)-(4.E78).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Zeta {
    pub z0: f64,
    pub z1: f64,
    pub z2: f64,
    pub z3: f64,
    pub z4: f64,
    pub z5: f64,
    pub z6: f64,
    pub z7: f64,
    pub z8: f64,
}

impl Zeta {
    /// No spin: every zeta is 1.
    pub const NONE: Zeta = Zeta { z0: 1.0, z1: 1.0, z2: 1.0, z3: 1.0, z4: 1.0, z5: 1.0, z6: 1.0, z7: 1.0, z8: 1.0 };
}
