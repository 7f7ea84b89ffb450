//! Which outputs an evaluation works out: a set over [`OUTPUT_NAMES`] (docs/outputs.md#selection).

use super::{N_OUTPUTS, OUTPUT_NAMES};

/// A set of outputs, by position in [`OUTPUT_NAMES`]; [`Model::evaluate_outputs`](super::Model::evaluate_outputs)
/// works out only what they need (docs/outputs.md#selection). One constant per output (`Outputs::FX`, ...), and
/// [`Outputs::ALL`], [`Outputs::FORCES`]; `|` joins sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Outputs(u32);

const _: () = assert!(N_OUTPUTS <= 32, "Outputs holds one bit per output in a u32");

/// An output name that is not one of [`OUTPUT_NAMES`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownOutput {
    /// The name asked for.
    pub name: String,
}

impl std::fmt::Display for UnknownOutput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown output {:?}; outputs: {}",
            self.name,
            OUTPUT_NAMES.join(", ")
        )
    }
}

impl std::error::Error for UnknownOutput {}

impl Outputs {
    /// No output.
    pub const NONE: Outputs = Outputs(0);
    /// Every output.
    pub const ALL: Outputs = Outputs((1 << N_OUTPUTS) - 1);
    /// The forces and moments F_x, F_y, M_z, M_x, M_y.
    pub const FORCES: Outputs =
        Outputs(Outputs::FX.0 | Outputs::FY.0 | Outputs::MZ.0 | Outputs::MX.0 | Outputs::MY.0);

    /// The output at `index` of [`OUTPUT_NAMES`] (none past the end).
    pub const fn at(index: usize) -> Outputs {
        if index < N_OUTPUTS {
            Outputs(1 << index)
        } else {
            Outputs::NONE
        }
    }

    /// The position of output `name` in [`OUTPUT_NAMES`].
    pub fn index_of(name: &str) -> Result<usize, UnknownOutput> {
        OUTPUT_NAMES
            .iter()
            .position(|n| *n == name)
            .ok_or_else(|| UnknownOutput {
                name: name.to_owned(),
            })
    }

    /// The outputs named, in any order; the first unknown name is the error.
    pub fn from_names<S: AsRef<str>>(names: &[S]) -> Result<Outputs, UnknownOutput> {
        names.iter().try_fold(Outputs::NONE, |set, name| {
            Ok(set | Outputs::at(Outputs::index_of(name.as_ref())?))
        })
    }

    /// The outputs at `indices` of [`OUTPUT_NAMES`] (those past the end are ignored).
    pub fn from_indices(indices: &[usize]) -> Outputs {
        indices
            .iter()
            .fold(Outputs::NONE, |set, &i| set | Outputs::at(i))
    }

    /// Whether every output of `other` is in the set.
    pub const fn contains(self, other: Outputs) -> bool {
        self.0 & other.0 == other.0
    }

    /// Whether any output of `other` is in the set.
    pub const fn intersects(self, other: Outputs) -> bool {
        self.0 & other.0 != 0
    }
}

impl std::ops::BitOr for Outputs {
    type Output = Outputs;
    fn bitor(self, other: Outputs) -> Outputs {
        Outputs(self.0 | other.0)
    }
}

impl std::ops::BitOrAssign for Outputs {
    fn bitor_assign(&mut self, other: Outputs) {
        self.0 |= other.0;
    }
}
