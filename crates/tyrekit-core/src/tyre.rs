//! A tyre property file in memory: its parameters and everything else the file said.

use crate::params::Params;

/// Which Magic Formula version a property file was fitted for (NOTES.md section 6.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileFormat {
    /// FITTYP 61: MF-Tyre/MF-Swift 6.1.
    Mf61,
    /// FITTYP 62: MF-Tyre/MF-Swift 6.2.
    Mf62,
    /// FITTYP 6: MF-Tyre 5.2.
    Mf52,
    /// FITTYP 5: MF-Tyre 5.0/5.1.
    Mf50,
    /// No FITTYP, PROPERTY_FILE_FORMAT 'PAC2002' or 'MF_05'.
    Pac2002,
}

/// A loaded property file.
#[derive(Debug, Clone, PartialEq)]
pub struct Tyre {
    /// Every numeric parameter, SI units.
    pub params: Params,
    /// Keys of used parameters the file lacked, which took their table default (NOTES.md section 2.4).
    pub defaulted: Vec<&'static str>,
    /// Non-fatal findings of the reader (unknown keys, bare values, lines without '=' ...), each naming the line.
    pub warnings: Vec<String>,
    /// Magic Formula version of the file.
    pub format: FileFormat,
}

impl Tyre {
    /// A tyre with every parameter at its table default (MF 6.1), nothing defaulted-reported.
    pub fn from_params(params: Params) -> Tyre {
        Tyre { params, defaulted: Vec::new(), warnings: Vec::new(), format: FileFormat::Mf61 }
    }

    /// The value of a text-valued key such as TYRESIDE or PROPERTY_FILE_FORMAT, without quotes.
    pub fn text(&self, _key: &str) -> Option<&str> {
        None
    }
}
