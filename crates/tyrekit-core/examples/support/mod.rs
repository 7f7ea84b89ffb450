//! What the examples share: a deterministic stream of numbers and a batch of columns.

use tyrekit_core::mf::BatchInput;

/// A deterministic stream of numbers in [0, 1) (a 64-bit linear congruential generator).
pub struct Lcg(pub u64);

impl Lcg {
    /// The next number, in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// The next number, in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// Columns (fz, kappa, alpha, gamma, phit, vx, p) and the wheel speeds `omega` (or none) as a batch.
pub fn batch<'a>(c: &'a [Vec<f64>; 7], omega: Option<&'a [f64]>) -> BatchInput<'a> {
    BatchInput {
        fz: &c[0],
        kappa: &c[1],
        alpha: &c[2],
        gamma: &c[3],
        phit: &c[4],
        vx: &c[5],
        p: &c[6],
        omega,
    }
}
