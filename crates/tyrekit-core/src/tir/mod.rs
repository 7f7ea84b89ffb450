//! The `.tir` property-file reader and writer (NOTES.md section 6).

use crate::tyre::Tyre;
use std::path::Path;

/// A property file that cannot be read: names the file, the line (1-based) and the key where known.
#[derive(Debug, Clone, PartialEq)]
pub struct TirError {
    pub file: String,
    pub line: Option<usize>,
    pub key: Option<String>,
    pub message: String,
}

impl std::fmt::Display for TirError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        if let Some(key) = &self.key {
            write!(f, ": {key}")?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for TirError {}

/// Read the property file at `path`.
pub fn read_tir(path: &Path) -> Result<Tyre, TirError> {
    let text = std::fs::read(path).map_err(|e| TirError {
        file: path.display().to_string(),
        line: None,
        key: None,
        message: e.to_string(),
    })?;
    parse_tir(&String::from_utf8_lossy(&text), &path.display().to_string())
}

/// Parse property-file text; `source` names it in errors.
pub fn parse_tir(_text: &str, source: &str) -> Result<Tyre, TirError> {
    Err(TirError { file: source.to_string(), line: None, key: None, message: "reader not written yet".into() })
}

/// The property-file text of `tyre`.
pub fn write_tir(_tyre: &Tyre) -> String {
    String::new()
}
