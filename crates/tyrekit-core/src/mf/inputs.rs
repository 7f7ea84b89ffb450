//! The inputs as they come: whether a point is an operating point, and a batch of them as columns. Their
//! processing (docs/inputs-and-limits.md#order) and the quantities (4.E1)-(4.E8) are the first of the equations
//! (`equations::prepare`).

use super::error::EvalError;
use super::Input;

/// Whether any input is not a finite number (NaN or infinite): such a point is no operating point, and
/// evaluates to all-NaN outputs.
pub(crate) fn is_operating_point(input: &Input) -> bool {
    [
        input.fz,
        input.kappa,
        input.alpha,
        input.gamma,
        input.phit,
        input.vx,
        input.p,
        input.omega.unwrap_or(0.0),
    ]
    .iter()
    .all(|v| v.is_finite())
}

/// A batch of operating points as parallel slices of equal length (see [`Input`] for units); a slice of one value
/// stands for that value at every point (a constant input, docs/simd.md#constant-inputs).
#[derive(Debug, Clone, Copy)]
pub struct BatchInput<'a> {
    pub fz: &'a [f64],
    pub kappa: &'a [f64],
    pub alpha: &'a [f64],
    pub gamma: &'a [f64],
    pub phit: &'a [f64],
    pub vx: &'a [f64],
    pub p: &'a [f64],
    /// Wheel spin rates, or `None` to estimate every point's.
    pub omega: Option<&'a [f64]>,
}

impl BatchInput<'_> {
    /// The number of points: the length of the longest slice (1 if every input is a constant).
    pub fn points(&self) -> usize {
        self.slices()
            .iter()
            .map(|(_, s)| s.len())
            .max()
            .unwrap_or(0)
    }

    /// The inputs by name, omega (when given) last.
    fn slices(&self) -> [(&'static str, &[f64]); 8] {
        [
            ("fz", self.fz),
            ("kappa", self.kappa),
            ("alpha", self.alpha),
            ("gamma", self.gamma),
            ("phit", self.phit),
            ("vx", self.vx),
            ("p", self.p),
            ("omega", self.omega.unwrap_or(self.fz)),
        ]
    }

    /// Every slice must have `n` points, or one value for all of them.
    pub(super) fn check(&self, n: usize) -> Result<(), EvalError> {
        match self
            .slices()
            .iter()
            .find(|(_, s)| s.len() != n && s.len() != 1)
        {
            Some(&(name, s)) => Err(EvalError::LengthMismatch {
                expected: n,
                name,
                got: s.len(),
            }),
            None => Ok(()),
        }
    }

    /// Point `i`.
    pub(super) fn point(&self, i: usize) -> Input {
        Input {
            fz: at(self.fz, i),
            kappa: at(self.kappa, i),
            alpha: at(self.alpha, i),
            gamma: at(self.gamma, i),
            phit: at(self.phit, i),
            vx: at(self.vx, i),
            p: at(self.p, i),
            omega: self.omega.map(|w| at(w, i)),
        }
    }
}

/// Point `i` of an input: `x[i]`, or the one value of a constant input.
fn at(x: &[f64], i: usize) -> f64 {
    if x.len() == 1 {
        x[0]
    } else {
        x[i]
    }
}
