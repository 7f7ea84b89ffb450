//! A tyre property file in memory: its parameters and everything else the file said.

use crate::params::Params;

/// A loaded property file.
#[derive(Debug, Clone, PartialEq)]
pub struct Tyre {
    /// Every numeric parameter, SI units.
    pub params: Params,
    /// Keys of used parameters the file lacked, which took their table default (NOTES.md section 2.4).
    pub defaulted: Vec<&'static str>,
    /// Non-fatal findings of the reader (unknown units, bare values, lines without '=' ...), each naming the line.
    pub warnings: Vec<String>,
}
