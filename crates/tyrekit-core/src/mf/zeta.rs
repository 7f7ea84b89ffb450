//! The turn-slip weighting factors zeta_0 ... zeta_8 of section 4.3.3, as the force and moment equations take
//! them: their own module, so that the equations that use them and `turn_slip`, which works them out from the
//! cornering stiffness of `lateral`, import them without importing each other.

/// The factors zeta_0 ... zeta_8 that section 4.3.3 substitutes into (4.E9)-(4.E78), with the spin quantities
/// they are built from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Zeta {
    pub z0: f64,
    pub z1: f64,
    pub z2: f64,
    pub z3: f64,
    pub z5: f64,
    pub z6: f64,
    pub z7: f64,
    pub z8: f64,
    /// Side-force shift by spin S_Hy_phi (4.80) [-]; zeta_4 (4.84) follows from it in each F_y0 evaluation.
    pub s_hy_phi: f64,
    /// Spin phi (4.76) [1/m].
    pub phi: f64,
    /// Camber reduction factor epsilon_gamma (4.90) [-].
    pub eps_gamma: f64,
}

impl Zeta {
    /// No spin: every zeta is 1.
    pub const NONE: Zeta = Zeta {
        z0: 1.0,
        z1: 1.0,
        z2: 1.0,
        z3: 1.0,
        z5: 1.0,
        z6: 1.0,
        z7: 1.0,
        z8: 1.0,
        s_hy_phi: 0.0,
        phi: 0.0,
        eps_gamma: 0.0,
    };
}
