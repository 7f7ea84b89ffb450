//! The unit tests' random numbers: a small xorshift generator, so that a test draws the same sample on every run.

/// xorshift64 (Marsaglia 2003, shifts 13, 7, 17) from a non-zero seed.
pub(crate) struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// One of `values`, or (with probability `p_typical`) uniform in `typical`.
    pub fn pick(&mut self, p_typical: f64, typical: (f64, f64), values: &[f64]) -> f64 {
        if self.uniform(0.0, 1.0) < p_typical {
            self.uniform(typical.0, typical.1)
        } else {
            values[(self.next() % values.len() as u64) as usize]
        }
    }
}
