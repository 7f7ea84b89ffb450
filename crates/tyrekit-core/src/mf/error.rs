//! Why a model cannot be built or a batch cannot be evaluated.

use super::N_OUTPUTS;

/// Why a model cannot be built or a batch cannot be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// Parameter values the equations cannot use (docs/inputs-and-limits.md#parameters), every one found.
    InvalidParameters(Vec<InvalidParameter>),
    /// An output position past the end of [`super::OUTPUT_NAMES`].
    UnknownOutput { index: usize },
    /// Batch slices of different lengths.
    LengthMismatch {
        expected: usize,
        name: &'static str,
        got: usize,
    },
}

/// One parameter value, or one range of the limit checks, that the equations cannot use.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    /// The keys concerned with their values: one parameter, or the lower and the upper end of a range.
    pub values: Vec<(&'static str, f64)>,
    /// What is wrong.
    pub why: &'static str,
}

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for (i, (key, value)) in self.values.iter().enumerate() {
            let separator = if i == 0 { "" } else { ", " };
            write!(f, "{separator}{key} = {value}")?;
        }
        write!(f, ": {}", self.why)
    }
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EvalError::InvalidParameters(bad) => {
                write!(f, "invalid parameters: ")?;
                for (i, b) in bad.iter().enumerate() {
                    let separator = if i == 0 { "" } else { "; " };
                    write!(f, "{separator}{b}")?;
                }
                Ok(())
            }
            EvalError::UnknownOutput { index } => {
                write!(f, "no output at position {index}: there are {N_OUTPUTS}")
            }
            EvalError::LengthMismatch {
                expected,
                name,
                got,
            } => {
                write!(f, "input {name} has {got} points, expected {expected}")
            }
        }
    }
}

impl std::error::Error for EvalError {}
