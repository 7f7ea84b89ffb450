//! One operating point to [`Output`], and the batch loop over slices.

use super::variant::{Forms, Options};
use super::{Input, Output, N_OUTPUTS};
use crate::params::Params;

/// Why a model cannot be built or a batch cannot be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// An option the engine does not implement yet.
    Unsupported(String),
    /// A parameter value the equations cannot use (e.g. FNOMIN <= 0).
    InvalidParameter { name: &'static str, value: f64, why: &'static str },
    /// Batch slices of different lengths.
    LengthMismatch { expected: usize, name: &'static str, got: usize },
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::Unsupported(what) => write!(f, "not supported yet: {what}"),
            EvalError::InvalidParameter { name, value, why } => write!(f, "parameter {name} = {value}: {why}"),
            EvalError::LengthMismatch { expected, name, got } => {
                write!(f, "input {name} has {got} points, expected {expected}")
            }
        }
    }
}

impl std::error::Error for EvalError {}

/// Parameters and options, checked once, with the load-independent constants worked out.
#[derive(Debug, Clone)]
pub struct Model {
    pub(crate) p: Params,
    pub(crate) opts: Options,
    pub(crate) forms: Forms,
}

impl Model {
    /// Check `params` and `opts` and build the model.
    pub fn new(params: Params, opts: Options) -> Result<Model, EvalError> {
        Ok(Model { p: params, opts, forms: Forms::of(opts.variant) })
    }

    /// The parameters the model evaluates.
    pub fn params(&self) -> &Params {
        &self.p
    }

    /// The options the model evaluates with.
    pub fn options(&self) -> &Options {
        &self.opts
    }

    /// Evaluate one operating point.
    pub fn evaluate(&self, _input: &Input) -> Output {
        Output::nan()
    }
}

/// Evaluate one point: `Model::new(params, opts)?.evaluate(input)`.
pub fn evaluate(params: &Params, opts: &Options, input: &Input) -> Result<Output, EvalError> {
    Ok(Model::new(params.clone(), *opts)?.evaluate(input))
}

/// A batch of operating points as parallel slices of equal length (see [`Input`] for units).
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

/// Evaluate every point of `inputs` into the rows of `out` (one row of [`N_OUTPUTS`] per point, in
/// [`super::OUTPUT_NAMES`] order). No allocation per point.
pub fn evaluate_batch(model: &Model, inputs: &BatchInput, out: &mut [[f64; N_OUTPUTS]]) -> Result<(), EvalError> {
    let n = out.len();
    let check = |name: &'static str, s: &[f64]| {
        if s.len() == n {
            Ok(())
        } else {
            Err(EvalError::LengthMismatch { expected: n, name, got: s.len() })
        }
    };
    check("fz", inputs.fz)?;
    check("kappa", inputs.kappa)?;
    check("alpha", inputs.alpha)?;
    check("gamma", inputs.gamma)?;
    check("phit", inputs.phit)?;
    check("vx", inputs.vx)?;
    check("p", inputs.p)?;
    if let Some(w) = inputs.omega {
        check("omega", w)?;
    }
    for (i, row) in out.iter_mut().enumerate() {
        let input = Input {
            fz: inputs.fz[i],
            kappa: inputs.kappa[i],
            alpha: inputs.alpha[i],
            gamma: inputs.gamma[i],
            phit: inputs.phit[i],
            vx: inputs.vx[i],
            p: inputs.p[i],
            omega: inputs.omega.map(|w| w[i]),
        };
        *row = model.evaluate(&input).to_array();
    }
    Ok(())
}
